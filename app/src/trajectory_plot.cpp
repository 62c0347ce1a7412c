#include "trajectory_plot.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace speechface::app {
namespace {

constexpr int kPanelW = 360;
constexpr int kPanelH = 130;
constexpr int kMargin = 28;

void draw_panel(cv::Mat& img, cv::Rect area, const audio::TakePrediction& take, size_t param,
                const std::string& title) {
  cv::rectangle(img, area, cv::Scalar(200, 200, 200));
  const size_t n = take.truth.rows;
  if (n < 2) return;
  float lo = take.truth.at(0, param), hi = lo;
  for (size_t k = 0; k < n; ++k) {
    lo = std::min({lo, take.truth.at(k, param), take.predicted.at(k, param)});
    hi = std::max({hi, take.truth.at(k, param), take.predicted.at(k, param)});
  }
  if (hi - lo < 1e-6f) hi = lo + 1.0f;
  auto point = [&](size_t k, float v) {
    const double x = area.x + 4 + (area.width - 8) * static_cast<double>(k) / (n - 1);
    const double y = area.y + area.height - 4 - (area.height - 8) * (v - lo) / (hi - lo);
    return cv::Point(static_cast<int>(x), static_cast<int>(y));
  };
  for (size_t k = 1; k < n; ++k) {
    cv::line(img, point(k - 1, take.truth.at(k - 1, param)), point(k, take.truth.at(k, param)),
             cv::Scalar(40, 40, 40), 3, cv::LINE_AA);
  }
  for (size_t k = 1; k < n; ++k) {
    cv::line(img, point(k - 1, take.predicted.at(k - 1, param)),
             point(k, take.predicted.at(k, param)), cv::Scalar(220, 80, 20), 1,
             cv::LINE_AA);  // BGR blue
  }
  char range[64];
  std::snprintf(range, sizeof range, "%.1f..%.1f", lo, hi);
  cv::putText(img, title, {area.x + 4, area.y - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, range, {area.x + area.width - 80, area.y - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.35,
              cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
}

}  // namespace

void plot_predictions(const std::vector<audio::TakePrediction>& takes,
                      const std::vector<std::string>& param_names,
                      const std::filesystem::path& png) {
  if (takes.empty()) throw std::invalid_argument("plot: no held-out takes to draw");
  const int cols = static_cast<int>(param_names.size());
  const int rows = static_cast<int>(takes.size());
  cv::Mat img(kMargin + rows * (kPanelH + kMargin), kMargin + cols * (kPanelW + kMargin), CV_8UC3,
              cv::Scalar(255, 255, 255));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const cv::Rect area(kMargin + c * (kPanelW + kMargin), kMargin + r * (kPanelH + kMargin),
                          kPanelW, kPanelH);
      draw_panel(img, area, takes[static_cast<size_t>(r)], static_cast<size_t>(c),
                 takes[static_cast<size_t>(r)].id + "  " + param_names[static_cast<size_t>(c)]);
    }
  }
  cv::putText(img, "true (thick)  predicted (thin, blue)", {kMargin, img.rows - 8},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (!cv::imwrite(png.string(), img)) {
    throw std::runtime_error(png.string() + ": cannot write the plot (is it a .png path?)");
  }
}

}  // namespace speechface::app
