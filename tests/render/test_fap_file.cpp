#include <gtest/gtest.h>

#include <fstream>

#include "render/fap_file.h"
#include "test_paths.h"

namespace speechface::render {
namespace {

TEST(FapFile, ReadsTheXfaceFiles) {
  SPEECHFACE_REQUIRE_SHARED(dir, "xface-fap");
  const std::pair<const char*, size_t> files[] = {
      {"anger.fap", 108},     {"beg.fap", 107},  {"disgust.fap", 107}, {"fear.fap", 107},
      {"happy-for.fap", 107}, {"hate.fap", 107}, {"joy.fap", 108},     {"pride.fap", 107}};
  for (const auto& [name, frames] : files) {
    const FapSequence s = read_fap_file(dir / name);
    EXPECT_EQ(s.frames.size(), frames) << name;
    EXPECT_DOUBLE_EQ(s.fps, 25.0) << name;
  }
  // anger.fap, frame 1: mask from FAP 3 on, values "1 0 8 10 1 1 8 8 10 10 ...".
  const FapSequence anger = read_fap_file(dir / "anger.fap");
  const FapFrame& f = anger.frames[1];
  EXPECT_EQ(f.number, 1);
  EXPECT_FALSE(f.has(1));
  EXPECT_FALSE(f.has(2));
  EXPECT_TRUE(f.has(3));
  EXPECT_EQ(f.get(3), 0);
  EXPECT_EQ(f.get(4), 8);
  EXPECT_EQ(f.get(5), 10);
  EXPECT_EQ(f.get(6), 1);
  EXPECT_EQ(f.get(9), 8);
  EXPECT_EQ(f.get(11), 10);
}

TEST(FapFile, WhatWeWriteReadsBackEqual) {
  FapSequence s;
  s.name = "round trip";
  s.fps = 60;
  for (int k = 0; k < 5; ++k) {
    FapFrame f;
    f.number = k;
    f.set(3, 100 * k);
    f.set(53, -7 * k);
    if (k == 2) {
      f.mask.set(0);
      f.viseme = {1, 5, 40, 0};
      f.mask.set(1);
      f.expression = {2, 30, 6, 12, 1, 0};
    }
    s.frames.push_back(f);
  }
  const auto dir = test::fresh_temp_dir("fap");
  write_fap_file(dir / "a.fap", s);
  const FapSequence back = read_fap_file(dir / "a.fap");
  EXPECT_EQ(back.name, "round trip");
  EXPECT_DOUBLE_EQ(back.fps, 60);
  ASSERT_EQ(back.frames.size(), 5u);
  for (size_t k = 0; k < 5; ++k) EXPECT_EQ(back.frames[k], s.frames[k]) << k;
}

TEST(FapFile, XfaceFilesSurviveARoundTrip) {
  SPEECHFACE_REQUIRE_SHARED(dir, "xface-fap");
  const FapSequence s = read_fap_file(dir / "joy.fap");
  const auto out = test::fresh_temp_dir("fap-xface");
  write_fap_file(out / "joy.fap", s);
  const FapSequence back = read_fap_file(out / "joy.fap");
  ASSERT_EQ(back.frames.size(), s.frames.size());
  for (size_t k = 0; k < s.frames.size(); ++k) EXPECT_EQ(back.frames[k], s.frames[k]);
}

std::string error_of(const std::string& text) {
  const auto dir = test::fresh_temp_dir("fap-bad");
  std::ofstream(dir / "x.fap") << text;
  try {
    read_fap_file(dir / "x.fap");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(FapFile, MalformedFilesNameTheLine) {
  const std::string mask68 = [] {
    std::string m;
    for (int i = 0; i < 68; ++i) m += (i ? " " : "") + std::string(i == 2 ? "1" : "0");
    return m;
  }();
  EXPECT_NE(error_of("").find("empty FAP file"), std::string::npos);
  EXPECT_NE(error_of("hello\n").find("x.fap:1: expected the header"), std::string::npos);
  EXPECT_NE(error_of("2.1 t 25 1\n0 1 0\n0 5\n").find("x.fap:2: a mask line needs 68"),
            std::string::npos);
  EXPECT_NE(
      error_of("2.1 t 25 1\n" + mask68 + "\n0 5 6\n").find("x.fap:3: the mask above sets 1 FAPs"),
      std::string::npos);
  EXPECT_NE(
      error_of("2.1 t 25 1\n" + mask68 + "\n0 five\n").find("x.fap:3: 'five' is not an integer"),
      std::string::npos);
  EXPECT_NE(error_of("2.1 t 25 2\n" + mask68 + "\n0 5\n")
                .find("header says 2 frames but the file holds 1"),
            std::string::npos);
  EXPECT_NE(error_of("2.1 t 25 1\n" + mask68 + "\n").find("no values line"), std::string::npos);
  EXPECT_NE(error_of("# comment\n2.1 t 25 1\n# c\n" + mask68 + "\n0 5\n"),
            "x");  // comments are fine
  EXPECT_EQ(error_of("# comment\n2.1 t 25 1\n# c\n" + mask68 + "\n0 5\n"), "");
  std::string bad_mask = mask68;
  bad_mask[0] = '2';
  EXPECT_NE(error_of("2.1 t 25 1\n" + bad_mask + "\n0 5\n").find("mask entry 1 is '2'"),
            std::string::npos);
}

}  // namespace
}  // namespace speechface::render
