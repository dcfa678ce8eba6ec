#include "core/base/stack.h"

#include <pthread.h>

#include <algorithm>

namespace coniectura::base {

namespace {

// The lowest address of the calling thread's stack, or 0 when unknown. Asked
// once per thread (for the main thread glibc reads /proc/self/maps).
uintptr_t ThreadStackEnd() {
    thread_local const uintptr_t end = [] {
        pthread_attr_t attr;
        if (pthread_getattr_np(pthread_self(), &attr) != 0) return uintptr_t{0};
        void *addr = nullptr;
        size_t size = 0;
        int rc = pthread_attr_getstack(&attr, &addr, &size);
        pthread_attr_destroy(&attr);
        return rc == 0 ? reinterpret_cast<uintptr_t>(addr) : uintptr_t{0};
    }();
    return end;
}

}  // namespace

uintptr_t StackFloor(size_t budget) {
    constexpr uintptr_t kMargin = uintptr_t{1} << 20;
    const uintptr_t here = StackPosition();
    uintptr_t floor = here > budget ? here - budget : 0;
    const uintptr_t end = ThreadStackEnd();
    if (end != 0 && end + kMargin < here) floor = std::max(floor, end + kMargin);
    if (end != 0 && end + kMargin >= here) floor = here;  // already at the margin
    return floor;
}

}  // namespace coniectura::base
