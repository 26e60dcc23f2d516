#include "core/diagnostics/allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>

namespace {

std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_count{0};

// Per thread, always on: a run reads its own thread's count around each controller update,
// whatever other threads allocate meanwhile. Initial-exec TLS is a fixed offset from the thread
// pointer, so reading it in malloc never calls into the dynamic loader (which may allocate).
[[gnu::tls_model("initial-exec")]] constinit thread_local std::size_t t_thread_count = 0;

inline void note_allocation() {
  ++t_thread_count;
  if (g_counting.load(std::memory_order_relaxed)) g_count.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

#if CTRLBENCH_SANITIZE
// Under AddressSanitizer the allocator is ASan's own: count through its hook, which it calls for
// every allocation, instead of replacing malloc (which would bypass ASan's checks).
// Declared here: GCC ships no <sanitizer/allocator_interface.h>, but its libasan, like clang's,
// exports the hook.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {

void count_sanitizer_allocation(const volatile void*, std::size_t) { note_allocation(); }
void ignore_free(const volatile void*) {}

const int g_hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(count_sanitizer_allocation, ignore_free);

}  // namespace

#else
// glibc's own entry points, which the replacements below forward to (reserved names by design).
// NOLINTBEGIN(bugprone-reserved-identifier)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);
}
// NOLINTEND(bugprone-reserved-identifier)

extern "C" {

void* malloc(std::size_t size) {
  note_allocation();
  return __libc_malloc(size);
}

void* calloc(std::size_t count, std::size_t size) {
  note_allocation();
  return __libc_calloc(count, size);
}

void* realloc(void* pointer, std::size_t size) {
  note_allocation();
  return __libc_realloc(pointer, size);
}

void* memalign(std::size_t alignment, std::size_t size) {
  note_allocation();
  return __libc_memalign(alignment, size);
}

void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note_allocation();
  return __libc_memalign(alignment, size);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  note_allocation();
  void* pointer = __libc_memalign(alignment, size);
  if (pointer == nullptr) return ENOMEM;
  *out = pointer;
  return 0;
}

void free(void* pointer) {
  // Eigen's destructors free null pointers many times per right-hand side: skip the call.
  if (pointer != nullptr) __libc_free(pointer);
}

}  // extern "C"

#endif  // CTRLBENCH_SANITIZE

namespace ctrlbench {

bool allocations_counted() { return true; }

std::size_t thread_allocations() { return t_thread_count; }

void start_counting_allocations() {
  g_count.store(0);
  g_counting.store(true);
}

std::size_t stop_counting_allocations() {
  g_counting.store(false);
  return g_count.load();
}

AllocationCounter::AllocationCounter() { start_counting_allocations(); }

AllocationCounter::~AllocationCounter() { g_counting.store(false); }

std::size_t AllocationCounter::count() const { return g_count.load(); }

}  // namespace ctrlbench
