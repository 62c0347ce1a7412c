// A text file written line by line (CSV indexes, trajectories) that reports a
// failed write with the file's name, and says so when the disk is full.
//   kAsWritten: the lines are in `path` as they are written (a take's indexes:
//               what was recorded before a crash stays readable).
//   kWhole:     the lines go to `<path>.part`, renamed to `path` by close():
//               the file is there only once it is complete. Destroyed before
//               close() (an error, a stop), the part is removed.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

namespace speechface::capture {

class LineFile {
 public:
  enum class Mode { kAsWritten, kWhole };
  LineFile(const std::filesystem::path& path, const char* header, Mode mode = Mode::kAsWritten);
  ~LineFile();
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  template <typename... A>
  void line(const char* fmt, A... args) {
    if (std::fprintf(f_, fmt, args...) < 0 || std::fputc('\n', f_) == EOF) fail();
  }
  void flush();
  // Throws when the lines could not all be written (kWhole: `path` is then
  // left as it was).
  void close();

 private:
  [[noreturn]] void fail();

  std::filesystem::path path_, written_;  // written_: path_, or its part
  std::FILE* f_ = nullptr;
};

}  // namespace speechface::capture
