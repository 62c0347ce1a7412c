// Articulatory trajectories as CSV: header `t_s,<name>,<name>,...` (by
// convention v1..v4 in mm), one row per sample, any sample rate. Time must
// increase strictly; NaN and infinities are rejected with the line number.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "audio/matrix.h"

namespace speechface::audio {

struct Trajectory {
  std::vector<std::string> names;
  std::vector<double> t_s;
  Matrix values;  // t_s.size() × names.size()
};

Trajectory read_trajectory_csv(const std::filesystem::path& path);
void write_trajectory_csv(const std::filesystem::path& path, const std::vector<std::string>& names,
                          std::span<const double> t_s, const Matrix& values);

// Values at `times` by linear interpolation; times outside the trajectory take
// the first / last sample.
Matrix sample_trajectory(const Trajectory& trajectory, std::span<const double> times);

}  // namespace speechface::audio
