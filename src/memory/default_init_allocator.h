#pragma once
// An allocator whose construct() without arguments default-initialises
// instead of value-initialising: a std::vector of a trivial struct then
// grows by emplace_back() without zeroing the new element first, for
// callers that write every field themselves (the rasterizer's tile
// entries: GCC zeroed each 120-byte entry with a `rep stosq`, whose
// start-up cost more than the entry's own stores on AMD's Zen 2).
#include <memory>
#include <type_traits>
#include <utility>

namespace valgus::memory {

template <class T, class Base = std::allocator<T>>
class DefaultInitAllocator : public Base {
  using Traits = std::allocator_traits<Base>;

 public:
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U, typename Traits::template rebind_alloc<U>>;
  };

  using Base::Base;

  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    Traits::construct(static_cast<Base&>(*this), p, std::forward<Args>(args)...);
  }
};

}  // namespace valgus::memory
