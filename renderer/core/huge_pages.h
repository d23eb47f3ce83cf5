// Moves a large, built-once array onto transparent huge pages (Linux, where
// the kernel grants them on request: THP "madvise" mode). A light tree and
// its VPLs at 10^6 span a quarter of a gigabyte read at random; with 4 KB
// pages nearly every access also misses the TLB.
#pragma once

#include <cstdint>
#include <vector>

#include <sys/mman.h>

namespace bdlc {

template <typename T>
void MoveToHugePages(std::vector<T>* v) {
  constexpr size_t kHuge = size_t(2) << 20;
  size_t bytes = v->size() * sizeof(T);
  if (bytes < 2 * kHuge) return;
  std::vector<T> moved;
  moved.reserve(v->size());  // a fresh mapping, untouched: advise before the copy faults it in
  uintptr_t begin = (reinterpret_cast<uintptr_t>(moved.data()) + kHuge - 1) & ~(kHuge - 1);
  uintptr_t end = (reinterpret_cast<uintptr_t>(moved.data()) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  moved.assign(v->begin(), v->end());
  v->swap(moved);
}

}  // namespace bdlc
