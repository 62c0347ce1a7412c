#include "audio/mocha_ema.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace speechface::audio {

Trajectory read_mocha_ema(const std::filesystem::path& path, const MochaOptions& options) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the EMA file");
  constexpr int kColumns = 22;
  Trajectory t;
  t.names = {"v2", "v3", "v4"};
  std::vector<float> rows;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    double v[kColumns];
    int n = 0;
    while (n < kColumns && fields >> v[n]) ++n;
    if (n != kColumns) {
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": " +
                               std::to_string(n) + " numbers where a MOCHA EMA row has 22");
    }
    for (double x : v) {
      if (!std::isfinite(x)) {
        throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": NaN");
      }
    }
    if (!t.t_s.empty() && v[0] <= t.t_s.back()) {
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) +
                               ": time does not increase");
    }
    t.t_s.push_back(v[0]);
    const double li_y = v[8] / 100.0, ul_y = v[9] / 100.0, ll_y = v[10] / 100.0;
    rows.push_back(static_cast<float>(ul_y - ll_y));
    rows.push_back(static_cast<float>(-li_y));
    rows.push_back(static_cast<float>(-ll_y));
  }
  if (t.t_s.size() < 2) throw std::runtime_error(path.string() + ": fewer than two EMA rows");
  t.values.rows = t.t_s.size();
  t.values.cols = 3;
  t.values.values = std::move(rows);
  // Neutral face: the mean of the leading silence.
  double neutral[3] = {0, 0, 0};
  size_t n = 0;
  for (size_t r = 0; r < t.t_s.size() && (t.t_s[r] - t.t_s[0] <= options.neutral_s || n == 0);
       ++r) {
    for (size_t c = 0; c < 3; ++c) neutral[c] += t.values.at(r, c);
    ++n;
  }
  for (size_t r = 0; r < t.t_s.size(); ++r) {
    for (size_t c = 0; c < 3; ++c) {
      t.values.at(r, c) -= static_cast<float>(neutral[c] / static_cast<double>(n));
    }
  }
  return t;
}

}  // namespace speechface::audio
