// CallWorker: jobs run off the posting thread, in order, and stop() drops the queued ones.
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "mbot_rviz/call_worker.h"

using mbot_rviz::CallWorker;

namespace {
template <class Pred>
bool waitUntil(Pred pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}
}  // namespace

TEST(CallWorker, RunsJobsInOrderOnAnotherThread) {
  CallWorker w;
  std::mutex m;
  std::vector<int> order;
  std::vector<std::thread::id> threads;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(w.post([&, i] {
      std::lock_guard<std::mutex> lock(m);
      order.push_back(i);
      threads.push_back(std::this_thread::get_id());
    }));
  }
  ASSERT_TRUE(waitUntil([&] { return w.pending() == 0; }, 5.0));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4}));
  for (const auto& id : threads) EXPECT_NE(id, std::this_thread::get_id());
}

TEST(CallWorker, PostReturnsWhileAJobBlocks) {
  CallWorker w;
  std::atomic<bool> release{false}, second{false};
  w.post([&] { waitUntil([&] { return release.load(); }, 10.0); });
  w.post([&] { second = true; });  // queued behind the blocked one; post itself did not wait
  EXPECT_EQ(w.pending(), 2u);
  EXPECT_FALSE(second.load());
  release = true;
  EXPECT_TRUE(waitUntil([&] { return second.load(); }, 5.0));
}

TEST(CallWorker, AThrowingJobDoesNotEndTheWorker) {
  CallWorker w;
  std::atomic<bool> ran{false};
  w.post([] { throw std::runtime_error("boom"); });
  w.post([&] { ran = true; });
  EXPECT_TRUE(waitUntil([&] { return ran.load(); }, 5.0));
}

TEST(CallWorker, StopDropsQueuedJobsAndRefusesNewOnes) {
  std::atomic<bool> started{false}, release{false}, dropped_ran{false};
  CallWorker w;
  w.post([&] {
    started = true;
    waitUntil([&] { return release.load(); }, 10.0);
  });
  w.post([&] { dropped_ran = true; });
  ASSERT_TRUE(waitUntil([&] { return started.load(); }, 5.0));
  std::thread releaser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    release = true;
  });
  w.stop();  // waits for the running job, drops the queued one
  releaser.join();
  EXPECT_FALSE(dropped_ran.load());
  EXPECT_FALSE(w.post([] {}));
}
