// `reload` and the watch of plugin libraries: a rebuilt swap fixture put over the one in use on
// a search-path folder (temporary file, then rename, as a build does) is loaded beside the old
// build and replaces it between two cycles; a broken rebuild is refused and the old build keeps
// running; a library outside the search path is refused; 1000 reloads leave neither mappings
// nor memory behind.
#include <spdlog/spdlog.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "hot_swap_support.hpp"

namespace {
namespace fs = std::filesystem;
using namespace agarre;
using agarre::hot_swap_test::install_variant;
using agarre::hot_swap_test::mapped_files;
using agarre::hot_swap_test::Rig;
using agarre::hot_swap_test::RigOptions;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

// source (the fixture's constant, scale 3: 3 on build 1, 6 on build 2) -> twice (gain 2)
const char* const kTask = R"(<?xml version="1.0"?>
<task name="reload">
  <clock mode="free" period="0.1"/>
  <component id="source" type="swapfix.constant">
    <param name="scale" value="3"/>
  </component>
  <component id="twice" type="demo.gain">
    <param name="gain" value="2"/>
  </component>
  <connect from="source.value" to="twice.in"/>
</task>
)";

// A search-path folder holding build 1 of the fixture, and the options of a rig that uses it.
struct Folder {
  explicit Folder(const std::string& name) : dir(agarre::test::scratch_dir(name)), library(dir / "swap_fixture.so") {
    install_variant(1, library);
  }
  RigOptions options(double watch_period_s = 0.0) const {
    RigOptions o;
    o.search_paths = {dir};
    o.libraries = {library, agarre::hot_swap_test::demo_library()};
    o.watch_period_s = watch_period_s;
    return o;
  }
  fs::path dir, library;
};

constexpr std::size_t kMiB = 1024 * 1024;

}  // namespace

TEST_CASE("reload: a rebuilt library replaces the running build at the next cycle, the old one is unmapped", "[reload]") {
  Folder folder("hot_swap_reload");
  Rig rig(kTask, folder.options());
  rig.cycle();
  CHECK(rig.value("source", "value") == 3.0);
  CHECK(rig.value("twice", "out") == 6.0);
  CHECK(mapped_files("swap_fixture") == 1);

  install_variant(2, folder.library);
  rig.cycle();
  CHECK(rig.value("source", "value") == 3.0);  // nothing happens without a reload

  CHECK(rig.command("reload swap_fixture.so") == "ok: reloaded swap_fixture.so; 1 component(s) on the new build: source");
  rig.cycle();
  CHECK(rig.value("source", "value") == 6.0);  // the new code, with its parameter carried
  CHECK(rig.value("twice", "out") == 12.0);    // and its consumer reads the new instance
  CHECK(mapped_files("swap_fixture") == 1);    // the old build is gone
  CHECK(rig.host().libraries().size() == 2);
  const auto record = rig.swap().records().back();
  CHECK(record.ok);
  CHECK(record.cycle == 2);
  CHECK(record.request == "reload swap_fixture.so");

  // By type and by path, too.
  install_variant(1, folder.library);
  CHECK_THAT(rig.command("reload swapfix.constant"), StartsWith("ok: reloaded swap_fixture.so; 1 component(s)"));
  rig.cycle();
  CHECK(rig.value("source", "value") == 3.0);
  install_variant(2, folder.library);
  CHECK_THAT(rig.command("reload " + folder.library.string()), StartsWith("ok: reloaded swap_fixture.so; 1 component(s)"));
  rig.cycle();
  CHECK(rig.value("source", "value") == 6.0);
  CHECK(mapped_files("swap_fixture") == 1);

  // A type made from the reloaded library comes from the new build.
  CHECK(rig.command("swap twice swapfix.bounded_gain") == "ok: 'twice' is now swapfix.bounded_gain (was demo.gain)");
  install_variant(1, folder.library);
  CHECK(rig.command("reload swap_fixture.so") == "ok: reloaded swap_fixture.so; 2 component(s) on the new build: source, twice");
  rig.cycle();
  CHECK(rig.value("twice", "out") == 6.0);
  CHECK(mapped_files("swap_fixture") == 1);
}

TEST_CASE("reload: a broken rebuild is refused, the old build keeps running and the record says why", "[reload]") {
  Folder folder("hot_swap_broken");
  Rig rig(kTask, folder.options());
  rig.cycle();
  const Component* running = rig.component("source");

  struct Broken {
    int variant;
    std::string why;
  };
  for (const Broken& b : {Broken{3, "no longer provides component type 'swapfix.constant'"},
                          Broken{4, "was not loaded: cannot load: undefined symbol 'swapfix::calibrate(double)'"},
                          Broken{5, "'source': the replacement's interfaces differ: output 'value' has type "}}) {
    INFO("variant " << b.variant);
    install_variant(b.variant, folder.library);
    const std::string reply = rig.command("reload swap_fixture.so");
    CHECK_THAT(reply, StartsWith("error: "));
    CHECK_THAT(reply, Contains(b.why));
    CHECK_THAT(reply, Contains("the running build stays"));
    CHECK(rig.component("source") == running);
    rig.cycle();
    CHECK(rig.value("source", "value") == 3.0);
    CHECK(rig.value("twice", "out") == 6.0);
    CHECK(mapped_files("swap_fixture") == 1);  // the refused build is not kept mapped
    const auto record = rig.swap().records().back();
    CHECK_FALSE(record.ok);
    CHECK(record.result == reply);
  }
  // The types of the running build are still registered, from the running build.
  REQUIRE(rig.host().find("swapfix.constant"));
  CHECK_FALSE(rig.host().find("swapfix.other"));

  // A good rebuild after the broken ones goes through.
  install_variant(2, folder.library);
  CHECK_THAT(rig.command("reload swap_fixture.so"), StartsWith("ok: "));
  rig.cycle();
  CHECK(rig.value("source", "value") == 6.0);
}

