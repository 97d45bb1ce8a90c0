// Record a connection with core.recorder, replay it with core.replay, and the file format's errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

#include "agarre/host/recording.hpp"
#include "test_support.hpp"

using namespace agarre;
using namespace agarre::test;

namespace {
std::vector<double> run_and_collect(Loaded& l, const std::string& out_path) {
  INFO(l.errors());
  REQUIRE(l.task);
  Executor ex(*l.task);
  REQUIRE(ex.start());
  const auto* out = l.task->nodes()[l.task->find(out_path.substr(0, out_path.find('.')))].component->find_output(
      out_path.substr(out_path.find('.') + 1));
  std::vector<double> seen;
  for (int i = 0; i < 20; ++i) {
    ex.step_cycle(i * 0.05);
    seen.push_back(out->present() ? static_cast<const TypedSlot<double>*>(out->slot())->value : -999.0);
  }
  ex.stop();
  return seen;
}
}  // namespace

TEST_CASE("a recorded connection replays the same values and stamps", "[recording]") {
  const auto dir = scratch_dir("record");
  const std::string file = dir + "/ramp.agrec";
  auto rec = load_text(R"(<task name="rec"><clock mode="free" period="0.05"/>
    <component id="src" type="demo.ramp"><param name="amplitude" value="1"/><param name="frequency_hz" value="2"/></component>
    <component id="gain" type="demo.gain"><param name="gain" value="2"/></component>
    <component id="rec" type="core.recorder"><param name="file" value=")" + file + R"("/></component>
    <connect from="src.value" to="gain.in"/>
    <connect from="src.value" to="rec.in"/>
  </task>)");
  const auto live = run_and_collect(rec, "gain.out");

  RecordingReader reader(file);
  CHECK(reader.header().type_name == "double");
  CHECK(reader.header().type_size == 8);
  int n = 0;
  while (auto v = reader.next()) {
    CHECK(v->present);
    CHECK(v->time_s == Approx(n * 0.05));
    ++n;
  }
  CHECK(n == 20);

  auto play = load_text(R"(<task name="play"><clock mode="free" period="0.05"/>
    <component id="src" type="core.replay"><param name="file" value=")" + file + R"("/></component>
    <component id="gain" type="demo.gain"><param name="gain" value="2"/></component>
    <connect from="src.out" to="gain.in"/>
  </task>)");
  CHECK(run_and_collect(play, "gain.out") == live);
}

TEST_CASE("replay into an input of another type is a type mismatch at load time", "[recording]") {
  const auto dir = scratch_dir("record_mismatch");
  const std::string file = dir + "/v.agrec";
  { RecordingWriter w(file, RecordingHeader{"double", 1, 8, "x"}); }
  auto l = load_text(R"(<task name="t"><clock mode="free"/>
    <component id="src" type="core.replay"><param name="file" value=")" + file + R"("/></component>
    <component id="inv" type="demo.invert"/>
    <connect from="src.out" to="inv.image"/>
  </task>)");
  CHECK_FALSE(l.task);
  CHECK_THAT(l.errors(), Catch::Contains("type mismatch: output 'out' of component 'src' (core.replay) is double, input "
                                         "'image' of component 'inv' (demo.invert) is agarre.Image"));
}

TEST_CASE("bad recording files are refused with the file named", "[recording]") {
  const auto dir = scratch_dir("record_bad");
  CHECK_THROWS_WITH(RecordingReader(dir + "/none.agrec"), "cannot open recording file '" + dir + "/none.agrec'");
  std::ofstream(dir + "/text.agrec") << "hello world, not a recording";
  CHECK_THROWS_WITH(RecordingReader(dir + "/text.agrec"), "'" + dir + "/text.agrec' is not an agarre recording (bad magic bytes)");
  {
    RecordingWriter w(dir + "/cut.agrec", RecordingHeader{"double", 1, 8, ""});
    w.write(RecordedValue{0, 0.0, true, {1, 2, 3, 4, 5, 6, 7, 8}});
  }
  // Cut the last value in half.
  std::string bytes;
  {
    std::ifstream in(dir + "/cut.agrec", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir + "/cut.agrec", std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 4);
  RecordingReader r(dir + "/cut.agrec");
  CHECK_THROWS_WITH(r.next(), "'" + dir + "/cut.agrec': the value at cycle 0 claims 8 bytes, and the file has 4 left (truncated or corrupt)");
  // A file cut inside the next record's first field is not a clean end either.
  std::ofstream(dir + "/cut2.agrec", std::ios::binary | std::ios::trunc) << bytes << std::string("\x01\x02\x03", 3);
  RecordingReader r2(dir + "/cut2.agrec");
  CHECK(r2.next());
  CHECK_THROWS_WITH(r2.next(), "'" + dir + "/cut2.agrec': truncated record header at the end of the file");

  auto l = load_text(R"(<task name="t"><clock mode="free"/>
    <component id="src" type="core.replay"><param name="file" value=")" + dir + R"(/text.agrec"/></component>
    <component id="g" type="demo.gain"/>
    <connect from="src.out" to="g.in"/>
  </task>)");
  CHECK_FALSE(l.task);
  CHECK_THAT(l.errors(), Catch::Contains("component 'src' (core.replay) refused its configuration: '" + dir +
                                         "/text.agrec' is not an agarre recording (bad magic bytes)"));
}

TEST_CASE("replay paced by time gives each record when the task clock reaches its stamp", "[recording]") {
  const auto dir = scratch_dir("record_pace");
  const std::string file = dir + "/slow.agrec";
  {
    RecordingWriter w(file, RecordingHeader{"double", 1, 8, "slow sensor"});
    for (int k = 0; k < 4; ++k) {  // a 10 Hz sensor: stamps 0, 0.1, 0.2, 0.3
      std::vector<std::uint8_t> bytes;
      ByteWriter bw(bytes);
      bw.put<double>(k * 1.0);
      w.write(RecordedValue{static_cast<std::uint64_t>(k), k * 0.1, true, bytes});
    }
  }
  for (const bool loop : {false, true}) {
    auto l = load_text(R"(<task name="t"><clock mode="free" period="0.04"/>
      <component id="src" type="core.replay"><param name="file" value=")" + file + R"("/>
        <param name="pace" value="time"/><param name="loop" value=")" + (loop ? "true" : "false") + R"("/></component>
      <component id="g" type="demo.gain"/>
      <connect from="src.out" to="g.in"/>
    </task>)");
    // run_and_collect steps at t = 0, 0.05, 0.10, ...: a record is due every other cycle
    const auto seen = run_and_collect(l, "g.out");
    const double _ = -999.0;  // absent
    if (loop) {  // the wrapped recording continues at 0.3 + 0.1 (its mean record interval)
      CHECK(std::vector<double>(seen.begin(), seen.begin() + 11) == std::vector<double>{0, _, 1, _, 2, _, 3, _, 0, _, 1});
    } else {
      CHECK(std::vector<double>(seen.begin(), seen.begin() + 7) == std::vector<double>{0, _, 1, _, 2, _, 3});
      CHECK(std::count(seen.begin() + 7, seen.end(), _) == 13);
    }
  }
}
