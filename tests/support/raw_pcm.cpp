#include "raw_pcm.h"

#include <fstream>

namespace speechface::test {

std::vector<int16_t> read_raw_pcm(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return {};
  std::ifstream in(path, std::ios::binary);
  std::vector<int16_t> v(std::filesystem::file_size(path) / 2);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * 2));
  return v;
}

}  // namespace speechface::test
