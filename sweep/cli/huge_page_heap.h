// The main heap of an `sssp` process on a transparent huge page.
//
// One deck run as its own process (`sssp run`) touches about a hundred fresh
// 4 KiB pages of heap: five $DATA1 sets of 44 KB, the trajectory inputs and
// the readers' maps. Each first touch is a page fault, and on a virtual
// machine a fault that needs a fresh page is dear: about 9 µs on the two-core
// VM of docs/performance.md, where one 2 MiB transparent huge page costs about
// 150 µs for all of them. So before anything else is allocated the CLI asks
// glibc's allocator to grow its main heap past a huge-page boundary, keeps the
// heap below that boundary out of use, and asks the kernel for huge pages
// above it (madvise MADV_HUGEPAGE). The allocator stays glibc's: where its
// next blocks lie and two of its thresholds change (mmap and trim, both
// 8 MiB, so the huge page is never given back), no result does, and the
// process holds 2 MiB more memory.
//
// The kernel decides: with /sys/kernel/mm/transparent_hugepage/enabled at
// "never", or with no huge page free, the heap stays on 4 KiB pages. The
// environment variable SSSP_SMALL_PAGE_HEAP=1 leaves the heap alone (for
// measuring the difference: scripts/bench).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sssp::cli {

/// Whether a sanitizer brings its own allocator into this build (its heap is
/// not glibc's, and is left alone).
inline constexpr bool kSanitizerAllocator =
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

/// What PlaceHeapOnHugePages did.
enum class HugePageHeapOutcome {
  kPlaced,           //!< the heap from `begin` on is marked for huge pages
  kSwitchedOff,      //!< SSSP_SMALL_PAGE_HEAP=1: nothing done
  kNotGlibc,         //!< the allocator is not glibc's (a sanitizer's, another libc)
  kNoHugePages,      //!< the kernel offers no transparent huge pages
  kHeapNotExtended,  //!< the heap did not grow in place past the boundary
  kAdviceRefused,    //!< madvise(MADV_HUGEPAGE) failed
};

struct HugePageHeap {
  HugePageHeapOutcome outcome = HugePageHeapOutcome::kSwitchedOff;
  std::uintptr_t begin = 0;         //!< first byte marked for huge pages, a huge-page boundary
  std::size_t bytes = 0;            //!< bytes marked, whole huge pages
  std::size_t huge_page_bytes = 0;  //!< the kernel's huge page (hpage_pmd_size); 0 if none
};

/// Places what the main heap hands out next on huge pages; the first
/// statement of main after the answers that allocate nothing. Call it once.
HugePageHeap PlaceHeapOnHugePages();

}  // namespace sssp::cli
