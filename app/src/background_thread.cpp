#include "background_thread.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace speechface::app {

void run_this_thread_in_background() {
  // On Linux a nice value belongs to each thread: PRIO_PROCESS with a
  // thread's id reads and sets that thread's alone.
  const auto tid = static_cast<id_t>(gettid());
  errno = 0;
  const int now = getpriority(PRIO_PROCESS, tid);  // -1 may be a nice value
  if (errno != 0) return;
  setpriority(PRIO_PROCESS, tid, std::min(now + kBackgroundNice, 19));
}

}  // namespace speechface::app
