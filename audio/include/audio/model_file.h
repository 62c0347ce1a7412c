// The model file: a versioned little-endian binary.
//
//   "SPFMODEL"  8-byte magic
//   u32         format version (this build writes and reads 1)
//   u64         payload size in bytes
//   payload     settings, feature and parameter names, normaliser, table
//   u32         CRC-32 (zlib) of the payload
//
// A foreign file, a newer version, a truncated or a corrupted file each get
// their own error message naming the file.
#pragma once

#include <filesystem>

#include "audio/model.h"

namespace speechface::audio {

inline constexpr unsigned kModelFormatVersion = 2;  // 2: the pitch window's placement

void save_model(const Model& model, const std::filesystem::path& path);
Model load_model(const std::filesystem::path& path);

}  // namespace speechface::audio
