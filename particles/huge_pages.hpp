// Transparent huge pages for the engine's large, randomly accessed arrays (queue buckets, cell
// heads, particle records, pair lists): at N ~ 1e6 TLB misses would otherwise dominate.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>

namespace freecool::particles {

// Reserves room for `count` values and asks for huge pages on it. Must be called on freshly
// reserved, untouched memory (the values are dropped). A no-op for small arrays.
template <class V>
void reserve_on_huge_pages(V& values, std::size_t count) {
  if (values.capacity() >= count) return;
  values = V();
  values.reserve(count);
  const std::size_t bytes = count * sizeof(typename V::value_type);
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  if (bytes < 2 * huge) return;
  const auto first = (reinterpret_cast<std::uintptr_t>(values.data()) + huge - 1) & ~(huge - 1);
  const auto last = (reinterpret_cast<std::uintptr_t>(values.data()) + bytes) & ~(huge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

// The same for an array that already holds its values (one read from a checkpoint): they are
// copied into fresh memory with the hint.
template <class V>
void move_to_huge_pages(V& values) {
  V fresh;
  reserve_on_huge_pages(fresh, values.size());
  fresh.assign(values.begin(), values.end());
  values.swap(fresh);
}

}  // namespace freecool::particles
