// Big blocks on transparent huge pages. The kernel here backs anonymous
// memory with 2 MiB pages only where asked (THP "madvise" mode), so every
// 4 KiB page of a fresh array costs a page fault: 59k of them on the 1M
// knot, a quarter of its CPU time. The command line's global operator new
// puts each block of 4 MiB or more at a 2 MiB boundary and asks for huge
// pages there (madvise is only advice: where the kernel gives none, nothing
// changes). Blocks still come from malloc and go back to it, so the
// sanitizers and valgrind see every one. Not in sanitizer builds: their own
// operator new reports mismatched deletes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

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
