// The fuzz entry under the regular suite: a valid take's files, mutated
// (bytes flipped, inserted, cut) a few thousand times, deterministically.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "capture/take.h"
#include "take_reader_fuzz.h"
#include "test_paths.h"

namespace speechface::test {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TakeReaderFuzz, MutatedTakesGiveErrorsNotCrashes) {
  const auto dir = fresh_temp_dir("fuzz-seed") / "t";
  {
    capture::TakeInfo info;
    info.cameras.push_back({"c0", 16, 12, capture::PixelFormat::kMono8, 60});
    info.microphone = {"m", 16000};
    capture::TakeWriter w(dir, info);
    for (uint64_t k = 0; k < 5; ++k) {
      capture::Frame f;
      f.info = {0, k, static_cast<int64_t>(k) * 16'666'667, -1, capture::FrameStatus::kOk};
      f.image = capture::Image(16, 12, capture::PixelFormat::kMono8);
      for (auto& p : f.image.pixels) p = static_cast<uint8_t>(k * 7 + (&p - f.image.pixels.data()));
      w.write_frame(f);
      std::vector<int16_t> a(267, static_cast<int16_t>(k));
      w.write_audio(static_cast<int64_t>(k) * 267, 0, a);
    }
    w.write_gap({capture::GapKind::kCameraFrames, 0, 0, 1, 1, "x"});
    w.finish("complete", {{"c0", "completed", 5}});
  }
  std::string seed;
  for (const char* f : {"take.json", "frames.csv", "audio_chunks.csv", "slots.csv", "gaps.csv",
                        "counters.csv", "cam0.mkv", "audio.wav"}) {
    if (!seed.empty()) seed += '\xFF';
    seed += slurp(dir / f);
  }
  std::mt19937 rng(12345);
  const auto scratch = fresh_temp_dir("fuzz-run");
  for (int round = 0; round < 1500; ++round) {
    std::string m = seed;
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits && !m.empty(); ++e) {
      const size_t at = rng() % m.size();
      switch (rng() % 4) {
        case 0:
          m[at] = static_cast<char>(rng());
          break;
        case 1:
          m.insert(at, 1, static_cast<char>("0,-9\n\"{}"[rng() % 8]));
          break;
        case 2:
          m.erase(at, 1 + rng() % 16);
          break;
        default:
          m.resize(at);
          break;
      }
    }
    fuzz_take_reader(reinterpret_cast<const uint8_t*>(m.data()), m.size(), scratch);
  }
  SUCCEED() << "1500 mutated takes opened or refused without a crash";
}

}  // namespace
}  // namespace speechface::test
