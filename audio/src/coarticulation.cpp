#include "audio/coarticulation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace speechface::audio {
namespace {

//                          v1    v2    v3    v4     α(v1) α(v2) α(v3) α(v4)  θant θcar
constexpr ArticulatoryTarget kPause{{0, 0, 0, 0}, {0.6f, 0.6f, 0.6f, 0.6f}, 10, 10};
// Between sentences the face returns to rest: more dominant than a pause within one.
constexpr ArticulatoryTarget kRest{{0, 0, 0, 0}, {2.0f, 2.0f, 2.0f, 2.0f}, 10, 10};
constexpr ArticulatoryTarget kBilabial{{-1, 0, 2, 1}, {0.5f, 4.0f, 0.8f, 3.0f}, 14, 16};
constexpr ArticulatoryTarget kLabiodental{{0, 1.5f, 2, -1}, {0.5f, 3.0f, 0.8f, 3.0f}, 14, 16};
constexpr ArticulatoryTarget kRounded{{-9, 4, 3, 5}, {3.0f, 1.0f, 1.0f, 1.0f}, 8, 10};
constexpr ArticulatoryTarget kPostalveolar{{-5, 4, 2, 4}, {1.5f, 1.0f, 1.0f, 1.0f}, 12, 14};
constexpr ArticulatoryTarget kRhotic{{-3, 4, 3, 5}, {1.0f, 0.8f, 0.8f, 0.8f}, 12, 14};
constexpr ArticulatoryTarget kSibilant{{1, 3, 1.5f, 3}, {0.6f, 1.2f, 1.5f, 1.2f}, 14, 16};
constexpr ArticulatoryTarget kDental{{1, 5, 3, 5}, {0.5f, 1.0f, 1.0f, 1.0f}, 14, 16};
constexpr ArticulatoryTarget kAlveolar{{1, 4, 2.5f, 4}, {0.4f, 0.7f, 0.8f, 0.7f}, 14, 16};
constexpr ArticulatoryTarget kVelar{{0, 5, 4, 6}, {0.4f, 0.6f, 0.8f, 0.6f}, 14, 16};
constexpr ArticulatoryTarget kGlide{{3, 3, 2, 3}, {0.8f, 0.6f, 0.6f, 0.6f}, 12, 14};  // /j/
constexpr ArticulatoryTarget kWeak{{0, 5, 3, 5}, {0.1f, 0.1f, 0.1f, 0.1f}, 12, 12};   // /h/
constexpr ArticulatoryTarget kOpen{{2, 13, 9, 13}, {1.0f, 1.2f, 1.2f, 1.2f}, 10, 10};
constexpr ArticulatoryTarget kMid{{2, 8, 6, 8}, {1.0f, 1.0f, 1.0f, 1.0f}, 10, 10};
constexpr ArticulatoryTarget kSchwa{{0, 6, 4, 6}, {0.5f, 0.5f, 0.5f, 0.5f}, 12, 12};
constexpr ArticulatoryTarget kCloseSpread{{5, 3, 2, 3}, {1.5f, 1.0f, 1.0f, 1.0f}, 10, 10};
constexpr ArticulatoryTarget kOpenRounded{{-5, 10, 8, 11}, {2.0f, 1.0f, 1.0f, 1.0f}, 10, 10};

bool is_one_of(std::string_view p, std::initializer_list<std::string_view> list) {
  for (auto s : list) {
    if (p == s) return true;
  }
  return false;
}

}  // namespace

