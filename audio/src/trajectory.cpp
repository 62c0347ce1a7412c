#include "audio/trajectory.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "capture/csv.h"

namespace speechface::audio {

Trajectory read_trajectory_csv(const std::filesystem::path& path) {
  const capture::CsvTable csv = capture::read_csv(path);
  if (csv.header.empty() || csv.header[0] != "t_s") {
    throw std::runtime_error(path.string() + ": the first column must be t_s (time in seconds)");
  }
  if (csv.header.size() < 2) {
    throw std::runtime_error(path.string() + ": no parameter columns after t_s");
  }
  if (csv.rows.size() < 2) {
    throw std::runtime_error(path.string() + ": a trajectory needs at least two rows");
  }
  Trajectory t;
  t.names.assign(csv.header.begin() + 1, csv.header.end());
  for (size_t i = 0; i < t.names.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (t.names[i] == t.names[j]) {
        throw std::runtime_error(path.string() + ": parameter '" + t.names[i] + "' appears twice");
      }
    }
  }
  t.values = Matrix(csv.rows.size(), t.names.size());
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    const double time = csv.number(r, 0);
    if (!t.t_s.empty() && time <= t.t_s.back()) {
      throw std::runtime_error(csv.where(r) + "time " + csv.rows[r][0] +
                               " does not increase (previous row " + csv.rows[r - 1][0] + ")");
    }
    t.t_s.push_back(time);
    for (size_t c = 0; c < t.names.size(); ++c) {
      t.values.at(r, c) = static_cast<float>(csv.number(r, static_cast<int>(c + 1)));
    }
  }
  return t;
}

void write_trajectory_csv(const std::filesystem::path& path, const std::vector<std::string>& names,
                          std::span<const double> t_s, const Matrix& values) {
  if (values.rows != t_s.size() || values.cols != names.size()) {
    throw std::invalid_argument("write_trajectory_csv: shapes differ");
  }
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot create");
  out << "t_s";
  for (const auto& n : names) out << ',' << capture::csv_field(n);
  out << '\n';
  char buf[32];
  for (size_t r = 0; r < values.rows; ++r) {
    std::snprintf(buf, sizeof buf, "%.6f", t_s[r]);
    out << buf;
    for (size_t c = 0; c < values.cols; ++c) {
      std::snprintf(buf, sizeof buf, ",%.6g", static_cast<double>(values.at(r, c)));
      out << buf;
    }
    out << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": writing failed; is the disk full?");
}

Matrix sample_trajectory(const Trajectory& trajectory, std::span<const double> times) {
  const auto& t = trajectory.t_s;
  Matrix out(times.size(), trajectory.names.size());
  for (size_t i = 0; i < times.size(); ++i) {
    const double x = times[i];
    const auto hi = std::upper_bound(t.begin(), t.end(), x);
    if (hi == t.begin() || hi == t.end()) {
      const size_t r = hi == t.begin() ? 0 : t.size() - 1;
      std::copy(trajectory.values.row(r), trajectory.values.row(r) + out.cols, out.row(i));
      continue;
    }
    const auto j = static_cast<size_t>(hi - t.begin());
    const double w = (x - t[j - 1]) / (t[j] - t[j - 1]);
    for (size_t c = 0; c < out.cols; ++c) {
      out.at(i, c) = static_cast<float>((1.0 - w) * trajectory.values.at(j - 1, c) +
                                        w * trajectory.values.at(j, c));
    }
  }
  return out;
}

}  // namespace speechface::audio
