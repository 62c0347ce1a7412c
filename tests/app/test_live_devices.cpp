// The Devices tab through the live session: exposure and gain reach the
// cameras; the operator switches devices and frame rate, stops and starts
// them; a device that cannot be opened leaves the ones before running.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#include "background_thread.h"
#include "child_process.h"
#include "live_session_waits.h"
#include "vision/virtual_camera.h"

namespace speechface {
namespace {

using namespace std::chrono_literals;

using test::quiet_simulated_rig;
using test::wait_for;

bool settled(const ui::PanelSnapshot& s) {
  return !s.devices_changing;
}

// Both cameras deliver pictures at about `fps` (the counters' one-second estimate).
bool streaming_at(const ui::PanelSnapshot& s, double fps) {
  if (s.devices_changing || !s.devices_running || s.cameras.size() != 2) return false;
  for (const auto& c : s.cameras)
    if (!c.running || std::abs(c.fps - fps) > 0.1 * fps) return false;
  return s.views[0].pixels && s.views[1].pixels;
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
  // The sliders' ranges: exposure up to one frame period, gain in dB.
  EXPECT_EQ(snap.cameras[1].exposure_min_us, vision::VirtualCamera::kMinExposureUs);
  EXPECT_NEAR(snap.cameras[1].exposure_max_us, 1e6 / 60, 1e-6);
  EXPECT_EQ(snap.cameras[1].gain_max, vision::VirtualCamera::kMaxGainDb);
  EXPECT_EQ(snap.cameras[1].gain_unit, "dB");
  session.handle(ui::SetExposureGain{1, 4000, 6});
  session.handle(ui::SetExposureGain{0, 25000, -1});
  session.snapshot(snap);
  EXPECT_EQ(snap.cameras[1].exposure_us, 4000);
  EXPECT_EQ(snap.cameras[1].gain, 6);
  EXPECT_EQ(snap.cameras[1].control_message, "");
  EXPECT_NE(snap.cameras[0].control_message.find("one frame period"), std::string::npos)
      << snap.cameras[0].control_message;
  EXPECT_EQ(snap.cameras[0].exposure_us, vision::VirtualCamera::kNominalExposureUs);
}

// The names of this process's threads, as top -H shows them.
std::set<std::string> thread_names() {
  std::set<std::string> names;
  for (const auto& t : std::filesystem::directory_iterator("/proc/self/task")) {
    std::string name;
    std::getline(std::ifstream(t.path() / "comm"), name);
    names.insert(name);
  }
  return names;
}

// Each thread the session owns says what it is.
TEST(LiveDevices, TheSessionsThreadsAreNamed) {
  app::LiveSession session(quiet_simulated_rig("live-threads"));
  const ui::PanelSnapshot snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return streaming_at(s, 60); }, 30s);
  ASSERT_TRUE(streaming_at(snap, 60));
  const auto names = thread_names();
  for (const char* n : {"sf-camera-0", "sf-camera-1", "sf-microphone", "sf-av-sync", "sf-vision",
                        "sf-lip-sync", "sf-playback", "sf-model", "sf-jobs", "sf-devices"})
    EXPECT_TRUE(names.count(n)) << n;
}

// The nice value of each of this process's threads, by name (one name may
// belong to several threads: OpenCV's workers are named after the thread that
// started them).
std::map<std::string, std::set<int>> thread_nice_values() {
  std::map<std::string, std::set<int>> nice;
  for (const auto& t : std::filesystem::directory_iterator("/proc/self/task")) {
    std::string name, stat;
    std::getline(std::ifstream(t.path() / "comm"), name);
    std::getline(std::ifstream(t.path() / "stat"), stat);
    // The fields after "pid (comm) ", from the state (proc(5): field 3) on;
    // nice is field 19.
    std::istringstream after_name(stat.substr(stat.rfind(')') + 2));
    const std::vector<std::string> fields{std::istream_iterator<std::string>(after_name), {}};
    nice[name].insert(std::stoi(fields.at(19 - 3)));
  }
  return nice;
}

