#include "app/process_memory.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

void keepFreedMemory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);               // big blocks from the heap too, so they are reused
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // and the heap's top is not handed back
#endif
}
