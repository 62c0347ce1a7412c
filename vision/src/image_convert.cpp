#include "image_convert.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace speechface::vision::detail {

cv::Mat grey_of(const capture::Image& image, const cv::Rect& rect, cv::Mat& storage) {
  auto* data = const_cast<uint8_t*>(image.pixels.data());
  switch (image.format) {
    case capture::PixelFormat::kMono8:
      return cv::Mat(image.height, image.width, CV_8UC1, data, image.stride())(rect);
    case capture::PixelFormat::kRgb8:
      cv::cvtColor(cv::Mat(image.height, image.width, CV_8UC3, data, image.stride())(rect), storage,
                   cv::COLOR_RGB2GRAY);
      return storage;
    default:
      throw std::invalid_argument("image has no pixel format");
  }
}

cv::Mat grey_of(const capture::Image& image, cv::Mat& storage) {
  return grey_of(image, cv::Rect(0, 0, image.width, image.height), storage);
}

}  // namespace speechface::vision::detail
