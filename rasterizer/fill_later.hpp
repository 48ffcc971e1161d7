// Big arrays sized first and then written, element by element, by parallel
// workers: resize() on them leaves the new elements uninitialized, so that
// no single thread walks (and page-faults) the whole memory first. The
// element type must be trivially copyable (an implicit-lifetime type: its
// objects need no constructor to run), and every element must be written
// before it is read.
#pragma once

#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace lw {

template <class T>
struct FillLater : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = FillLater<U>;
    };
    FillLater() = default;
    template <class U>
    FillLater(const FillLater<U>&) noexcept {}
    template <class U>
    void construct(U*) noexcept {  // resize(): nothing written
        static_assert(std::is_trivially_copyable_v<U>, "FillLater holds trivially copyable elements only");
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

template <class T>
using FilledLater = std::vector<T, FillLater<T>>;

}  // namespace lw
