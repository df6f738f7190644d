#pragma once

namespace mintime::cli {

/// Asks for the process heap to be backed by transparent huge pages (Linux, glibc; elsewhere, or
/// where the kernel says no, nothing changes). A solve's working set is a few MiB of fresh heap,
/// and on virtual machines each first touch of a 4 KiB page can cost ~9 us: paper 001's
/// continuation faulted ~400 pages, a third of a one-off `mintime solve`. Call it first in main,
/// before the heap has grown. The heap is then kept (no trimming) for the life of the process.
void prefer_huge_pages_for_heap();

}  // namespace mintime::cli
