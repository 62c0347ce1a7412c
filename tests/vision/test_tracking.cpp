// Tracking, triangulation and lip parameters on the virtual rig, against its truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "test_paths.h"
#include "vision/face_reconstruction.h"
#include "vision/live_face_tracker.h"
#include "vision/marker_snap.h"
#include "vision/marker_tracker.h"
#include "vision/virtual_rig.h"

namespace speechface::vision {
namespace {

MarkerSet markers() {
  return MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv");
}

// Speech-like lip motion: up to ~150 mm/s, opening 0..14 mm.
LipParameters lips_at(double t) {
  const double w = 2 * std::numbers::pi;
  return {4.0 * std::sin(w * 1.3 * t),
          7.0 - 7.0 * std::cos(w * 2.1 * t) + 1.5 * std::sin(w * 3.1 * t),
          3.5 - 3.5 * std::cos(w * 1.7 * t), 6.0 - 6.0 * std::cos(w * 2.1 * t)};
}

struct TakeErrors {
  double px_rms = 0, mm_rms = 0, lips_rms = 0, lips_max = 0;
  size_t px_n = 0, mm_n = 0, lips_n = 0;
  size_t lost = 0;
};

// Renders `frames` frames, tracks from truth-placed markers, reconstructs, and
// compares everything with the rig's truth.
TakeErrors run_take(const VirtualRig& rig, int frames, const std::function<RigState(int)>& state_of,
                    int reject_lost_marker = -1) {
  const MarkerSet& set = rig.markers();
  MarkerTracker trackers[2] = {MarkerTracker(set.size()), MarkerTracker(set.size())};
  FaceReconstructor recon(set, rig.calibration());
  std::vector<std::optional<LipParameters>> lips;
  std::vector<LipParameters> truth_lips;
  TakeErrors r;
  double px2 = 0, mm2 = 0;
  for (int k = 0; k < frames; ++k) {
    const RigState s = state_of(k);
    for (int c = 0; c < 2; ++c) {
      const capture::Image img = rig.render(c, s, static_cast<uint64_t>(k));
      const std::vector<Vec2> truth = rig.marker_pixels(c, s);
      if (k == 0) {
        for (size_t i = 0; i < set.size(); ++i) trackers[c].place(i, truth[i], img);
      } else {
        trackers[c].track(img);
      }
      for (size_t i = 0; i < set.size(); ++i) {
        const MarkerObservation& o = trackers[c].observations()[i];
        if (o.state != MarkerState::kTracking) {
          ++r.lost;
          continue;
        }
        const double e2 = std::pow(o.px.x - truth[i].x, 2) + std::pow(o.px.y - truth[i].y, 2);
        if (static_cast<int>(i) == reject_lost_marker) {
          EXPECT_LT(std::sqrt(e2), 1.0) << "marker " << i << " tracked wrongly in frame " << k;
        }
        px2 += e2;
        ++r.px_n;
      }
    }
    const ReconstructedFrame f = recon.add(trackers[0].observations(), trackers[1].observations());
    const std::vector<Vec3> truth3 = rig.markers_in_left_cam(s);
    for (size_t i = 0; i < set.size(); ++i) {
      if (f.view[i] != MarkerView::kBoth) continue;
      mm2 += std::pow((f.markers_in_cam[i] - truth3[i]).norm(), 2);
      ++r.mm_n;
    }
    lips.push_back(f.lips_mm);
    truth_lips.push_back(s.lips_mm);
  }
  const auto neutral = neutral_lips(lips, 1);  // frame 0 is the neutral face
  EXPECT_TRUE(neutral.has_value());
  double l2 = 0;
  for (size_t k = 0; k < lips.size() && neutral; ++k) {
    if (!lips[k]) continue;
    for (size_t p = 0; p < 4; ++p) {
      const double e = (*lips[k])[p] - (*neutral)[p] - truth_lips[k][p];
      l2 += e * e;
      r.lips_max = std::max(r.lips_max, std::abs(e));
      ++r.lips_n;
    }
  }
  r.px_rms = std::sqrt(px2 / static_cast<double>(std::max<size_t>(1, r.px_n)));
  r.mm_rms = std::sqrt(mm2 / static_cast<double>(std::max<size_t>(1, r.mm_n)));
  r.lips_rms = std::sqrt(l2 / static_cast<double>(std::max<size_t>(1, r.lips_n)));
  return r;
}

TEST(VirtualRigTracking, TracksTriangulatesAndMeasuresLipsWithinTolerance) {
  const VirtualRig rig(markers());
  const TakeErrors r = run_take(rig, 120, [](int k) {
    RigState s;
    s.t_s = k / 60.0;
    s.lips_mm = lips_at(s.t_s);
    return s;
  });
  EXPECT_EQ(r.lost, 0u);
  EXPECT_LT(r.px_rms, 0.3) << "2D tracking RMS, px";
  EXPECT_LT(r.mm_rms, 0.5) << "3D RMS, mm";
  EXPECT_LT(r.lips_max, 0.5) << "v1..v4 worst error, mm (RMS " << r.lips_rms << ")";
  RecordProperty("px_rms", std::to_string(r.px_rms));
  RecordProperty("mm_rms", std::to_string(r.mm_rms));
  RecordProperty("lips_max", std::to_string(r.lips_max));
}

TEST(VirtualRigTracking, GreyFramesWorkToo) {
  VirtualRigOptions o;
  o.colour = false;
  const VirtualRig rig(markers(), o);
  const TakeErrors r = run_take(rig, 60, [](int k) {
    RigState s;
    s.t_s = k / 60.0;
    s.lips_mm = lips_at(s.t_s);
    return s;
  });
  EXPECT_EQ(r.lost, 0u);
  EXPECT_LT(r.px_rms, 0.3);
}

TEST(VirtualRigTracking, HeadMotionDoesNotLeakIntoTheLips) {
  const VirtualRig rig(markers());
  const TakeErrors r = run_take(rig, 150, [](int k) {
    RigState s;
    s.t_s = k / 60.0;
    s.lips_mm = lips_at(s.t_s);
    const double w = 2 * std::numbers::pi, t = s.t_s;
    // ±10 mm and ±5° (nodding, turning and tilting at once).
    const double deg = std::numbers::pi / 180;
    s.head_motion.R =
        Mat3::rotation({5 * deg * std::sin(w * 0.4 * t), 5 * deg * std::sin(w * 0.3 * t + 1),
                        5 * deg * std::sin(w * 0.5 * t + 2)});
    s.head_motion.t = {10 * std::sin(w * 0.35 * t), 10 * std::sin(w * 0.45 * t + 0.5),
                       10 * std::sin(w * 0.25 * t + 1)};
    return s;
  });
  EXPECT_EQ(r.lost, 0u);
  EXPECT_LT(r.lips_max, 0.5) << "v1..v4 worst error under head motion, mm (RMS " << r.lips_rms
                             << ")";
}

TEST(VirtualRigTracking, OccludedMarkerIsLostNotMistracked) {
  const VirtualRig rig(markers());
  const MarkerSet set = markers();
  const int corner = set.index_of("8.3");
  MarkerTracker tracker(set.size());
  bool lost_seen = false;
  std::vector<bool> touched(set.size(), false);  // ever near the finger: may stay lost
  for (int k = 0; k < 90; ++k) {
    RigState s;
    s.t_s = k / 60.0;
    s.lips_mm = lips_at(s.t_s);
    // A fingertip comes in from the side over the left lip corner and leaves
    // again, between frames 20 and 60.
    Vec3 finger;
    const bool finger_in = k >= 20 && k < 60;
    if (finger_in) {
      const double a = (k - 20) / 40.0;  // 0 → 1: x from 60 mm to 25 mm (the corner) and back
      finger = {25 + 35 * std::abs(2 * a - 1), -65, 16};
      s.occluders.push_back({finger, 6});
    }
    const capture::Image img = rig.render(0, s, static_cast<uint64_t>(k));
    const std::vector<Vec2> truth = rig.marker_pixels(0, s);
    if (k == 0) {
      for (size_t i = 0; i < set.size(); ++i) tracker.place(i, truth[i], img);
      continue;
    }
    tracker.track(img);
    const MarkerObservation& o = tracker.observations()[static_cast<size_t>(corner)];
    if (o.state == MarkerState::kTracking) {
      const double e = std::hypot(o.px.x - truth[static_cast<size_t>(corner)].x,
                                  o.px.y - truth[static_cast<size_t>(corner)].y);
      EXPECT_LT(e, 1.0) << "frame " << k << ": the corner was tracked to the wrong place";
    } else {
      EXPECT_EQ(o.state, MarkerState::kLost);
      lost_seen = true;
    }
    const bool hidden = rig.occluded(0, s)[static_cast<size_t>(corner)];
    if (hidden) {
      EXPECT_NE(o.state, MarkerState::kTracking) << "frame " << k << ": hidden but tracked";
    }
    // Every other marker that the finger never came near in the image (within
    // its radius plus a template's) keeps tracking.
    const Vec2 finger_px = rig.pixel_of(0, s, finger);
    for (size_t i = 0; i < set.size(); ++i) {
      const Vec2 m = truth[i];
      const double finger_r_px = 6.0 * 1000.0 / 500.0;
      const bool near_finger =
          finger_in && std::hypot(m.x - finger_px.x, m.y - finger_px.y) < finger_r_px + 8 + 3;
      touched[i] = touched[i] || near_finger;
      if (static_cast<int>(i) != corner && !touched[i]) {
        EXPECT_EQ(tracker.observations()[i].state, MarkerState::kTracking)
            << "marker " << i << " frame " << k;
      }
    }
    if (k == 75) {
      // Placed again by the operator once the finger has gone: tracks again.
      EXPECT_EQ(o.state, MarkerState::kLost);
      tracker.place(static_cast<size_t>(corner), truth[static_cast<size_t>(corner)], img);
    }
  }
  EXPECT_TRUE(lost_seen);
  EXPECT_EQ(tracker.observations()[static_cast<size_t>(corner)].state, MarkerState::kTracking);
}

TEST(VirtualRigTracking, OneCameraMarkersAreFlagged) {
  const VirtualRig rig(markers());
  const MarkerSet set = markers();
  MarkerTracker l(set.size()), r(set.size());
  RigState s;
  const capture::Image a = rig.render(0, s, 0), b = rig.render(1, s, 0);
  for (size_t i = 0; i < set.size(); ++i) {
    l.place(i, rig.marker_pixels(0, s)[i], a);
    if (i != 12) r.place(i, rig.marker_pixels(1, s)[i], b);
  }
  FaceReconstructor recon(set, rig.calibration());
  const ReconstructedFrame f = recon.add(l.observations(), r.observations());
  EXPECT_EQ(f.view[12], MarkerView::kLeftOnly);
  EXPECT_EQ(f.view[0], MarkerView::kBoth);
  EXPECT_FALSE(f.lips_mm.has_value());  // 8.3 is needed for v1
  EXPECT_TRUE(f.head_found);
}

// The operator says the right view cannot see the right jaw angle (2.14): it
// is asked for no more there, never tracked there, and the lips are measured
// without it. Those the lips or the head frame need cannot be left out; Ask
// again brings the left-out ones back to be placed.
TEST(LiveFaceTracker, AMarkerOneViewCannotSeeIsLeftOutThereAndTheLipsAreStillMeasured) {
  const VirtualRig rig(markers());
  const MarkerSet set = markers();
  const int jaw = set.index_of("2.14"), corner = set.index_of("8.3"), bridge = set.index_of("9.12");
  LiveFaceTracker tracker(set, rig.calibration());
  RigState s;
  capture::Image img[2] = {rig.render(0, s, 0), rig.render(1, s, 0)};
  for (int c = 0; c < 2; ++c)
    for (size_t i = 0; i < set.size(); ++i)
      if (!(c == 1 && static_cast<int>(i) == jaw))
        tracker.place(c, static_cast<int>(i), rig.marker_pixels(c, s)[i], img[c]);
  int m = -1, c = -1;
  ASSERT_TRUE(tracker.next_to_place(m, c));
  EXPECT_EQ(m, jaw);
  EXPECT_EQ(c, 1);
  EXPECT_FALSE(tracker.ready());
  for (const int needed : {corner, bridge}) {
    try {
      tracker.set_not_visible(1, needed);
      ADD_FAILURE() << "marker " << needed << " was left out, though the lips need it";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("needed in both views"), std::string::npos) << e.what();
    }
    EXPECT_EQ(tracker.observations(1)[static_cast<size_t>(needed)].state, MarkerState::kTracking);
  }
  tracker.set_not_visible(1, jaw);
  EXPECT_TRUE(tracker.ready());
  EXPECT_FALSE(tracker.next_to_place(m, c));
  // 30 neutral frames, then the mouth opens: the lips follow, 2.14 stays out.
  for (int k = 1; k <= 45; ++k) {
    s.t_s = k / 60.0;
    const double open = std::clamp((k - 30) / 15.0, 0.0, 1.0);  // over a quarter second
    s.lips_mm = {2.0 * open, 8.0 * open, 4.0 * open, 6.0 * open};
    img[0] = rig.render(0, s, static_cast<uint64_t>(k));
    img[1] = rig.render(1, s, static_cast<uint64_t>(k));
    tracker.track(&img[0], &img[1]);
    EXPECT_EQ(tracker.observations(1)[static_cast<size_t>(jaw)].state, MarkerState::kNotVisible);
    EXPECT_EQ(tracker.observations(0)[static_cast<size_t>(jaw)].state, MarkerState::kTracking);
  }
  ASSERT_TRUE(tracker.neutral_captured());
  ASSERT_TRUE(tracker.lips().has_value()) << "no lips measured without 2.14 in the right view";
  for (size_t p = 0; p < 4; ++p)
    EXPECT_NEAR((*tracker.lips())[p], s.lips_mm[p], 0.5) << "v" << p + 1;
  // Ask again: 2.14 is asked for in the right view, and placing it there tracks it.
  tracker.ask_again_not_visible();
  ASSERT_TRUE(tracker.next_to_place(m, c));
  EXPECT_EQ(m, jaw);
  EXPECT_EQ(c, 1);
  tracker.place(1, jaw, rig.marker_pixels(1, s)[static_cast<size_t>(jaw)], img[1]);
  EXPECT_TRUE(tracker.ready());
  EXPECT_EQ(tracker.observations(1)[static_cast<size_t>(jaw)].state, MarkerState::kTracking);
}

TEST(Tracker, RejectsMarkersAtTheBorder) {
  MarkerTracker t(1);
  const capture::Image img(100, 100, capture::PixelFormat::kMono8);
  EXPECT_THROW(t.place(0, {2, 50}, img), std::invalid_argument);
  EXPECT_THROW(t.place(3, {50, 50}, img), std::out_of_range);
}

TEST(MarkerSnap, AClickNearAMarkerFindsItsCentre) {
  // The operator clicks a view shown at about half size: up to 3 image pixels off.
  const VirtualRig rig(markers());
  RigState s;
  s.lips_mm = {1.0, 6.0, 3.0, 4.0};  // the mouth a little open
  double worst_snapped = 0;
  std::vector<double> errors;
  size_t snapped = 0, markers_seen = 0;
  for (int c = 0; c < 2; ++c) {
    const capture::Image img = rig.render(c, s, 0);
    const std::vector<Vec2> truth = rig.marker_pixels(c, s);
    const std::vector<bool> hidden = rig.occluded(c, s);
    for (size_t i = 0; i < truth.size(); ++i) {
      if (hidden[i]) continue;
      ++markers_seen;
      for (const Vec2 off : {Vec2{3, 0}, Vec2{-2, 2}, Vec2{0, -3}, Vec2{2.2, 1.7}}) {
        const auto p = snap_to_marker(img, {truth[i].x + off.x, truth[i].y + off.y});
        ASSERT_TRUE(p.has_value()) << "camera " << c << " marker " << i;
        ++snapped;
        worst_snapped = std::max(worst_snapped, std::hypot(p->x - truth[i].x, p->y - truth[i].y));
        errors.push_back(std::hypot(p->x - truth[i].x, p->y - truth[i].y));
      }
    }
  }
  EXPECT_GE(markers_seen, 50u);
  EXPECT_EQ(snapped, 4 * markers_seen);
  // From 3 px off to under a pixel. The worst are the lip markers, half on the
  // lip and half on the skin or the open mouth: the darker side pulls them by
  // up to 0.8 px; markers on even skin land within a few tenths.
  EXPECT_LT(worst_snapped, 1.0);
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.2);
}