int this_threads_nice() {
  return getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
}

// On a loaded machine the panel's frame and the audio come first: the live
// tracker, the simulated rig's cameras, which draw each frame, and the model's
// jobs (training...) run five nice steps below the rest. The threads that
// start capture and recording threads (the session's and the devices' job
// queues) are not lowered, or what they start would be too.
TEST(LiveDevices, TheTrackerTheSimulatedCamerasAndTrainingYieldToThePanelAndTheAudio) {
  const int base = this_threads_nice();
  app::LiveSession session(quiet_simulated_rig("live-priorities"));
  const ui::PanelSnapshot snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return streaming_at(s, 60); }, 30s);
  ASSERT_TRUE(streaming_at(snap, 60));
  const auto nice = thread_nice_values();
  const int lowered = std::min(base + app::kBackgroundNice, 19);
  for (const char* n : {"sf-vision", "sf-camera-0", "sf-camera-1", "sf-model"})
    EXPECT_EQ(nice.at(n), std::set<int>{lowered}) << n;
  for (const char* n :
       {"sf-microphone", "sf-av-sync", "sf-lip-sync", "sf-playback", "sf-jobs", "sf-devices"})
    EXPECT_EQ(nice.at(n), std::set<int>{base}) << n;
  EXPECT_EQ(this_threads_nice(), base) << "the thread that made the session was lowered";
}

// A thread already low goes no lower than the kernel's lowest priority.
TEST(LiveDevices, ABackgroundThreadStopsAtTheLowestPriority) {
  int before = 0, after = 0;
  std::thread([&] {
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 17);
    before = this_threads_nice();
    app::run_this_thread_in_background();
    after = this_threads_nice();
  }).join();
  if (before != 17) GTEST_SKIP() << "this machine refused nice 17 to a thread";
  EXPECT_EQ(after, 19);
}

// Starting the devices loses no frame: nothing is due before the capture
// threads read. The Devices tab showed 71 dropped per camera at every start of
// the demo, while the AV ring's slots were being filled; this test lost 65 so.
// Either fix alone passes it here: the ring that is reserved, not filled, or the
// simulated rig's clock that starts at the first frame asked for (the panel,
// busier at its start, needed that too: it lost 16 with the ring's fix alone).
TEST(LiveDevices, StartingTheSimulatedRigLosesNoFrame) {
  app::LiveSession session(quiet_simulated_rig("live-start"));
  ui::PanelSnapshot snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return streaming_at(s, 60); }, 30s);
  ASSERT_TRUE(streaming_at(snap, 60));
  std::this_thread::sleep_for(1s);
  session.snapshot(snap);
  ASSERT_EQ(snap.cameras.size(), 2u);
  for (const auto& c : snap.cameras) {
    EXPECT_GT(c.frames, 60u) << c.id;
    EXPECT_EQ(c.dropped, 0u) << c.id << " lost frames";
  }
  EXPECT_EQ(snap.microphone.dropped, 0u) << "the microphone lost samples";
}

