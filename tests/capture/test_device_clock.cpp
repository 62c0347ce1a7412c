// DeviceClock: a camera's timestamps on the host clock without the arrival jitter.
#include "capture/device_clock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace speechface::capture {
namespace {

constexpr int64_t kPeriod = 16'666'667;  // 60 fps
constexpr int64_t kOffset = 5'000'000'000'000;

// Transfer delays of 0.2–12 ms: more than half a period of jitter.
struct Delays {
  std::mt19937 rng{7};
  std::uniform_int_distribution<int64_t> d{200'000, 12'000'000};
  int64_t operator()() { return d(rng); }
};

TEST(DeviceClock, TakesTheArrivalJitterOut) {
  DeviceClock clock;
  Delays delay;
  int64_t prev = 0;
  double worst_interval_error = 0, worst_arrival_error = 0;
  int64_t prev_arrival = 0;
  for (int i = 0; i < 600; ++i) {
    const int64_t device = 1'000'000'000 + i * kPeriod;
    const int64_t arrival = device + kOffset + delay();
    const int64_t t = clock.host_time(device, arrival);
    EXPECT_LE(t, arrival) << "frame " << i;  // never later than it arrived
    if (i >= 60) {
      worst_interval_error = std::max(worst_interval_error, std::abs(double(t - prev - kPeriod)));
      worst_arrival_error =
          std::max(worst_arrival_error, std::abs(double(arrival - prev_arrival - kPeriod)));
      // Within the window's smallest delay of the true time.
      EXPECT_LT(t - (device + kOffset), 1'000'000) << "frame " << i;
    }
    prev = t;
    prev_arrival = arrival;
  }
  EXPECT_GT(worst_arrival_error, 8'000'000);   // the arrivals do split pairs...
  EXPECT_LT(worst_interval_error, 1'000'000);  // ...the mapped times do not
}

TEST(DeviceClock, FollowsDriftBetweenTheClocks) {
  DeviceClock clock;
  Delays delay;
  for (int i = 0; i < 60 * 60; ++i) {  // a minute, device 100 ppm fast
    const int64_t device = i * kPeriod + 1;
    const auto host_true =
        static_cast<int64_t>(std::llround(double(device) / (1 + 100e-6))) + kOffset;
    const int64_t t = clock.host_time(device, host_true + delay());
    if (i >= 60) {
      EXPECT_NEAR(double(t - host_true), 0.0, 1.5e6) << "frame " << i;
    }
  }
}

TEST(DeviceClock, AResetDeviceClockStartsAgain) {
  DeviceClock clock;
  Delays delay;
  for (int i = 0; i < 300; ++i)
    clock.host_time(1'000'000'000 + i * kPeriod, kOffset + i * kPeriod + delay());
  // The camera resets: its clock starts again near zero, the host's goes on.
  for (int i = 300; i < 400; ++i) {
    const int64_t device = 1000 + (i - 300) * kPeriod;
    const int64_t host_true = kOffset + i * kPeriod + 3 * kPeriod;
    const int64_t arrival = host_true + delay();
    const int64_t t = clock.host_time(device, arrival);
    EXPECT_LE(t, arrival);
    EXPECT_GE(t, host_true) << "frame " << i;
  }
}

TEST(DeviceClock, NoDeviceTimestampMeansArrivalTime) {
  DeviceClock clock;
  EXPECT_EQ(clock.host_time(0, 123456789), 123456789);
  EXPECT_EQ(clock.host_time(-1, 223456789), 223456789);
}

}  // namespace
}  // namespace speechface::capture
