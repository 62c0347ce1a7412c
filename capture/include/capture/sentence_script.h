// Sentence scripts: what the speaker reads, one take per sentence and
// repetition. Text files with one sentence per line; blank lines and lines
// starting with '#' are skipped.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace speechface::capture {

// Throws naming the file when it cannot be read or holds no sentence.
std::vector<std::string> read_sentence_script(const std::filesystem::path& path);

}  // namespace speechface::capture