TEST(LiveDevices, SwitchingFrameRateStoppingAndStartingKeepTheSessionRunning) {
  app::LiveOptions o = quiet_simulated_rig("live-switch");
  o.place_markers_from_simulation = true;  // placed again on the new pictures after a switch
  app::LiveSession session(o);
  ui::PanelSnapshot snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return streaming_at(s, 60); }, 60s);
  ASSERT_TRUE(streaming_at(snap, 60)) << snap.message;
  EXPECT_EQ(snap.camera_specs, (std::vector<std::string>{"virtual:0", "virtual:1"}));
  EXPECT_EQ(snap.microphone_spec, "virtual");

  // The same rig at 30 fps: the cameras run at the new rate, the markers are placed again.
  session.handle(ui::UseDevices{{"virtual:0", "virtual:1"}, "virtual", 30});
  snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) {
        return streaming_at(s, 30) && s.frame_rate == 30 && s.markers_ready;
      },
      60s);
  ASSERT_TRUE(streaming_at(snap, 30)) << snap.message;
  EXPECT_EQ(snap.frame_rate, 30);
  EXPECT_TRUE(snap.markers_ready);
  EXPECT_NEAR(snap.cameras[0].exposure_max_us, 1e6 / 30, 1e-6) << "one frame period at 30 fps";
  EXPECT_EQ(snap.message.find("now on virtual:0 + virtual:1 + virtual at 30 fps"), 0u)
      << snap.message;

  // Wrong choices are refused before anything stops.
  session.handle(ui::UseDevices{{"virtual:0", "virtual:1"}, "virtual", 0});
  session.snapshot(snap);
  EXPECT_EQ(snap.message, "the frame rate must be 1 to 240 fps");
  EXPECT_FALSE(snap.devices_changing);
  session.handle(ui::UseDevices{{"", ""}, "virtual", 60});
  session.snapshot(snap);
  EXPECT_EQ(snap.message, "choose at least one camera");

  // A microphone that cannot be opened: the message says which and why, and
  // the devices before run again.
  session.handle(ui::UseDevices{{"virtual:0", "virtual:1"}, "alsa:no_such_pcm", 60});
  snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) {
        return s.message.rfind("could not switch", 0) == 0 && streaming_at(s, 30);
      },
      60s);
  EXPECT_NE(snap.message.find("cannot open the capture device"), std::string::npos) << snap.message;
  EXPECT_NE(snap.message.find("still on virtual:0 + virtual:1 + virtual at 30 fps"),
            std::string::npos)
      << snap.message;
  EXPECT_TRUE(streaming_at(snap, 30)) << snap.message;
  EXPECT_EQ(snap.microphone_spec, "virtual");

  // Stopped: nothing runs, and what needs the devices says so.
  session.handle(ui::SetDevicesRunning{false});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return settled(s) && !s.devices_running; }, 30s);
  ASSERT_FALSE(snap.devices_running);
  EXPECT_TRUE(snap.cameras.empty());
  EXPECT_EQ(snap.views[0].pixels, nullptr);
  session.handle(ui::StartRecording{});
  session.snapshot(snap);
  EXPECT_EQ(snap.message, "the devices are stopped: Start them first");
  EXPECT_FALSE(snap.recording);
  session.handle(ui::SetExposureGain{0, 4000, -1});
  session.snapshot(snap);
  EXPECT_EQ(snap.cameras.size(), 0u);

  // Started again, as they were.
  session.handle(ui::SetDevicesRunning{true});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return streaming_at(s, 30); }, 60s);
  EXPECT_TRUE(streaming_at(snap, 30)) << snap.message;
  EXPECT_EQ(snap.message.find("started virtual:0 + virtual:1 + virtual at 30 fps"), 0u)
      << snap.message;
}

