// Radix heap: a monotone priority queue of (uint64 key, int32 value) (Ahuja et al. 1990).
// Keys pushed must not be smaller than the last popped key; smaller keys are raised to it.
// Push O(1), pop amortised O(log C). Core library: no ROS.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace mbot_planner {

class RadixHeap {
 public:
  void clear() {
    for (auto& b : buckets_) b.clear();
    last_ = 0;
    size_ = 0;
  }
  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  uint64_t lastKey() const { return last_; }

  /// Returns the key actually stored (max(key, last popped key)).
  uint64_t push(uint64_t key, int32_t value) {
    if (key < last_) key = last_;
    buckets_[bucketOf(key)].emplace_back(key, value);
    ++size_;
    return key;
  }

  /// Smallest (key, value); the heap must not be empty.
  std::pair<uint64_t, int32_t> pop() {
    if (buckets_[0].empty()) {
      size_t i = 1;
      while (buckets_[i].empty()) ++i;
      auto& b = buckets_[i];
      uint64_t m = b[0].first;
      for (const auto& e : b) m = e.first < m ? e.first : m;
      last_ = m;
      for (const auto& e : b) buckets_[bucketOf(e.first)].push_back(e);
      b.clear();
    }
    const auto e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return e;
  }

 private:
  size_t bucketOf(uint64_t key) const { return key == last_ ? 0 : 64 - __builtin_clzll(key ^ last_); }

  std::vector<std::pair<uint64_t, int32_t>> buckets_[65];
  uint64_t last_ = 0;
  size_t size_ = 0;
};

}  // namespace mbot_planner
