// The Model tab's Evaluate through the live session: Table 2 for the paper's
// mode and the causal one, held out by repetition, on the demo corpus when
// the session has none of its own.
#include <gtest/gtest.h>

#include <chrono>

#include "live_session_waits.h"

namespace speechface {
namespace {

using namespace std::chrono_literals;

TEST(LiveModel, EvaluateScoresThePapersModeAndTheCausalOne) {
  app::LiveSession session(test::quiet_simulated_rig("live-model"));
  session.handle(ui::EvaluateModel{});  // after the demo model, in the job queue
  const ui::PanelSnapshot snap = test::wait_for(
      session, [](const ui::PanelSnapshot& s) { return !s.scores.empty() && s.job.empty(); }, 600s);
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

}  // namespace
}  // namespace speechface
