#include "experiments/heap.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pdr::experiments {

void keep_freed_heap() {
#if defined(__GLIBC__)
  mallopt(M_TOP_PAD, 64 << 20);  // bytes
#endif
}

}  // namespace pdr::experiments
