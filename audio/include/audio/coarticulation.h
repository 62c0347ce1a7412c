// Lip trajectories from phoneme timing: the simulated speaker's articulation.
//
// Cohen & Massaro (1993), "Modeling coarticulation in synthetic visual speech":
// each segment s has, per articulatory parameter p, a target T_sp and a
// dominance function
//     D_sp(t) = α_sp · exp(−θ_s · |t − c_s|)
// around its centre c_s (θ_s differs before the centre, anticipation, and after
// it, carry-over), and the parameter is the dominance-weighted mean of targets
//     v_p(t) = Σ_s D_sp(t) T_sp / Σ_s D_sp(t).
// Strong dominance makes a segment reach its target (bilabial closure for
// /p b m/, rounding for /w u:/); weak dominance lets neighbours shape it (/h/).
// The parameters are those of §3.2, as changes from the neutral face, in mm:
//   v1 lip width (corner to corner), v2 lip opening (upper to lower lip),
//   v3 nose to chin (the jaw), v4 nose to lower lip.
// Targets are set by phonetic class from espeak-ng's English mnemonics; they
// are plausible magnitudes for an adult speaker, not measurements. Reentrant.
#pragma once

#include <string_view>
#include <vector>

#include "audio/matrix.h"
#include "audio/speech_synth.h"

namespace speechface::audio {

inline constexpr int kLipParams = 4;  // v1..v4 (§3.2)

struct ArticulatoryTarget {
  float target_mm[kLipParams];  // v1..v4 relative to neutral
  float dominance[kLipParams];  // α per parameter
  float anticipation_per_s;     // θ before the centre
  float carryover_per_s;        // θ after the centre
};

// The target of an espeak-ng phoneme mnemonic (unknown ones get a neutral,
// weakly dominant target).
ArticulatoryTarget articulatory_target(std::string_view phoneme);

struct CoarticulationOptions {
  // Per-segment random scaling of targets (relative s.d.), modelling a speaker
  // who never says a sentence the same way twice; 0 for none.
  double target_variation = 0.0;
  unsigned seed = 1;
};

// One segment of the model: its centre and its (possibly varied) target.
struct ArticulatorySegment {
  double centre_s;
  ArticulatoryTarget target;
};

// The segments of a phoneme sequence, centred on each phoneme, with the
// options' random variation applied (the same seed gives the same variation).
std::vector<ArticulatorySegment> articulatory_segments(const std::vector<PhonemeEvent>& phonemes,
                                                       const CoarticulationOptions& options = {});

// A rest segment (the neutral face, more dominant than a pause within a
// sentence) centred at `centre_s`: what silence between sentences is made of,
// so that the lips leave and reach rest smoothly.
ArticulatorySegment pause_segment(double centre_s);

// v1..v4 (mm) at each time in `times_s`: times × 4. Segments in any order.
Matrix coarticulate(std::vector<ArticulatorySegment> segments, const std::vector<double>& times_s);

// The same, from phonemes: coarticulate(articulatory_segments(phonemes, options), times_s).
Matrix coarticulate(const std::vector<PhonemeEvent>& phonemes, const std::vector<double>& times_s,
                    const CoarticulationOptions& options = {});

}  // namespace speechface::audio
