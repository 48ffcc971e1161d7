// Memory for one batch job. This VM backs a fresh 4 KiB page with about
// 1 ms of kernel time a MB (a 2 MiB huge page: 0.1-0.2 ms a MB), and the
// kernel gives huge pages only where asked (THP "madvise" mode). So:
// - setup_memory (main's first call): freed memory is kept for reuse, not
//   returned to the kernel; one malloc arena serves every thread, so what a
//   worker frees the main thread reuses; and the heap is grown at once by
//   512 MiB of address space marked for huge pages (nothing is touched:
//   pages are made when first written), so every block, small or big,
//   comes from huge pages. Engine: page faults 8.7k -> 0.9k, system time
//   39 -> 21 ms, wall 236 -> 209 ms (median of 15).
// - The command line's global operator new puts each block of 2 MiB or more
//   at a 2 MiB boundary and asks for huge pages there: for blocks beyond
//   the reserve (the 1M knot had 59k page faults without it, a quarter of
//   its CPU time).
// madvise is only advice: where the kernel gives none, nothing changes.
// Blocks still come from malloc and go back to it, so the sanitizers and
// valgrind see every one. Not in sanitizer builds: their own operator new
// reports mismatched deletes, and their allocator is not glibc's.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <malloc.h>

#include <sys/mman.h>
#include <unistd.h>

#include "commands.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
#define LW_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LW_SANITIZED 1
#endif

#ifndef LW_SANITIZED
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kBig = std::size_t(2) << 20;

void* allocate(std::size_t n) {
    for (;;) {
        void* p = nullptr;
        if (n >= kBig) {
            if (posix_memalign(&p, kHugePage, n) == 0) {
                madvise(p, (n + 4095) & ~std::size_t(4095), MADV_HUGEPAGE);
                return p;
            }
        } else if ((p = std::malloc(n ? n : 1)) != nullptr) {
            return p;
        }
        std::new_handler h = std::get_new_handler();
        if (!h) throw std::bad_alloc();
        h();
    }
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace lwcli {

void setup_memory() {
    mallopt(M_MMAP_THRESHOLD, 1 << 30);  // big blocks from the heap too, reused when freed
    mallopt(M_TRIM_THRESHOLD, 1 << 30);  // freed memory stays for the next stage
    mallopt(M_ARENA_MAX, 1);             // one heap for all threads (workers allocate per chunk, not per item)
#ifndef LW_SANITIZED
    // The reserve: the heap's next growth is padded by it (address space
    // only), and madvise marks the heap up to its new end. (Under valgrind
    // malloc is not glibc's: the heap does not grow, and nothing changes.)
    constexpr std::size_t kReserve = std::size_t(512) << 20;
    mallopt(M_TOP_PAD, int(kReserve));
    if (void* first = std::malloc(std::size_t(256) << 10)) {
        const std::uintptr_t lo = (reinterpret_cast<std::uintptr_t>(first) + kHugePage - 1) & ~(kHugePage - 1);
        const std::uintptr_t hi = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHugePage - 1);
        if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
        std::free(first);
    }
#endif
}

}  // namespace lwcli
