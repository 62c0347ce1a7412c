// For tests that drive a LiveSession as the panel does: a quiet simulated rig
// and waiting for what the snapshot shows.
#pragma once

#include <chrono>
#include <string>
#include <thread>

#include "live_session.h"
#include "test_paths.h"

namespace speechface::test {

// Waits until `done(snapshot)` or the timeout; returns the last snapshot.
template <class F>
ui::PanelSnapshot wait_for(app::LiveSession& s, F done, std::chrono::seconds timeout) {
  ui::PanelSnapshot snap;
  const auto until = std::chrono::steady_clock::now() + timeout;
  do {
    s.snapshot(snap);
    if (done(snap)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  } while (std::chrono::steady_clock::now() < until);
  return snap;
}

// Holds the pictures (H); the snapshot once they are held.
inline ui::PanelSnapshot hold_pictures(app::LiveSession& s) {
  s.handle(ui::HoldPictures{true});
  return wait_for(
      s, [](const ui::PanelSnapshot& snap) { return snap.pictures_held; }, std::chrono::seconds(5));
}

// A live session on the simulated rig, markers unplaced and lip-sync off.
inline app::LiveOptions quiet_simulated_rig(const std::string& name) {
  app::LiveOptions o;
  o.session_dir = fresh_temp_dir(name);
  o.place_markers_from_simulation = false;
  o.live_on_start = false;
  return o;
}

}  // namespace speechface::test
