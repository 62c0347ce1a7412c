#include "audio/streaming_lip_sync.h"

#include <algorithm>

#include "audio/smoothing.h"

namespace speechface::audio {

StreamingLipSync::StreamingLipSync(std::shared_ptr<const Predictor> predictor)
    : predictor_(std::move(predictor)) {
  const ModelSettings& s = predictor_->model().settings;
  extractor_ = std::make_unique<FeatureExtractor>(s.features);
  taps_ = s.context.offsets();
  future_ = s.context.lookahead_frames();
  causal_ = s.context.causal;
  smooth_half_ = smoothing_window_frames(s.smooth_ms, s.features.blocks_per_s) / 2;
  reset();
}

void StreamingLipSync::reset() {
  buffer_.clear();
  buffer_first_ = 0;
  next_feature_block_ = 0;
  features_ = Matrix(0, extractor_->dims());
  features_first_ = 0;
  next_raw_ = 0;
  raw_.clear();
  next_out_ = 0;
}

int64_t StreamingLipSync::latency_samples() const {
  const BlockGrid& g = extractor_->grid();
  const int64_t block = g.sample_rate_hz() / g.blocks_per_s();
  const int64_t smoothing = causal_ ? 0 : smooth_half_;
  return extractor_->lookahead_samples() + (future_ + smoothing) * block;
}

void StreamingLipSync::push(const int16_t* samples, size_t n, std::vector<LivePrediction>& out) {
  for (size_t i = 0; i < n; ++i) buffer_.push_back(static_cast<float>(samples[i]) / 32768.0f);
  const BlockGrid& g = extractor_->grid();
  const int64_t have = buffer_first_ + static_cast<int64_t>(buffer_.size());
  const Normalizer& norm = predictor_->model().normalizer;
  const size_t dims = extractor_->dims();
  // Features of every block whose pitch window has arrived.
  while (g.end(next_feature_block_) + extractor_->lookahead_samples() <= have) {
    const SignalView view{buffer_.data(), buffer_first_, static_cast<int64_t>(buffer_.size())};
    std::vector<float> f(dims);
    extractor_->compute_block(view, next_feature_block_, f.data());
    norm.apply(f.data());
    features_.values.insert(features_.values.end(), f.begin(), f.end());
    ++features_.rows;
    ++next_feature_block_;
  }
  // Look up every block whose taps are all there (the past clamps at the
  // stream's start, as the offline delay line clamps at a take's start).
  std::vector<float> stacked(dims * taps_.size());
  const size_t p = predictor_->model().outputs.cols;
  while (next_raw_ + future_ < next_feature_block_) {
    float* o = stacked.data();
    for (int t : taps_) {
      const int64_t b = std::clamp<int64_t>(next_raw_ + t, 0, next_feature_block_ - 1);
      const float* row = features_.row(static_cast<size_t>(b - features_first_));
      std::copy(row, row + dims, o);
      o += dims;
    }
    std::vector<float> v(p);
    predictor_->predict_stacked(stacked.data(), v.data());
    raw_.emplace_back(next_raw_, std::move(v));
    ++next_raw_;
  }
  // Smooth: centred (needs smooth_half_ blocks ahead) or, causal, trailing.
  while (!raw_.empty()) {
    const int64_t k = next_out_;
    const int64_t ahead = causal_ ? 0 : smooth_half_;
    if (k + ahead >= next_raw_) break;
    LivePrediction lp;
    lp.block = k;
    lp.params.assign(p, 0.0f);
    int count = 0;
    for (const auto& [b, v] : raw_) {
      const bool in = causal_ ? (b <= k && b >= k - 2 * smooth_half_)
                              : (b >= k - smooth_half_ && b <= k + smooth_half_);
      if (!in) continue;
      for (size_t c = 0; c < p; ++c) lp.params[c] += v[c];
      ++count;
    }
    for (auto& x : lp.params) x /= static_cast<float>(std::max(1, count));
    lp.block_end_sample = g.end(k);
    out.push_back(std::move(lp));
    ++next_out_;
    while (!raw_.empty() && raw_.front().first < next_out_ - 2 * smooth_half_ - 1) raw_.pop_front();
  }
  // Keep what later blocks still need: samples for the pitch window's history,
  // features for the delay line's past taps.
  const int64_t keep_from = g.begin(next_feature_block_) - extractor_->history_samples() - 1;
  if (keep_from > buffer_first_) {
    const auto drop =
        std::min<int64_t>(keep_from - buffer_first_, static_cast<int64_t>(buffer_.size()));
    buffer_.erase(buffer_.begin(), buffer_.begin() + drop);
    buffer_first_ += drop;
  }
  const int64_t past = taps_.empty() ? 0 : -*std::min_element(taps_.begin(), taps_.end());
  const int64_t keep_block = std::max<int64_t>(0, next_raw_ - past - 1);
  if (keep_block > features_first_ && features_.rows > 0) {
    const auto drop = static_cast<size_t>(
        std::min<int64_t>(keep_block - features_first_, static_cast<int64_t>(features_.rows)));
    features_.values.erase(features_.values.begin(),
                           features_.values.begin() + static_cast<std::ptrdiff_t>(drop * dims));
    features_.rows -= drop;
    features_first_ += static_cast<int64_t>(drop);
  }
}

}  // namespace speechface::audio
