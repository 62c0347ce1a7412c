// Names the calling thread as top -H, ps -L, gdb and perf show it, so an
// operator can tell the panel's threads apart ("sf-vision", "sf-camera-0").
// Linux keeps 15 characters; longer names are cut.
#pragma once

#include <string>

namespace speechface::app {

void name_this_thread(const std::string& name);

}  // namespace speechface::app
