#include "synthetic_corpus.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "audio/corpus.h"
#include "audio/sound_file.h"
#include "audio/trajectory.h"

namespace speechface::test {
namespace {

// A smooth random curve in [0, 5]: a few sinusoids of 0.3..3 Hz.
struct Curve {
  double f[3], phase[3];
  explicit Curve(std::mt19937& rng) {
    std::uniform_real_distribution<double> fd(0.3, 3.0), pd(0.0, 2 * std::numbers::pi);
    for (int i = 0; i < 3; ++i) {
      f[i] = fd(rng);
      phase[i] = pd(rng);
    }
  }
  double operator()(double t) const {
    double s = 0;
    for (int i = 0; i < 3; ++i) s += std::sin(2 * std::numbers::pi * f[i] * t + phase[i]);
    return 2.5 + 2.5 * s / 3.0;
  }
};

}  // namespace

void write_synthetic_corpus(const std::filesystem::path& dir, const SyntheticCorpusOptions& o) {
  std::filesystem::create_directories(dir);
  std::mt19937 rng(o.seed);
  std::vector<audio::CorpusTake> takes;
  for (int s = 0; s < o.sentences; ++s) {
    for (int r = 1; r <= o.repetitions; ++r) {
      const Curve v1(rng), v2(rng);
      const auto n = static_cast<size_t>(o.seconds * o.audio_rate_hz);
      std::vector<float> wave(n);
      double phase = 0;
      for (size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / o.audio_rate_hz - o.lead_s;
        phase += 2 * std::numbers::pi * (150.0 + 40.0 * v1(t)) / o.audio_rate_hz;
        wave[i] = static_cast<float>((0.05 + 0.04 * v2(t)) * std::sin(phase));
      }
      const std::string id = "s" + std::to_string(s + 1) + "_r" + std::to_string(r);
      audio::write_wav(dir / (id + ".wav"), wave, o.audio_rate_hz);
      const auto rows = static_cast<size_t>(o.seconds * 100);
      std::vector<double> t(rows);
      audio::Matrix v(rows, 2);
      for (size_t k = 0; k < rows; ++k) {
        t[k] = static_cast<double>(k) / 100.0;
        v.at(k, 0) = static_cast<float>(v1(t[k]));
        v.at(k, 1) = static_cast<float>(v2(t[k]));
      }
      audio::write_trajectory_csv(dir / (id + ".csv"), {"v1", "v2"}, t, v);
      takes.push_back({id, "synthetic sentence " + std::to_string(s + 1), r, {}, {}});
    }
  }
  audio::write_takes_csv(dir, takes);
}

}  // namespace speechface::test
