// Drawing the virtual rig's held chessboard (virtual_rig.h) into a frame.
#pragma once

#include <opencv2/core.hpp>

#include "vision/virtual_rig.h"

namespace speechface::vision::detail {

// Draws `board` into `img` (CV_32FC3) as a camera sees it whose pixels look
// along `rays` (CV_32FC2: each pixel's undistorted normalised ray x/z, y/z),
// with `cam_from_board` its pose, inside `box`. Square edges are anti-aliased
// by the checker pattern box-filtered over each pixel's footprint on the board.
void draw_chessboard(cv::Mat& img, const cv::Mat& rays, const Rigid3& cam_from_board,
                     const HeldChessboard& board, const cv::Rect& box);

}  // namespace speechface::vision::detail
