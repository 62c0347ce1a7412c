#include "assets.h"

#include <cstdlib>
#include <stdexcept>

namespace speechface::app {

std::filesystem::path asset_path(const std::string& relative) {
  const char* env = std::getenv("SPEECHFACE_ASSETS");
  const std::filesystem::path root = env ? env : SPEECHFACE_ASSETS_DIR;
  const auto p = root / relative;
  if (!std::filesystem::exists(p)) {
    throw std::runtime_error("asset " + p.string() +
                             " is missing (set SPEECHFACE_ASSETS to the assets folder)");
  }
  return p;
}

std::filesystem::path cache_dir() {
  std::filesystem::path root;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    root = xdg;
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    root = std::filesystem::path(home) / ".cache";
  } else {
    root = std::filesystem::temp_directory_path();
  }
  return root / "speechface";
}

}  // namespace speechface::app
