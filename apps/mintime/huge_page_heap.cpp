#include "huge_page_heap.hpp"

#include <cstdint>
#include <cstdlib>  // defines __GLIBC__ where glibc is the C library

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace mintime::cli {

#if defined(__linux__) && defined(__GLIBC__)
void prefer_huge_pages_for_heap() {
  constexpr std::size_t kHugePage = std::size_t{2} << 20, kGrowth = std::size_t{16} << 20;
  // Everything but very large blocks on the one heap, grown in steps of kGrowth and never
  // trimmed, so the region advised below is where allocations land and stays mapped.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_TOP_PAD, static_cast<int>(kGrowth));
  // A block larger than any free one is carved from the start of the heap's top: there, after the
  // heap has grown by kGrowth, the next allocations land.
  void* volatile probe = std::malloc(kGrowth / 2);
  char* const top = static_cast<char*>(probe);
  std::free(probe);
  char* const after = static_cast<char*>(sbrk(0));
  const auto start = reinterpret_cast<std::uintptr_t>(top);
  char* const aligned = reinterpret_cast<char*>((start + kHugePage - 1) & ~(kHugePage - 1));
  if (after == reinterpret_cast<char*>(-1) || top == nullptr || after <= aligned + kHugePage)
    return;
  if (madvise(aligned, static_cast<std::size_t>(after - aligned), MADV_HUGEPAGE) != 0) return;
  // The unaligned head of the top taken once and never touched (virtual memory only), so that the
  // allocations that follow start in the huge pages. (The next block's header goes just before
  // `aligned`: at most one small page of the head is touched.)
  const auto head_size = static_cast<std::size_t>(aligned - top);
  if (head_size <= 4 * sizeof(void*)) return;
  void* volatile head = std::malloc(head_size - 2 * sizeof(void*));
  static_cast<void>(head);
}
#else
void prefer_huge_pages_for_heap() {}
#endif

}  // namespace mintime::cli
