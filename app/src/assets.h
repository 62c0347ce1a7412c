// Run-time files the application loads (assets/): sentence scripts, shaders,
// the face model. Found in $SPEECHFACE_ASSETS, else the source tree's assets/.
#pragma once

#include <filesystem>
#include <string>

namespace speechface::app {

// The path of an asset; throws naming where it looked when it is missing.
std::filesystem::path asset_path(const std::string& relative);

// Where the application keeps what it makes for itself (the demo corpus and
// model): $XDG_CACHE_HOME/speechface or ~/.cache/speechface.
std::filesystem::path cache_dir();

}  // namespace speechface::app
