// A corpus with a known audio→parameter relation, for tests.
//
// Each take is a tone whose frequency follows v1 (f = 150 Hz + 40 Hz·v1) and
// whose amplitude follows v2 (a = 0.05 + 0.04·v2), both smooth random
// trajectories in [0, 5]; v1 and v2 are therefore exactly recoverable from
// the audio. Written as DIR/takes.csv, DIR/<take>.wav and DIR/<take>.csv with
// the trajectory at 100 Hz.
// With lead_s > 0 the parameters at t are heard at t + lead_s, so only a delay
// line that looks ahead (§3.3) can recover them.
#pragma once

#include <filesystem>

namespace speechface::test {

struct SyntheticCorpusOptions {
  int sentences = 3;
  int repetitions = 3;
  double seconds = 3.0;
  int audio_rate_hz = 16000;
  unsigned seed = 7;
  // The trajectory leads the audio by this much: v(t) drives the audio at
  // t + lead_s, as lips anticipate the sound (coarticulation). 0 makes the
  // relation frame to frame.
  double lead_s = 0.0;
};

void write_synthetic_corpus(const std::filesystem::path& dir, const SyntheticCorpusOptions& o = {});

}  // namespace speechface::test
