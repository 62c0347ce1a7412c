// The Recording tab through the live session: the operator's own script,
// recorded take by take in its random order, and a session that goes on
// where it stopped when the panel is opened again.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "assets.h"
#include "live_session_waits.h"
#include "vision/marker_init.h"
#include "vision/marker_set.h"

namespace speechface {
namespace {

using namespace std::chrono_literals;

using test::quiet_simulated_rig;
using test::wait_for;

std::filesystem::path write_script(const std::filesystem::path& dir, const std::string& text) {
  const auto f = dir / "script.txt";
  std::ofstream(f) << text;
  return f;
}

std::string thrown_by(const app::LiveOptions& o) {
  try {
    app::LiveSession session(o);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(LiveRecording, TheOperatorsScriptIsRecordedInTurnAndASessionGoesOnWhereItStopped) {
  app::LiveOptions o = quiet_simulated_rig("live-script");
  o.script = write_script(o.session_dir, "# two short ones\nYes, please.\n\nNo, thank you.\n");
  o.repetitions = 2;
  const std::vector<std::string> sentences{"Yes, please.", "No, thank you."};
  ui::PanelSnapshot snap;
  std::pair<int, int> first, second;
  {
    app::LiveSession session(o);
    session.snapshot(snap);
    EXPECT_EQ(snap.script, sentences);
    // Each sentence twice, the first repetition of both before the second.
    ASSERT_EQ(snap.schedule.size(), 4u);
    std::map<std::pair<int, int>, int> seen;
    for (const auto& e : snap.schedule) ++seen[e];
    EXPECT_EQ(seen, (std::map<std::pair<int, int>, int>{
                        {{0, 1}, 1}, {{1, 1}, 1}, {{0, 2}, 1}, {{1, 2}, 1}}));
    EXPECT_EQ(snap.schedule[0].second, 1);
    EXPECT_EQ(snap.schedule[1].second, 1);
    EXPECT_EQ(snap.schedule_position, 0);
    EXPECT_EQ(snap.schedule_recorded, 0);
    EXPECT_FALSE(snap.prompt_recorded);
    first = snap.schedule[0];
    second = snap.schedule[1];
    EXPECT_EQ(snap.prompt, sentences[static_cast<size_t>(first.first)]);

    // The simulated speaker says the operator's sentences: the take is the prompt.
    session.handle(ui::StartRecording{});
    snap = wait_for(
        session, [](const ui::PanelSnapshot& s) { return s.takes.size() == 1 && s.job.empty(); },
        90s);
    ASSERT_EQ(snap.takes.size(), 1u) << snap.message;
    EXPECT_EQ(snap.takes[0].status, "complete") << snap.message;
    EXPECT_EQ(snap.takes[0].sentence, sentences[static_cast<size_t>(first.first)]);
    EXPECT_EQ(snap.takes[0].repetition, 1);
    EXPECT_EQ(snap.takes[0].speaker, "speaker");
    EXPECT_GT(snap.takes[0].frames[0], 30);
    EXPECT_EQ(snap.schedule_position, 1);
    EXPECT_EQ(snap.prompt, sentences[static_cast<size_t>(second.first)]);
    EXPECT_EQ(snap.schedule_recorded, 1);
    EXPECT_FALSE(snap.prompt_recorded);
  }

  // The panel opened again on the session: the next take to record is the
  // one after the take made, and the take made is known as recorded.
  {
    app::LiveSession session(o);
    session.snapshot(snap);
    EXPECT_EQ(snap.schedule[0], first);  // the same order in every run
    EXPECT_EQ(snap.schedule_position, 1);
    EXPECT_EQ(snap.schedule_recorded, 1);
    EXPECT_EQ(snap.takes.size(), 1u);
    session.handle(ui::SkipPrompt{-1});
    session.snapshot(snap);
    EXPECT_EQ(snap.schedule_position, 0);
    EXPECT_TRUE(snap.prompt_recorded);
    // Another speaker starts the script from its first take.
    session.handle(ui::SkipPrompt{2});
    session.handle(ui::SetSpeaker{"Ann"});
    session.snapshot(snap);
    EXPECT_EQ(snap.schedule_position, 0);
    EXPECT_EQ(snap.schedule_recorded, 0);
    EXPECT_FALSE(snap.prompt_recorded);
  }
}

// The model's jobs have a thread of their own: training does not wait for the
// take being recorded (nor a take for training), and says what it needs.
TEST(LiveRecording, TheModelsJobsRunWhileATakeRecords) {
  app::LiveSession session(quiet_simulated_rig("live-record-and-train"));
  ui::PanelSnapshot snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) {
        return s.model_job.empty() && s.job_log.find("is live") != std::string::npos;
      },
      120s);
  ASSERT_NE(snap.job_log.find("the demo model is live"), std::string::npos) << snap.job_log;
  session.handle(ui::StartRecording{});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.recording; }, 60s);
  ASSERT_TRUE(snap.recording) << snap.message;
  session.handle(ui::TrainModel{});  // no corpus in this session yet
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.job_log.find("training failed") == 0; },
      60s);
  EXPECT_EQ(snap.job_log, "training failed: no corpus yet: record and track takes first");
  EXPECT_TRUE(snap.recording) << "training waited for the take to end";
  EXPECT_EQ(snap.job, "recording a take");
  // Tracking reads the takes on disk, the one being recorded too: that one is
  // listed as recording, and not tracked.
  session.handle(ui::TrackTakes{});
  snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) {
        return s.job_log.rfind("no new complete", 0) == 0 || s.job_log.rfind("tracked ", 0) == 0;
      },
      60s);
  if (snap.job_log.rfind("no new complete", 0) == 0) {  // else the take had ended already
    ASSERT_EQ(snap.takes.size(), 1u);
    EXPECT_EQ(snap.takes[0].status, "recording");
    EXPECT_FALSE(snap.takes[0].tracked);
  }
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.takes.size() == 1 && s.job.empty(); },
      90s);
  ASSERT_EQ(snap.takes.size(), 1u) << snap.message;
  EXPECT_EQ(snap.takes[0].status, "complete") << snap.message;
}

