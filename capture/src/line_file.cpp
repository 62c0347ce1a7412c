#include "capture/line_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace speechface::capture {

LineFile::LineFile(const std::filesystem::path& path, const char* header, Mode mode)
    : path_(path),
      written_(mode == Mode::kWhole ? std::filesystem::path(path).concat(".part") : path) {
  f_ = std::fopen(written_.c_str(), "w");
  if (!f_)
    throw std::runtime_error(path.string() + ": cannot create (" + std::strerror(errno) + ")");
  line("%s", header);
}

LineFile::~LineFile() {
  if (!f_) return;
  std::fclose(f_);
  if (written_ != path_) {
    std::error_code ignored;  // the part of a file not finished
    std::filesystem::remove(written_, ignored);
  }
}

void LineFile::flush() {
  if (std::fflush(f_) != 0) fail();
}

void LineFile::close() {
  if (!f_) return;
  const bool written = std::ferror(f_) == 0;
  const int r = std::fclose(f_);
  f_ = nullptr;
  if (!written || r != 0) {
    const int e = errno;
    if (written_ != path_) std::remove(written_.c_str());
    errno = e;
    fail();
  }
  if (written_ != path_) std::filesystem::rename(written_, path_);
}

void LineFile::fail() {
  const int e = errno;
  throw std::runtime_error(path_.string() + ": writing failed (" + std::strerror(e) + ")" +
                           (e == ENOSPC ? "; the disk is full" : ""));
}

}  // namespace speechface::capture
