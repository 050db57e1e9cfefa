// Giving freed heap memory back to the system (private to the library).
#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace frontmesh::detail {

// glibc keeps freed blocks in its heaps (its mmap threshold rises with the large blocks freed,
// so later large blocks come from the heaps too), where a new allocation larger than every hole
// cannot use them: after freeing many large blocks whose memory is then allocated again in one
// piece, this keeps the peak down. Elsewhere nothing.
inline void give_back_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace frontmesh::detail
