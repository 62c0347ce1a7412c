// Where tests find things: the shared real data (optional, tests skip without
// it), the assets folder and the built `speechface` executable.
#pragma once

#include <filesystem>
#include <string>

namespace speechface::test {

// ../shared/data, or $SPEECHFACE_SHARED_DATA when set.
std::filesystem::path shared_data();
// shared_data() / relative, or an empty path when it does not exist.
std::filesystem::path shared_file(const std::string& relative);
std::filesystem::path assets_dir();
std::filesystem::path speechface_binary();
// A fresh empty directory under the system temp dir, unique per call.
std::filesystem::path fresh_temp_dir(const std::string& tag);
// A file's whole text; empty when it cannot be read.
std::string read_text(const std::filesystem::path& file);

// Result of running a command through the shell.
struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};
CommandResult run_command(const std::string& command_line);

}  // namespace speechface::test

// Skips the test with a message naming the folder when shared data is missing.
#define SPEECHFACE_REQUIRE_SHARED(path_var, relative)                                  \
  const std::filesystem::path path_var = ::speechface::test::shared_file(relative);    \
  if (path_var.empty()) {                                                              \
    GTEST_SKIP() << "shared data " << (::speechface::test::shared_data() / (relative)) \
                 << " is absent (see ../shared/data/README.md)";                       \
  }