// The operator's markers carry over to the takes: where the live tracker has
// them on a take's first frame pair is the take's init.csv, which Track takes
// starts from. On the simulated rig, with the head swaying, they are where
// the rig says they are on that frame (sim_init.csv); one the operator left
// out of a view is not in it there, and the take is tracked without it. A take
// recorded before the cameras were calibrated waits for the session's
// calibration.
TEST(LiveRecording, ATakeIsTrackedFromTheMarkersPlacedLiveAndACalibrationMadeLater) {
  app::LiveOptions o = quiet_simulated_rig("live-take-init");
  o.place_markers_from_simulation = true;  // as the operator's 54 clicks would
  o.sim_sway = 8;
  app::LiveSession session(o);
  ui::PanelSnapshot snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.markers_ready; }, 60s);
  ASSERT_TRUE(snap.markers_ready) << snap.message;
  // The operator says the right camera cannot see the right jaw angle (2.14);
  // the left lip corner (8.3) it may not leave out.
  const auto markers = vision::MarkerSet::load(app::asset_path("markers/mpeg4_27.csv"));
  const int jaw = markers.index_of("2.14"), corner = markers.index_of("8.3");
  session.handle(ui::MarkNotVisible{1, corner});
  snap = wait_for(
      session,
      [](const ui::PanelSnapshot& s) {
        return s.message.find("needed in both views") != std::string::npos;
      },
      5s);
  EXPECT_NE(snap.message.find("8.3 left lip corner is needed in both views"), std::string::npos)
      << snap.message;
  session.handle(ui::MarkNotVisible{1, jaw});
  snap = wait_for(
      session,
      [&](const ui::PanelSnapshot& s) {
        return s.views[1].markers.size() == markers.size() &&
               s.views[1].markers[static_cast<size_t>(jaw)].state == 3 && s.measured_valid;
      },
      10s);
  ASSERT_EQ(snap.views[1].markers[static_cast<size_t>(jaw)].state, 3) << snap.message;
  EXPECT_EQ(snap.views[1].markers[static_cast<size_t>(corner)].state, 1);
  EXPECT_TRUE(snap.markers_ready);
  EXPECT_TRUE(snap.measured_valid) << "no lips measured without 2.14 in the right view";
  session.handle(ui::StartRecording{});
  snap = wait_for(
      session, [](const ui::PanelSnapshot& s) { return s.takes.size() == 1 && s.job.empty(); },
      90s);
  ASSERT_EQ(snap.takes.size(), 1u) << snap.message;
  ASSERT_EQ(snap.takes[0].status, "complete") << snap.message;
  const auto take = o.session_dir / "takes" / snap.takes[0].id;
  ASSERT_TRUE(std::filesystem::exists(take / "init.csv"));
  const vision::MarkerInit live = vision::read_marker_init(take / "init.csv", markers);
  const vision::MarkerInit truth = vision::read_marker_init(take / "sim_init.csv", markers);
  double worst = 0, sum = 0;
  int n = 0;
  for (int c = 0; c < 2; ++c) {
    for (size_t m = 0; m < markers.size(); ++m) {
      if (c == 1 && static_cast<int>(m) == jaw) {  // left out there: not in the take's init
        EXPECT_FALSE(live.positions[c][m]) << "2.14 was left out of the right view";
        continue;
      }
      ASSERT_TRUE(live.positions[c][m]) << markers[m].fdp << " in camera " << c;
      const double e = std::hypot(live.positions[c][m]->x - truth.positions[c][m]->x,
                                  live.positions[c][m]->y - truth.positions[c][m]->y);
      worst = std::max(worst, e);
      sum += e * e;
      ++n;
    }
  }
  std::printf("init.csv against the rig's truth: %.3f px RMS, worst %.3f px\n", std::sqrt(sum / n),
              worst);
  EXPECT_LT(std::sqrt(sum / n), 0.3);
  EXPECT_LT(worst, 0.8);
  // A take recorded before calibrating (here: its calibration taken away) is
  // tracked once the session has a calibration, with it.
  const auto calibration = o.session_dir / "calibration.yml";
  std::filesystem::rename(take / "calibration.yml", calibration.string() + ".later");
  const auto tracking_done = [](const ui::PanelSnapshot& s) {
    return s.model_job.empty() && s.job_log.rfind("tracked ", 0) == 0;
  };
  session.handle(ui::TrackTakes{});
  snap = wait_for(session, tracking_done, 60s);
  EXPECT_EQ(snap.job_log.rfind("tracked 0 takes", 0), 0u) << snap.job_log;
  EXPECT_NE(snap.job_log.find("; not " + snap.takes[0].id + ": recorded before calibrating"),
            std::string::npos)
      << snap.job_log;
  EXPECT_FALSE(snap.takes[0].tracked);
  std::filesystem::rename(calibration.string() + ".later", calibration);
  session.handle(ui::TrackTakes{});
  snap = wait_for(
      session, [&](const ui::PanelSnapshot& s) { return tracking_done(s) && s.takes[0].tracked; },
      120s);
  EXPECT_TRUE(snap.takes[0].tracked) << snap.job_log;
  EXPECT_EQ(snap.job_log.rfind("tracked 1 takes", 0), 0u) << snap.job_log;
}

TEST(LiveRecording, AScriptThatCannotBeUsedIsRefusedWithTheReason) {
  app::LiveOptions o = quiet_simulated_rig("live-bad-script");
  o.script = o.session_dir / "no_such_script.txt";
  std::string why = thrown_by(o);
  EXPECT_NE(why.find("no_such_script.txt"), std::string::npos) << why;

  o.script = write_script(o.session_dir, "# only a comment\n\n");
  why = thrown_by(o);
  EXPECT_NE(why.find("script.txt"), std::string::npos) << why;
  EXPECT_NE(why.find("no sentence"), std::string::npos) << why;

  o.script = write_script(o.session_dir, "Yes.\n");
  o.repetitions = 0;
  why = thrown_by(o);
  EXPECT_EQ(why, "repetitions must be 1 to 100, not 0");
}

}  // namespace
}  // namespace speechface
