// The live demo's "play the audio, delayed to match": the microphone's speech
// goes out on the ALSA device the operator chose (--audio-out), behind by as
// much as the face lags the voice. The device here is ALSA's file plugin, so
// what was played can be read back.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "capture/frame.h"
#include "live_session_waits.h"
#include "playback_delay.h"
#include "raw_pcm.h"

namespace speechface {
namespace {

using namespace std::chrono_literals;

// $HOME set to `home` (where ALSA finds .asoundrc) while it lives, with the
// cache (the demo model) left where it was; both as before afterwards.
class EnvironmentFor {
 public:
  explicit EnvironmentFor(const std::filesystem::path& home) {
    if (const char* h = std::getenv("HOME")) home_ = h;
    if (const char* c = std::getenv("XDG_CACHE_HOME")) cache_ = c;
    if (!cache_ && home_) setenv("XDG_CACHE_HOME", (*home_ + "/.cache").c_str(), 1);
    setenv("HOME", home.c_str(), 1);
  }
  ~EnvironmentFor() {
    restore("HOME", home_);
    restore("XDG_CACHE_HOME", cache_);
  }
  EnvironmentFor(const EnvironmentFor&) = delete;
  EnvironmentFor& operator=(const EnvironmentFor&) = delete;

 private:
  static void restore(const char* name, const std::optional<std::string>& value) {
    if (value) {
      setenv(name, value->c_str(), 1);
    } else {
      unsetenv(name);
    }
  }
  std::optional<std::string> home_, cache_;
};

TEST(LivePlayback, TheSpeechPlaysOnTheChosenDeviceBehindByTheFacesLag) {
  // The ALSA device "sfplay" writes what it plays to played.raw. ALSA reads
  // it from $HOME/.asoundrc; the demo model stays where it is cached.
  const auto home = test::fresh_temp_dir("live-playback-home");
  const auto played = home / "played.raw";
  std::ofstream(home / ".asoundrc") << "pcm.sfplay {\n type file\n slave.pcm \"null\"\n file \""
                                    << played.string() << "\"\n format \"raw\"\n}\n";
  const EnvironmentFor alsa_here(home);

  app::LiveOptions o = test::quiet_simulated_rig("live-playback");
  o.live_on_start = true;
  o.audio_out = "sfplay";
  app::LiveSession session(o);
  ASSERT_TRUE(session.wait_for_model(600)) << "no demo model";
  // The face is shown (as the panel would show it) until its lag is measured.
  ui::PanelSnapshot snap;
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < until) {
    int64_t audio_ns = 0;
    session.face_lips(&audio_ns);
    session.face_shown(audio_ns, capture::monotonic_ns());
    session.snapshot(snap);
    if (snap.latency_ms > 0 && snap.history[0].size() > 120) break;
    std::this_thread::sleep_for(16ms);
  }
  ASSERT_GT(snap.latency_ms, snap.lookahead_ms) << "no live lip-sync";
  session.handle(ui::SetAudioOut{true});
  snap = test::wait_for(
      session, [](const ui::PanelSnapshot& s) { return !s.audio_out_status.empty(); }, 10s);
  ASSERT_NE(snap.audio_out_status.find("delayed"), std::string::npos) << snap.audio_out_status;
  EXPECT_NE(snap.audio_out_status.find("alsa:sfplay"), std::string::npos) << snap.audio_out_status;
  std::this_thread::sleep_for(3s);
  session.handle(ui::SetAudioOut{false});
  std::this_thread::sleep_for(200ms);

  // Silence for the delay the status names, then the speech.
  const int delay_ms =
      std::stoi(snap.audio_out_status.substr(snap.audio_out_status.find("delayed") + 8));
  // The face lags by the look-ahead and the time to get a prediction on screen.
  EXPECT_GT(delay_ms, snap.lookahead_ms + 3) << "the delay is the face's lag, not the look-ahead";
  EXPECT_NEAR(delay_ms, snap.latency_ms, 6.0) << "the delay is the face's measured lag";
  std::printf("look-ahead %.1f ms, face lag %.1f ms, audio delayed %d ms\n", snap.lookahead_ms,
              snap.latency_ms, delay_ms);
  const std::vector<int16_t> out = test::read_raw_pcm(played);
  const size_t delay = static_cast<size_t>(delay_ms) * 16;
  ASSERT_GT(out.size(), delay + 2 * 16000u) << "less than 2 s played in 3 s";
  for (size_t i = 0; i + 16 < delay; ++i) ASSERT_EQ(out[i], 0) << "sample " << i;
  int loud = 0;
  for (size_t i = delay; i < out.size(); ++i) loud += std::abs(out[i]) > 1000;
  EXPECT_GT(loud, 1000) << "no speech came out";
}

// After the output ran dry, what is queued (here and in the device) is the
// delay again: silence before what waits, or its oldest samples dropped. (No
// device here runs dry: ALSA's null and file devices have no clock.)
TEST(LivePlayback, AnOutputThatRanDryGetsItsDelayBack) {
  const auto queue = [](int first, int n) {
    std::deque<int16_t> q;
    for (int i = 0; i < n; ++i) q.push_back(static_cast<int16_t>(first + i));
    return q;
  };
  // The device played everything: 900 samples of silence, then the 100 waiting.
  std::deque<int16_t> pending = queue(1, 100);
  app::restore_playback_delay(pending, 0, 1000);
  ASSERT_EQ(pending.size(), 1000u);
  for (size_t i = 0; i < 900; ++i) ASSERT_EQ(pending[i], 0) << i;
  for (size_t i = 900; i < 1000; ++i) ASSERT_EQ(pending[i], static_cast<int16_t>(i - 899)) << i;
  // Behind by more than the delay (a burst came while it was held up): the
  // oldest 300 waiting go, the newest 200 stay.
  pending = queue(1, 500);
  app::restore_playback_delay(pending, 800, 1000);
  EXPECT_EQ(pending, queue(301, 200));
  // The device alone holds more than the delay: nothing more waits.
  pending = queue(1, 100);
  app::restore_playback_delay(pending, 1200, 1000);
  EXPECT_TRUE(pending.empty());
  // On time: as it was.
  pending = queue(1, 400);
  app::restore_playback_delay(pending, 600, 1000);
  EXPECT_EQ(pending, queue(1, 400));
}

// A device that cannot be opened: the panel says which and how to choose
// another, and audio out goes off again.
TEST(LivePlayback, AnOutputThatCannotBeOpenedIsReported) {
  app::LiveOptions o = test::quiet_simulated_rig("live-playback-bad");
  o.audio_out = "no-such-output";
  app::LiveSession session(o);
  session.handle(ui::SetAudioOut{true});
  const ui::PanelSnapshot snap = test::wait_for(
      session, [](const ui::PanelSnapshot& s) { return !s.audio_out_status.empty(); }, 10s);
  EXPECT_NE(snap.audio_out_status.find("alsa:no-such-output: no audio output"), std::string::npos)
      << snap.audio_out_status;
  EXPECT_NE(snap.audio_out_status.find("--audio-out DEVICE"), std::string::npos)
      << snap.audio_out_status;
  EXPECT_FALSE(snap.audio_out);
}

}  // namespace
}  // namespace speechface
