#pragma once
/// An allocator that default-initialises (for trivial types: leaves uninitialised) the
/// elements of a resized vector, for per-frame buffers that are overwritten before they are
/// read, so that they are not cleared first.

#include <memory>
#include <utility>

namespace morphox::detail {

template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  using std::allocator<T>::allocator;
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace morphox::detail
