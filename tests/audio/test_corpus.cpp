#include <gtest/gtest.h>

#include <fstream>

#include "audio/corpus.h"
#include "audio/evaluation.h"
#include "audio/sound_file.h"
#include "synthetic_corpus.h"
#include "test_paths.h"

namespace speechface::audio {
namespace {

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::trunc) << text;
}

// A one-take corpus: 1 s of audio, and the given trajectory CSV text.
std::filesystem::path one_take(const std::string& tag, const std::string& trajectory,
                               double audio_s = 1.0) {
  const auto dir = test::fresh_temp_dir(tag);
  write_text(dir / "takes.csv", "take,sentence,repetition\nt1,hello,1\n");
  write_wav(dir / "t1.wav", std::vector<float>(static_cast<size_t>(audio_s * 16000), 0.01f), 16000);
  write_text(dir / "t1.csv", trajectory);
  return dir;
}

std::string error_of(const std::filesystem::path& dir) {
  try {
    load_corpus(open_corpus(dir), FeatureOptions{});
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Corpus, LoadsAndResamplesToBlockCentres) {
  const auto dir = one_take("ok", "t_s,v1,v2\n0,0,10\n1,60,10\n");
  const auto takes = load_corpus(open_corpus(dir), FeatureOptions{});
  ASSERT_EQ(takes.size(), 1u);
  EXPECT_EQ(takes[0].features.rows, 60u);
  EXPECT_EQ(takes[0].targets.rows, 60u);
  EXPECT_EQ(takes[0].param_names, (std::vector<std::string>{"v1", "v2"}));
  // v1 = 60·t sampled at block centres (k + 0.5)/60 s, within the rounding of the grid.
  EXPECT_NEAR(takes[0].targets.at(0, 0), 0.5f, 0.01f);
  EXPECT_NEAR(takes[0].targets.at(30, 0), 30.5f, 0.01f);
  EXPECT_FLOAT_EQ(takes[0].targets.at(30, 1), 10.0f);
}

TEST(Corpus, RejectsWithClearMessages) {
  auto expect = [](const std::filesystem::path& dir, const std::string& needle) {
    const std::string e = error_of(dir);
    EXPECT_NE(e.find(needle), std::string::npos) << "expected '" << needle << "' in: " << e;
  };
  expect(one_take("short", "t_s,v1\n0,0\n0.5,1\n"), "more than 2 blocks apart");
  expect(one_take("long", "t_s,v1\n0,0\n1.2,1\n"), "more than 2 blocks apart");
  expect(one_take("nan", "t_s,v1\n0,0\n0.5,nan\n1,1\n"), "t1.csv:3: column 'v1' is NaN");
  expect(one_take("time", "t_s,v1\n0,0\n0.5,1\n0.5,2\n1,1\n"),
         "t1.csv:4: time 0.5 does not increase");
  expect(one_take("notnum", "t_s,v1\n0,0\n0.5,abc\n1,1\n"), "'abc' is not a number");
  expect(one_take("notime", "v1,v2\n0,0\n1,1\n"), "first column must be t_s");

  auto dir = one_take("twice", "t_s,v1\n0,0\n1,1\n");
  write_text(dir / "takes.csv", "take,sentence,repetition\nt1,a,1\nt1,b,2\n");
  expect(dir, "take 't1' is listed twice");

  dir = one_take("missingwav", "t_s,v1\n0,0\n1,1\n");
  std::filesystem::remove(dir / "t1.wav");
  expect(dir, "missing file");

  dir = one_take("noindex", "t_s,v1\n0,0\n1,1\n");
  std::filesystem::remove(dir / "takes.csv");
  expect(dir, "takes.csv: missing");

  dir = one_take("nocol", "t_s,v1\n0,0\n1,1\n");
  write_text(dir / "takes.csv", "take,sentence\nt1,a\n");
  expect(dir, "no column 'repetition'");

  dir = one_take("badwav", "t_s,v1\n0,0\n1,1\n");
  write_text(dir / "t1.wav", "not really a wav");
  expect(dir, "cannot read as sound");

  expect(test::fresh_temp_dir("empty") / "nope", "not a corpus directory");
}

TEST(Corpus, DifferentParametersAcrossTakesAreRejected) {
  const auto dir = test::fresh_temp_dir("params");
  write_text(dir / "takes.csv", "take,sentence,repetition\na,x,1\nb,x,2\n");
  for (const char* id : {"a", "b"})
    write_wav(dir / (std::string(id) + ".wav"), std::vector<float>(16000, 0.01f), 16000);
  write_text(dir / "a.csv", "t_s,v1\n0,0\n1,1\n");
  write_text(dir / "b.csv", "t_s,v2\n0,0\n1,1\n");
  EXPECT_NE(error_of(dir).find("parameters differ"), std::string::npos);
}

TEST(Evaluation, FrameToFrameRelationIsPredicted) {
  // v1, v2 are exactly audible in the same frame: the nearest neighbour without
  // context recovers them on held-out repetitions.
  const auto dir = test::fresh_temp_dir("synthetic");
  test::write_synthetic_corpus(dir);
  const auto takes = load_corpus(open_corpus(dir), FeatureOptions{});
  ModelSettings s;
  s.context = {0, 1, false};
  const Evaluation ev = cross_validate_by_repetition(takes, s);
  EXPECT_EQ(ev.folds, 3u);
  EXPECT_EQ(ev.takes.size(), 9u);
  EXPECT_EQ(ev.frames, 9u * 180u);
  ASSERT_EQ(ev.params.size(), 2u);
  for (const auto& p : ev.params) {
    EXPECT_GT(p.rho, 0.95) << p.name;
    EXPECT_LT(p.eps, 0.1) << p.name;
  }
}

TEST(Evaluation, DelayLineRecoversAnticipation) {
  // The lips lead the sound by 5 frames (83 ms): a(k+5) determines v(k). The
  // paper's taps [k−5, k, k+5] see it; a single frame cannot.
  const auto dir = test::fresh_temp_dir("lead");
  test::SyntheticCorpusOptions o;
  o.lead_s = 5.0 / 60.0;
  test::write_synthetic_corpus(dir, o);
  const auto takes = load_corpus(open_corpus(dir), FeatureOptions{});
  const Evaluation paper = cross_validate_by_repetition(takes, ModelSettings{});
  ModelSettings none;
  none.context = {0, 1, false};
  const Evaluation flat = cross_validate_by_repetition(takes, none);
  EXPECT_GT(paper.mean_rho, 0.85);
  EXPECT_LT(flat.mean_rho, 0.65);
  EXPECT_GT(paper.mean_rho, flat.mean_rho + 0.25);
  EXPECT_LT(paper.mean_eps, flat.mean_eps);
  // The causal taps [k−10, k−5, k] look the wrong way and lose it too.
  ModelSettings causal;
  causal.context.causal = true;
  EXPECT_LT(cross_validate_by_repetition(takes, causal).mean_rho, 0.65);
}

TEST(Evaluation, NeedsTwoRepetitions) {
  const auto dir = test::fresh_temp_dir("onerep");
  test::write_synthetic_corpus(dir, {2, 1, 1.0, 16000, 1});
  const auto takes = load_corpus(open_corpus(dir), FeatureOptions{});
  EXPECT_THROW(cross_validate_by_repetition(takes, ModelSettings{}), std::invalid_argument);
}

TEST(Corpus, ResamplesAudioAtOtherRates) {
  const auto dir = test::fresh_temp_dir("rate");
  test::write_synthetic_corpus(dir, {1, 2, 1.0, 44100, 3});
  const auto takes = load_corpus(open_corpus(dir), FeatureOptions{});
  EXPECT_EQ(takes[0].features.rows, 60u);
}

}  // namespace
}  // namespace speechface::audio
