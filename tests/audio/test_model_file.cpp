#include <gtest/gtest.h>

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "audio/model.h"
#include "audio/model_file.h"
#include "test_paths.h"

namespace speechface::audio {
namespace {

Model small_model() {
  ModelSettings s;
  s.features.kind = FeatureKind::kLpc;
  s.k = 3;
  s.smooth_ms = 33.0;
  Model m;
  m.settings = s;
  m.feature_names = s.features.names();
  m.param_names = {"v1", "v2"};
  m.normalizer.mean.assign(18, 0.5f);
  m.normalizer.scale.assign(18, 2.0f);
  m.inputs = Matrix(4, 18 * 3, 0.25f);
  m.inputs.at(3, 7) = -1.5f;
  m.outputs = Matrix(4, 2, 1.0f);
  m.outputs.at(2, 1) = 42.0f;
  return m;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

std::string load_error(const std::filesystem::path& p) {
  try {
    load_model(p);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, RoundTripIsExact) {
  const auto dir = test::fresh_temp_dir("model");
  const Model m = small_model();
  save_model(m, dir / "m.model");
  const Model back = load_model(dir / "m.model");
  EXPECT_EQ(back.settings.features.kind, FeatureKind::kLpc);
  EXPECT_EQ(back.settings.k, 3);
  EXPECT_EQ(back.settings.smooth_ms, 33.0);
  EXPECT_EQ(back.settings.context.offsets(), m.settings.context.offsets());
  EXPECT_EQ(back.feature_names, m.feature_names);
  EXPECT_EQ(back.param_names, m.param_names);
  EXPECT_EQ(back.normalizer.scale, m.normalizer.scale);
  EXPECT_EQ(back.inputs.values, m.inputs.values);
  EXPECT_EQ(back.outputs.values, m.outputs.values);
}

TEST(ModelFile, TheTrailingPitchWindowIsKept) {
  const auto dir = test::fresh_temp_dir("model-causal");
  Model m = small_model();
  m.settings = causal_settings(m.settings);
  save_model(m, dir / "c.model");
  const Model back = load_model(dir / "c.model");
  EXPECT_EQ(back.settings.features.pitch_window, PitchWindow::kTrailing);
  EXPECT_TRUE(back.settings.context.causal);
}

// A model file of format 1 (before the pitch window's placement was stored):
// the file of format 2 without that byte. It loads, centred.
TEST(ModelFile, FormatOneFilesStillLoad) {
  const auto dir = test::fresh_temp_dir("model-v1");
  Model centred = small_model();
  centred.settings.features.pitch_window = PitchWindow::kCentred;
  save_model(centred, dir / "v2.model");
  const std::string v2 = slurp(dir / "v2.model");
  constexpr size_t kHeader = 8 + 4 + 8;  // magic, version, body size
  // The byte after kind, rate, blocks, pre-emphasis, bands, order, FFT and the
  // seven pitch settings.
  constexpr size_t kPlacement = 4 + 4 + 4 + 8 + 4 + 4 + 4 + 7 * 8;
  std::string body = v2.substr(kHeader, v2.size() - kHeader - 4);
  ASSERT_EQ(body[kPlacement], 0);  // centred
  body.erase(kPlacement, 1);
  std::string v1 = v2.substr(0, kHeader);
  v1[8] = 1;
  const uint64_t size = body.size();
  std::memcpy(v1.data() + 12, &size, sizeof size);
  const auto crc = static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
  v1 += body;
  v1.append(reinterpret_cast<const char*>(&crc), sizeof crc);
  spit(dir / "v1.model", v1);
  const Model back = load_model(dir / "v1.model");
  EXPECT_EQ(back.settings.features.pitch_window, PitchWindow::kCentred);
  EXPECT_EQ(back.settings.k, 3);
  EXPECT_EQ(back.outputs.values, small_model().outputs.values);
}

TEST(ModelFile, ForeignTruncatedNewerAndCorruptFilesAreNamed) {
  const auto dir = test::fresh_temp_dir("model-bad");
  save_model(small_model(), dir / "good.model");
  const std::string good = slurp(dir / "good.model");

  spit(dir / "foreign.model", "RIFF....WAVEfmt this is a sound file");
  EXPECT_NE(load_error(dir / "foreign.model").find("not a speechface model file"),
            std::string::npos);

  spit(dir / "short.model", good.substr(0, good.size() / 2));
  EXPECT_NE(load_error(dir / "short.model").find("truncated"), std::string::npos);

  spit(dir / "header.model", good.substr(0, 10));
  EXPECT_NE(load_error(dir / "header.model").find("truncated"), std::string::npos);

  std::string newer = good;
  newer[8] = 3;  // format version 3
  spit(dir / "newer.model", newer);
  const std::string e = load_error(dir / "newer.model");
  EXPECT_NE(e.find("newer speechface"), std::string::npos) << e;
  EXPECT_NE(e.find("format 3"), std::string::npos) << e;

  std::string flipped = good;
  flipped[good.size() - 20] ^= 0x40;
  spit(dir / "flipped.model", flipped);
  EXPECT_NE(load_error(dir / "flipped.model").find("checksum"), std::string::npos);

  EXPECT_NE(load_error(dir / "absent.model").find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace speechface::audio
