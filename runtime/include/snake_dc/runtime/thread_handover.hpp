#pragma once
/// An object handed to a thread of an uninstrumented library (Fast DDS's listener and transport
/// threads), marked for ThreadSanitizer: the library's own hand-over (its queues and locks) is
/// invisible to TSan, which would report the object's construction against its first use on that
/// thread. handed_over() after the object is made, taken_over() where the library's thread first
/// uses it: the happens-before the library provides, stated. No-ops without TSan.

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
#endif

namespace snake_dc::runtime {

/// `object` is whole; a library thread will use it from here on.
inline void handed_over(const void* object) {
#if defined(__SANITIZE_THREAD__)
  __tsan_release(const_cast<void*>(object));
#else
  (void)object;
#endif
}

/// A library thread's use of an object handed over with handed_over().
inline void taken_over(const void* object) {
#if defined(__SANITIZE_THREAD__)
  __tsan_acquire(const_cast<void*>(object));
#else
  (void)object;
#endif
}

}  // namespace snake_dc::runtime
