// libFuzzer target: build with -DSPEECHFACE_FUZZ=ON and clang, then
//   ./fuzz_take_reader -max_total_time=60 corpus/
#include <unistd.h>

#include <string>

#include "take_reader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("speechface-fuzz-" + std::to_string(getpid()));
  speechface::test::fuzz_take_reader(data, size, dir);
  return 0;
}
