// Constraints from feature curves: every face next to a kept
// feature edge (a sharp edge: the faces on both sides; a boundary edge: its face) gets the
// edge's direction as an iso-line constraint, so that the edge becomes an iso-line of u or v;
// with Features::window > 0 (quads), an edge shorter than the window takes the chain's direction
// over that length around it, so that a curve zigzagging finer than the quads gives one
// direction at the quad scale.
// A face next to one feature direction gets a partial constraint (alpha only); a face next to
// two directions more than 20 degrees apart (a corner: the face touches two chains) gets a
// full constraint with both. Earlier constraints win: a face that already has one (the user's,
// a stroke's) keeps it, and the overlap is counted.
// These are Eq. 23 constraints like the user's (partial: alpha only, §5): the closeness term
// pulls alpha to the unit edge direction, its length included (PrepareConstraints scales all
// constraints by one common factor). The paper has no feature constraints; that a length is
// imposed along a whole curve is the suspected cause of the extra singularities on
// demosthenes-low-res's aligned boundary (benchmarks/README.md).
#ifndef IPVF_FIELD_FEATURE_CONSTRAINTS_H_
#define IPVF_FIELD_FEATURE_CONSTRAINTS_H_

#include <vector>

#include "field/constraints.h"
#include "mesh/features.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

struct FeatureConstraintCounts {
  int partial = 0, full = 0;  // added
  int user_kept = 0;          // faces next to a feature that had a constraint already
};

// Appends the feature constraints to *constraints (which holds the earlier ones, if any).
FeatureConstraintCounts AddFeatureConstraints(const TriMesh& mesh, const Features& features,
                                              std::vector<RawConstraint>* constraints);

}  // namespace ipvf

#endif  // IPVF_FIELD_FEATURE_CONSTRAINTS_H_
