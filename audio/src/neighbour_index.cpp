#include "audio/neighbour_index.h"

#include <flann/flann.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace speechface::audio {

std::string_view to_string(IndexKind kind) {
  switch (kind) {
    case IndexKind::kAuto:
      return "auto";
    case IndexKind::kExact:
      return "exact";
    case IndexKind::kKdTree:
      return "kdtree";
    default:
      return "invalid";
  }
}

IndexKind parse_index_kind(std::string_view text) {
  if (text == "auto") return IndexKind::kAuto;
  if (text == "exact") return IndexKind::kExact;
  if (text == "kdtree") return IndexKind::kKdTree;
  throw std::invalid_argument("unknown index '" + std::string(text) +
                              "': use auto, exact or kdtree");
}

void IndexOptions::check() const {
  if (kind == IndexKind::kInvalid) throw std::invalid_argument("index: kind is invalid");
  if (trees < 1 || trees > 64) throw std::invalid_argument("index: trees must be 1..64");
  if (checks < 1) throw std::invalid_argument("index: checks must be >= 1");
}

struct NeighbourIndex::Impl {
  std::vector<float> data;
  size_t rows = 0;
  size_t dims = 0;
  IndexKind kind = IndexKind::kInvalid;
  int checks = 0;
  std::unique_ptr<flann::Index<flann::L2<float>>> index;
};

NeighbourIndex::NeighbourIndex(const Matrix& rows, const IndexOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.check();
  if (rows.rows == 0 || rows.cols == 0) {
    throw std::invalid_argument("nearest-neighbour table is empty: nothing to train on");
  }
  impl_->data = rows.values;
  impl_->rows = rows.rows;
  impl_->dims = rows.cols;
  impl_->checks = options.checks;
  impl_->kind = options.kind;
  if (impl_->kind == IndexKind::kAuto) {
    impl_->kind = rows.rows <= options.auto_exact_max_rows ? IndexKind::kExact : IndexKind::kKdTree;
  }
  flann::Matrix<float> table(impl_->data.data(), impl_->rows, impl_->dims);
  if (impl_->kind == IndexKind::kExact) {
    impl_->index =
        std::make_unique<flann::Index<flann::L2<float>>>(table, flann::LinearIndexParams());
  } else {
    impl_->index = std::make_unique<flann::Index<flann::L2<float>>>(
        table, flann::KDTreeIndexParams(options.trees));
  }
  impl_->index->buildIndex();
}

NeighbourIndex::~NeighbourIndex() = default;
NeighbourIndex::NeighbourIndex(NeighbourIndex&&) noexcept = default;
NeighbourIndex& NeighbourIndex::operator=(NeighbourIndex&&) noexcept = default;

IndexKind NeighbourIndex::kind() const {
  return impl_->kind;
}
size_t NeighbourIndex::size() const {
  return impl_->rows;
}
size_t NeighbourIndex::dims() const {
  return impl_->dims;
}

void NeighbourIndex::search(const float* query, int k, size_t* indices, float* sq_distances) const {
  flann::Matrix<float> q(const_cast<float*>(query), 1, impl_->dims);
  flann::Matrix<size_t> idx(indices, 1, static_cast<size_t>(k));
  flann::Matrix<float> dist(sq_distances, 1, static_cast<size_t>(k));
  flann::SearchParams params(impl_->kind == IndexKind::kExact ? flann::FLANN_CHECKS_UNLIMITED
                                                              : impl_->checks);
  impl_->index->knnSearch(q, idx, dist, static_cast<size_t>(k), params);
}

void NeighbourIndex::search(const Matrix& queries, int k, size_t* indices,
                            float* sq_distances) const {
  if (queries.cols != impl_->dims) {
    throw std::invalid_argument("nearest-neighbour query has " + std::to_string(queries.cols) +
                                " values where the table has " + std::to_string(impl_->dims));
  }
  for (size_t r = 0; r < queries.rows; ++r) {
    search(queries.row(r), k, indices + r * static_cast<size_t>(k),
           sq_distances + r * static_cast<size_t>(k));
  }
}

}  // namespace speechface::audio
