// The operator panel as its users drive it: a real window on the X display
// (Xvfb under ctest), clicked and typed at with xdotool, observed through the
// state file the panel writes (--state) and through its screenshot.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <thread>

#include "child_process.h"
#include "test_paths.h"

namespace speechface {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

bool have_xdotool() {
  return test::run_command("xdotool version").exit_code == 0;
}

// The panel's window (1600x900) must fit on the screen for xdotool to reach it.
bool screen_fits_panel() {
  const auto r = test::run_command("xdotool getdisplaygeometry");
  int w = 0, h = 0;
  return std::sscanf(r.out.c_str(), "%d %d", &w, &h) == 2 && w >= 1600 && h >= 900;
}

#define REQUIRE_DISPLAY()                                                              \
  do {                                                                                 \
    if (!have_display())                                                               \
      GTEST_SKIP() << "no X display: run the tests with ./run.sh test (it uses Xvfb)"; \
  } while (0)

// For the tests that click: a display, xdotool, and a screen the window fits on.
#define REQUIRE_XDOTOOL_ON_PANEL()                                                          \
  do {                                                                                      \
    REQUIRE_DISPLAY();                                                                      \
    if (!have_xdotool()) GTEST_SKIP() << "xdotool is not installed (./run.sh installs it)"; \
    ASSERT_TRUE(screen_fits_panel())                                                        \
        << "the X screen is smaller than the panel's 1600x900 window: run the tests with "  \
           "./run.sh test (Xvfb at 1920x1080)";                                             \
  } while (0)

json read_state(const std::filesystem::path& f) {
  std::ifstream in(f);
  if (!in) return {};
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return {};
  }
}

// Polls the state file until `ok` holds; the last state read.
json wait_for_state(const std::filesystem::path& f, const std::function<bool(const json&)>& ok,
                    std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  json s;
  while (std::chrono::steady_clock::now() < until) {
    s = read_state(f);
    if (!s.is_null() && ok(s)) return s;
    std::this_thread::sleep_for(50ms);
  }
  return s;
}

// The panel's window, for xdotool's --window (coordinates inside it).
std::string panel_window() {
  for (int i = 0; i < 100; ++i) {
    const auto r = test::run_command("xdotool search --onlyvisible --name '^speechface$'");
    if (r.exit_code == 0 && !r.out.empty()) return r.out.substr(0, r.out.find('\n'));
    std::this_thread::sleep_for(100ms);
  }
  return "";
}

void xdotool(const std::string& args) {
  const auto r = test::run_command("xdotool " + args);
  ASSERT_EQ(r.exit_code, 0) << "xdotool " << args << ": " << r.out;
}

// Screen position of image pixel (x, y) in camera view `c`, zoomed or not.
std::pair<int, int> screen_of(const json& s, int c, double x, double y) {
  const json& v = s["views"][c];
  const double scale = v["scale"].get<double>();
  return {static_cast<int>(
              std::lround(v["x"].get<double>() + (x - v["image_x0"].get<double>()) * scale)),
          static_cast<int>(
              std::lround(v["y"].get<double>() + (y - v["image_y0"].get<double>()) * scale))};
}

// The image pixel at screen position (x, y) in camera view `c`.
std::pair<double, double> image_of(const json& s, int c, int x, int y) {
  const json& v = s["views"][c];
  const double scale = v["scale"].get<double>();
  return {v["image_x0"].get<double>() + (x - v["x"].get<double>()) / scale,
          v["image_y0"].get<double>() + (y - v["y"].get<double>()) / scale};
}

// Clicks the centre of the control the panel drew as `name` (its "controls"
// map), once it is there and has stayed in place for two state files (a list
// that has just opened is laid out again in its second frame).
void click_control(const std::filesystem::path& state, const std::string& win,
                   const std::string& name) {
  json last;
  int64_t last_frame = -1;
  const json s = wait_for_state(
      state,
      [&](const json& j) {
        if (!j["controls"].contains(name)) return false;
        const auto frame = j["frames"].get<int64_t>();
        if (frame == last_frame) return false;  // the same file again
        const bool settled = last == j["controls"][name];
        last = j["controls"][name];
        last_frame = frame;
        return settled;
      },
      10s);
  ASSERT_TRUE(s["controls"].contains(name)) << "the panel shows no control \"" << name << "\"";
  const json& r = s["controls"][name];
  const int x = static_cast<int>(r["x"].get<double>() + r["w"].get<double>() / 2);
  const int y = static_cast<int>(r["y"].get<double>() + r["h"].get<double>() / 2);
  xdotool("mousemove --window " + win + " " + std::to_string(x) + " " + std::to_string(y) +
          " sleep 0.2 click 1");
}

// `speechface panel` on the simulated rig, its session in dir/session, its
// state in dir/state.json and its output in dir/panel.log.
std::vector<std::string> panel_command(const std::filesystem::path& dir, bool sim_markers) {
  std::vector<std::string> argv{
      test::speechface_binary().string(), "panel",     "--state",
      (dir / "state.json").string(),      "--session", (dir / "session").string()};
  if (!sim_markers) argv.push_back("--no-sim-markers");
  return argv;
}

// Both views drawn, with their true markers.
bool views_with_truth(const json& j) {
  for (int c = 0; c < 2; ++c)
    if (j["views"][c]["w"].get<double>() <= 0 || j["truth"][c].size() != 27) return false;
  return true;
}

