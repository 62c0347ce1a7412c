// The take reader's fuzz entry: bytes become a take directory (take.json and
// the index files, split at 0xFF bytes) and the reader opens, summarises and
// decodes it. It may throw std::exception; anything else (a crash, a hang, a
// foreign exception) is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace speechface::test {

void fuzz_take_reader(const uint8_t* data, size_t size, const std::filesystem::path& scratch_dir);

}  // namespace speechface::test
