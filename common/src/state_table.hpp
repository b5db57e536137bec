// A map from space-time state keys to node indices for the searches of CBS's low level and its
// reasoning (internal to mrp_common): an open-addressing hash table whose generation stamp
// replaces clearing, sized to the states a search generates (a table indexed by every (tick,
// cell) up to the search's bound was most of the time on warehouse K = 50, zeroing memory the
// search never touched). Meant to be reused, one per thread.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrp::cbs {

class StateTable {
 public:
  /// Forgets every key.
  void reset() {
    used_ = 0;
    if (++generation_ == 0) {  // the stamps wrapped: forget them for real
      std::fill(entries_.begin(), entries_.end(), Entry{});
      generation_ = 1;
    }
    if (entries_.empty()) entries_.resize(std::size_t{1} << 12);
  }
  /// The slot of `key` (-1 if new); valid until the next call.
  int& slot(std::uint64_t key) {
    if (2 * (used_ + 1) > entries_.size()) grow();
    return find(key);
  }
  /// Inserts `key`; false if it was there already.
  bool insert(std::uint64_t key) {
    int& s = slot(key);
    if (s >= 0) return false;
    s = 0;
    return true;
  }

 private:
  struct Entry {
    std::uint64_t key = 0;
    std::uint32_t stamp = 0;
    int index = -1;
  };
  int& find(std::uint64_t key) {
    const std::size_t mask = entries_.size() - 1;
    for (std::size_t i = (key * 0x9e3779b97f4a7c15ULL) >> 20 & mask;; i = (i + 1) & mask) {
      Entry& e = entries_[i];
      if (e.stamp != generation_) {
        e = {key, generation_, -1};
        ++used_;
        return e.index;
      }
      if (e.key == key) return e.index;
    }
  }
  void grow() {
    std::vector<Entry> old(entries_.size() * 2);
    old.swap(entries_);
    used_ = 0;
    for (const Entry& e : old) {
      if (e.stamp == generation_) find(e.key) = e.index;
    }
  }
  std::uint32_t generation_ = 0;
  std::size_t used_ = 0;
  std::vector<Entry> entries_;  // a power of two, at most half full
};

}  // namespace mrp::cbs
