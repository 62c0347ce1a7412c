// Work run one job at a time, in the order posted, on a thread the queue owns.
// The live session has three: its model's jobs (tracking, training,
// evaluating), on a lowered thread; its session jobs (recording,
// calibrating); and its device changes. None waits behind another's.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace speechface::app {

class JobQueue {
 public:
  // `failed` hears of a job that threw: its name and what it said. The
  // thread is called `thread_name` (thread_name.h). A kBackground queue
  // runs its jobs below the application's priority (background_thread.h): it
  // must not be given jobs that start capture or recording threads.
  using Failed = std::function<void(const std::string& job, const std::string& why)>;
  enum class Priority { kApplication, kBackground };
  JobQueue(std::string thread_name, Failed failed, Priority priority = Priority::kApplication);
  ~JobQueue();  // stop()
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  void post(std::string name, std::function<void()> job);
  // The name of the job running now, or "".
  std::string running() const;
  // Lets the running job finish, drops the others and joins the thread.
  void stop();

 private:
  void loop();

  std::string thread_name_;
  Failed failed_;
  Priority priority_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<std::string, std::function<void()>>> jobs_;
  std::string running_;
  bool stopping_ = false;
  std::thread thread_;  // last: starts once the rest is there
};

}  // namespace speechface::app