// From the simulated rig to two real GigE Vision cameras (arv-fake-gv-camera
// on loopback) at 30 fps, without a microphone, while the session runs; then
// one of them dies, and the panel says so while the other goes on. A take
// recorded on them before placing markers or calibrating says what it needs.
TEST(LiveDevices, SwitchesFromTheSimulatedRigToTwoGigECameras) {
  auto cam_a = test::start_fake_gige_camera(21);
  auto cam_b = test::start_fake_gige_camera(22);
  if (!cam_a || !cam_b)
    GTEST_SKIP() << "arv-fake-gv-camera-0.8 or loopback aliases (root) unavailable";
  app::LiveSession session(quiet_simulated_rig("live-gige"));
  ui::PanelSnapshot snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return streaming_at(s, 60); }, 60s);
  ASSERT_TRUE(snap.simulated);
  session.handle(ui::UseDevices{{"aravis:127.0.0.21", "aravis:127.0.0.22"}, "none", 30});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return streaming_at(s, 30); }, 60s);
  ASSERT_TRUE(streaming_at(snap, 30)) << snap.message;
  EXPECT_FALSE(snap.simulated);
  EXPECT_EQ(snap.cameras[0].id, "aravis:127.0.0.21");
  EXPECT_EQ(snap.cameras[1].id, "aravis:127.0.0.22");
  EXPECT_EQ(snap.microphone_spec, "none");
  EXPECT_NE(snap.calibration_summary.find("not calibrated"), std::string::npos)
      << snap.calibration_summary;
  EXPECT_FALSE(snap.markers_ready) << "new cameras: the operator places the markers";
  // GigE cameras wait on the network, and a late read loses frames: their
  // threads keep the application's priority (only the simulated rig's yield).
  const auto nice = thread_nice_values();
  for (const char* n : {"sf-camera-0", "sf-camera-1"})
    EXPECT_TRUE(nice.at(n).count(this_threads_nice())) << n << " was lowered";
  // A take recorded before any marker was placed says it cannot be tracked,
  // and Track takes names it instead of failing on it.
  session.handle(ui::StartRecording{});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.recording; }, 30s);
  ASSERT_TRUE(snap.recording) << snap.message;
  std::this_thread::sleep_for(1s);
  session.handle(ui::StopRecording{});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.takes.size() == 1 && s.job.empty(); },
      30s);
  ASSERT_EQ(snap.takes.size(), 1u) << snap.message;
  EXPECT_NE(snap.message.find("no markers were placed as it began, so it cannot be tracked"),
            std::string::npos)
      << snap.message;
  // Nor were the cameras calibrated: the take keeps no placeholder as its calibration.
  EXPECT_NE(snap.message.find("recorded before calibrating: Track takes uses the session's"),
            std::string::npos)
      << snap.message;
  EXPECT_FALSE(
      std::filesystem::exists(std::filesystem::path(snap.takes[0].dir) / "calibration.yml"));
  if (snap.takes[0].status == "complete") {
    session.handle(ui::TrackTakes{});
    snap = wait_for(
        session,
        [](const ui::PanelSnapshot& s) {
          return s.model_job.empty() && s.job_log.find(" takes") != std::string::npos;
        },
        60s);
    EXPECT_EQ(snap.job_log.rfind("tracked 0 takes", 0), 0u) << snap.job_log;
    EXPECT_NE(snap.job_log.find("; not " + snap.takes[0].id + ": no markers were placed"),
              std::string::npos)
        << snap.job_log;
  } else {
    ADD_FAILURE() << "the take is " << snap.takes[0].status << ": " << snap.message;
  }

  cam_b->kill(SIGKILL);
  snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) { return s.cameras.size() == 2 && !s.cameras[1].running; },
      30s);
  ASSERT_FALSE(snap.cameras[1].running) << "the dead camera still shows as running";
  EXPECT_NE(snap.cameras[1].error.find("stopped or was disconnected"), std::string::npos)
      << snap.cameras[1].error;
  const uint64_t frames = snap.cameras[0].frames;
  snap = wait_for(
      session, [&](const ui::PanelSnapshot& s) { return s.cameras[0].frames >= frames + 60; }, 30s);
  EXPECT_TRUE(snap.cameras[0].running);
  EXPECT_GE(snap.cameras[0].frames, frames + 60) << "the live camera stopped with the dead one";
  EXPECT_FALSE(snap.views[0].pixels == nullptr);
  // A click on the dead camera's view waits for a picture that never comes, and
  // the operator is told so instead of the click vanishing.
  session.handle(ui::PlaceMarker{1, 0, 100, 100, true});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.message.rfind("camera 1", 0) == 0; }, 10s);
  EXPECT_EQ(
      snap.message.find("camera 1 sent no picture for half a second: the click was not placed"), 0u)
      << snap.message;
  EXPECT_EQ(snap.markers_ready, false);
}

}  // namespace
}  // namespace speechface
