#include "image_file.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace speechface::app {

void write_image_png(const std::filesystem::path& path, const capture::Image& img) {
  const bool rgb = img.format == capture::PixelFormat::kRgb8;
  const cv::Mat m(img.height, img.width, rgb ? CV_8UC3 : CV_8UC1,
                  const_cast<uint8_t*>(img.pixels.data()));
  cv::Mat bgr;
  if (rgb) {
    cv::cvtColor(m, bgr, cv::COLOR_RGB2BGR);
  } else {
    bgr = m;
  }
  if (!cv::imwrite(path.string(), bgr))
    throw std::runtime_error(path.string() + ": cannot write; is the disk full?");
}

}  // namespace speechface::app
