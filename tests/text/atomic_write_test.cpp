// write_file_atomically: the file is the new text or the old one, and no partial file is left.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "agarre/text/atomic_write.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using agarre::text::partial_path;
using agarre::text::write_file_atomically;

namespace {

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST_CASE("a new file is written whole, and an old one replaced") {
  const fs::path dir = agarre::test::scratch_dir("text_write");
  const fs::path file = dir / "report.json";
  REQUIRE(write_file_atomically(file, "{}\n").ok);
  CHECK(contents(file) == "{}\n");
  const std::string longer(100000, 'x');
  const auto written = write_file_atomically(file, longer);
  CHECK(written.ok);
  CHECK(written.error.empty());
  CHECK(contents(file) == longer);
  CHECK_FALSE(fs::exists(partial_path(file)));
}

TEST_CASE("the temporary file is in the same folder, so the rename stays on one file system") {
  CHECK(partial_path("/out/run/series.csv") == fs::path("/out/run/series.csv.partial"));
  CHECK(partial_path("summary.md").parent_path().empty());
}

TEST_CASE("a file that cannot be written leaves the old one and says why") {
  const fs::path dir = agarre::test::scratch_dir("text_fail");
  const auto missing = write_file_atomically(dir / "no_such_folder" / "x.txt", "text");
  CHECK_FALSE(missing.ok);
  CHECK(missing.error.find("no_such_folder/x.txt") != std::string::npos);

  // A folder where the file should be: the partial file is written, the rename fails.
  const fs::path occupied = dir / "taken";
  fs::create_directories(occupied / "inside");
  const auto refused = write_file_atomically(occupied, "text");
  CHECK_FALSE(refused.ok);
  CHECK(refused.error.find("taken") != std::string::npos);
  CHECK(fs::is_directory(occupied / "inside"));
  CHECK_FALSE(fs::exists(partial_path(occupied)));
}
