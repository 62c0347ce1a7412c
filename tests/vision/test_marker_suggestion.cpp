// The second view's suggestion, on a speaker whose face is not the marker
// set's typical one: 7% larger, every marker up to 3 mm off, the head turned.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "test_paths.h"
#include "vision/marker_suggestion.h"
#include "vision/virtual_rig.h"

namespace speechface::vision {
namespace {

const std::filesystem::path kSet = "markers/mpeg4_27.csv";

// The marker set with every neutral position scaled and moved at random.
MarkerSet other_face(double scale, double off_mm) {
  std::ifstream in(test::assets_dir() / kSet);
  const auto path = test::fresh_temp_dir("other-face") / "face.csv";
  std::ofstream out(path);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> off(-off_mm, off_mm);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("id,", 0) == 0) {
      out << line << "\n";
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    for (size_t i = f.size() - 3; i < f.size(); ++i)
      f[i] = std::to_string(std::stod(f[i]) * scale + off(rng));
    for (size_t i = 0; i < f.size(); ++i) out << (i ? "," : "") << f[i];
    out << "\n";
  }
  out.close();
  return MarkerSet::load(path);
}

RigState turned_head() {
  RigState s;
  s.head_motion = {Mat3::rotation({-0.09, 0.14, 0.03}), {12, -6, 25}};
  return s;
}

TEST(MarkerSuggestion, EachMarkerClickedInOneViewIsFoundInTheOther) {
  const MarkerSet typical = MarkerSet::load(test::assets_dir() / kSet);
  const VirtualRig rig(other_face(1.07, 3.0));
  const RigState s = turned_head();
  const capture::Image img[2] = {rig.render(0, s, 1), rig.render(1, s, 1)};
  const std::vector<Vec2> truth[2] = {rig.marker_pixels(0, s), rig.marker_pixels(1, s)};
  // The panel's order: each marker in the left view, then in the right, here
  // at the truth (the operator's click, snapped).
  std::vector<MarkerObservation> views[2] = {std::vector<MarkerObservation>(typical.size()),
                                             std::vector<MarkerObservation>(typical.size())};
  double worst = 0;
  for (size_t m = 0; m < typical.size(); ++m) {
    views[0][m] = {truth[0][m], 1.0, MarkerState::kTracking};
    const auto got = suggest_in_second_view(typical, rig.calibration(), views[0], views[1], 1,
                                            static_cast<int>(m), img[1]);
    if (m == 0) {
      EXPECT_FALSE(got) << "nothing placed in both views yet: no depth to go on";
    } else {
      ASSERT_TRUE(got) << "no suggestion for " << typical[m].fdp;
      // Where a click on the marker lands (snap_to_marker: within a pixel of
      // the centre, the lips' edges pulling it), to a twentieth of a pixel.
      const auto click = snap_to_marker(img[1], truth[1][m]);
      ASSERT_TRUE(click);
      EXPECT_LT(std::hypot(got->x - click->x, got->y - click->y), 0.05) << typical[m].fdp;
      const double e = std::hypot(got->x - truth[1][m].x, got->y - truth[1][m].y);
      EXPECT_LT(e, 1.0) << typical[m].fdp << " " << typical[m].prompt;
      worst = std::max(worst, e);
    }
    views[1][m] = {truth[1][m], 1.0, MarkerState::kTracking};
  }
  std::printf("suggested in the right view: worst %.3f px from the marker\n", worst);
  // The other way round: the left lip corner clicked first in the right view.
  const int corner = typical.index_of("8.3");
  views[0][static_cast<size_t>(corner)] = {};
  const auto left =
      suggest_in_second_view(typical, rig.calibration(), views[0], views[1], 0, corner, img[0]);
  ASSERT_TRUE(left);
  const auto click = snap_to_marker(img[0], truth[0][static_cast<size_t>(corner)]);
  ASSERT_TRUE(click);
  EXPECT_LT(std::hypot(left->x - click->x, left->y - click->y), 0.05);
  // No marker where it should be (a picture of nothing): nothing suggested.
  capture::Image blank = img[0];
  std::fill(blank.pixels.begin(), blank.pixels.end(), uint8_t{128});
  EXPECT_FALSE(
      suggest_in_second_view(typical, rig.calibration(), views[0], views[1], 0, corner, blank));
  // Nor for a marker not placed in the first view.
  views[1][static_cast<size_t>(corner)] = {};
  EXPECT_FALSE(
      suggest_in_second_view(typical, rig.calibration(), views[0], views[1], 0, corner, img[0]));
}

}  // namespace
}  // namespace speechface::vision
