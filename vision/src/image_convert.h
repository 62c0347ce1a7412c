// capture::Image to a grey cv::Mat (private to vision).
#pragma once

#include <opencv2/core.hpp>

#include "capture/frame.h"

namespace speechface::vision::detail {

// A grey view (Mono8: no copy) or conversion (Rgb8) of an image.
cv::Mat grey_of(const capture::Image& image, cv::Mat& storage);
// The same of a rectangle inside it only (a colour image: that much converted).
cv::Mat grey_of(const capture::Image& image, const cv::Rect& rect, cv::Mat& storage);

}  // namespace speechface::vision::detail
