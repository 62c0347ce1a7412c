#include "audio/metrics.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace speechface::audio {
namespace {

struct Moments {
  double mean = 0.0;
  double sd = 0.0;
};

Moments moments(std::span<const float> x) {
  Moments m;
  for (float v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (float v : x) var += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(var / static_cast<double>(x.size()));
  return m;
}

void check_sizes(std::span<const float> a, std::span<const float> b) {
  if (a.size() != b.size() || a.empty()) {
    throw std::invalid_argument("metrics: prediction and truth must be non-empty and equal length");
  }
}

}  // namespace

double normalised_mse(std::span<const float> predicted, std::span<const float> truth) {
  check_sizes(predicted, truth);
  const Moments t = moments(truth);
  if (t.sd == 0.0) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (size_t k = 0; k < truth.size(); ++k) {
    const double d = static_cast<double>(predicted[k]) - truth[k];
    sum += d * d;
  }
  return sum / static_cast<double>(truth.size()) / (t.sd * t.sd);
}

double correlation(std::span<const float> predicted, std::span<const float> truth) {
  check_sizes(predicted, truth);
  const Moments p = moments(predicted);
  const Moments t = moments(truth);
  if (p.sd == 0.0 || t.sd == 0.0) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (size_t k = 0; k < truth.size(); ++k) sum += (predicted[k] - p.mean) * (truth[k] - t.mean);
  return sum / static_cast<double>(truth.size()) / (p.sd * t.sd);
}

std::vector<ParameterScore> score_parameters(const Matrix& predicted, const Matrix& truth,
                                             const std::vector<std::string>& names) {
  if (predicted.rows != truth.rows || predicted.cols != truth.cols || names.size() != truth.cols) {
    throw std::invalid_argument("score_parameters: shapes differ");
  }
  std::vector<ParameterScore> out;
  for (size_t c = 0; c < truth.cols; ++c) {
    const std::vector<float> p = predicted.column(c);
    const std::vector<float> t = truth.column(c);
    out.push_back({names[c], normalised_mse(p, t), correlation(p, t)});
  }
  return out;
}

}  // namespace speechface::audio
