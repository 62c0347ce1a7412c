// Placing markers on held pictures (H) while the simulated speaker talks: the
// clicks go on the still pictures, and on letting go the tracker follows the
// face through the video it missed, so every marker is where it really is.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "live_session_waits.h"
#include "vision/marker_tracker.h"

namespace speechface {
namespace {

using namespace std::chrono_literals;

using test::hold_pictures;
using test::quiet_simulated_rig;
using test::wait_for;

bool both_pictures(const ui::PanelSnapshot& s) {
  return s.views[0].pixels && s.views[1].pixels && s.views[0].truth.size() == 27 &&
         s.views[1].truth.size() == 27;
}

// The largest distance of a tracked marker from the truth, in pixels; infinity
// when one is not tracked.
double worst_distance(const ui::PanelSnapshot& s) {
  double worst = 0;
  for (int c = 0; c < 2; ++c) {
    for (size_t m = 0; m < 27; ++m) {
      const ui::MarkerView& mk = s.views[c].markers[m];
      if (mk.state != 1) return INFINITY;
      const ui::MarkerView& t = s.views[c].truth[m];
      worst = std::max<double>(worst, std::hypot(mk.x - t.x, mk.y - t.y));
    }
  }
  return worst;
}

// How far the truth moved between two snapshots, the most of any marker.
double moved(const ui::PanelSnapshot& a, const ui::PanelSnapshot& b) {
  double most = 0;
  for (int c = 0; c < 2; ++c)
    for (size_t m = 0; m < 27; ++m)
      most = std::max<double>(most, std::hypot(a.views[c].truth[m].x - b.views[c].truth[m].x,
                                               a.views[c].truth[m].y - b.views[c].truth[m].y));
  return most;
}

// Lets the pictures go; the snapshot once both views have moved on from `held`.
ui::PanelSnapshot let_go(app::LiveSession& session, const ui::PanelSnapshot& held) {
  session.handle(ui::HoldPictures{false});
  return wait_for(
      session,
      [&](const ui::PanelSnapshot& s) {
        return !s.pictures_held && s.views[0].version > held.views[0].version + 2 &&
               s.views[1].version > held.views[1].version + 2;
      },
      5s);
}

void place_all_on(app::LiveSession& session, const ui::PanelSnapshot& held) {
  for (int c = 0; c < 2; ++c)
    for (int m = 0; m < 27; ++m) {
      const ui::MarkerView& t = held.views[c].truth[static_cast<size_t>(m)];
      session.handle(ui::PlaceMarker{c, m, t.x, t.y, true});
    }
}

TEST(LiveMarkers, ClickedOnHeldPicturesTheyAreTrackedThroughTheVideoMissed) {
  app::LiveSession session(quiet_simulated_rig("live-hold"));
  ui::PanelSnapshot snap = wait_for(session, both_pictures, 60s);
  ASSERT_TRUE(both_pictures(snap)) << "no pictures from the simulated rig";
  const ui::PanelSnapshot held = hold_pictures(session);
  ASSERT_TRUE(held.pictures_held);
  EXPECT_TRUE(held.hold_pictures);
  // Held, the pictures stay as they are while the speaker goes on.
  std::this_thread::sleep_for(300ms);
  session.snapshot(snap);
  EXPECT_EQ(snap.views[0].version, held.views[0].version);
  EXPECT_EQ(snap.views[1].version, held.views[1].version);
  EXPECT_GT(snap.held_s, 0.25);
  // The clicks, exactly on the held pictures' markers, land there.
  place_all_on(session, held);
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.markers_ready; }, 5s);
  ASSERT_TRUE(snap.markers_ready);
  EXPECT_LT(worst_distance(snap), 0.01) << "not placed where clicked on the held pictures";
  // The neutral face is measured on live pictures only.
  session.handle(ui::CaptureNeutral{});
  session.snapshot(snap);
  EXPECT_NE(snap.message.find("let them go (H) first"), std::string::npos) << snap.message;
  std::this_thread::sleep_for(700ms);  // a second held in all, as a hand clicking takes longer
  snap = let_go(session, held);
  ASSERT_FALSE(snap.pictures_held);
  // The face moved 8-14 px while held, so a marker left where it was clicked
  // would be that far off. The tracker's own error on the moving lips is up to
  // 1.1 px here (0.3-1.1 px over runs, slot by slot), hence 2.5 px. Tracked
  // from the held pictures straight to the newest instead, it was 0.2-1.1 px
  // too (tried): the simulated face stays inside the tracker's ±12 px window in
  // a held second, so this does not single out the slot-by-slot catch-up; the
  // restless head below does.
  EXPECT_GT(moved(held, snap), 5.0) << "the face kept still: this proves nothing";
  EXPECT_LT(worst_distance(snap), 2.5) << "a marker did not follow the face while held";
  EXPECT_EQ(snap.message.find("held longer"), std::string::npos) << snap.message;

