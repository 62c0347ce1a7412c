#include "test_paths.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace speechface::test {

std::filesystem::path shared_data() {
  if (const char* env = std::getenv("SPEECHFACE_SHARED_DATA")) return env;
  return SPEECHFACE_SHARED_DATA;
}

std::filesystem::path shared_file(const std::string& relative) {
  const auto p = shared_data() / relative;
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

std::filesystem::path assets_dir() {
  return SPEECHFACE_ASSETS_DIR;
}
std::filesystem::path speechface_binary() {
  return SPEECHFACE_BINARY;
}

std::filesystem::path fresh_temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("speechface-test-" + tag + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), {}};
}

CommandResult run_command(const std::string& command_line) {
  CommandResult r;
  FILE* p = popen((command_line + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace speechface::test
