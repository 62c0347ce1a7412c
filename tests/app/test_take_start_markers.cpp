// TakeStartMarkers: the markers of a take's first frame pair, from the live
// tracker's slots, only when every slot from the take's start was tracked.
#include <gtest/gtest.h>

#include <vector>

#include "take_start_markers.h"

namespace speechface::app {
namespace {

using vision::MarkerObservation;
using vision::MarkerState;

// Two markers in both views at x = slot (the first lost in the right view).
void track(TakeStartMarkers& t, int64_t slot, bool both = true) {
  std::vector<MarkerObservation> views[2];
  for (int c = 0; c < 2; ++c) {
    views[c] = {{{static_cast<double>(slot), 1.0}, 0.9, MarkerState::kTracking},
                {{static_cast<double>(slot), 2.0}, 0.9, MarkerState::kTracking}};
  }
  views[1][0].state = MarkerState::kLost;
  t.tracked(slot, views[0], views[1], both);
}

TEST(TakeStartMarkers, TheTakesFirstPairGivesTheMarkers) {
  TakeStartMarkers t;
  EXPECT_EQ(t.next_wanted(), -1);  // nothing armed: the newest slot will do
  t.arm(10);
  EXPECT_EQ(t.next_wanted(), 10);
  track(t, 9);  // before: not wanted
  track(t, 10);
  EXPECT_EQ(t.next_wanted(), 11);
  t.began_at(11);  // the recorder started one slot later
  EXPECT_FALSE(t.result());
  track(t, 11, false);  // one camera's picture missing: tracking starts on the next pair
  EXPECT_FALSE(t.result());
  track(t, 12);
  ASSERT_TRUE(t.result());
  EXPECT_EQ(t.next_wanted(), -1);  // the worker goes back to the newest slot
  const vision::MarkerInit& init = *t.result();
  ASSERT_EQ(init.positions[0].size(), 2u);
  EXPECT_EQ(init.positions[0][1]->x, 12.0);
  EXPECT_EQ(init.positions[0][1]->y, 2.0);
  EXPECT_FALSE(init.positions[1][0]) << "a lost marker is not placed";
  EXPECT_TRUE(init.positions[1][1]);
}

TEST(TakeStartMarkers, ASlotTrackedBeforeTheRecorderSaidIsUsed) {
  TakeStartMarkers t;
  t.arm(10);
  track(t, 10);
  track(t, 11);
  t.began_at(10);
  ASSERT_TRUE(t.result());
  EXPECT_EQ(t.result()->positions[0][0]->x, 10.0);
}

TEST(TakeStartMarkers, ASlotSkippedGivesNone) {
  TakeStartMarkers t;
  t.arm(10);
  t.began_at(10);
  track(t, 12);  // the worker fell behind the ring: 10 and 11 were never tracked
  EXPECT_FALSE(t.result());
  EXPECT_EQ(t.next_wanted(), -1);
  track(t, 13);
  EXPECT_FALSE(t.result());
}

}  // namespace
}  // namespace speechface::app
