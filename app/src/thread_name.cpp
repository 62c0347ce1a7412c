#include "thread_name.h"

#include <pthread.h>

namespace speechface::app {

void name_this_thread(const std::string& name) {
  // A name the kernel refuses leaves the thread as it was: it only helps debugging.
  pthread_setname_np(pthread_self(), name.substr(0, 15).c_str());
}

}  // namespace speechface::app
