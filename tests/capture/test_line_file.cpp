// LineFile and write_file_whole: a file written whole is there only once
// complete, and a failed write says which file and that the disk is full.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "capture/line_file.h"
#include "capture/whole_file.h"
#include "test_paths.h"

namespace speechface::capture {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LineFile, AWholeFileIsThereOnlyOnceClosed) {
  const auto dir = test::fresh_temp_dir("line-file");
  const auto path = dir / "r1_s1.csv", part = dir / "r1_s1.csv.part";
  {
    LineFile f(path, "t_s,v1", LineFile::Mode::kWhole);
    f.line("%.1f,%d", 0.5, 3);
    f.flush();
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_EQ(read(part), "t_s,v1\n0.5,3\n");
    f.close();
  }
  EXPECT_EQ(read(path), "t_s,v1\n0.5,3\n");
  EXPECT_FALSE(std::filesystem::exists(part));
  // Not closed (stopped, or an error on the way): the file before stays, the part goes.
  {
    LineFile f(path, "t_s,v1", LineFile::Mode::kWhole);
    f.line("%.1f,%d", 9.0, 9);
  }
  EXPECT_EQ(read(path), "t_s,v1\n0.5,3\n");
  EXPECT_FALSE(std::filesystem::exists(part));
}

TEST(LineFile, LinesAsWrittenAreThereBeforeItCloses) {
  const auto path = test::fresh_temp_dir("line-file-as-written") / "frames.csv";
  LineFile f(path, "camera,sequence");
  f.line("%d,%d", 0, 41);
  f.flush();
  EXPECT_EQ(read(path), "camera,sequence\n0,41\n");
}

TEST(LineFile, AFullDiskIsToldWithTheFilesName) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  LineFile f("/dev/full", "t_s,v1");
  f.line("%d", 1);
  try {
    f.close();  // the buffered lines meet the full disk
    FAIL() << "closing a file on a full disk did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/dev/full: writing failed (No space left on device); the disk is full");
  }
}

TEST(LineFile, AFileThatCannotBeMadeSaysWhy) {
  try {
    LineFile f("/nonexistent-dir/x.csv", "a");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent-dir/x.csv: cannot create (No such file or directory)");
  }
}

TEST(WholeFile, ReplacesTheFileBeforeOnlyOnceWrittenAndSaysWhyItCannot) {
  const auto path = test::fresh_temp_dir("whole-file") / "take.json";
  write_file_whole(path, {"{\"a\": 1}", "\n"});
  write_file_whole(path, {"{\"a\": 2}", "\n"});
  EXPECT_EQ(read(path), "{\"a\": 2}\n");
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".part"));
  try {
    write_file_whole("/nonexistent-dir/x.model", {"x"});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent-dir/x.model: cannot create (No such file or directory)");
  }
}

}  // namespace
}  // namespace speechface::capture