ArticulatoryTarget articulatory_target(std::string_view p) {
  if (p.empty() || p[0] == '_') return kPause;
  if (is_one_of(p, {"p", "b", "m", "m-"})) return kBilabial;
  if (is_one_of(p, {"f", "v"})) return kLabiodental;
  if (is_one_of(p, {"w", "u:", "U", "oU", "oU#", "u@", "U@", "W"})) return kRounded;
  if (is_one_of(p, {"O:", "O", "OI", "O@", "o@", "0"})) return kOpenRounded;
  if (is_one_of(p, {"S", "Z", "tS", "dZ"})) return kPostalveolar;
  if (is_one_of(p, {"r", "r-", "R", "3:", "3"})) return kRhotic;
  if (is_one_of(p, {"s", "z"})) return kSibilant;
  if (is_one_of(p, {"T", "D"})) return kDental;
  if (is_one_of(p, {"t", "d", "n", "l", "L", "t#", "d#", "n-", "l-", "t2", "d2"})) return kAlveolar;
  if (is_one_of(p, {"k", "g", "N", "x", "?"})) return kVelar;
  if (p == "j") return kGlide;
  if (p == "h") return kWeak;
  if (is_one_of(p, {"a", "aa", "A:", "A@", "a#", "aI", "aU", "aI@", "aU@", "aI3", "A"}))
    return kOpen;
  if (is_one_of(p, {"i:", "i", "I", "eI", "i@", "i@3", "I2", "I#"})) return kCloseSpread;
  if (is_one_of(p, {"@", "@L", "@2", "@5", "a2"})) return kSchwa;
  if (is_one_of(p, {"E", "e@", "V", "e", "E2", "E3"})) return kMid;
  return kWeak;
}

std::vector<ArticulatorySegment> articulatory_segments(const std::vector<PhonemeEvent>& phonemes,
                                                       const CoarticulationOptions& options) {
  std::mt19937 rng(options.seed);
  std::normal_distribution<float> variation(1.0f, static_cast<float>(options.target_variation));
  std::vector<ArticulatorySegment> segments;
  segments.reserve(phonemes.size());
  for (const auto& ph : phonemes) {
    ArticulatorySegment s{0.5 * (ph.start_s + ph.end_s), articulatory_target(ph.phoneme)};
    if (options.target_variation > 0) {
      const float scale = std::max(0.3f, variation(rng));
      for (float& v : s.target.target_mm) v *= scale;
    }
    segments.push_back(s);
  }
  return segments;
}

ArticulatorySegment pause_segment(double centre_s) {
  return {centre_s, kRest};
}

Matrix coarticulate(std::vector<ArticulatorySegment> segments, const std::vector<double>& times_s) {
  std::sort(segments.begin(), segments.end(),
            [](const auto& a, const auto& b) { return a.centre_s < b.centre_s; });
  // Dominance decays at least as exp(-8|dt|) (the smallest θ): beyond 2.5 s a
  // segment weighs under 2e-9 of its peak and is left out.
  constexpr double kReach = 2.5;
  const auto centre_below = [](const ArticulatorySegment& s, double t) { return s.centre_s < t; };
  Matrix out(times_s.size(), kLipParams);
  for (size_t i = 0; i < times_s.size(); ++i) {
    const double t = times_s[i];
    double num[kLipParams] = {0, 0, 0, 0};
    double den[kLipParams] = {0, 0, 0, 0};
    auto it = std::lower_bound(segments.begin(), segments.end(), t - kReach, centre_below);
    for (; it != segments.end() && it->centre_s <= t + kReach; ++it) {
      const ArticulatorySegment& s = *it;
      const double dt = t - s.centre_s;
      const double theta = dt < 0 ? s.target.anticipation_per_s : s.target.carryover_per_s;
      const double shape = std::exp(-theta * std::abs(dt));
      for (int p = 0; p < kLipParams; ++p) {
        const double d = s.target.dominance[p] * shape;
        num[p] += d * s.target.target_mm[p];
        den[p] += d;
      }
    }
    for (int p = 0; p < kLipParams; ++p) {
      out.at(i, static_cast<size_t>(p)) = den[p] > 0 ? static_cast<float>(num[p] / den[p]) : 0.0f;
    }
  }
  return out;
}

Matrix coarticulate(const std::vector<PhonemeEvent>& phonemes, const std::vector<double>& times_s,
                    const CoarticulationOptions& options) {
  return coarticulate(articulatory_segments(phonemes, options), times_s);
}

}  // namespace speechface::audio