TEST(MarkerSnap, AClickOnPlainSkinStaysNothing) {
  const VirtualRig rig(markers());
  RigState s;
  const capture::Image img = rig.render(0, s, 0);
  // Halfway between the forehead centre and the nose bridge: bare skin
  // (checked below: no marker within 12 px).
  const std::vector<Vec2> truth = rig.marker_pixels(0, s);
  const Vec2 forehead{(truth[0].x + truth[3].x) / 2, (truth[0].y + truth[3].y) / 2};
  for (const Vec2& t : truth) ASSERT_GT(std::hypot(t.x - forehead.x, t.y - forehead.y), 12);
  EXPECT_FALSE(snap_to_marker(img, forehead).has_value());
  // Off the image: nothing, no crash.
  EXPECT_FALSE(snap_to_marker(img, {-100, -100}).has_value());
  // An empty frame has no markers.
  EXPECT_FALSE(snap_to_marker(capture::Image(64, 64, capture::PixelFormat::kMono8), {32, 32}));
}

// The rig blurs only the part of a frame where something is drawn (the rest is
// flat background). Its frames match blurring the whole sharp frame: a
// feature drawn outside that part would stay sharp, many grey levels off at
// its edges. The sharp frame is 8-bit, so the two differ by a grey level at most.
TEST(VirtualRig, BlurringWhereDrawnMatchesBlurringTheWholeFrame) {
  VirtualRigOptions sharp_o;
  sharp_o.noise_sd = 0;
  sharp_o.lighting_change = 0;
  sharp_o.blur_sigma_px = 0;
  VirtualRigOptions blurred_o = sharp_o;
  blurred_o.blur_sigma_px = 0.6;
  const VirtualRig sharp(markers(), sharp_o), blurred(markers(), blurred_o);
  for (int k = 0; k < 4; ++k) {
    RigState s;
    s.t_s = k * 0.7;
    s.lips_mm = {2, 10, 4, 6};                            // the mouth open
    s.head_motion.t = {k * 40.0 - 60, k * 15.0 - 20, 0};  // towards either side of the frame
    s.occluders.push_back({{20, 70, 30}, 10});
    if (k % 2 == 1) s.chessboard = waved_chessboard(s.t_s);
    for (int c = 0; c < 2; ++c) {
      const capture::Image a = sharp.render(c, s, 0), b = blurred.render(c, s, 0);
      const auto mat = [](const capture::Image& i) {
        return cv::Mat(i.height, i.width, CV_8UC3, const_cast<uint8_t*>(i.pixels.data()));
      };
      cv::Mat af, ref;
      mat(a).convertTo(af, CV_32FC3);
      cv::GaussianBlur(af, af, cv::Size(0, 0), blurred_o.blur_sigma_px);
      af.convertTo(ref, CV_8UC3);
      EXPECT_LE(cv::norm(ref, mat(b), cv::NORM_INF), 1.0) << "frame " << k << ", camera " << c;
      // The blur did something: the sharp frame is not the blurred one.
      EXPECT_GT(cv::norm(ref, mat(a), cv::NORM_INF), 10.0);
    }
  }
}

TEST(VirtualRig, ImplausibleOptionsAreRefused) {
  VirtualRigOptions o;
  o.lighting_change = 1.0;  // the light would go out
  EXPECT_THROW(VirtualRig(markers(), o), std::invalid_argument);
  o = {};
  o.noise_sd = -1;
  EXPECT_THROW(VirtualRig(markers(), o), std::invalid_argument);
  o = {};
  o.width = 10;
  EXPECT_THROW(VirtualRig(markers(), o), std::invalid_argument);
}

}  // namespace
}  // namespace speechface::vision
