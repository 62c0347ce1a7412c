// take.json in and out (private to capture).
#pragma once

#include <filesystem>

#include "capture/take.h"

namespace speechface::capture::detail {

// Written to a temporary file and renamed, so a crash never leaves half a file.
void write_take_json(const std::filesystem::path& path, const TakeInfo& info);
TakeInfo read_take_json(const std::filesystem::path& path);

}  // namespace speechface::capture::detail
