#include "job_queue.h"

#include <exception>

#include "background_thread.h"
#include "thread_name.h"

namespace speechface::app {

JobQueue::JobQueue(std::string thread_name, Failed failed, Priority priority)
    : thread_name_(std::move(thread_name)),
      failed_(std::move(failed)),
      priority_(priority),
      thread_([this] { loop(); }) {}

JobQueue::~JobQueue() {
  stop();
}

void JobQueue::post(std::string name, std::function<void()> job) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    jobs_.emplace_back(std::move(name), std::move(job));
  }
  cv_.notify_one();
}

std::string JobQueue::running() const {
  std::lock_guard lock(mutex_);
  return running_;
}

void JobQueue::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    jobs_.clear();
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void JobQueue::loop() {
  name_this_thread(thread_name_);
  if (priority_ == Priority::kBackground) run_this_thread_in_background();
  for (;;) {
    std::pair<std::string, std::function<void()>> job;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return !jobs_.empty() || stopping_; });
      if (stopping_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
      running_ = job.first;
    }
    try {
      job.second();
    } catch (const std::exception& e) {
      failed_(job.first, e.what());
    }
    std::lock_guard lock(mutex_);
    running_.clear();
  }
}

}  // namespace speechface::app
