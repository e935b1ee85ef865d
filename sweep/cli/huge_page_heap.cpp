#include "sweep/cli/huge_page_heap.h"

#include <cstdlib>
#include <cstring>
#include <string_view>

#if defined(__linux__) && defined(__GLIBC__)
#include <fcntl.h>
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#define SSSP_GLIBC_HEAP 1
#endif

namespace sssp::cli {
namespace {

bool SwitchedOff() {
  const char* value = std::getenv("SSSP_SMALL_PAGE_HEAP");
  return value != nullptr && std::string_view(value) == "1";
}

#ifdef SSSP_GLIBC_HEAP

// Reads a small sysfs file without the heap (nothing may be allocated before
// the heap is placed). Returns the bytes read, 0 if none.
std::size_t ReadSmallFile(const char* path, char* buffer, std::size_t capacity) {
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  const ssize_t got = ::read(fd, buffer, capacity - 1);
  ::close(fd);
  if (got <= 0) return 0;
  buffer[got] = '\0';
  return static_cast<std::size_t>(got);
}

// The kernel's transparent huge page in bytes; 0 when it offers none (not
// built in, or "never").
std::size_t OfferedHugePageBytes() {
  char text[128];
  if (ReadSmallFile("/sys/kernel/mm/transparent_hugepage/enabled", text, sizeof text) == 0 ||
      std::strstr(text, "[never]") != nullptr) {
    return 0;
  }
  if (ReadSmallFile("/sys/kernel/mm/transparent_hugepage/hpage_pmd_size", text, sizeof text) == 0) {
    return 0;
  }
  const unsigned long long bytes = std::strtoull(text, nullptr, 10);
  // A power of two of at least a page, or not understood.
  if (bytes < 4096 || (bytes & (bytes - 1)) != 0) return 0;
  return static_cast<std::size_t>(bytes);
}

std::uintptr_t HeapEnd() { return reinterpret_cast<std::uintptr_t>(::sbrk(0)); }

#endif

}  // namespace

HugePageHeap PlaceHeapOnHugePages() {
  HugePageHeap heap;
  if (SwitchedOff()) return heap;
  heap.outcome = HugePageHeapOutcome::kNotGlibc;
  if (kSanitizerAllocator) return heap;
#ifdef SSSP_GLIBC_HEAP
  const std::size_t huge = OfferedHugePageBytes();
  heap.huge_page_bytes = huge;
  heap.outcome = HugePageHeapOutcome::kNoHugePages;
  if (huge == 0) return heap;

  // The main arena exists, with its per-thread cache, before its top is read.
  void* volatile probe = std::malloc(1);
  std::free(probe);

  // glibc's main heap ends in its top chunk, [top, end). A block that takes
  // all of the top up to 16 bytes below the next huge-page boundary past
  // `end` makes the heap grow in place (brk), and leaves the new top's header
  // in those 16 bytes, on the last 4 KiB page below the boundary: so nothing
  // above the boundary is touched before the kernel is asked for huge pages
  // there, and the next block from the top begins at the boundary. The block
  // itself is address space only: its pages past the old end are never
  // touched, so they take no memory.
  constexpr std::size_t kChunkHeaderBytes = 2 * sizeof(std::size_t);  // prev_size, size
  const std::uintptr_t end = HeapEnd();
  const std::size_t top_bytes = mallinfo2().keepcost;
  const std::uintptr_t top = end - top_bytes;
  const std::uintptr_t begin = (end + kChunkHeaderBytes + huge - 1) & ~(huge - 1);
  const std::size_t filler_chunk_bytes = begin - kChunkHeaderBytes - top;
  // The block must come from the heap, not from mmap; a free must never give
  // the top's pages back (brk shrunk) while the huge page holds them; and
  // the growth must reach at least one whole huge page past the boundary.
  const std::size_t mmap_threshold = 4 * huge;
  if (top_bytes == 0 || top_bytes > end || filler_chunk_bytes >= mmap_threshold / 2) {
    heap.outcome = HugePageHeapOutcome::kHeapNotExtended;
    return heap;
  }
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(mmap_threshold));
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(4 * huge));
  mallopt(M_TOP_PAD, static_cast<int>(huge));
  // A request of n bytes takes a chunk of n + sizeof(size_t) rounded up to 16.
  void* filler = std::malloc(filler_chunk_bytes - sizeof(std::size_t));
  mallopt(M_TOP_PAD, 128 * 1024);  // mallopt(3)'s default, for what grows later
  const std::uintptr_t grown_end = HeapEnd();
  const bool in_place = filler != nullptr &&
                        reinterpret_cast<std::uintptr_t>(filler) == top + kChunkHeaderBytes &&
                        grown_end - mallinfo2().keepcost == begin - kChunkHeaderBytes;
  const std::uintptr_t marked_end = grown_end & ~(huge - 1);
  if (!in_place || marked_end <= begin) {
    std::free(filler);
    heap.outcome = HugePageHeapOutcome::kHeapNotExtended;
    return heap;
  }
  if (::madvise(reinterpret_cast<void*>(begin), marked_end - begin, MADV_HUGEPAGE) != 0) {
    heap.outcome = HugePageHeapOutcome::kAdviceRefused;
    return heap;
  }
  heap.outcome = HugePageHeapOutcome::kPlaced;
  heap.begin = begin;
  heap.bytes = marked_end - begin;
#endif
  return heap;
}

}  // namespace sssp::cli
