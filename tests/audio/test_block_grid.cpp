#include <gtest/gtest.h>

#include "audio/block_grid.h"

namespace speechface::audio {
namespace {

TEST(BlockGrid, SixteenKiloHertzBlocksAre267_266_267) {
  const BlockGrid g;  // 16 kHz, 60 blocks/s (§3.1)
  EXPECT_EQ(g.begin(0), 0);
  EXPECT_EQ(g.length(0), 267);  // round(266.67)
  EXPECT_EQ(g.length(1), 266);  // 533 - 267
  EXPECT_EQ(g.length(2), 267);  // 800 - 533
  EXPECT_EQ(g.begin(3), 800);
}

TEST(BlockGrid, NoDriftOverHours) {
  const BlockGrid g;
  const int64_t blocks_per_hour = 60 * 3600;
  EXPECT_EQ(g.begin(blocks_per_hour), 16000LL * 3600);
  EXPECT_EQ(g.begin(10 * blocks_per_hour), 160000LL * 3600);
  // Every block is 266 or 267 samples, also after ten hours.
  for (int64_t k = 10 * blocks_per_hour - 5; k < 10 * blocks_per_hour + 5; ++k) {
    EXPECT_GE(g.length(k), 266);
    EXPECT_LE(g.length(k), 267);
  }
}

TEST(BlockGrid, CountsOnlyCompleteBlocks) {
  const BlockGrid g;
  EXPECT_EQ(g.count(0), 0);
  EXPECT_EQ(g.count(266), 0);
  EXPECT_EQ(g.count(267), 1);
  EXPECT_EQ(g.count(532), 1);
  EXPECT_EQ(g.count(533), 2);
  EXPECT_EQ(g.count(799), 2);
  EXPECT_EQ(g.count(800), 3);
  EXPECT_EQ(g.count(16000), 60);
  EXPECT_EQ(g.count(16001), 60);
}

TEST(BlockGrid, OddRates) {
  const BlockGrid g44(44100);  // 735 exactly
  EXPECT_EQ(g44.length(0), 735);
  EXPECT_EQ(g44.begin(60), 44100);
  const BlockGrid g22(22050);  // 367.5: round half up, alternating 368, 367
  EXPECT_EQ(g22.begin(1), 368);
  EXPECT_EQ(g22.begin(2), 735);
  EXPECT_EQ(g22.count(735), 2);
  EXPECT_EQ(g22.count(734), 1);
  const BlockGrid g8(8000, 60);  // 133.33
  EXPECT_EQ(g8.begin(3), 400);
  EXPECT_EQ(g8.count(8000 * 7 + 1), 420);
}

TEST(BlockGrid, BlockOfSampleAndCentres) {
  const BlockGrid g;
  EXPECT_EQ(g.block_of(0), 0);
  EXPECT_EQ(g.block_of(266), 0);
  EXPECT_EQ(g.block_of(267), 1);
  EXPECT_EQ(g.block_of(-1), -1);
  EXPECT_NEAR(g.center_s(0), 133.5 / 16000.0, 1e-12);
  EXPECT_NEAR(g.center_s(3), (800 + 1067) / 2.0 / 16000.0, 1e-12);
}

TEST(BlockGrid, RejectsNonsense) {
  EXPECT_THROW(BlockGrid(0), std::invalid_argument);
  EXPECT_THROW(BlockGrid(16000, 0), std::invalid_argument);
}

}  // namespace
}  // namespace speechface::audio
