#include "capture/sentence_script.h"

#include <fstream>
#include <stdexcept>

namespace speechface::capture {

std::vector<std::string> read_sentence_script(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the sentence script");
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    const auto e = line.find_last_not_of(" \t\r");
    out.push_back(line.substr(b, e - b + 1));
  }
  if (out.empty()) throw std::runtime_error(path.string() + ": the script holds no sentence");
  return out;
}

}  // namespace speechface::capture
