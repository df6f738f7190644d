#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mintime/core/error.hpp"
#include "mintime/io/atomic_file.hpp"
#include "mintime/io/csv_table.hpp"
#include "mintime/io/reproduction_record.hpp"

namespace mintime::io {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CsvTable, RoundTripPrecision) {
  CsvTable table{{"t", "y"}, {}};
  table.add_row({0.1, 1.0 / 3.0});
  const std::string csv = table.to_csv();
  EXPECT_EQ(csv.substr(0, 4), "t,y\n");
  const double y = std::stod(csv.substr(csv.find(',', 4) + 1));
  EXPECT_EQ(y, 1.0 / 3.0);
  EXPECT_THROW(table.add_row({1.0}), InvalidArgument);
}

TEST(ReproductionRecord, JsonHasTheAgreedFieldsAndNulls) {
  const std::vector<ReproductionRecord> records{
      {"t_f", 0.1125, 0.11247721473490702, "s", 0.005, "note"},
      {"extra", std::nullopt, std::nan(""), "-", std::nullopt, ""}};
  const auto json = nlohmann::json::parse(records_to_json(records));
  ASSERT_EQ(json.size(), 2u);
  EXPECT_EQ(json[0]["quantity"], "t_f");
  EXPECT_EQ(json[0]["published"].get<double>(), 0.1125);
  EXPECT_EQ(json[0]["computed"].get<double>(), 0.11247721473490702);  // full precision
  EXPECT_EQ(json[0]["unit"], "s");
  EXPECT_EQ(json[0]["tolerance"].get<double>(), 0.005);
  EXPECT_EQ(json[0]["note"], "note");
  EXPECT_TRUE(json[1]["published"].is_null());
  EXPECT_TRUE(json[1]["computed"].is_null());
  EXPECT_TRUE(json[1]["tolerance"].is_null());
  EXPECT_NEAR(records[0].relative_difference(), (0.11247721473490702 - 0.1125) / 0.1125, 1e-15);
  EXPECT_NE(records_to_text(records).find("-0.02%"), std::string::npos);
}

TEST(AtomicFile, WritesWholeAndReplaces) {
  const fs::path dir = fs::temp_directory_path() / "mintime_test_atomic";
  fs::create_directories(dir);
  const fs::path file = dir / "out.txt";
  write_file_atomically(file, "first");
  write_file_atomically(file, "second");
  EXPECT_EQ(read(file), "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);  // no temporary left behind
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingDirectoryIsAnErrorAndWritesNothing) {
  const fs::path file = fs::temp_directory_path() / "mintime_no_such_dir" / "x.txt";
  EXPECT_THROW(write_file_atomically(file, "x"), IoError);
  EXPECT_FALSE(fs::exists(file));
}

// A rename would put a regular file where a directory, device or pipe is: refused, and the thing
// there is left alone. A symbolic link is written through (the link stays a link).
TEST(AtomicFile, SpecialFilesAreNotReplacedAndLinksAreFollowed) {
  const fs::path dir = fs::temp_directory_path() / "mintime_test_atomic_special";
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  EXPECT_THROW(write_file_atomically(dir / "sub", "x"), IoError);
  EXPECT_TRUE(fs::is_directory(dir / "sub"));
  // Devices and descriptors are streams, written in place, never renamed over.
  EXPECT_NO_THROW(write_file_atomically("/dev/null", "x"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_THROW(write_file_atomically("/dev/full", "x"), IoError);  // no space left on it
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_TRUE(is_stream_path("/dev/stdout"));
  EXPECT_TRUE(is_stream_path("/proc/self/fd/1"));
  EXPECT_FALSE(is_stream_path(dir / "target.txt"));
  // Nothing is created under /dev; a descriptor is written through itself, at its own offset and
  // without truncating what it wrote before (as a redirected stdout must be).
  EXPECT_THROW(write_file_atomically("/dev/mintime-no-such-device", "x"), IoError);
  EXPECT_FALSE(fs::exists("/dev/mintime-no-such-device"));
  {
    const fs::path log = dir / "descriptor.txt";
    std::FILE* file = std::fopen(log.c_str(), "w");
    ASSERT_NE(file, nullptr);
    std::fputs("before ", file);
    std::fflush(file);
    write_file_atomically("/proc/self/fd/" + std::to_string(fileno(file)), "json ");
    std::fputs("after", file);
    std::fclose(file);
    EXPECT_EQ(read(log), "before json after");
    fs::remove(log);
  }
  write_file_atomically(dir / "target.txt", "old");
  fs::create_symlink("target.txt", dir / "link.txt");
  write_file_atomically(dir / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(read(dir / "target.txt"), "new");
  // Two spellings of one file, relative or absolute, through a missing directory and back.
  EXPECT_TRUE(same_file(dir / "missing" / ".." / "target.txt", dir / "target.txt"));
  EXPECT_TRUE(same_file(dir / "link.txt", dir / "target.txt"));
  EXPECT_TRUE(same_file(fs::relative(dir / "target.txt"), dir / "target.txt"));
  EXPECT_FALSE(same_file(dir / "target.txt", dir / "other.txt"));
  // A replaced file keeps its permissions.
  fs::permissions(dir / "target.txt", fs::perms::owner_read | fs::perms::owner_write);
  write_file_atomically(dir / "target.txt", "private");
  EXPECT_EQ(fs::status(dir / "target.txt").permissions(),
            fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink("missing.txt", dir / "dangling.txt");
  EXPECT_THROW(write_file_atomically(dir / "dangling.txt", "x"), IoError);
  EXPECT_FALSE(fs::exists(dir / "missing.txt"));
  EXPECT_NO_THROW(check_can_create_files_in(dir));
  EXPECT_THROW(check_can_create_files_in(dir / "no_such_sub"), IoError);
  // Before a computation: the directory made, the extra file's real target returned.
  EXPECT_EQ(prepare_outputs(dir / "sub", dir / "link.txt"), fs::canonical(dir / "target.txt"));
  EXPECT_EQ(prepare_outputs(dir / "sub", {}), fs::path());
  EXPECT_THROW(prepare_outputs(dir / "sub", dir / "sub"), IoError);
  EXPECT_THROW(prepare_outputs(dir / "made", dir / "sub"), IoError);
  EXPECT_FALSE(fs::exists(dir / "made"));  // made for a refused file, and removed again
  EXPECT_THROW(prepare_outputs(dir / "target.txt" / "under_a_file", {}), IoError);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 4);  // sub, target, both links: no temporary or probe left behind
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mintime::io
