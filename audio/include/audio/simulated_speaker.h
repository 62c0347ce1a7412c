// The simulated speaker: speech from espeak-ng and lip trajectories from its
// phoneme timing through the coarticulation model, in step. It stands in for
// the paper's female speaker (§4) wherever there is no real one: the built-in
// demo corpus and the simulated rig's microphone and face.
#pragma once

#include <filesystem>
#include <stop_token>
#include <string>
#include <vector>

#include "audio/coarticulation.h"
#include "audio/matrix.h"
#include "audio/speech_synth.h"

namespace speechface::audio {

inline constexpr double kTrajectoryRateHz = 60.0;  // one sample per video frame (§3)

struct SimulatedTake {
  std::vector<float> audio;  // at sample_rate_hz
  int sample_rate_hz = 16000;
  std::vector<PhonemeEvent> phonemes;
  std::vector<double> t_s;  // trajectory times, 60 Hz from 0
  Matrix lips_mm;           // t_s.size() × 4: v1..v4 minus neutral
};

struct SpeakerStyle {
  SynthesisOptions voice;
  double target_variation = 0.08;  // repetitions differ as a real speaker's do
  unsigned seed = 1;
};

// One sentence: audio at 16 kHz and v1..v4 at 60 Hz over its whole length.
SimulatedTake simulate_take(const std::string& sentence, const SpeakerStyle& style);
// The same sentence's audio and phonemes only (no t_s, no lips): for a
// timeline that coarticulates its sentences together.
SimulatedTake simulate_speech(const std::string& sentence, const SpeakerStyle& style);

// The style of repetition r (1-based) of a session: speaking rate and pitch
// vary a little between repetitions, from `seed`.
SpeakerStyle repetition_style(int repetition, unsigned seed);

struct DemoCorpusOptions {
  std::vector<std::string> sentences;  // the script (assets/scripts/paper_timit5.txt: Table 1)
  int repetitions = 5;                 // §4: five repetitions
  unsigned seed = 1;
  std::stop_token stop;  // asked: throws capture::Stopped between takes, takes.csv unwritten
};

// Writes a corpus (corpus.h format): every sentence once per repetition, in a
// new random order each repetition (§4), ids "r<rep>_s<sentence>".
void write_demo_corpus(const std::filesystem::path& dir, const DemoCorpusOptions& options);

}  // namespace speechface::audio
