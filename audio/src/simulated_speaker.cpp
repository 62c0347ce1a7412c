#include "audio/simulated_speaker.h"

#include <algorithm>
#include <numeric>
#include <random>

#include "audio/corpus.h"
#include "audio/sound_file.h"
#include "audio/trajectory.h"
#include "capture/stop.h"

namespace speechface::audio {

SimulatedTake simulate_speech(const std::string& sentence, const SpeakerStyle& style) {
  const SynthesisResult speech = synthesize_speech(sentence, style.voice);
  SimulatedTake take;
  take.sample_rate_hz = 16000;
  take.audio = resample(speech.audio.samples, speech.audio.sample_rate_hz, take.sample_rate_hz);
  take.phonemes = speech.phonemes;
  return take;
}

SimulatedTake simulate_take(const std::string& sentence, const SpeakerStyle& style) {
  SimulatedTake take = simulate_speech(sentence, style);
  const double duration = static_cast<double>(take.audio.size()) / take.sample_rate_hz;
  const auto n = static_cast<size_t>(duration * kTrajectoryRateHz) + 1;
  take.t_s.resize(n);
  for (size_t k = 0; k < n; ++k) take.t_s[k] = static_cast<double>(k) / kTrajectoryRateHz;
  take.lips_mm = coarticulate(take.phonemes, take.t_s, {style.target_variation, style.seed});
  return take;
}

SpeakerStyle repetition_style(int repetition, unsigned seed) {
  std::mt19937 rng(seed * 7919u + static_cast<unsigned>(repetition));
  std::uniform_int_distribution<int> rate(145, 185), pitch(42, 58);
  SpeakerStyle s;
  s.voice.words_per_minute = rate(rng);
  s.voice.pitch = pitch(rng);
  s.seed = static_cast<unsigned>(rng());
  return s;
}

void write_demo_corpus(const std::filesystem::path& dir, const DemoCorpusOptions& options) {
  const std::vector<std::string>& sentences = options.sentences;
  if (sentences.empty()) throw std::invalid_argument("demo corpus: no sentences to speak");
  if (options.repetitions < 1) throw std::invalid_argument("demo corpus: repetitions must be >= 1");
  std::filesystem::create_directories(dir);
  std::mt19937 order_rng(options.seed);
  std::vector<CorpusTake> takes;
  for (int r = 1; r <= options.repetitions; ++r) {
    std::vector<size_t> order(sentences.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), order_rng);  // §4: random order each repetition
    for (size_t i : order) {
      capture::stop_if_asked(options.stop, "while making the demo corpus");
      SpeakerStyle style = repetition_style(r, options.seed);
      style.seed += static_cast<unsigned>(i);
      const SimulatedTake take = simulate_take(sentences[i], style);
      const std::string id = "r" + std::to_string(r) + "_s" + std::to_string(i + 1);
      write_wav(dir / (id + ".wav"), take.audio, take.sample_rate_hz);
      write_trajectory_csv(dir / (id + ".csv"), {"v1", "v2", "v3", "v4"}, take.t_s, take.lips_mm);
      takes.push_back({id, sentences[i], r, {}, {}});
    }
  }
  write_takes_csv(dir, takes);
}

}  // namespace speechface::audio
