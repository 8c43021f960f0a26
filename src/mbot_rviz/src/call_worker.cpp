#include "mbot_rviz/call_worker.h"

#include <exception>
#include <utility>

namespace mbot_rviz {

CallWorker::CallWorker() : thread_([this] { run(); }) {}

CallWorker::~CallWorker() { stop(); }

bool CallWorker::post(Job job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return false;
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
  return true;
}

size_t CallWorker::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return jobs_.size() + (running_job_ ? 1 : 0);
}

void CallWorker::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    jobs_.clear();
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void CallWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
    if (stopping_) return;
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    running_job_ = true;
    lock.unlock();
    try {
      job();
    } catch (const std::exception&) {
      // a job reports its own failures; one that throws must not end the worker
    }
    lock.lock();
    running_job_ = false;
  }
}

}  // namespace mbot_rviz
