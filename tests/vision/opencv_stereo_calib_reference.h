// The procedure of OpenCV 4.6's samples/cpp/stereo_calib.cpp, as the reference
// our calibration is measured against: the same corner detection (adaptive
// threshold + normalisation, up to 2× upscaling, 11×11 sub-pixel refinement),
// initCameraMatrix2D, stereoCalibrate with the sample's flags (fixed aspect
// ratio, zero tangential, same focal length, rational model with k3..k5
// fixed), and its average epipolar error.
#pragma once

#include <filesystem>
#include <vector>

namespace speechface::test {

struct ReferenceCalibration {
  double rms_px = 0;
  double epipolar_px = 0;
  int pairs_used = 0;
};

ReferenceCalibration opencv_stereo_calib_sample(const std::vector<std::filesystem::path>& left,
                                                const std::vector<std::filesystem::path>& right,
                                                int inner_cols, int inner_rows, double square);

}  // namespace speechface::test
