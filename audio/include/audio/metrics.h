// Table 2's measures (§4), per articulatory parameter, pooled over frames:
//   ε = (1/σ_v²) · (1/N) Σ (v̂(k) − v(k))²
//   ρ = (1/N) Σ (v̂(k) − μ_v̂)(v(k) − μ_v) / (σ_v̂ σ_v)
// with population (1/N) means and standard deviations. A constant truth or
// prediction makes the measure undefined: NaN, never a made-up number.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "audio/matrix.h"

namespace speechface::audio {

double normalised_mse(std::span<const float> predicted, std::span<const float> truth);
double correlation(std::span<const float> predicted, std::span<const float> truth);

struct ParameterScore {
  std::string name;
  double eps = 0.0;
  double rho = 0.0;
};

// One score per column; `predicted` and `truth` have the same shape.
std::vector<ParameterScore> score_parameters(const Matrix& predicted, const Matrix& truth,
                                             const std::vector<std::string>& names);

}  // namespace speechface::audio
