// Lowers the calling thread's scheduling priority, five nice steps below the
// rest of the application, for threads whose work may wait a little when the
// CPU is short: the live tracker, the simulated rig's cameras (which draw
// each frame) and the model's jobs (tracking takes, training, evaluating). On
// a loaded machine they then yield to the panel's frame and to the audio,
// whose lateness shows; with CPU to spare nothing changes.
// Threads started by a lowered thread inherit its priority, and only a
// privileged user may raise it again: a thread that starts capture or
// recording threads (the session's and the devices' job queues) must not be
// lowered. Any user may lower a priority; a refusal leaves the thread as it
// was.
#pragma once

namespace speechface::app {

inline constexpr int kBackgroundNice = 5;

void run_this_thread_in_background();

}  // namespace speechface::app
