// Linear prediction, the paper's comparison features (§4, Table 2).
//
// Autocorrelation method (Rabiner & Schafer 1978, §8.1): the autocorrelation of
// the pre-emphasised, Hamming-windowed block, solved by the Levinson–Durbin
// recursion. Order 16 by default, the rule of thumb of one pole pair per kHz of
// bandwidth (fs = 16 kHz); pre-emphasis has already removed the glottal and
// radiation tilt that the customary "+2" poles would model. The coefficients
// are the predictor's a_1..a_p in x̂(n) = Σ a_i x(n − i). Reentrant.
#pragma once

#include <cstddef>

namespace speechface::audio {

// r[0..max_lag] of x[0..n).
void autocorrelation(const float* x, size_t n, int max_lag, double* r);

// Levinson–Durbin on r[0..order]; writes a[0..order) = a_1..a_p and returns the
// final prediction error. A silent block (r[0] == 0) gives all zeros.
double levinson_durbin(const double* r, int order, double* a);

}  // namespace speechface::audio
