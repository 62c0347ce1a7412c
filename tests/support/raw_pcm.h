// Raw 16-bit PCM files, as ALSA's file plugin reads and writes them in tests.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace speechface::test {

// Every sample of the file; none when it does not exist.
std::vector<int16_t> read_raw_pcm(const std::filesystem::path& path);

}  // namespace speechface::test
