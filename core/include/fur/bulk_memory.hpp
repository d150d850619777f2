#pragma once
// Memory for the big arrays (pixels, strand points). Large buffers are asked
// for in 2 MiB pages where the system offers them (Linux transparent huge
// pages): first touching a 48 MB plane in 4 KiB pages cost 120 ms on the
// 2-core reference machine, in 2 MiB pages 5 ms, and every stage allocates a
// few such arrays. Their pages are first touched by all the workers at once:
// a fresh page is cleared by the system at its first touch, and at 12
// megapixels the fresh memory of a stage took longer than its own work.

#include <cstddef>
#include <vector>

namespace fur {

void* allocate_bulk_memory(std::size_t bytes);
void free_bulk_memory(void* memory, std::size_t bytes) noexcept;

template <typename T>
struct BulkAllocator {
  using value_type = T;
  BulkAllocator() = default;
  template <typename U>
  BulkAllocator(const BulkAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_bulk_memory(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { free_bulk_memory(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const BulkAllocator<U>&) const noexcept { return true; }
};

template <typename T>
using BulkVector = std::vector<T, BulkAllocator<T>>;

}  // namespace fur
