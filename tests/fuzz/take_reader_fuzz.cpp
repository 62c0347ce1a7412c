#include "take_reader_fuzz.h"

#include <fstream>
#include <stdexcept>

#include "capture/take.h"

namespace speechface::test {

void fuzz_take_reader(const uint8_t* data, size_t size, const std::filesystem::path& dir) {
  static const char* kFiles[] = {"take.json", "frames.csv",   "audio_chunks.csv", "slots.csv",
                                 "gaps.csv",  "counters.csv", "cam0.mkv",         "audio.wav"};
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  size_t file = 0, start = 0;
  for (size_t i = 0; i <= size && file < std::size(kFiles); ++i) {
    if (i == size || data[i] == 0xFF) {
      std::ofstream(dir / kFiles[file++], std::ios::binary)
          .write(reinterpret_cast<const char*>(data + start),
                 static_cast<std::streamsize>(i - start));
      start = i + 1;
    }
  }
  try {
    capture::TakeReader r(dir);
    (void)r.summarize();
    capture::FrameRecord rec;
    capture::Image img;
    for (size_t c = 0; c < r.info().cameras.size() && c < 2; ++c) {
      int n = 0;
      while (n++ < 50 && r.next_frame(static_cast<int>(c), rec, img)) {
      }
    }
    (void)r.audio();
  } catch (const std::exception&) {
    // A clear error is the right answer to a broken take.
  }
}

}  // namespace speechface::test
