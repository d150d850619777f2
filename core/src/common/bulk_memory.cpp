// Bulk memory in huge pages where the system has them (see bulk_memory.hpp).

#include <cstdlib>
#include <new>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "fur/bulk_memory.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fur {
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
// Below this a buffer gains little from huge pages and would waste most of one.
constexpr std::size_t kLargeBuffer = std::size_t(4) << 20;

}  // namespace

void* allocate_bulk_memory(std::size_t bytes) {
  if (bytes < kLargeBuffer) return ::operator new(bytes);
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* memory = std::aligned_alloc(kHugePage, rounded);
  if (!memory) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(memory, rounded, MADV_HUGEPAGE);  // a hint: failure only costs speed
#endif
  // The first touch of each page is what costs (the system clears it): done
  // here by all the workers, rather than page after page by the one thread
  // that fills the buffer. Isolated, so that a worker waiting for the others
  // does not take up unrelated work of an enclosing loop meanwhile.
  char* pages = static_cast<char*>(memory);
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(std::size_t(0), rounded / kHugePage, [&](std::size_t page) { pages[page * kHugePage] = 0; });
  });
  return memory;
}

void free_bulk_memory(void* memory, std::size_t bytes) noexcept {
  if (bytes < kLargeBuffer) ::operator delete(memory);
  else std::free(memory);
}

}  // namespace fur
