// The AV ring, the SPSC queue, the audio clock and the slot assembler.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "capture/audio_clock.h"
#include "capture/av_ring.h"
#include "capture/slot_assembler.h"
#include "capture/spsc_queue.h"

namespace speechface::capture {
namespace {

AvSlot prototype() {
  AvSlot s;
  s.frames[0].image = Image(32, 24, PixelFormat::kMono8);
  s.frames[1].image = Image(32, 24, PixelFormat::kMono8);
  s.audio.reserve(600);
  return s;
}

TEST(AvRing, EveryReaderAtItsOwnPace) {
  AvRing ring(8, prototype());
  AvRing::Reader fast, slow;
  AvSlot out = prototype();
  for (int k = 0; k < 5; ++k) {
    AvSlot& s = ring.begin_write();
    s.t_ns = k;
    ring.end_write();
    ASSERT_TRUE(ring.read(fast, out));
    EXPECT_EQ(out.index, k);
    EXPECT_EQ(out.t_ns, k);
  }
  EXPECT_FALSE(ring.read(fast, out));
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(ring.read(slow, out));
  EXPECT_EQ(slow.dropped, 0u);
}

// Making a ring writes none of its slots' pages (seconds of video), yet the
// writer's frames go into buffers already there.
TEST(AvRing, SlotsAreReservedSoTheWritersFramesAllocateNothing) {
  const AvSlot proto = prototype();
  AvRing ring(4, proto);
  for (int k = 0; k < 4; ++k) {
    AvSlot& s = ring.begin_write();
    for (int c = 0; c < 2; ++c) {
      EXPECT_TRUE(s.frames[c].image.empty()) << "slot " << k << ": filled before any frame";
      ASSERT_GE(s.frames[c].image.pixels.capacity(), proto.frames[c].image.pixels.size());
      const uint8_t* buffer = s.frames[c].image.pixels.data();
      s.frames[c].image = proto.frames[c].image;
      EXPECT_EQ(s.frames[c].image.pixels.data(), buffer) << "slot " << k << ": the frame allocated";
      EXPECT_EQ(s.frames[c].image.width, 32);
    }
    ASSERT_GE(s.audio.capacity(), 600u);
    const int16_t* samples = s.audio.data();
    s.audio.assign(600, 7);
    EXPECT_EQ(s.audio.data(), samples) << "slot " << k << ": the audio allocated";
    ring.end_write();
  }
  AvRing::Reader r;
  AvSlot out = prototype();
  ASSERT_TRUE(ring.read(r, out));
  EXPECT_EQ(out.frames[1].image.pixels.size(), 32u * 24u);
  EXPECT_EQ(out.audio.size(), 600u);
}

TEST(AvRing, ALappedReaderSkipsToTheOldestAndCounts) {
  AvRing ring(8, prototype());
  AvRing::Reader r;
  for (int k = 0; k < 20; ++k) {
    ring.begin_write().t_ns = k;
    ring.end_write();
  }
  AvSlot out = prototype();
  ASSERT_TRUE(ring.read(r, out));
  EXPECT_EQ(out.index, 13);  // 20 written, 8 slots, one may be being rewritten
  EXPECT_EQ(r.dropped, 13u);
  int n = 1;
  while (ring.read(r, out)) ++n;
  EXPECT_EQ(n, 7);
}

TEST(AvRing, StalledConsumerIsCountedAndRecoversWhileTheWriterNeverWaits) {
  // 60 slots a second into a 2-second ring; a consumer stalls for 2.5 s.
  AvRing ring(120, prototype());
  std::atomic<bool> done{false};
  std::atomic<int64_t> max_write_ns{0};
  std::thread writer([&] {
    Image picture = prototype().frames[0].image;
    for (int k = 0; k < 300; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      AvSlot& s = ring.begin_write();
      picture.pixels[0] = static_cast<uint8_t>(k);
      s.frames[0].image = picture;
      s.t_ns = k;
      ring.end_write();
      const auto dt = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::steady_clock::now() - t0)
                          .count();
      max_write_ns = std::max<int64_t>(max_write_ns, dt);
      std::this_thread::sleep_for(std::chrono::microseconds(16667));
    }
    done = true;
  });
  AvRing::Reader r;
  AvSlot out = prototype();
  int64_t read = 0, last = -1;
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // the stall
  while (!done || r.next < ring.written()) {
    if (ring.read(r, out)) {
      EXPECT_GT(out.index, last);
      EXPECT_EQ(out.t_ns, out.index);
      EXPECT_EQ(out.frames[0].image.pixels[0], static_cast<uint8_t>(out.index));
      last = out.index;
      ++read;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  writer.join();
  EXPECT_GT(r.dropped, 0u);                                // the stall cost slots, counted
  EXPECT_EQ(static_cast<int64_t>(r.dropped) + read, 300);  // and nothing else was lost
  EXPECT_EQ(last, 299);                                    // it caught up
  EXPECT_LT(max_write_ns.load(), 5'000'000);               // the writer never waited for it
}

TEST(SpscQueue, OrderAndFullness) {
  SpscQueue<int> q(3);
  for (int i = 0; i < 3; ++i) {
    int* s = q.try_begin_push();
    ASSERT_NE(s, nullptr);
    *s = i;
    q.commit_push();
  }
  EXPECT_EQ(q.try_begin_push(), nullptr);  // full: the producer drops, never blocks
  for (int i = 0; i < 3; ++i) {
    ASSERT_NE(q.front(), nullptr);
    EXPECT_EQ(*q.front(), i);
    q.pop();
  }
  EXPECT_EQ(q.front(), nullptr);
}

TEST(SpscQueue, TwoThreadsLoseNothingAcceptedAndKeepOrder) {
  SpscQueue<uint64_t> q(64);
  std::atomic<bool> done{false};
  uint64_t accepted = 0;
  std::thread producer([&] {
    for (uint64_t i = 0; i < 200000; ++i) {
      if (uint64_t* s = q.try_begin_push()) {
        *s = i;
        q.commit_push();
        ++accepted;
      }
    }
    done = true;
  });
  uint64_t received = 0, last = 0;
  bool first = true;
  while (!done || q.front()) {
    if (uint64_t* v = q.front()) {
      if (!first) {
        EXPECT_GT(*v, last);
      }
      last = *v;
      first = false;
      q.pop();
      ++received;
    }
  }
  producer.join();
  EXPECT_EQ(received, accepted);
}

TEST(AudioClock, EstimatesAKnownDrift) {
  AudioClock clock(16000);
  // The sound card runs 50 ppm fast against the capture clock.
  const double rate = 16000 * (1 + 50e-6);
  for (int64_t n = 0; n < 16000 * 30; n += 256) {
    const auto t = static_cast<int64_t>(static_cast<double>(n) / rate * 1e9);
    clock.add(n, t + (n % 3 == 0 ? 200'000 : -100'000));  // ±0.2 ms arrival jitter
  }
  EXPECT_NEAR(clock.drift_ppm(), 50.0, 3.0);
  EXPECT_NEAR(clock.sample_at(static_cast<int64_t>(20.0 * 1e9)), 20.0 * rate, 3.0);
}

// A camera pair and a microphone, with a known schedule, through the assembler.
struct Fixture {
  AssemblerOptions o;
  SlotAssembler a{o};
  Frame f[2];
  AvSlot slot = prototype();
  std::vector<Gap> gaps;
  Fixture() {
    for (auto& x : f) x.image = Image(32, 24, PixelFormat::kMono8);
  }
  void audio_until(int64_t& next, int64_t until_sample) {
    while (next < until_sample) {
      AudioChunk c;
      c.first_sample = next;
      c.t_ns = next * 62'500;
      c.samples.assign(256, static_cast<int16_t>(next % 1000));
      a.add_audio(c);
      next += 256;
    }
  }
};

TEST(SlotAssembler, PairsFramesAndCutsContiguousAudioSpans) {
  Fixture x;
  int64_t audio_next = 0;
  int64_t covered = -1;
  int64_t total = 0;
  for (int k = 0; k < 120; ++k) {
    const int64_t t = k * 16'666'667;
    for (int c = 0; c < 2; ++c)
      x.f[c].info = {c, static_cast<uint64_t>(k), t + c * 300'000, -1, FrameStatus::kOk};
    x.audio_until(audio_next, (k + 2) * 267 + 512);
    const Frame* front[2] = {&x.f[0], &x.f[1]};
    bool consumed[2];
    ASSERT_EQ(x.a.step(front, consumed, x.slot, x.gaps, t + 30'000'000), SlotAssembler::Step::kSlot)
        << k;
    EXPECT_TRUE(consumed[0] && consumed[1]);
    EXPECT_TRUE(x.slot.has_frame[0] && x.slot.has_frame[1]);
    if (covered >= 0) {
      EXPECT_EQ(x.slot.audio_first, covered);  // no sample twice, none skipped
    }
    covered = x.slot.audio_first + x.slot.audio_span;
    EXPECT_GE(x.slot.audio_span, 266);
    EXPECT_LE(x.slot.audio_span, 268);
    EXPECT_EQ(x.slot.audio_lost, 0);
    total += x.slot.audio_span;
  }
  EXPECT_NEAR(static_cast<double>(total), 120 * 16000 / 60.0, 2.0);
  EXPECT_TRUE(x.gaps.empty());
}

TEST(SlotAssembler, AFrameWithoutPartnerGoesOutAloneAndIsLogged) {
  Fixture x;
  x.o.has_microphone = false;
  SlotAssembler a(x.o);
  x.f[0].info = {0, 0, 0, -1, FrameStatus::kOk};
  x.f[1].info = {1, 1, 16'666'667, -1, FrameStatus::kOk};  // camera 1 lost frame 0
  const Frame* front[2] = {&x.f[0], &x.f[1]};
  bool consumed[2];
  ASSERT_EQ(a.step(front, consumed, x.slot, x.gaps, 1), SlotAssembler::Step::kSlot);
  EXPECT_TRUE(consumed[0]);
  EXPECT_FALSE(consumed[1]);
  EXPECT_TRUE(x.slot.has_frame[0]);
  EXPECT_FALSE(x.slot.has_frame[1]);
  ASSERT_EQ(x.gaps.size(), 1u);
  EXPECT_EQ(x.gaps[0].kind, GapKind::kUnpaired);
  // Only camera 1 waiting, camera 0 silent: it goes alone after the timeout.
  const Frame* only1[2] = {nullptr, &x.f[1]};
  EXPECT_EQ(a.step(only1, consumed, x.slot, x.gaps, 2), SlotAssembler::Step::kNothing);
  EXPECT_EQ(a.step(only1, consumed, x.slot, x.gaps, 2 + x.o.unpaired_after_ns + 1),
            SlotAssembler::Step::kSlot);
  EXPECT_TRUE(consumed[1]);
  // With camera 0 ended, camera 1's frames go out alone at once.
  a.camera_ended(0);
  x.f[1].info.sequence = 2;
  x.f[1].info.t_ns = 2 * 16'666'667;
  EXPECT_EQ(a.step(only1, consumed, x.slot, x.gaps, 3), SlotAssembler::Step::kSlot);
}

TEST(SlotAssembler, AFrameLaterThanItsSlotGetsNoSecondSlotAndIsLogged) {
  Fixture x;
  x.o.has_microphone = false;
  SlotAssembler a(x.o);
  const int64_t p = 16'666'667;
  Frame f0, f1;
  f1.info = {1, 0, 0, -1, FrameStatus::kOk};
  const Frame* only1[2] = {nullptr, &f1};
  bool consumed[2];
  // Camera 0 is starved: camera 1's frame 0 goes out alone after the timeout.
  ASSERT_EQ(a.step(only1, consumed, x.slot, x.gaps, x.o.unpaired_after_ns + 1),
            SlotAssembler::Step::kSlot);
  // Then camera 0's frame 0 comes, with camera 1's frame 1: frame 0 is late.
  f0.info = {0, 0, 0, -1, FrameStatus::kOk};
  f1.info = {1, 1, p, -1, FrameStatus::kOk};
  const Frame* both[2] = {&f0, &f1};
  const int64_t now = x.o.unpaired_after_ns + 2;
  ASSERT_EQ(a.step(both, consumed, x.slot, x.gaps, now), SlotAssembler::Step::kDroppedLate);
  EXPECT_TRUE(consumed[0]);
  EXPECT_FALSE(consumed[1]);
  ASSERT_EQ(x.gaps.size(), 2u);  // the unpaired slot, then the late frame
  EXPECT_EQ(x.gaps[1].kind, GapKind::kLateFrame);
  EXPECT_EQ(x.gaps[1].device, 0);
  // The next frames pair as usual: one slot per frame time.
  f0.info = {0, 1, p, -1, FrameStatus::kOk};
  ASSERT_EQ(a.step(both, consumed, x.slot, x.gaps, now), SlotAssembler::Step::kSlot);
  EXPECT_TRUE(consumed[0] && consumed[1]);
  EXPECT_TRUE(x.slot.has_frame[0] && x.slot.has_frame[1]);
  EXPECT_EQ(a.slots_made(), 2);
  // Host arrival times jitter: frames 6 ms after the last pair are new, not late.
  f0.info = {0, 2, p + 6'000'000, -1, FrameStatus::kOk};
  f1.info = {1, 2, p + 6'500'000, -1, FrameStatus::kOk};
  ASSERT_EQ(a.step(both, consumed, x.slot, x.gaps, now), SlotAssembler::Step::kSlot);
  EXPECT_EQ(x.gaps.size(), 2u);
}

TEST(SlotAssembler, LostSamplesAreCountedNeverFilledIn) {
  Fixture x;
  int64_t next = 0;
  x.audio_until(next, 2048);
  next = 4096;  // an overrun: samples 2048..4095 never arrive
  x.audio_until(next, 16000);
  int64_t lost = 0, kept = 0;
  for (int k = 0; k < 40; ++k) {
    const int64_t t = k * 16'666'667;
    for (int c = 0; c < 2; ++c)
      x.f[c].info = {c, static_cast<uint64_t>(k), t, -1, FrameStatus::kOk};
    const Frame* front[2] = {&x.f[0], &x.f[1]};
    bool consumed[2];
    ASSERT_EQ(x.a.step(front, consumed, x.slot, x.gaps, t + 30'000'000),
              SlotAssembler::Step::kSlot);
    lost += x.slot.audio_lost;
    kept += static_cast<int64_t>(x.slot.audio.size());
    EXPECT_EQ(static_cast<int64_t>(x.slot.audio.size()) + x.slot.audio_lost, x.slot.audio_span);
  }
  EXPECT_EQ(lost, 2048);
  EXPECT_FALSE(x.gaps.empty());
  EXPECT_EQ(x.gaps.front().kind, GapKind::kAudioSamples);
  EXPECT_GT(kept, 0);
}

}  // namespace
}  // namespace speechface::capture
