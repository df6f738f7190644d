// The CLI's heap set-up (apps/mintime/huge_page_heap.cpp): the heap where the next allocations land
// is advised for huge pages, and allocation works as before. Each test runs in its own process
// (gtest_discover_tests), so the set-up meets a heap in its start-up state.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <sys/mman.h>

#include "huge_page_heap.hpp"

namespace {

/// The VmFlags of the mapping that holds `address`, from /proc/self/smaps ("" if none).
std::string flags_of_mapping(const void* address) {
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    unsigned long long start = 0, end = 0;
    if (std::sscanf(line.c_str(), "%llx-%llx ", &start, &end) == 2 &&
        line.find('-') < line.find(' ')) {
      inside = start <= at && at < end;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line.substr(8);
    }
  }
  return "";
}

/// Transparent huge pages on, and madvise allowed to ask for them (not, say, refused by seccomp).
bool kernel_has_transparent_huge_pages() {
  if (mintime::cli::transparent_huge_page_size() == 0) return false;
  constexpr std::size_t kSize = std::size_t{4} << 20;
  void* const scratch =
      mmap(nullptr, kSize, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (scratch == MAP_FAILED) return false;
  const bool advised = madvise(scratch, kSize, MADV_HUGEPAGE) == 0;
  munmap(scratch, kSize);
  return advised;
}

// Where the heap can be advised, the block allocated next lies in advised memory at the start of
// a huge page; where it cannot (no transparent huge pages, or madvise refused), nothing is
// advised. (The mappings are read from /proc/self/smaps: Linux only.)
TEST(HugePageHeap, AllocationsThatFollowLandInAdvisedMemory) {
  constexpr bool kSupported =
#if defined(__linux__) && defined(__GLIBC__) && UINTPTR_MAX > 0xffffffffu
      true;
#else
      false;
#endif
  const bool advisable = kSupported && kernel_has_transparent_huge_pages();
  void* const before = std::malloc(64 << 10);
  const std::string flags_before = flags_of_mapping(before);
  mintime::cli::prefer_huge_pages_for_heap();
  std::unique_ptr<char[]> block(new char[64 << 10]);
  std::memset(block.get(), 1, 64 << 10);
  const std::string flags = flags_of_mapping(block.get());
  ASSERT_FALSE(flags.empty()) << "no /proc/self/smaps entry for the heap";
  // "hg": advised with MADV_HUGEPAGE (proc(5)); the start-up heap's block is not.
  EXPECT_EQ(flags_before.find(" hg"), std::string::npos) << flags_before;
  if (!advisable) {
    EXPECT_EQ(flags.find(" hg"), std::string::npos) << flags;
    std::free(before);
    return;
  }
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
  // The first block after the set-up starts the advised region: at a huge page's start, past its
  // chunk header (no huge page left half used by a head taken too long).
  const auto huge = static_cast<std::uintptr_t>(mintime::cli::transparent_huge_page_size());
  ASSERT_GT(huge, 0u);
  const auto at = reinterpret_cast<std::uintptr_t>(block.get());
  EXPECT_LT(at % huge, 64u);
  // ... the first such start above `before`, which the heap's top had just given (a fresh process).
  const auto from = reinterpret_cast<std::uintptr_t>(before);
  EXPECT_GT(at, from);
  EXPECT_LT(at - from, huge + (128u << 10));
  std::free(before);
}

TEST(HugePageHeap, AllocationKeepsWorking) {
  mintime::cli::prefer_huge_pages_for_heap();
  mintime::cli::prefer_huge_pages_for_heap();  // twice: harmless
  std::mt19937 random(7);
  std::vector<std::vector<double>> blocks;
  for (int i = 0; i < 2000; ++i) {
    const std::size_t size = 1 + random() % 20000;
    blocks.emplace_back(size, static_cast<double>(i));
    if (random() % 3 == 0)
      blocks.erase(blocks.begin() + static_cast<long>(random() % blocks.size()));
  }
  for (const auto& block : blocks) {
    ASSERT_FALSE(block.empty());
    EXPECT_EQ(block.front(), block.back());
  }
  std::vector<char> large(std::size_t{80} << 20, 'x');  // beyond the heap's mmap threshold
  EXPECT_EQ(large[large.size() - 1], 'x');
}

}  // namespace