  // Held for longer than the ring keeps: the tracker jumps, and says so.
  snap = hold_pictures(session);
  ASSERT_TRUE(snap.pictures_held);
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.held_s > s.video_kept_s + 0.3; }, 10s);
  session.handle(ui::HoldPictures{false});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return !s.pictures_held; }, 5s);
  ASSERT_FALSE(snap.pictures_held);
  snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) { return s.message.find("held longer") != std::string::npos; },
      2s);
  EXPECT_NE(snap.message.find("the tracker jumped"), std::string::npos) << snap.message;
}

// A restless speaker (the simulated head sways eight times as far and fast)
// moves further while the pictures are held than the tracker searches from a
// marker's last position (±12 px). Tracked straight from the held pictures to
// the newest, the markers would be lost or caught on a neighbour (tried: 37-45
// px off); frame by frame through the video the ring kept, they follow the head.
TEST(LiveMarkers, ARestlessHeadThatMovedBeyondTheSearchWhileHeldIsFollowed) {
  app::LiveOptions o = quiet_simulated_rig("live-hold-restless");
  o.sim_sway = 8;
  app::LiveSession session(o);
  ui::PanelSnapshot snap = wait_for(session, both_pictures, 60s);
  ASSERT_TRUE(both_pictures(snap)) << "no pictures from the simulated rig";
  const ui::PanelSnapshot held = hold_pictures(session);
  ASSERT_TRUE(held.pictures_held);
  place_all_on(session, held);
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.markers_ready; }, 5s);
  ASSERT_TRUE(snap.markers_ready);
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.held_s > 1.5; }, 5s);
  snap = let_go(session, held);
  ASSERT_FALSE(snap.pictures_held);
  const int search = vision::TrackerOptions{}.search_radius_px;
  EXPECT_GT(moved(held, snap), 2.0 * search) << "the head did not move beyond the search window";
  EXPECT_LT(worst_distance(snap), 2.5) << "a marker did not follow the head while held";
  EXPECT_EQ(snap.message.find("held longer"), std::string::npos) << snap.message;
}

// The least distance from a point to the guide's polyline, in pixels.
double distance_to_guide(const std::vector<ui::ImagePoint>& g, const ui::MarkerView& p) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < g.size(); ++i) {
    const double dx = g[i + 1].x - g[i].x, dy = g[i + 1].y - g[i].y;
    const double t =
        std::clamp(((p.x - g[i].x) * dx + (p.y - g[i].y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(g[i].x + t * dx - p.x, g[i].y + t * dy - p.y));
  }
  return best;
}

// Placing a marker in the left view, the right view shows where it can be
// (calibrated cameras: the simulated rig's): the marker is on that curve, and
// the next marker (forehead left, 11.2) is well off it. From the second
// marker on, the right view also circles the marker found on the curve.
TEST(LiveMarkers, TheSecondViewShowsWhereTheMarkerAskedForCanBe) {
  app::LiveSession session(quiet_simulated_rig("live-guide"));
  ui::PanelSnapshot snap = wait_for(session, both_pictures, 60s);
  ASSERT_TRUE(both_pictures(snap)) << "no pictures from the simulated rig";
  EXPECT_TRUE(snap.views[0].guide.empty() && snap.views[1].guide.empty());
  const ui::PanelSnapshot held = hold_pictures(session);  // truth and pictures agree
  ASSERT_TRUE(held.pictures_held);
  const ui::MarkerView& forehead = held.views[0].truth[0];
  session.handle(ui::PlaceMarker{0, 0, forehead.x, forehead.y, true});
  snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) { return s.next_camera == 1 && s.views[1].guide.size() > 10; },
      5s);
  ASSERT_EQ(snap.next_camera, 1);
  ASSERT_GT(snap.views[1].guide.size(), 10u) << "no guide in the right view";
  EXPECT_TRUE(snap.views[0].guide.empty());
  EXPECT_LT(distance_to_guide(snap.views[1].guide, held.views[1].truth[0]), 0.5);
  EXPECT_GT(distance_to_guide(snap.views[1].guide, held.views[1].truth[1]), 5.0);
  EXPECT_FALSE(snap.views[1].suggestion) << "the first marker: nothing yet tells how far it is";
  // Placed there too, the next (11.2 in the left view) has no guide yet.
  const ui::MarkerView& there = held.views[1].truth[0];
  session.handle(ui::PlaceMarker{1, 0, there.x, there.y, true});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.next_marker == 1; }, 5s);
  ASSERT_EQ(snap.next_marker, 1);
  EXPECT_TRUE(snap.views[0].guide.empty() && snap.views[1].guide.empty());
  // 11.2 placed in the left view: the right view has it circled, where it is.
  const ui::MarkerView& left = held.views[0].truth[1];
  session.handle(ui::PlaceMarker{0, 1, left.x, left.y, true});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.views[1].suggestion.has_value(); }, 5s);
  ASSERT_TRUE(snap.views[1].suggestion) << "11.2 was not found in the right view";
  EXPECT_LT(std::hypot(snap.views[1].suggestion->x - held.views[1].truth[1].x,
                       snap.views[1].suggestion->y - held.views[1].truth[1].y),
            1.0);
  EXPECT_FALSE(snap.views[0].suggestion);
}