TEST_CASE("reload: a library outside the plugin search path is refused with the reason", "[reload]") {
  Folder folder("hot_swap_outside");
  const fs::path elsewhere = fs::path(agarre::test::scratch_dir("hot_swap_outside_elsewhere")) / "swap_fixture.so";
  install_variant(2, elsewhere);
  Rig rig(kTask, folder.options());
  rig.cycle();

  const std::string reply = rig.command("reload " + elsewhere.string());
  CHECK_THAT(reply, StartsWith("error: '" + elsewhere.string() + "' is not in a plugin search path directory (search path: "));
  CHECK_THAT(reply, Contains(folder.dir.string()));
  CHECK_THAT(reply, Contains("only libraries on the search path are loaded; the running build stays"));
  CHECK(rig.command("reload nothing.so") == "error: no loaded plugin library or component type named 'nothing.so'");
  CHECK_THAT(rig.command("reload " + (folder.dir / "missing.so").string()), Contains("does not exist or is not a file"));
  rig.cycle();
  CHECK(rig.value("source", "value") == 3.0);
  CHECK(mapped_files("swap_fixture") == 1);
}

TEST_CASE("watch: a rebuilt library is picked up without a command, a broken one is refused", "[reload][watch]") {
  Folder folder("hot_swap_watch_library");
  Rig rig(kTask, folder.options(0.05));
  rig.cycle();
  CHECK(rig.value("source", "value") == 3.0);

  install_variant(2, folder.library);
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(rig.cycle_until([&] { return rig.value("source", "value") == 6.0; }, std::chrono::seconds(5)));
  const double seen_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(seen_after_s < 3.0);  // two polls of 0.05 s, generously
  auto records = rig.swap().records();
  REQUIRE(records.size() == 1);
  CHECK(records[0].source == "watch");
  CHECK(records[0].request == "reload " + folder.library.string());
  CHECK(records[0].ok);
  CHECK(mapped_files("swap_fixture") == 1);

  // A broken rebuild: refused once, the running build stays (and is not retried until the
  // file changes again).
  install_variant(3, folder.library);
  REQUIRE(rig.cycle_until([&] { return rig.swap().records().size() == 2; }, std::chrono::seconds(5)));
  records = rig.swap().records();
  CHECK(records[1].source == "watch");
  CHECK_FALSE(records[1].ok);
  CHECK_THAT(records[1].result, Contains("no longer provides component type 'swapfix.constant'"));
  for (int i = 0; i < 5; ++i) {
    rig.cycle();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  CHECK(rig.value("source", "value") == 6.0);
  CHECK(rig.swap().records().size() == 2);

  // Fixed: picked up again.
  install_variant(1, folder.library);
  REQUIRE(rig.cycle_until([&] { return rig.value("source", "value") == 3.0; }, std::chrono::seconds(5)));
  CHECK(rig.swap().records().back().ok);
}

TEST_CASE("1000 reloads in a loop: no growth in mapped libraries or memory", "[reload][soak]") {
  Folder folder("hot_swap_soak");
  Rig rig(kTask, folder.options());
  rig.cycle();
  const auto level = spdlog::get_level();
  spdlog::set_level(spdlog::level::warn);  // one info line per swap otherwise

  const auto reload = [&](int i) {
    const int variant = 1 + (i % 2);
    install_variant(variant, folder.library);
    const std::string reply = rig.command("reload swap_fixture.so");
    if (reply.rfind("ok: ", 0) != 0) FAIL("reload " << i << ": " << reply);
    rig.cycle();
    if (rig.value("source", "value") != 3.0 * variant) FAIL("reload " << i << ": value " << rig.value("source", "value"));
  };
  for (int i = 0; i < 50; ++i) reload(i);  // warm-up: allocator pools, loader caches
  const std::size_t rss_before = agarre::hot_swap_test::resident_bytes();
  std::size_t max_mapped = 0;
  std::vector<double> seconds;
  seconds.reserve(1000);
  for (int i = 0; i < 1000; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    reload(i);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    max_mapped = std::max(max_mapped, mapped_files("swap_fixture"));
  }
  const std::size_t rss_after = agarre::hot_swap_test::resident_bytes();
  spdlog::set_level(level);

  std::sort(seconds.begin(), seconds.end());
  const double growth_mib = (static_cast<double>(rss_after) - static_cast<double>(rss_before)) / kMiB;
  std::cout << "1000 reloads: median " << seconds[500] * 1e3 << " ms (copy, stage, commit, replace, one cycle), max "
            << seconds.back() * 1e3 << " ms; RSS " << rss_before / kMiB << " MiB -> " << rss_after / kMiB
            << " MiB (growth " << growth_mib << " MiB); at most " << max_mapped << " mapped fixture file(s)\n";
  CHECK(max_mapped == 1);
  CHECK(mapped_files("swap_fixture") == 1);
#if defined(__SANITIZE_ADDRESS__)
  // Under AddressSanitizer RSS says nothing: freed memory waits in its quarantine, and every
  // load of a library at a new address adds new stack traces to its never-freed stack depot
  // (measured: +600 MiB over 1000 reloads; LeakSanitizer reports no leak). The mappings above
  // are what shows the old builds going away.
  WARN("RSS growth not checked under AddressSanitizer: " << growth_mib << " MiB");
#else
  CHECK(growth_mib < 4.0);
#endif
  CHECK(rig.swap().records().size() == 1050);
}
