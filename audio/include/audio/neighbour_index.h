// Nearest-neighbour search over the training table (§3.3), through FLANN.
//
// exact   FLANN's linear index: every row is compared; the paper's method.
// kdtree  FLANN's randomised kd-tree forest, an approximate search for large
//         tables (the paper expects plain search to become impractical as the
//         database grows, §5).
// auto    exact up to `auto_exact_max_rows` rows, kdtree above.
// Distances are squared Euclidean. search() is thread-safe after construction.
#pragma once

#include <cstddef>
#include <memory>
#include <string_view>

#include "audio/matrix.h"

namespace speechface::audio {

enum class IndexKind : int { kInvalid = 0, kAuto = 1, kExact = 2, kKdTree = 3 };
std::string_view to_string(IndexKind kind);
// "auto", "exact" or "kdtree"; throws naming the accepted values otherwise.
IndexKind parse_index_kind(std::string_view text);

struct IndexOptions {
  IndexKind kind = IndexKind::kAuto;
  size_t auto_exact_max_rows = 50000;  // exact below, kdtree above
  int trees = 8;                       // kd-trees in the forest
  int checks = 1024;                   // leaves visited per query
  void check() const;
};

class NeighbourIndex {
 public:
  // Copies `rows` (one table row per matrix row) and builds the index.
  NeighbourIndex(const Matrix& rows, const IndexOptions& options);
  ~NeighbourIndex();
  NeighbourIndex(NeighbourIndex&&) noexcept;
  NeighbourIndex& operator=(NeighbourIndex&&) noexcept;

  IndexKind kind() const;  // the resolved kind (never kAuto)
  size_t size() const;
  size_t dims() const;
  // The k nearest rows to `query` (dims() values), nearest first.
  void search(const float* query, int k, size_t* indices, float* sq_distances) const;
  // Batch search: queries.rows × k indices and distances, row-major.
  void search(const Matrix& queries, int k, size_t* indices, float* sq_distances) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace speechface::audio
