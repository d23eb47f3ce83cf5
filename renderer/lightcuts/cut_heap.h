// The cut of a lightcut solve: a max-heap of cut entries on their error
// bound. A refined entry gives way to one of its children by one sift-down
// and only the other child is pushed (a pop and two pushes cost a third
// more). The storage is one buffer per thread and entry type, reused from
// pixel to pixel: at most one CutHeap<Entry> per thread at a time.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace bdlc {

// `Entry` orders by bound with operator<.
template <class Entry>
class CutHeap {
 public:
  CutHeap() : h_(Buffer()) { h_.clear(); }
  CutHeap(const CutHeap&) = delete;
  CutHeap& operator=(const CutHeap&) = delete;

  bool empty() const { return h_.empty(); }
  size_t size() const { return h_.size(); }
  const Entry& top() const { return h_.front(); }
  void Push(const Entry& e) {
    h_.push_back(e);
    std::push_heap(h_.begin(), h_.end());
  }
  void ReplaceTop(const Entry& e) {
    size_t i = 0, n = h_.size();
    for (;;) {
      size_t c = 2 * i + 1;
      if (c >= n) break;
      if (c + 1 < n && h_[c] < h_[c + 1]) ++c;
      if (!(e < h_[c])) break;
      h_[i] = h_[c];
      i = c;
    }
    h_[i] = e;
  }

 private:
  static std::vector<Entry>& Buffer() {
    thread_local std::vector<Entry> buffer;
    return buffer;
  }
  std::vector<Entry>& h_;
};

}  // namespace bdlc
