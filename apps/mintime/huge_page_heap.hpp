#pragma once

namespace mintime::cli {

/// Asks for the process heap to be backed by transparent huge pages (64-bit Linux with glibc and
/// transparent huge pages; elsewhere nothing changes). A solve's working set is a few MiB of
/// fresh heap, and on virtual machines each first touch of a 4 KiB page can cost ~9 us: paper
/// 001's continuation faulted ~400 pages, a third of a one-off `mintime solve`. Call it first in
/// main, before the heap has grown. Where it runs, glibc's allocator keeps blocks up to 32 MiB on
/// the heap, grows it in 16 MiB steps and never trims it, for the life of the process; the first
/// such step (about 24 MiB) is advised for huge pages, later growth is not.
void prefer_huge_pages_for_heap();

/// The kernel's transparent huge page size in bytes (2 MiB on x86-64), 0 where it has none or has
/// them turned off (`never`).
unsigned long long transparent_huge_page_size();

}  // namespace mintime::cli
