// The program's operator new and delete, counting the bytes held (memory_budget.h): the
// budget is checked before an allocation, not after the kernel has run out of pages.
#include "tiling/memory_budget.h"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace straightstrip {
namespace {

std::atomic<std::size_t> held{0};
std::atomic<std::size_t> budget{0};
std::array<std::atomic<std::size_t>, 4> peaks{};
std::atomic<int> exhausted{-1};  // a MemoryStage, once the budget was met
thread_local MemoryStage current = MemoryStage::tiling;

void raise_peak(std::atomic<std::size_t>& peak, std::size_t now) {
  std::size_t seen = peak.load(std::memory_order_relaxed);
  while (now > seen && !peak.compare_exchange_weak(seen, now, std::memory_order_relaxed)) {
  }
}

// Counts p's usable size in, or null (and counts nothing) when it would exceed the budget.
void* counted(void* p) {
  if (!p) return nullptr;
  const std::size_t size = malloc_usable_size(p);
  const std::size_t now = held.fetch_add(size, std::memory_order_relaxed) + size;
  const std::size_t limit = budget.load(std::memory_order_relaxed);
  if (limit != 0 && now > limit) {
    held.fetch_sub(size, std::memory_order_relaxed);
    std::free(p);
    int none = -1;
    exhausted.compare_exchange_strong(none, static_cast<int>(current));
    return nullptr;
  }
  raise_peak(peaks[static_cast<size_t>(current)], now);
  return p;
}

void* allocate(std::size_t size, std::size_t alignment) {
  void* p = alignment <= alignof(std::max_align_t) ? std::malloc(size ? size : 1)
                                                    : std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  return counted(p);
}

void release(void* p) {
  if (!p) return;
  held.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
  std::free(p);
}

void* allocate_or_throw(std::size_t size, std::size_t alignment) {
  if (void* p = allocate(size, alignment)) return p;
  throw std::bad_alloc();
}

}  // namespace

InMemoryStage::InMemoryStage(MemoryStage stage) : outer_(current) {
  current = stage;
}
InMemoryStage::~InMemoryStage() {
  current = outer_;
}

void set_memory_budget(std::size_t bytes) { budget.store(bytes); }
std::size_t memory_budget() { return budget.load(); }

std::array<std::size_t, 4> memory_peaks() {
  std::array<std::size_t, 4> out{};
  for (size_t i = 0; i < out.size(); ++i) out[i] = peaks[i].load();
  return out;
}

const std::string_view* memory_exhausted_in() {
  const int stage = exhausted.load();
  return stage < 0 ? nullptr : &kMemoryStageNames[static_cast<size_t>(stage)];
}

}  // namespace straightstrip

// The replaceable allocation functions ([new.delete]), all routed through the count.
void* operator new(std::size_t size) { return straightstrip::allocate_or_throw(size, 0); }
void* operator new[](std::size_t size) { return straightstrip::allocate_or_throw(size, 0); }
void* operator new(std::size_t size, std::align_val_t a) { return straightstrip::allocate_or_throw(size, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return straightstrip::allocate_or_throw(size, static_cast<std::size_t>(a)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return straightstrip::allocate(size, 0); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return straightstrip::allocate(size, 0); }
void operator delete(void* p) noexcept { straightstrip::release(p); }
void operator delete[](void* p) noexcept { straightstrip::release(p); }
void operator delete(void* p, std::size_t) noexcept { straightstrip::release(p); }
void operator delete[](void* p, std::size_t) noexcept { straightstrip::release(p); }
void operator delete(void* p, std::align_val_t) noexcept { straightstrip::release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { straightstrip::release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { straightstrip::release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { straightstrip::release(p); }
