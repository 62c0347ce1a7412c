// A file written whole or not at all (take.json, model files): the bytes go
// to `<path>.part`, renamed to `path` once written, so a file that is there is
// complete and a failed write leaves the one before. Throws, naming the file,
// when it cannot be made or written (the part is then removed). Line by line,
// capture::LineFile does the same.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string_view>

namespace speechface::capture {

void write_file_whole(const std::filesystem::path& path,
                      std::initializer_list<std::string_view> parts);

}  // namespace speechface::capture
