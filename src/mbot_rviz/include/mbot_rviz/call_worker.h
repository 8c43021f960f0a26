// One worker thread with a job queue: the panel's service and action calls run here, never on
// rviz's GUI thread. Jobs run one after the other in the order they were posted. No ROS, no Qt.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace mbot_rviz {

class CallWorker {
 public:
  using Job = std::function<void()>;

  CallWorker();
  /// Drops the jobs not yet started, waits for the running one, joins the thread.
  ~CallWorker();
  CallWorker(const CallWorker&) = delete;
  CallWorker& operator=(const CallWorker&) = delete;

  /// Queues a job; returns at once. False (job dropped) after stop().
  bool post(Job job);
  /// Jobs queued or running.
  size_t pending() const;
  /// Stops taking jobs, drops the queued ones, waits for the running one.
  void stop();

 private:
  void run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  bool running_job_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace mbot_rviz
