#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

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
  newer[8] = 2;  // format version 2
  spit(dir / "newer.model", newer);
  const std::string e = load_error(dir / "newer.model");
  EXPECT_NE(e.find("newer speechface"), std::string::npos) << e;
  EXPECT_NE(e.find("format 2"), std::string::npos) << e;

  std::string flipped = good;
  flipped[good.size() - 20] ^= 0x40;
  spit(dir / "flipped.model", flipped);
  EXPECT_NE(load_error(dir / "flipped.model").find("checksum"), std::string::npos);

  EXPECT_NE(load_error(dir / "absent.model").find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace speechface::audio
