#pragma once
// Process-wide heap setting for the executables (pdrbench, pdr_bench), not for the library.

namespace pdr::experiments {

/// Keeps up to 64 MB of freed heap mapped at the top instead of giving it back to the OS after
/// every walk (glibc's M_TOP_PAD; a no-op elsewhere). Every run allocates its trajectory and the
/// smoother's checkpoints and frees them when the caller is done; with glibc's default the next
/// run of a sweep or benchmark faults all of them in again. On the development VM a page fault
/// costs about 9 us: the x-io long walk's 15IEZ+ZARU+RTS run faulted 1,300 pages (12 ms of 44)
/// each time. Freed memory stays resident only up to the pad.
void keep_freed_heap();

}  // namespace pdr::experiments
