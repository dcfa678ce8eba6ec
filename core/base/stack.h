#pragma once

// How deep a computation may nest on the C++ stack of the thread running it.
// The derivation recurses for each rule application, part and call; it checks
// the stack pointer against a floor at each level so that a runaway nesting
// ends with a diagnostic, never a stack overflow.

#include <cstddef>
#include <cstdint>

namespace coniectura::base {

// The stack a derivation may use (bytes), on every thread it runs on: the
// main thread's default (8 MB) and the sampler's worker threads (16 MB) both
// hold it, so where a derivation stops never depends on the thread count.
inline constexpr size_t kDerivationStack = size_t{6} << 20;
// The stack size the sampler asks for its worker threads (bytes).
inline constexpr size_t kWorkerStack = size_t{16} << 20;

// The current stack position (the stack grows down on every platform we build for).
inline uintptr_t StackPosition() {
    return reinterpret_cast<uintptr_t>(__builtin_frame_address(0));
}

// The lowest stack address a computation starting at the caller may reach:
// `budget` bytes below the current position, and never closer than a margin
// (1 MB: the code between two checks, library calls and unwinding) to the end
// of the thread's stack. 0 when the thread's stack is unknown (no limit but
// the budget is checked).
uintptr_t StackFloor(size_t budget);

}  // namespace coniectura::base
