#include "capture/whole_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace speechface::capture {

void write_file_whole(const std::filesystem::path& path,
                      std::initializer_list<std::string_view> parts) {
  const auto part = std::filesystem::path(path).concat(".part");
  std::ofstream out(part, std::ios::binary | std::ios::trunc);
  if (!out)
    throw std::runtime_error(path.string() + ": cannot create (" + std::strerror(errno) + ")");
  for (const std::string_view p : parts)
    out.write(p.data(), static_cast<std::streamsize>(p.size()));
  out.close();
  if (!out) {
    std::error_code ignored;
    std::filesystem::remove(part, ignored);
    throw std::runtime_error(path.string() + ": writing failed; is the disk full?");
  }
  std::filesystem::rename(part, path);
}

}  // namespace speechface::capture