// The picture a click lands on is a frame or more older than the newest by the
// time the vision worker has it, and a talking speaker's lips move up to 7 px a
// frame: the click is placed on the picture clicked and followed from there to
// the newest, so it lands on the marker and not on the skin the marker has
// left. Here the click comes on a picture a quarter of a second old, with the
// mouth closed (a marker's template holds the mouth's shape of its picture, and
// one taken mid-word can lose it later, as README says), on a marker that has
// moved 8 px or more since: further than a click is snapped (6 px).
TEST(LiveMarkers, AClickOnAnOlderPictureLandsOnTheMarkerWhereItHasMovedTo) {
  app::LiveSession session(quiet_simulated_rig("live-late-click"));
  ui::PanelSnapshot clicked = wait_for(session, both_pictures, 60s);
  ASSERT_TRUE(both_pictures(clicked)) << "no pictures from the simulated rig";
  const auto lip_gap = [](const ui::PanelSnapshot& s) {  // 8.1 to 8.2, left view
    return std::hypot(s.views[0].truth[10].x - s.views[0].truth[11].x,
                      s.views[0].truth[10].y - s.views[0].truth[11].y);
  };
  const double closed = lip_gap(clicked);  // the rig starts on a neutral face
  ui::PanelSnapshot later;
  int m = -1;
  double most = 0;
  for (int tries = 0; tries < 200 && m < 0; ++tries) {
    session.snapshot(clicked);
    if (lip_gap(clicked) > closed + 4.0) {
      std::this_thread::sleep_for(20ms);
      continue;
    }
    std::this_thread::sleep_for(250ms);
    session.snapshot(later);
    for (int i = 0; i < 27; ++i) {
      const ui::MarkerView &a = clicked.views[0].truth[static_cast<size_t>(i)],
                           &b = later.views[0].truth[static_cast<size_t>(i)];
      const double d = std::hypot(a.x - b.x, a.y - b.y);
      if (d >= 8.0 && d > most) most = d, m = i;
    }
  }
  ASSERT_GE(m, 0) << "the mouth never opened 8 px in a quarter of a second from closed";
  ASSERT_GE(clicked.views[0].slot, 0);
  ASSERT_GT(later.views[0].slot, clicked.views[0].slot);
  // Clicked 1.5 px beside it, as a hand does.
  const ui::MarkerView& t = clicked.views[0].truth[static_cast<size_t>(m)];
  session.handle(ui::PlaceMarker{0, m, t.x + 1.5f, t.y - 1.0f, false, clicked.views[0].slot});
  const ui::PanelSnapshot placed = wait_for(
      session,
      [&](const ui::PanelSnapshot& s) {
        return s.views[0].markers[static_cast<size_t>(m)].state != 0;
      },
      5s);
  const ui::MarkerView& mk = placed.views[0].markers[static_cast<size_t>(m)];
  ASSERT_EQ(mk.state, 1) << "the click did not place marker " << m << " (" << placed.message << ")";
  const ui::MarkerView& now = placed.views[0].truth[static_cast<size_t>(m)];
  EXPECT_LT(std::hypot(mk.x - now.x, mk.y - now.y), 1.0)
      << "marker " << m << " moved " << most << " px in a quarter of a second; placed "
      << std::hypot(mk.x - t.x, mk.y - t.y) << " px from the click";
}

}  // namespace
}  // namespace speechface
