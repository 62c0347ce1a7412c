// Calibration and camera controls in the live session, as the panel drives them.
// Calibration, as the Calibration tab drives it:
// the simulated operator holds up the board, pairs are captured from the live
// cameras (kept only when both see the whole board), and the calibration made
// from them recovers the virtual rig's own cameras.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "live_session.h"
#include "test_paths.h"
#include "vision/stereo_calibration.h"
#include "vision/virtual_camera.h"
#include "vision/virtual_rig.h"

namespace speechface {
namespace {

using namespace std::chrono_literals;

// Waits until `done(snapshot)` or the timeout; returns the last snapshot.
template <class F>
ui::PanelSnapshot wait_for(app::LiveSession& s, F done, std::chrono::seconds timeout) {
  ui::PanelSnapshot snap;
  const auto until = std::chrono::steady_clock::now() + timeout;
  do {
    s.snapshot(snap);
    if (done(snap)) break;
    std::this_thread::sleep_for(50ms);
  } while (std::chrono::steady_clock::now() < until);
  return snap;
}

// A live session on the simulated rig, markers unplaced and lip-sync off.
app::LiveOptions quiet_simulated_rig(const std::string& name) {
  app::LiveOptions o;
  o.session_dir = test::fresh_temp_dir(name);
  o.place_markers_from_simulation = false;
  o.live_on_start = false;
  return o;
}

TEST(LiveCalibration, TheSimulatedOperatorsBoardCalibratesTheRig) {
  const app::LiveOptions o = quiet_simulated_rig("live-calibration");
  app::LiveSession session(o);
  ui::PanelSnapshot snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.views[0].rgba && s.views[1].rgba; }, 30s);
  ASSERT_TRUE(snap.views[0].rgba && snap.views[1].rgba) << "the virtual cameras show nothing";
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

// The Devices tab's exposure and gain, through the session to the virtual
// cameras: what the camera took shows in the snapshot, and a value it refuses
// shows why, for that camera only.
TEST(LiveDevices, ExposureAndGainReachTheCameras) {
  app::LiveSession session(quiet_simulated_rig("live-devices"));
  ui::PanelSnapshot snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.cameras.size() == 2; }, 30s);
  ASSERT_EQ(snap.cameras.size(), 2u);
  EXPECT_EQ(snap.cameras[1].exposure_us, vision::VirtualCamera::kNominalExposureUs);
  session.handle(ui::SetExposureGain{1, 4000, 6});
  session.handle(ui::SetExposureGain{0, 25000, -1});
  session.snapshot(snap);
  EXPECT_EQ(snap.cameras[1].exposure_us, 4000);
  EXPECT_EQ(snap.cameras[1].gain_db, 6);
  EXPECT_EQ(snap.cameras[1].control_message, "");
  EXPECT_NE(snap.cameras[0].control_message.find("one frame period"), std::string::npos)
      << snap.cameras[0].control_message;
  EXPECT_EQ(snap.cameras[0].exposure_us, vision::VirtualCamera::kNominalExposureUs);
}

}  // namespace
}  // namespace speechface
