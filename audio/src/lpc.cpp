#include "audio/lpc.h"

#include <vector>

namespace speechface::audio {

void autocorrelation(const float* x, size_t n, int max_lag, double* r) {
  for (int lag = 0; lag <= max_lag; ++lag) {
    double sum = 0.0;
    for (size_t i = static_cast<size_t>(lag); i < n; ++i) {
      sum += static_cast<double>(x[i]) * x[i - static_cast<size_t>(lag)];
    }
    r[lag] = sum;
  }
}

double levinson_durbin(const double* r, int order, double* a) {
  for (int i = 0; i < order; ++i) a[i] = 0.0;
  if (r[0] <= 0.0) return 0.0;
  std::vector<double> prev(static_cast<size_t>(order), 0.0);
  // A tiny white-noise floor keeps the recursion stable on near-singular blocks.
  const double r0 = r[0] * (1.0 + 1e-9);
  double error = r0;
  for (int i = 0; i < order; ++i) {
    double acc = r[i + 1];
    for (int j = 0; j < i; ++j) acc -= prev[j] * r[i - j];
    const double k = acc / error;
    a[i] = k;
    for (int j = 0; j < i; ++j) a[j] = prev[j] - k * prev[i - 1 - j];
    error *= (1.0 - k * k);
    if (error <= 0.0) break;
    for (int j = 0; j <= i; ++j) prev[j] = a[j];
  }
  return error;
}

}  // namespace speechface::audio
