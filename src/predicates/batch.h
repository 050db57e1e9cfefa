// Many in-circle tests at once (private to the library).
//
// incircle_signs gives, for each of n tests, the sign incircle(a, b, c, d) has: the same
// floating-point filter (stage A, the same operations in the same order, so the same determinant
// and bound), evaluated for two tests per packed SSE2 instruction, then the exact stages, one test
// at a time, for the tests the filter leaves open. A scan over every edge of a mesh spends most
// of its time in the filter's call and its register saves; a batch pays them once per block.
#pragma once

#include <cstddef>

#include "frontmesh/predicates.h"

namespace frontmesh::detail {

// The coordinates of the tests' points, one array per coordinate: test i is a = (ax[i], ay[i]),
// b, c, d likewise.
struct InCircleColumns {
  const double *ax, *ay, *bx, *by, *cx, *cy, *dx, *dy;
};

void incircle_signs(const InCircleColumns& in, std::size_t n, Sign* out);

}  // namespace frontmesh::detail
