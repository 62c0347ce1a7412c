// The Model tab through the live session: Evaluate gives Table 2 for the
// paper's mode and the causal one, held out by repetition, on the demo corpus
// when the session has none of its own; takes the operator leaves out are
// neither trained on nor evaluated.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "live_session_waits.h"
#include "synthetic_corpus.h"

namespace speechface {
namespace {

using namespace std::chrono_literals;

TEST(LiveModel, EvaluateScoresThePapersModeAndTheCausalOne) {
  app::LiveSession session(test::quiet_simulated_rig("live-model"));
  session.handle(ui::EvaluateModel{});  // after the demo model, in the model's job queue
  const ui::PanelSnapshot snap = test::wait_for(
      session, [](const ui::PanelSnapshot& s) { return !s.scores.empty() && s.model_job.empty(); },
      600s);
  ASSERT_EQ(snap.scores.size(), 5u) << snap.job_log;
  for (int p = 0; p < 4; ++p) {
    const ui::ScoreLine& l = snap.scores[static_cast<size_t>(p)];
    EXPECT_EQ(l.name, "v" + std::to_string(p + 1));
    EXPECT_GT(l.rho, 0.8) << l.name;
    EXPECT_GT(l.causal_rho, 0.7) << l.name;
  }
  const ui::ScoreLine& mean = snap.scores.back();
  EXPECT_EQ(mean.name, "mean");
  // Without look-ahead the predictor does worse: that is the cost the panel shows.
  EXPECT_LT(mean.causal_rho, mean.rho);
  EXPECT_GT(mean.causal_eps, mean.eps);
  RecordProperty("rho", std::to_string(mean.rho));
  RecordProperty("causal_rho", std::to_string(mean.causal_rho));
  std::printf("held out: paper rho %.3f eps %.3f, causal rho %.3f eps %.3f\n", mean.rho, mean.eps,
              mean.causal_rho, mean.causal_eps);
}

// Frames held out in the last evaluation, as its log line says.
int held_out_frames(const ui::PanelSnapshot& s) {
  int frames = -1;
  const auto colon = s.job_log.rfind(": ");
  if (colon == std::string::npos ||
      std::sscanf(s.job_log.c_str() + colon + 2, "%d held-out frames", &frames) != 1)
    ADD_FAILURE() << "no frame count in \"" << s.job_log << "\"";
  return frames;
}

bool idle(const ui::PanelSnapshot& s) {
  return s.model_job.empty();
}

TEST(LiveModel, TakesLeftOutAreNeitherTrainedOnNorEvaluated) {
  app::LiveOptions o = test::quiet_simulated_rig("live-choose");
  test::SyntheticCorpusOptions corpus;  // 3 sentences x 3 repetitions, all as long
  corpus.seconds = 2;
  test::write_synthetic_corpus(o.session_dir / "corpus", corpus);
  int all_frames = 0;
  {
    app::LiveSession session(o);
    session.handle(ui::EvaluateModel{});  // after the demo model, in the model's job queue
    ui::PanelSnapshot snap = test::wait_for(
        session, [](const ui::PanelSnapshot& s) { return !s.scores.empty() && idle(s); }, 600s);
    ASSERT_FALSE(snap.scores.empty()) << snap.job_log;
    all_frames = held_out_frames(snap);
    ASSERT_GT(all_frames, 9 * 100) << snap.job_log;

    session.handle(ui::ChooseTakes{{"s1_r1"}, false});
    EXPECT_NE(test::read_text(o.session_dir / "left_out_takes.txt").find("\ns1_r1\n"),
              std::string::npos);
    session.handle(ui::TrainModel{});
    snap = test::wait_for(
        session,
        [](const ui::PanelSnapshot& s) {
          return idle(s) && s.model_summary.rfind("model: ", 0) == 0;
        },
        120s);
    EXPECT_EQ(snap.model_summary.find("model: 8 takes (1 left out)"), 0u) << snap.model_summary;
    session.handle(ui::EvaluateModel{});
    snap = test::wait_for(
        session,
        [](const ui::PanelSnapshot& s) { return idle(s) && s.job_log.rfind("evaluated", 0) == 0; },
        120s);
    EXPECT_EQ(held_out_frames(snap) * 9, all_frames * 8) << snap.job_log;  // one take of nine fewer
  }
  // The choice stays with the session.
  {
    app::LiveSession session(o);
    session.handle(ui::TrainModel{});
    ui::PanelSnapshot snap = test::wait_for(
        session,
        [](const ui::PanelSnapshot& s) {
          return idle(s) && s.model_summary.rfind("model: ", 0) == 0;
        },
        600s);
    EXPECT_EQ(snap.model_summary.find("model: 8 takes (1 left out)"), 0u) << snap.model_summary;
    // Every take left out: training says what to do, and the model stays.
    std::vector<std::string> every;
    for (int s = 1; s <= 3; ++s)
      for (int r = 1; r <= 3; ++r)
        every.push_back("s" + std::to_string(s) + "_r" + std::to_string(r));
    session.handle(ui::ChooseTakes{every, false});
    session.handle(ui::TrainModel{});
    snap = test::wait_for(
        session,
        [](const ui::PanelSnapshot& s) {
          return idle(s) && s.job_log.find("failed") != std::string::npos;
        },
        60s);
    EXPECT_NE(snap.job_log.find("is left out: keep at least one (Model tab"), std::string::npos)
        << snap.job_log;
    EXPECT_EQ(snap.model_summary.find("model: 8 takes (1 left out)"), 0u) << snap.model_summary;
    session.handle(ui::ChooseTakes{every, true});
  }
  EXPECT_EQ(test::read_text(o.session_dir / "left_out_takes.txt").find("_r"), std::string::npos);
}

// Takes being tracked stop at once, mid-take, when the operator presses Stop
// or closes the panel: neither waits for all of them. Those tracked before stay
// so, the take it was on is not half-written into the corpus, and Track takes
// goes on with the rest next time.
TEST(LiveModel, TrackingStopsMidTakeOnStopAndOnClosing) {
  const app::LiveOptions o = test::quiet_simulated_rig("live-stop-tracking");
  {
    app::LiveSession session(o);
    session.handle(ui::StartRecording{});
    const ui::PanelSnapshot snap = test::wait_for(
        session, [](const ui::PanelSnapshot& s) { return s.takes.size() == 1 && s.job.empty(); },
        90s);
    ASSERT_EQ(snap.takes.size(), 1u) << snap.message;
    ASSERT_EQ(snap.takes[0].status, "complete") << snap.message;
  }
  // Seven more takes, copies of that one.
  const auto takes = o.session_dir / "takes";
  const auto first = std::filesystem::directory_iterator(takes)->path();
  constexpr int kTakes = 8;
  for (int n = 1; n < kTakes; ++n)
    std::filesystem::copy(first, takes / (first.filename().string() + "_copy" + std::to_string(n)),
                          std::filesystem::copy_options::recursive);
  const auto tracked = [&] {  // takes with their lips in the corpus
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(takes))
      n += std::filesystem::exists(o.session_dir / "corpus" /
                                   (e.path().filename().string() + ".csv"));
    return n;
  };
  const auto tracking = [&](int k) {
    return [k](const ui::PanelSnapshot& s) {
      return s.job_log.find("(" + std::to_string(k) + " of ") != std::string::npos;
    };
  };
  {
    app::LiveSession session(o);
    session.handle(ui::TrackTakes{});
    ui::PanelSnapshot snap = test::wait_for(session, tracking(2), 120s);
    ASSERT_TRUE(tracking(2)(snap)) << snap.job_log;
    session.handle(ui::StopModelJob{});  // while the second take is being tracked
    snap = test::wait_for(session, idle, 60s);
    ASSERT_TRUE(idle(snap)) << "still " << snap.model_job;
    EXPECT_EQ(snap.job_log.find("tracking takes: stopped while tracking take "), 0u)
        << snap.job_log;
    EXPECT_NE(snap.job_log.find("Track takes does the rest"), std::string::npos) << snap.job_log;
    EXPECT_EQ(tracked(), 1) << "Stop waited for the take being tracked";
    // Of the take it was on, nothing is in the corpus: no markers, no part of a file.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(o.session_dir / "corpus"))
      files += e.path().filename().string().find("_copy") != std::string::npos ||
               e.path().extension() == ".part";
    EXPECT_EQ(files, 0);  // the first tracked is the take copied, whose id sorts first

    int listed = 0;
    for (const auto& t : snap.takes) listed += t.tracked;
    EXPECT_EQ(listed, 1);  // the take list says so too

    session.handle(ui::TrackTakes{});
    snap = test::wait_for(session, tracking(2), 120s);  // the second of the seven left
    ASSERT_TRUE(tracking(2)(snap)) << snap.job_log;
    EXPECT_NE(snap.job_log.find(" of 7)"), std::string::npos) << snap.job_log;
  }  // closed while the third take in all is being tracked
  EXPECT_EQ(tracked(), 2) << "closing waited for the take being tracked";
  {
    app::LiveSession session(o);
    session.handle(ui::TrackTakes{});
    const ui::PanelSnapshot snap = test::wait_for(
        session,
        [](const ui::PanelSnapshot& s) { return idle(s) && s.job_log.rfind("tracked ", 0) == 0; },
        300s);
    EXPECT_EQ(snap.job_log.find("tracked " + std::to_string(kTakes - 2) + " takes"), 0u)
        << snap.job_log;
    EXPECT_EQ(tracked(), kTakes);
  }
}

// Stop during an evaluation leaves the table as the last evaluation made it,
// and during training the live lip-sync keeps its model; both run again whole.
TEST(LiveModel, StoppedEvaluatingAndTrainingKeepWhatTheyHad) {
  app::LiveOptions o = test::quiet_simulated_rig("live-stop-model");
  test::SyntheticCorpusOptions corpus;  // 3 sentences x 3 repetitions
  corpus.seconds = 2;
  test::write_synthetic_corpus(o.session_dir / "corpus", corpus);
  app::LiveSession session(o);
  session.handle(ui::EvaluateModel{});  // after the demo model
  ui::PanelSnapshot snap = test::wait_for(
      session, [](const ui::PanelSnapshot& s) { return !s.scores.empty() && idle(s); }, 600s);
  ASSERT_FALSE(snap.scores.empty()) << snap.job_log;
  const std::string evaluated = snap.job_log, demo_model = snap.model_summary;
  const double rho = snap.scores.back().rho;
  ASSERT_EQ(demo_model.rfind("demo model: ", 0), 0u) << demo_model;

  // Takes long enough to stop in: 3 sentences x 5 repetitions of a minute.
  // Training on them takes 2 s here (evaluating 30), so Stop, pressed as soon
  // as the job shows, finds it running.
  corpus.seconds = 60;
  corpus.repetitions = 5;
  test::write_synthetic_corpus(o.session_dir / "corpus", corpus);
  for (const bool training : {false, true}) {
    SCOPED_TRACE(training ? "training" : "evaluating");
    session.handle(training ? ui::PanelCommand{ui::TrainModel{}}
                            : ui::PanelCommand{ui::EvaluateModel{}});
    snap = test::wait_for(
        session, [](const ui::PanelSnapshot& s) { return !idle(s); }, 60s);
    ASSERT_FALSE(idle(snap));
    session.handle(ui::StopModelJob{});
    snap = test::wait_for(
        session, [](const ui::PanelSnapshot& s) { return s.model_job_stopping || idle(s); }, 5s);
    EXPECT_TRUE(snap.model_job_stopping || idle(snap));  // the tab says it is stopping
    snap = test::wait_for(session, idle, 60s);
    ASSERT_TRUE(idle(snap)) << "still " << snap.model_job;
    EXPECT_EQ(snap.job_log.find(training ? "training: stopped " : "evaluating: stopped "), 0u)
        << snap.job_log;
    EXPECT_EQ(snap.model_summary, demo_model);
    ASSERT_FALSE(snap.scores.empty());
    EXPECT_EQ(snap.scores.back().rho, rho);  // the last evaluation's, not a part of a new one
  }
  session.handle(ui::TrainModel{});
  snap = test::wait_for(
      session,
      [](const ui::PanelSnapshot& s) {
        return idle(s) && s.model_summary.rfind("model: ", 0) == 0;
      },
      300s);
  EXPECT_EQ(snap.model_summary.find("model: 15 takes"), 0u) << snap.model_summary << snap.job_log;
}

}  // namespace
}  // namespace speechface
