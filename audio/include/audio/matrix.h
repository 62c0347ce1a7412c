// A dense row-major float matrix: frames × dimensions, the currency of the
// audio pipeline (features, stacked vectors, trajectories). Plain value type.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace speechface::audio {

struct Matrix {
  size_t rows = 0;
  size_t cols = 0;
  std::vector<float> values;

  Matrix() = default;
  Matrix(size_t n_rows, size_t n_cols, float fill = 0.0f)
      : rows(n_rows), cols(n_cols), values(n_rows * n_cols, fill) {}

  float* row(size_t r) { return values.data() + r * cols; }
  const float* row(size_t r) const { return values.data() + r * cols; }
  float& at(size_t r, size_t c) { return values[r * cols + c]; }
  float at(size_t r, size_t c) const { return values[r * cols + c]; }
  bool empty() const { return rows == 0; }

  // Appends the rows of `other`, which must have the same width.
  void append_rows(const Matrix& other) {
    if (rows == 0 && values.empty()) cols = other.cols;
    if (other.cols != cols) throw std::invalid_argument("Matrix::append_rows: widths differ");
    values.insert(values.end(), other.values.begin(), other.values.end());
    rows += other.rows;
  }
  // One column as a vector.
  std::vector<float> column(size_t c) const {
    std::vector<float> out(rows);
    for (size_t r = 0; r < rows; ++r) out[r] = at(r, c);
    return out;
  }
};

}  // namespace speechface::audio
