#pragma once
// CGAL's constrained Delaunay triangulation with the contract of cdt.h (statuses, depth, orientation):
// the reference the CDT property tests compare freecut's own with. Tests only: the core has no CGAL.

#include "../../../modules/cut/src/cdt.h"

namespace freecut::detail {

[[nodiscard]] CdtResult triangulateConstrainedCgal(const CdtInput& input);

}  // namespace freecut::detail
