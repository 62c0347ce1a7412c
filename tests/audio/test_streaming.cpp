#include <gtest/gtest.h>

#include <random>

#include "audio/corpus.h"
#include "audio/sound_file.h"
#include "audio/streaming_lip_sync.h"
#include "synthetic_corpus.h"
#include "test_paths.h"

namespace speechface::audio {
namespace {

enum class Mode { kPaper, kPaperCentredF0, kCausal };

ModelSettings settings_of(Mode mode) {
  ModelSettings s;
  if (mode == Mode::kCausal) s = causal_settings(s);
  if (mode == Mode::kPaperCentredF0) s.features.pitch_window = PitchWindow::kCentred;
  return s;
}

std::string mode_name(Mode mode) {
  switch (mode) {
    case Mode::kPaper:
      return "Paper";
    case Mode::kPaperCentredF0:
      return "PaperCentredF0";
    case Mode::kCausal:
      return "Causal";
  }
  return "?";
}

std::shared_ptr<const Predictor> model_of(const std::filesystem::path& dir, Mode mode) {
  const ModelSettings s = settings_of(mode);
  const auto takes = load_corpus(open_corpus(dir), s.features);
  std::vector<TrainingTake> train;
  for (const auto& t : takes) train.push_back({t.features, t.targets});
  return std::make_shared<Predictor>(
      train_model(train, s, takes[0].feature_names, takes[0].param_names));
}

class StreamingLipSyncModes : public ::testing::TestWithParam<Mode> {};

TEST_P(StreamingLipSyncModes, EqualsTheOfflinePredictionBlockForBlock) {
  const Mode mode = GetParam();
  const auto dir = test::fresh_temp_dir("stream-" + std::to_string(static_cast<int>(mode)));
  test::SyntheticCorpusOptions o;
  o.lead_s = 5.0 / 60;
  test::write_synthetic_corpus(dir, o);
  const auto predictor = model_of(dir, mode);
  const Waveform w = read_speech(dir / "s2_r3.wav");
  FeatureExtractor fx(predictor->model().settings.features);
  const Matrix offline = predictor->predict(fx.compute(w.samples).values);

  StreamingLipSync live(predictor);
  std::vector<int16_t> pcm(w.samples.size());
  for (size_t i = 0; i < pcm.size(); ++i)
    pcm[i] = static_cast<int16_t>(std::lround(w.samples[i] * 32767));
  // Feed it in uneven chunks, as a microphone delivers.
  std::vector<LivePrediction> out;
  std::mt19937 rng(1);
  for (size_t i = 0; i < pcm.size();) {
    const size_t n = std::min<size_t>(pcm.size() - i, 50 + rng() % 400);
    live.push(pcm.data() + i, n, out);
    i += n;
  }
  // The last blocks wait for look-ahead that never comes; everything before matches.
  ASSERT_GT(out.size(), offline.rows - 10);
  for (size_t k = 0; k + 8 < offline.rows && k < out.size(); ++k) {
    EXPECT_EQ(out[k].block, static_cast<int64_t>(k));
    for (size_t c = 0; c < offline.cols; ++c) {
      EXPECT_NEAR(out[k].params[c], offline.at(k, c), 1e-3) << "block " << k << " param " << c;
    }
  }
  // Latency: 5 blocks of delay line and 1 of smoothing, and a centred pitch
  // window's look-ahead (400 − 133 samples); a causal model waits for nothing.
  const int64_t expected[] = {6 * 266, 267 + 6 * 266, 0};
  EXPECT_EQ(live.latency_samples(), expected[static_cast<int>(mode)]);
}
INSTANTIATE_TEST_SUITE_P(PaperAndCausal, StreamingLipSyncModes,
                         ::testing::Values(Mode::kPaper, Mode::kPaperCentredF0, Mode::kCausal),
                         [](const auto& p) { return mode_name(p.param); });

TEST(StreamingLipSync, CausalModeNeedsNoDelayLineLookAhead) {
  const auto dir = test::fresh_temp_dir("stream-causal");
  test::write_synthetic_corpus(dir, {});
  StreamingLipSync live(model_of(dir, Mode::kCausal));
  EXPECT_EQ(live.latency_samples(), 0);  // the pitch window ends with the block
  std::vector<int16_t> pcm(16000, 0);
  std::vector<LivePrediction> out;
  live.push(pcm.data(), pcm.size(), out);
  EXPECT_EQ(out.size(), 60u);  // every block of the second, as soon as it ends
}

}  // namespace
}  // namespace speechface::audio