bool both_cameras_near(const json& j, double fps) {
  if (j["cameras"].size() != 2) return false;
  for (const json& c : j["cameras"])
    if (!c["running"].get<bool>() || std::abs(c["fps"].get<double>() - fps) > 2.0) return false;
  return true;
}

double distance_to_truth(const json& s, int c, int m) {
  const json& mk = s["markers"][c][m];
  const json& t = s["truth"][c][m];
  return std::hypot(mk["x"].get<double>() - t["x"].get<double>(),
                    mk["y"].get<double>() - t["y"].get<double>());
}

std::pair<int, int> png_size(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  if (!in || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
  auto be32 = [&](int at) {
    return (h[at] << 24) | (h[at + 1] << 16) | (h[at + 2] << 8) | h[at + 3];
  };
  return {be32(16), be32(20)};
}

// The face drawn in the rectangle the panel left for it: skin in its middle
// (cheeks and nose), the face view's own background in its corners.
void expect_face_in(const cv::Mat& shot, const json& f) {
  const int fx = f["x"].get<int>(), fy = f["y"].get<int>();
  const int fw = f["w"].get<int>(), fh = f["h"].get<int>();
  const auto pixel = [&](int x, int y) { return shot.at<cv::Vec3b>(y, x); };  // BGR
  int skin = 0, n = 0;
  const int across = std::min(fw, fh) * 15 / 100;  // the face scales with the shorter side
  for (int y = fy + fh * 45 / 100; y < fy + fh * 55 / 100; y += 4) {
    for (int x = fx + fw / 2 - across; x < fx + fw / 2 + across; x += 4, ++n) {
      const cv::Vec3b p = pixel(x, y);
      skin += p[2] > 120 && p[2] > p[1] && p[1] > p[0];  // red over green over blue
    }
  }
  EXPECT_GT(skin, n * 9 / 10) << skin << " of " << n << " pixels skin-coloured";
  for (const auto& [x, y] : {std::pair{fx + 3, fy + 3}, std::pair{fx + fw - 4, fy + fh - 4}}) {
    const cv::Vec3b p = pixel(x, y);  // 0.13, 0.14, 0.17 of full scale
    EXPECT_NEAR(p[2], 33, 2);
    EXPECT_NEAR(p[1], 36, 2);
    EXPECT_NEAR(p[0], 43, 2);
  }
}

TEST(Panel, DemoRunsLiveLipSyncOnTheSimulatedRig) {
  REQUIRE_DISPLAY();
  const auto dir = test::fresh_temp_dir("panel-demo");
  const auto r =
      test::run_command(test::speechface_binary().string() + " demo --frames 240 --screenshot " +
                        (dir / "panel.png").string() + " --state " + (dir / "state.json").string() +
                        " --session " + (dir / "session").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(png_size(dir / "panel.png"), (std::pair<int, int>{1600, 900}));
  const json s = read_state(dir / "state.json");
  ASSERT_FALSE(s.is_null());
  // The face is drawn in the rectangle the panel left for it: skin in its
  // middle, the face view's own background in its corners.
  const cv::Mat shot = cv::imread((dir / "panel.png").string(), cv::IMREAD_COLOR);  // BGR
  ASSERT_FALSE(shot.empty());
  const json& f = s["face"];
  ASSERT_GT(f["w"].get<int>(), 300);
  ASSERT_GT(f["h"].get<int>(), 300);
  expect_face_in(shot, f);
  EXPECT_EQ(s["frames"], 240);
  EXPECT_TRUE(s["simulated"].get<bool>());
  // The Devices tab lists what this machine has, the simulated rig included.
  std::set<std::string> found;
  for (const json& d : s["found_cameras"]) found.insert(d["spec"].get<std::string>());
  for (const json& d : s["found_microphones"]) found.insert(d["spec"].get<std::string>());
  EXPECT_TRUE(found.count("virtual:0") && found.count("virtual:1") && found.count("virtual"))
      << s["found_cameras"] << s["found_microphones"];
  // Both cameras stream at 60 fps (within 10 %, as the live session's tests
  // allow: the simulated cameras run free and skip the frames their thread could
  // not deliver in time, counted as dropped, which a loaded 2-core machine
  // does); every marker is placed and tracked.
  ASSERT_EQ(s["cameras"].size(), 2u);
  for (const json& c : s["cameras"]) {
    EXPECT_TRUE(c["running"].get<bool>()) << c;
    EXPECT_NEAR(c["fps"].get<double>(), 60.0, 6.0) << c;
  }
  EXPECT_TRUE(s["markers_ready"].get<bool>());
  for (int c = 0; c < 2; ++c) {
    ASSERT_EQ(s["markers"][c].size(), 27u);
    int tracking = 0;
    for (int m = 0; m < 27; ++m) {
      if (s["markers"][c][m]["state"] != 1) continue;
      ++tracking;
      EXPECT_LT(distance_to_truth(s, c, m), 1.5) << "camera " << c << " marker " << m;
    }
    EXPECT_GE(tracking, 25) << "camera " << c;
  }
  EXPECT_TRUE(s["measured_valid"].get<bool>());
  // Labels go where they lie on no other label and no other marker; at this
  // size most of the 27 find room (the inner lips' need a zoom or the mouse). A
  // lost marker's label is drawn, room or not.
  const auto overlap = [](const json& a, double bx, double by, double bw, double bh) {
    const double ax = a["x"].get<double>(), ay = a["y"].get<double>();
    return ax < bx + bw && bx < ax + a["w"].get<double>() && ay < by + bh &&
           by < ay + a["h"].get<double>();
  };
  for (int c = 0; c < 2; ++c) {
    const json& labels = s["views"][c]["labels"];
    EXPECT_GE(labels.size(), 12u) << "camera " << c;
    const auto lost = [&](const json& label) {
      return s["markers"][c][label["marker"].get<int>()]["state"] == 2;
    };
    for (size_t i = 0; i < labels.size(); ++i) {
      if (lost(labels[i])) continue;
      for (size_t j = i + 1; j < labels.size(); ++j) {
        if (lost(labels[j])) continue;
        EXPECT_FALSE(overlap(labels[i], labels[j]["x"].get<double>(), labels[j]["y"].get<double>(),
                             labels[j]["w"].get<double>(), labels[j]["h"].get<double>()))
            << "camera " << c << ": labels of markers " << labels[i]["marker"] << " and "
            << labels[j]["marker"] << " overlap";
      }
      for (int m = 0; m < 27; ++m) {
        if (m == labels[i]["marker"].get<int>() || s["markers"][c][m]["state"] == 0) continue;
        const auto [px, py] = screen_of(s, c, s["markers"][c][m]["x"].get<double>(),
                                        s["markers"][c][m]["y"].get<double>());
        EXPECT_FALSE(overlap(labels[i], px - 3, py - 3, 6, 6))
            << "camera " << c << ": the label of marker " << labels[i]["marker"]
            << " covers marker " << m;
      }
    }
  }
  // Live lip-sync on the demo model: predictions flow, and the face shows them
  // after the look-ahead of the paper's delay line (5 frames = 83 ms) and of
  // the centred mean filter (1 frame).
  EXPECT_TRUE(s["live"].get<bool>());
  EXPECT_FALSE(s["causal"].get<bool>());
  EXPECT_GT(s["predictions"].get<int>(), 100);
  const double lookahead = s["lookahead_ms"].get<double>();
  EXPECT_NEAR(lookahead, 1000.0 * (5.0 / 60 + 1.0 / 60), 1.0);
  EXPECT_GT(s["latency_ms"].get<double>(), lookahead);
  EXPECT_LT(s["latency_ms"].get<double>(), lookahead + 250);
}

// On a real GigE Vision camera (arv-fake-gv-camera, Mono8) with no microphone:
// the demo does not wait for a model (only the simulated rig builds one by
// itself), and the grey picture shows as grey, its one channel in all three.
TEST(Panel, DemoOnAGreyGigECameraShowsItsPictureWithoutWaitingForAModel) {
  REQUIRE_DISPLAY();
  auto camera = test::start_fake_gige_camera(23);
  if (!camera) GTEST_SKIP() << "arv-fake-gv-camera-0.8 or a loopback alias (root) unavailable";
  const auto dir = test::fresh_temp_dir("panel-gige");
  const auto start = std::chrono::steady_clock::now();
  const auto r =
      test::run_command(test::speechface_binary().string() +
                        " demo --camera aravis:127.0.0.23 --mic none --frames 120 --screenshot " +
                        (dir / "panel.png").string() + " --state " + (dir / "state.json").string() +
                        " --session " + (dir / "session").string());
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_LT(took_s, 40) << "the demo waited for a model (60 s) that real devices never build";
  const json s = read_state(dir / "state.json");
  ASSERT_FALSE(s.is_null());
  EXPECT_FALSE(s["simulated"].get<bool>());
  ASSERT_EQ(s["cameras"].size(), 1u);
  EXPECT_TRUE(s["cameras"][0]["running"].get<bool>()) << s["cameras"][0];
  const cv::Mat shot = cv::imread((dir / "panel.png").string(), cv::IMREAD_COLOR);  // BGR
  ASSERT_FALSE(shot.empty());
  const json& v = s["views"][0];
  const cv::Rect view(v["x"].get<int>() + 3, v["y"].get<int>() + 3, v["w"].get<int>() - 6,
                      v["h"].get<int>() - 6);
  ASSERT_GT(view.width, 200);
  ASSERT_GT(view.height, 150);
  int not_grey = 0, darkest = 255, brightest = 0;
  for (int y = view.y; y < view.y + view.height; ++y) {
    for (int x = view.x; x < view.x + view.width; ++x) {
      const cv::Vec3b p = shot.at<cv::Vec3b>(y, x);
      if (std::abs(p[0] - p[1]) > 1 || std::abs(p[1] - p[2]) > 1) ++not_grey;
      darkest = std::min<int>(darkest, p[1]);
      brightest = std::max<int>(brightest, p[1]);
    }
  }
  EXPECT_EQ(not_grey, 0) << "the grey picture is shown in colour";
  EXPECT_LT(darkest, 60) << "the camera's test pattern (a grey ramp) is not in the view";
  EXPECT_GT(brightest, 190) << "the camera's test pattern (a grey ramp) is not in the view";
}

TEST(Panel, OperatorClicksMarkersIntoPlace) {
  REQUIRE_XDOTOOL_ON_PANEL();
  const auto dir = test::fresh_temp_dir("panel-click");
  const auto state = dir / "state.json";
  test::ChildProcess panel(panel_command(dir, false), (dir / "panel.log").string());
  json s = wait_for_state(state, views_with_truth, 60s);
  ASSERT_FALSE(s.is_null()) << "the panel wrote no state; see " << (dir / "panel.log");
  ASSERT_EQ(s["next_marker"], 0);
  ASSERT_EQ(s["next_camera"], 0);
  const std::string win = panel_window();
  ASSERT_FALSE(win.empty()) << "no panel window";
  // The rigid markers (forehead, nose bridge, eye corners: 0..5) in the order
  // the panel asks for them, each clicked 2 px right and 1.5 px above its centre,
  // as a hand on a half-size view does.
  int clicks = 0;
  while (true) {
    const int m = s["next_marker"], c = s["next_camera"];
    if (m >= 6) break;
    const json& t = s["truth"][c][m];
    const auto [x, y] = screen_of(s, c, t["x"].get<double>() + 2.0, t["y"].get<double>() - 1.5);
    xdotool("mousemove --window " + win + " " + std::to_string(x) + " " + std::to_string(y) +
            " sleep 0.1 click 1");
    ++clicks;
    s = wait_for_state(
        state, [&](const json& j) { return j["next_marker"] != m || j["next_camera"] != c; }, 5s);
    ASSERT_TRUE(s["next_marker"] != m || s["next_camera"] != c)
        << "the click on marker " << m << " camera " << c << " did not place it";
  }
  EXPECT_EQ(clicks, 12);
  // Placed on the markers' centres (not where clicked) and tracked since.
  std::this_thread::sleep_for(300ms);
  s = read_state(state);
  for (int c = 0; c < 2; ++c) {
    for (int m = 0; m < 6; ++m) {
      EXPECT_EQ(s["markers"][c][m]["state"], 1) << "camera " << c << " marker " << m;
      EXPECT_LT(distance_to_truth(s, c, m), 1.0) << "camera " << c << " marker " << m;
    }
    for (int m = 7; m < 27; ++m) EXPECT_EQ(s["markers"][c][m]["state"], 0);
  }
  ASSERT_EQ(s["next_marker"], 6);
  ASSERT_EQ(s["next_camera"], 0);
  // N for the nose tip (9.3): refused, for v3 and v4 are measured from it; the
  // panel asks for it still.
  xdotool("key --window " + win + " n");
  s = wait_for_state(
      state,
      [](const json& j) {
        return j["message"].get<std::string>().find("needed in both views") != std::string::npos;
      },
      5s);
  EXPECT_NE(s["message"].get<std::string>().find("9.3 nose tip is needed in both views"),
            std::string::npos)
      << s["message"];
  EXPECT_EQ(s["markers"][0][6]["state"], 0);
  EXPECT_EQ(s["next_marker"], 6);
  EXPECT_EQ(s["next_camera"], 0);
  // Shift-click places exactly where clicked: the nose tip, 3 px to the right.
  {
    const json& t = s["truth"][0][6];
    const auto [x, y] = screen_of(s, 0, t["x"].get<double>() + 3.0, t["y"].get<double>());
    xdotool("mousemove --window " + win + " " + std::to_string(x) + " " + std::to_string(y) +
            " sleep 0.1 keydown shift sleep 0.1 click 1 sleep 0.1 keyup shift");
  }
  s = wait_for_state(
      state, [](const json& j) { return j["markers"][0][6]["state"] == 1; }, 5s);
  ASSERT_EQ(s["markers"][0][6]["state"], 1);
  EXPECT_GT(distance_to_truth(s, 0, 6), 1.5);
  // Dragging it onto the marker corrects it (and finds the centre again).
  {
    const json& mk = s["markers"][0][6];
    const json& t = s["truth"][0][6];
    const auto [x0, y0] = screen_of(s, 0, mk["x"].get<double>(), mk["y"].get<double>());
    const auto [x1, y1] = screen_of(s, 0, t["x"].get<double>(), t["y"].get<double>());
    xdotool("mousemove --window " + win + " " + std::to_string(x0) + " " + std::to_string(y0) +
            " sleep 0.1 mousedown 1 sleep 0.1 mousemove --window " + win + " " +
            std::to_string((x0 + x1) / 2 + 4) + " " + std::to_string(y0 + 4) +
            " sleep 0.1 mousemove --window " + win + " " + std::to_string(x1) + " " +
            std::to_string(y1) + " sleep 0.1 mouseup 1");
  }
  s = wait_for_state(
      state, [](const json& j) { return distance_to_truth(j, 0, 6) < 1.0; }, 5s);
  EXPECT_LT(distance_to_truth(s, 0, 6), 1.0);
  EXPECT_EQ(s["next_marker"], 6);  // the right view's nose tip is next
  EXPECT_EQ(s["next_camera"], 1);
  // H holds the pictures: the click goes on the held one, and H lets go.
  xdotool("key --window " + win + " h");
  s = wait_for_state(
      state, [](const json& j) { return j["pictures_held"] == true; }, 5s);
  ASSERT_EQ(s["pictures_held"], true) << "H did not hold the pictures";
  {
    const json& t = s["truth"][1][6];
    const auto [x, y] = screen_of(s, 1, t["x"].get<double>() + 2.0, t["y"].get<double>() - 1.5);
    xdotool("mousemove --window " + win + " " + std::to_string(x) + " " + std::to_string(y) +
            " sleep 0.1 click 1");
  }
  s = wait_for_state(
      state, [](const json& j) { return j["markers"][1][6]["state"] == 1; }, 5s);
  ASSERT_EQ(s["markers"][1][6]["state"], 1) << "the click on the held picture did not place it";
  EXPECT_LT(distance_to_truth(s, 1, 6), 1.0);
  EXPECT_EQ(s["pictures_held"], true);
  xdotool("key --window " + win + " h");
  s = wait_for_state(
      state, [](const json& j) { return j["pictures_held"] == false; }, 5s);
  EXPECT_EQ(s["pictures_held"], false) << "H did not let the pictures go";
  EXPECT_EQ(s["markers"][1][6]["state"], 1);
  EXPECT_LT(distance_to_truth(s, 1, 6), 1.0);
  // The left nostril (9.1), which the lips do not need: N says the left view
  // cannot see it, and the panel asks for it in the right view; the button says
  // the same there, and the right nostril is next.
  ASSERT_EQ(s["next_marker"], 7);
  ASSERT_EQ(s["next_camera"], 0);
  xdotool("key --window " + win + " n");
  s = wait_for_state(
      state, [](const json& j) { return j["markers"][0][7]["state"] == 3; }, 5s);
  ASSERT_EQ(s["markers"][0][7]["state"], 3) << "N did not mark 9.1 not visible in the left view";
  EXPECT_EQ(s["next_marker"], 7);
  EXPECT_EQ(s["next_camera"], 1);
  EXPECT_NE(s["message"].get<std::string>().find("9.1 left nostril: left out of the left view"),
            std::string::npos)
      << s["message"];
  click_control(state, win, "Not visible here");
  s = wait_for_state(
      state, [](const json& j) { return j["markers"][1][7]["state"] == 3; }, 5s);
  ASSERT_EQ(s["markers"][1][7]["state"], 3) << "the button did not mark 9.1 in the right view";
  EXPECT_EQ(s["next_marker"], 8);
  EXPECT_EQ(s["next_camera"], 0);
  // Ask again: both asked for anew, from the left view.
  click_control(state, win, "Ask again");
  s = wait_for_state(
      state,
      [](const json& j) {
        return j["markers"][0][7]["state"] == 0 && j["markers"][1][7]["state"] == 0;
      },
      5s);
  EXPECT_EQ(s["markers"][0][7]["state"], 0);
  EXPECT_EQ(s["markers"][1][7]["state"], 0);
  EXPECT_EQ(s["next_marker"], 7);
  EXPECT_EQ(s["next_camera"], 0);
  EXPECT_FALSE(s["controls"].contains("Ask again"));
  // 9.1 clicked in the left view, the right view circles it, on its curve, and
  // Enter places it there.
  {
    const json& t = s["truth"][0][7];
    const auto [x, y] = screen_of(s, 0, t["x"].get<double>(), t["y"].get<double>());
    xdotool("mousemove --window " + win + " " + std::to_string(x) + " " + std::to_string(y) +
            " sleep 0.1 click 1");
  }
  s = wait_for_state(
      state,
      [](const json& j) { return j["next_camera"] == 1 && !j["views"][1]["suggestion"].is_null(); },
      5s);
  ASSERT_FALSE(s["views"][1]["suggestion"].is_null()) << "nothing circled in the right view";
  EXPECT_GT(s["views"][1]["guide_points"].get<int>(), 10);
  EXPECT_LT(
      std::hypot(
          s["views"][1]["suggestion"]["x"].get<double>() - s["truth"][1][7]["x"].get<double>(),
          s["views"][1]["suggestion"]["y"].get<double>() - s["truth"][1][7]["y"].get<double>()),
      1.0);
  xdotool("key --window " + win + " Return");
  s = wait_for_state(
      state, [](const json& j) { return j["markers"][1][7]["state"] == 1; }, 5s);
  ASSERT_EQ(s["markers"][1][7]["state"], 1) << "Enter did not place 9.1 in the right view";
  EXPECT_LT(distance_to_truth(s, 1, 7), 1.0);
  EXPECT_EQ(s["next_marker"], 8);
  panel.kill(SIGTERM);
  EXPECT_EQ(panel.wait(), 0) << "the panel did not close cleanly; see " << (dir / "panel.log");
}

// Zooming a view for a closer look: the wheel zooms about the mouse (the pixel
// under it stays there), the right button drags the picture, a Shift-click on
// the zoomed picture places the marker on the image pixel under the mouse, and
// "Whole pictures" zooms out again. The other view follows the zoomed one.
TEST(Panel, ZoomedViewPlacesMarkersWhereClicked) {
  REQUIRE_XDOTOOL_ON_PANEL();
  const auto dir = test::fresh_temp_dir("panel-zoom");
  const auto state = dir / "state.json";
  test::ChildProcess panel(panel_command(dir, false), (dir / "panel.log").string());
  json s = wait_for_state(state, views_with_truth, 60s);
  ASSERT_EQ(s["truth"][0].size(), 27u) << "see " << (dir / "panel.log");
  ASSERT_EQ(s["next_marker"], 0);
  ASSERT_EQ(s["next_camera"], 0);
  const std::string win = panel_window();
  ASSERT_FALSE(win.empty()) << "no panel window";
  const double fit = s["views"][0]["scale"].get<double>();
  EXPECT_EQ(s["views"][0]["image_x0"], 0.0);
  // Four notches of the wheel over the first marker the panel asks for.
  const json t0 = s["truth"][0][0];
  const auto [mx, my] = screen_of(s, 0, t0["x"].get<double>(), t0["y"].get<double>());
  const auto [ix, iy] = image_of(s, 0, mx, my);
  xdotool("mousemove --window " + win + " " + std::to_string(mx) + " " + std::to_string(my) +
          " sleep 0.2 click 4 sleep 0.1 click 4 sleep 0.1 click 4 sleep 0.1 click 4");
  s = wait_for_state(
      state, [&](const json& j) { return j["views"][0]["scale"].get<double>() > 2 * fit; }, 5s);
  const double scale = s["views"][0]["scale"].get<double>();
  EXPECT_NEAR(scale, fit * std::pow(1.25, 4), 0.01 * fit);
  // The other view follows, to show the same part of its picture.
  EXPECT_EQ(s["views"][1]["scale"].get<double>(), scale);
  EXPECT_EQ(s["views"][1]["image_x0"].get<double>(), s["views"][0]["image_x0"].get<double>());
  EXPECT_EQ(s["views"][1]["image_y0"].get<double>(), s["views"][0]["image_y0"].get<double>());
  {
    const auto [jx, jy] = image_of(s, 0, mx, my);
    EXPECT_NEAR(jx, ix, 0.01);
    EXPECT_NEAR(jy, iy, 0.01);
  }
  // Shift-click 1.5 image pixels right of the marker's centre: placed on the
  // image pixel under the mouse. The head sways, so the marker's centre at the
  // moment the click is taken lies between where the state files before and
  // after it saw it; the marker keeps its offset from the centre once placed.
  {
    const json before = read_state(state);
    const json& t = before["truth"][0][0];
    const auto [x, y] = screen_of(before, 0, t["x"].get<double>() + 1.5, t["y"].get<double>());
    const auto [cx, cy] = image_of(before, 0, x, y);  // the pixel under that screen position
    xdotool("mousemove --window " + win + " " + std::to_string(x) + " " + std::to_string(y) +
            " sleep 0.1 keydown shift sleep 0.1 click 1 sleep 0.1 keyup shift");
    s = wait_for_state(
        state, [](const json& j) { return j["markers"][0][0]["state"] == 1; }, 5s);
    ASSERT_EQ(s["markers"][0][0]["state"], 1) << "the click did not place the marker";
    const json& mk = s["markers"][0][0];
    const json& after = s["truth"][0][0];
    // Where the centre was when the click was taken, if it was placed at (cx, cy).
    const double px = cx - (mk["x"].get<double>() - after["x"].get<double>());
    const double py = cy - (mk["y"].get<double>() - after["y"].get<double>());
    const double ax = t["x"].get<double>(), ay = t["y"].get<double>();
    const double dx = after["x"].get<double>() - ax, dy = after["y"].get<double>() - ay;
    const double along =
        std::clamp(((px - ax) * dx + (py - ay) * dy) / std::max(1e-9, dx * dx + dy * dy), 0.0, 1.0);
    EXPECT_LT(std::hypot(px - (ax + along * dx), py - (ay + along * dy)), 0.3)
        << "clicked image pixel " << cx << ", " << cy << "; marker " << mk << "; centre before "
        << t << ", after " << after;
  }
  // The right button drags the picture: 60 screen pixels left, 30 up.
  {
    const double x0 = s["views"][0]["image_x0"].get<double>();
    const double y0 = s["views"][0]["image_y0"].get<double>();
    xdotool("mousemove --window " + win + " " + std::to_string(mx) + " " + std::to_string(my) +
            " sleep 0.1 mousedown 3 sleep 0.1 mousemove --window " + win + " " +
            std::to_string(mx - 30) + " " + std::to_string(my - 15) +
            " sleep 0.1 mousemove --window " + win + " " + std::to_string(mx - 60) + " " +
            std::to_string(my - 30) + " sleep 0.1 mouseup 3");
    // (Until the panel has taken both moves.)
    s = wait_for_state(
        state,
        [&](const json& j) {
          return std::abs(j["views"][0]["image_x0"].get<double>() - (x0 + 60 / scale)) < 0.5;
        },
        5s);
    EXPECT_NEAR(s["views"][0]["image_x0"].get<double>(), x0 + 60 / scale, 0.5);
    EXPECT_NEAR(s["views"][0]["image_y0"].get<double>(), y0 + 30 / scale, 0.5);
  }
  click_control(state, win, "Whole pictures");
  s = wait_for_state(
      state,
      [&](const json& j) {
        return j["views"][0]["scale"].get<double>() == fit &&
               !j["controls"].contains("Whole pictures");
      },
      5s);
  EXPECT_EQ(s["views"][0]["scale"].get<double>(), fit);
  EXPECT_EQ(s["views"][0]["image_x0"], 0.0);
  EXPECT_EQ(s["views"][0]["image_y0"], 0.0);
  EXPECT_EQ(s["views"][1]["scale"].get<double>(), fit);
  EXPECT_FALSE(s["controls"].contains("Whole pictures"));
  panel.kill(SIGTERM);
  EXPECT_EQ(panel.wait(), 0) << "the panel did not close cleanly; see " << (dir / "panel.log");
}

// The Devices tab as the operator uses it: pick 30 fps from the frame-rate
// list, press "Use these devices", then stop and start the devices.
TEST(Panel, DevicesTabSwitchesTheFrameRateAndStopsAndStartsTheDevices) {
  REQUIRE_XDOTOOL_ON_PANEL();
  const auto dir = test::fresh_temp_dir("panel-devices");
  const auto state = dir / "state.json";
  test::ChildProcess panel(panel_command(dir, true), (dir / "panel.log").string());
  json s = wait_for_state(
      state, [](const json& j) { return both_cameras_near(j, 60); }, 60s);
  ASSERT_TRUE(both_cameras_near(s, 60)) << s["cameras"].dump() << "; see " << (dir / "panel.log");
  ASSERT_EQ(s["devices"]["frame_rate"], 60.0);
  const std::string win = panel_window();
  ASSERT_FALSE(win.empty()) << "no panel window";
  click_control(state, win, "tab:Devices");
  click_control(state, win, "frame rate");
  click_control(state, win, "frame rate/30 fps");
  // Choosing a rate changes nothing until the operator says so.
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(read_state(state)["devices"]["frame_rate"], 60.0);
  click_control(state, win, "Use these devices");
  s = wait_for_state(
      state,
      [](const json& j) {
        return j["devices"]["frame_rate"] == 30.0 && !j["devices"]["changing"].get<bool>() &&
               both_cameras_near(j, 30);
      },
      60s);
  EXPECT_EQ(s["devices"]["frame_rate"], 30.0) << s["message"];
  EXPECT_TRUE(both_cameras_near(s, 30)) << s["cameras"].dump();
  EXPECT_TRUE(s["devices"]["running"].get<bool>());

  click_control(state, win, "Stop devices");
  s = wait_for_state(
      state,
      [](const json& j) {
        return !j["devices"]["running"].get<bool>() && !j["devices"]["changing"].get<bool>();
      },
      30s);
  EXPECT_FALSE(s["devices"]["running"].get<bool>()) << s["message"];
  click_control(state, win, "Start devices");
  s = wait_for_state(
      state,
      [](const json& j) { return j["devices"]["running"].get<bool>() && both_cameras_near(j, 30); },
      60s);
  EXPECT_TRUE(s["devices"]["running"].get<bool>()) << s["message"];
  EXPECT_TRUE(both_cameras_near(s, 30)) << s["cameras"].dump();  // the rate chosen stays
  panel.kill(SIGTERM);
  EXPECT_EQ(panel.wait(), 0) << "the panel did not close cleanly; see " << (dir / "panel.log");
}

// The presenter's view: the face alone, filling the window, from the Face
// window's Present button or F; Esc or F brings the panel back; F11 fills the
// screen. Headless, `demo --present` shows it.
TEST(Panel, PresentShowsTheFaceAloneAndEscBringsThePanelBack) {
  REQUIRE_XDOTOOL_ON_PANEL();
  const auto dir = test::fresh_temp_dir("panel-present");
  const auto state = dir / "state.json";
  test::ChildProcess panel(panel_command(dir, true), (dir / "panel.log").string());
  json s = wait_for_state(
      state, [](const json& j) { return j["controls"].contains("Present"); }, 60s);
  ASSERT_TRUE(s["controls"].contains("Present")) << "see " << (dir / "panel.log");
  EXPECT_FALSE(s["presenting"].get<bool>());
  const double panel_face_w = s["face"]["w"].get<double>();
  EXPECT_LT(panel_face_w, 600);
  const std::string win = panel_window();
  ASSERT_FALSE(win.empty()) << "no panel window";
  const auto presenting = [&](bool on) {
    return wait_for_state(
        state,
        [&](const json& j) {
          return j["presenting"].get<bool>() == on &&
                 (on ? j["face"]["w"].get<double>() > 1500 : j["controls"].contains("tab:Devices"));
        },
        10s);
  };
  click_control(state, win, "Present");
  s = presenting(true);
  ASSERT_TRUE(s["presenting"].get<bool>());
  EXPECT_GT(s["face"]["w"].get<double>(), 1500);  // of the window's 1600 x 900
  EXPECT_GT(s["face"]["h"].get<double>(), 800);
  EXPECT_FALSE(s["controls"].contains("tab:Devices"));  // nothing of the panel
  xdotool("key --window " + win + " Escape");
  s = presenting(false);
  EXPECT_FALSE(s["presenting"].get<bool>());
  EXPECT_EQ(s["face"]["w"].get<double>(), panel_face_w);
  xdotool("key --window " + win + " f");
  EXPECT_TRUE(presenting(true)["presenting"].get<bool>());
  xdotool("key --window " + win + " f");
  EXPECT_FALSE(presenting(false)["presenting"].get<bool>());
  // F11 fills the screen, and gives the window back as it was.
  int screen_w = 0, screen_h = 0;
  ASSERT_EQ(std::sscanf(test::run_command("xdotool getdisplaygeometry").out.c_str(), "%d %d",
                        &screen_w, &screen_h),
            2);
  const auto window_is = [&](int w, int h, bool full) {
    return wait_for_state(
        state,
        [&](const json& j) {
          return j["window"]["w"] == w && j["window"]["h"] == h && j["fullscreen"] == full;
        },
        10s);
  };
  xdotool("key --window " + win + " F11");
  s = window_is(screen_w, screen_h, true);
  EXPECT_TRUE(s["fullscreen"].get<bool>());
  EXPECT_EQ(s["window"]["w"], screen_w);
  EXPECT_EQ(s["window"]["h"], screen_h);
  xdotool("key --window " + win + " F11");
  s = window_is(1600, 900, false);
  EXPECT_FALSE(s["fullscreen"].get<bool>());
  EXPECT_EQ(s["window"]["w"], 1600);
  EXPECT_EQ(s["window"]["h"], 900);
  panel.kill(SIGTERM);
  EXPECT_EQ(panel.wait(), 0) << "the panel did not close cleanly; see " << (dir / "panel.log");

  const auto r = test::run_command(
      test::speechface_binary().string() + " demo --present --frames 120 --screenshot " +
      (dir / "present.png").string() + " --state " + (dir / "present.json").string() +
      " --session " + (dir / "session").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const json p = read_state(dir / "present.json");
  EXPECT_TRUE(p["presenting"].get<bool>());
  const cv::Mat shot = cv::imread((dir / "present.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(shot.empty());
  ASSERT_GT(p["face"]["w"].get<int>(), 1500);
  expect_face_in(shot, p["face"]);
  // The presenter sees whether the microphone hears: its level, or that there is none.
  EXPECT_TRUE(p["controls"].contains("mic level")) << p["controls"];
  const auto deaf = test::run_command(
      test::speechface_binary().string() + " demo --present --mic none --frames 30 --state " +
      (dir / "deaf.json").string() + " --session " + (dir / "session").string());
  ASSERT_EQ(deaf.exit_code, 0) << deaf.out;
  const json d = read_state(dir / "deaf.json");
  EXPECT_TRUE(d["controls"].contains("no microphone")) << d["controls"];
  EXPECT_FALSE(d["controls"].contains("mic level")) << d["controls"];
}

TEST(Panel, RKeyRecordsATakeThatTheModelTabCanLeaveOutAndStopStopsAnEvaluation) {
  REQUIRE_XDOTOOL_ON_PANEL();
  const auto dir = test::fresh_temp_dir("panel-record");
  const auto state = dir / "state.json";
  test::ChildProcess panel(panel_command(dir, true), (dir / "panel.log").string());
  json s = wait_for_state(
      state, [](const json& j) { return j["markers_ready"].get<bool>(); }, 60s);
  ASSERT_TRUE(s["markers_ready"].get<bool>()) << "see " << (dir / "panel.log");
  ASSERT_TRUE(s["takes"].empty());
  // The window has the keyboard once the mouse is over it.
  const std::string win = panel_window();
  ASSERT_FALSE(win.empty()) << "no panel window";
  xdotool("mousemove --window " + win +
          " 800 450 sleep 0.2 key r");  // even while the demo model is built
  s = wait_for_state(
      state, [](const json& j) { return j["job"] == "recording a take"; }, 60s);
  EXPECT_EQ(s["job"], "recording a take");
  // The simulated speaker says the script in turn: the take starts with the
  // first sentence (within a cycle of the script) and ends after it.
  s = wait_for_state(
      state, [](const json& j) { return j["takes"].size() == 1 && j["job"] == ""; }, 90s);
  ASSERT_EQ(s["takes"].size(), 1u) << "see " << (dir / "panel.log");
  const json& t = s["takes"][0];
  EXPECT_EQ(t["status"], "complete");
  EXPECT_GT(t["frames"][0].get<int>(), 60);
  const auto take_dir = dir / "session" / "takes" / t["id"].get<std::string>();
  for (const char* f : {"take.json", "cam0.mkv", "cam1.mkv", "audio.wav", "slots.csv", "gaps.csv"})
    EXPECT_TRUE(std::filesystem::exists(take_dir / f)) << f;
  const auto r = test::run_command(test::speechface_binary().string() + " inspect " +
                                   take_dir.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const json in = json::parse(r.out);
  EXPECT_EQ(in["status"], "complete");
  // Both cameras account for the same frame periods: a frame the loaded
  // machine let a virtual camera skip (a free-running camera's underrun) is
  // listed as missing. (Periods both skipped have no slot: slots <= periods.)
  int periods[2];
  for (int c = 0; c < 2; ++c) {
    const json& cam = in["cameras"][c];
    EXPECT_EQ(cam["frames"], t["frames"][c]);
    periods[c] = cam["frames"].get<int>() + cam["missing"].get<int>();
    EXPECT_GE(periods[c], in["slots"].get<int>()) << r.out;
    EXPECT_GT(cam["frames"].get<int>(), in["slots"].get<int>() * 9 / 10) << r.out;
  }
  EXPECT_LE(std::abs(periods[0] - periods[1]), 1) << r.out;
  // The simulated devices share one clock: no drift, skipped frames or not.
  EXPECT_LT(std::abs(in["audio"]["drift_ppm"].get<double>()), 50.0) << r.out;
  // The Model tab leaves the take out when its box is unticked, and keeps that in the session.
  const std::string id = t["id"].get<std::string>();
  EXPECT_TRUE(t["chosen"].get<bool>());
  click_control(state, win, "tab:Model");
  click_control(state, win, "take:" + id);
  s = wait_for_state(
      state, [](const json& j) { return !j["takes"][0]["chosen"].get<bool>(); }, 10s);
  EXPECT_FALSE(s["takes"][0]["chosen"].get<bool>());
  const std::string listed = test::read_text(dir / "session" / "left_out_takes.txt");
  EXPECT_NE(listed.find("\n" + id + "\n"), std::string::npos) << listed;
  // Evaluate (the demo corpus: the session has no takes tracked), and Stop stops it.
  click_control(state, win, "Evaluate");
  s = wait_for_state(
      state, [](const json& j) { return j["model_job"] == "evaluating"; }, 60s);
  ASSERT_EQ(s["model_job"], "evaluating") << s["model_log"];
  click_control(state, win, "stop model job");
  s = wait_for_state(
      state, [](const json& j) { return j["model_job"] == ""; }, 30s);
  EXPECT_EQ(s["model_job"], "");
  EXPECT_EQ(s["model_log"].get<std::string>().rfind("evaluating: stopped ", 0), 0u)
      << s["model_log"];
  panel.kill(SIGTERM);
  EXPECT_EQ(panel.wait(), 0);
}

}  // namespace
}  // namespace speechface
