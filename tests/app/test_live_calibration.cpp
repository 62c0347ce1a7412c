// Calibration, as the Calibration tab drives it:
// the simulated operator holds up the board, pairs are captured from the live
// cameras (kept only when both see the whole board), and the calibration made
// from them recovers the virtual rig's own cameras.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "live_session_waits.h"
#include "vision/stereo_calibration.h"
#include "vision/virtual_rig.h"

namespace speechface {
namespace {

using namespace std::chrono_literals;

using test::quiet_simulated_rig;
using test::wait_for;

TEST(LiveCalibration, TheSimulatedOperatorsBoardCalibratesTheRig) {
  const app::LiveOptions o = quiet_simulated_rig("live-calibration");
  app::LiveSession session(o);
  ui::PanelSnapshot snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.views[0].pixels && s.views[1].pixels; },
      30s);
  ASSERT_TRUE(snap.views[0].pixels && snap.views[1].pixels) << "the virtual cameras show nothing";
  const vision::HeldChessboard board;
  EXPECT_EQ(snap.board_cols, board.inner_cols);
  EXPECT_DOUBLE_EQ(snap.board_square_mm, board.square_mm);

  // Without the board, a capture is refused with the reason.
  session.handle(ui::CaptureChessboardPair{snap.board_cols, snap.board_rows});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.message.find("pair not kept") == 0; },
      120s);
  EXPECT_EQ(snap.message.find("pair not kept: the left camera does not see the whole 9x6 board"),
            0u)
      << snap.message;
  EXPECT_EQ(snap.chessboard_pairs, 0);

  session.handle(ui::HoldUpChessboard{true});
  for (int i = 0; i < 12; ++i) {
    std::this_thread::sleep_for(1300ms);  // the board turns a little between captures
    session.handle(ui::CaptureChessboardPair{snap.board_cols, snap.board_rows});
  }
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.job.empty() && s.chessboard_pairs >= 10; },
      120s);
  EXPECT_TRUE(snap.chessboard_held);
  EXPECT_GE(snap.chessboard_pairs, 10) << snap.message;

  // With the pictures held (H), their pair is captured once; again, it would
  // only count the same view twice, and the operator is told what to do.
  snap = test::hold_pictures(session);
  ASSERT_TRUE(snap.pictures_held);
  session.handle(ui::CaptureChessboardPair{snap.board_cols, snap.board_rows});
  std::this_thread::sleep_for(300ms);  // the pair's job starts
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.job.empty(); }, 60s);
  const int held_once = snap.chessboard_pairs;
  session.handle(ui::CaptureChessboardPair{snap.board_cols, snap.board_rows});
  snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) {
        return s.message.find("captured already") != s.message.npos;
      },
      5s);
  EXPECT_NE(snap.message.find("this pair was captured already: the pictures are held (H)"),
            std::string::npos)
      << snap.message;
  std::this_thread::sleep_for(300ms);
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.job.empty(); }, 60s);
  EXPECT_EQ(snap.chessboard_pairs, held_once);
  session.handle(ui::HoldPictures{false});
  session.handle(ui::RunCalibration{snap.board_cols, snap.board_rows, snap.board_square_mm});
  snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) {
        return s.job.empty() && s.calibration_summary.find("RMS") != std::string::npos;
      },
      120s);
  ASSERT_NE(snap.calibration_summary.find("RMS"), std::string::npos) << snap.message;

  const auto got = vision::StereoCalibration::load(o.session_dir / "calibration.yml");
  const vision::VirtualRig truth_rig(
      vision::MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv"));
  const vision::StereoCalibration& truth = truth_rig.calibration();
  EXPECT_LT(got.rms_px, 0.5);
  EXPECT_LT(got.epipolar_px, 0.5);
  EXPECT_NEAR(got.left.fx, truth.left.fx, 0.02 * truth.left.fx);
  EXPECT_NEAR(got.right.fx, truth.right.fx, 0.02 * truth.right.fx);
  EXPECT_NEAR(got.right_from_left.t.norm(), truth.right_from_left.t.norm(), 2.0)
      << "the baseline, mm";
  RecordProperty("rms_px", std::to_string(got.rms_px));
  RecordProperty("epipolar_px", std::to_string(got.epipolar_px));
}

}  // namespace
}  // namespace speechface
