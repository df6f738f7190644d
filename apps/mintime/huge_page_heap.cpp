#include "huge_page_heap.hpp"

#include <cstdint>
#include <cstdlib>  // defines __GLIBC__ where glibc is the C library
#include <fstream>
#include <string>

#if defined(__linux__) && defined(__GLIBC__) && !defined(__UCLIBC__) && UINTPTR_MAX > 0xffffffffu
#define MINTIME_HUGE_PAGE_HEAP 1
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace mintime::cli {

unsigned long long transparent_huge_page_size() {
  std::ifstream enabled("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  if (!std::getline(enabled, modes) || modes.find("[never]") != std::string::npos) return 0;
  std::ifstream file("/sys/kernel/mm/transparent_hugepage/hpage_pmd_size");
  unsigned long long size = 0;
  return file >> size ? size : 0;
}

#ifdef MINTIME_HUGE_PAGE_HEAP
namespace {

/// The head taken below, kept reachable (for leak checkers) and volatile (so that it is taken).
void* volatile head_block = nullptr;

}  // namespace

void prefer_huge_pages_for_heap() {
  constexpr std::uintptr_t kGrowth = std::uintptr_t{16} << 20;
  const auto huge = static_cast<std::uintptr_t>(transparent_huge_page_size());
  if (huge == 0 || (huge & (huge - 1)) != 0 || huge > kGrowth / 4) return;
  // Everything but very large blocks on the one heap, grown in steps of kGrowth and never
  // trimmed (-1), so that the region advised below is where allocations land and stays mapped.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_TOP_PAD, static_cast<int>(kGrowth));
  // A block larger than any free one is carved from the start of the heap's top: there, after the
  // heap has grown by kGrowth, the next allocations land. (Its end leaves a chunk header in the
  // region, so that one huge page's range stays on small pages.)
  void* volatile probe = std::malloc(kGrowth / 2);
  const auto top = reinterpret_cast<std::uintptr_t>(probe);
  std::free(probe);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // Not carved from the brk heap just grown (an mmap fallback, another allocator): leave it.
  if (top == 0 || end == static_cast<std::uintptr_t>(-1) || !(top < end) ||
      end - top > kGrowth + kGrowth / 2 + huge)
    return;
  const std::uintptr_t aligned = (top + huge - 1) & ~(huge - 1);
  if (end <= aligned + huge) return;
  if (madvise(reinterpret_cast<void*>(aligned), end - aligned, MADV_HUGEPAGE) != 0) return;
  // The unaligned head of the top taken once and never touched (virtual memory only), so that the
  // allocations that follow start in the huge pages. (The next block's header goes just before
  // `aligned`: at most one small page of the head is touched.)
  const std::uintptr_t head_size = aligned - top;
  if (head_size <= 4 * sizeof(void*)) return;
  head_block = std::malloc(head_size - 2 * sizeof(void*));
}
#else
void prefer_huge_pages_for_heap() {}
#endif

}  // namespace mintime::cli
