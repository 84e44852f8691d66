#pragma once
// Large arrays that the renderer reads out of order (a frame's vertices, a
// mesh's triangles, the output image, texel levels) on 2 MiB pages where the
// system allows it (Linux transparent huge pages; elsewhere a no-op).
//
// Why: a tile reads its triangles' vertices from all over arrays of tens of
// megabytes. With 4 KiB pages nearly every such read also misses the TLB,
// and in a virtual machine each page walk is itself a chain of memory reads.
// With 2 MiB pages the same arrays need a few dozen TLB entries (measured:
// docs/performance.md, row 48). Only whole 2 MiB pages inside the array are
// asked for, so no memory beyond the array's own is touched.
#include <cstddef>
#include <vector>

namespace valgus::memory {

// Asks for the whole 2 MiB pages inside [data, data + bytes) to become huge
// pages when first touched (MADV_HUGEPAGE). Arrays under 4 MiB are left
// alone: they hold at most one whole huge page. Refused quietly where the
// system does not allow it: the same results on ordinary pages.
void advise_huge_pages(const void* data, std::size_t bytes);

// The same for an array already written (a mesh as its reader left it): its
// pages are also moved onto huge pages now (MADV_COLLAPSE, Linux 6.1 and
// later), one copy of the array.
void use_huge_pages(const void* data, std::size_t bytes);

template <typename T>
void use_huge_pages(const std::vector<T>& v) {
  use_huge_pages(v.data(), v.size() * sizeof(T));
}

// v.resize(count) for arrays that are rewritten whole every frame: when v
// must grow, its new storage is asked for huge pages before anything is
// written to it (its old contents are dropped, not copied).
template <typename T>
void resize_on_huge_pages(std::vector<T>& v, std::size_t count) {
  if (count > v.capacity()) {
    std::vector<T>().swap(v);
    v.reserve(count);
    advise_huge_pages(v.data(), count * sizeof(T));
  }
  v.resize(count);
}

}  // namespace valgus::memory
