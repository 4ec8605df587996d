// Which quantities of the integer-grid map's rounding are free integers and which follow from
// them: without this, the greedy rounding could fix quantities in an order that left no
// integer value for others, and they stayed at half-integers (seen on joint and 129110__sf).
//
// The seam equalities psi_g = i^k psi_f + t (two per seam edge) relate the cut-mesh copies
// and the seam translations with unit coefficients. Only the copies of singular vertices and
// the translations must be integers (Gaussian integers, Z[i]); the other copies are real.
// Eliminating the real copies first (exactly, in Z[i]) leaves relations among the integer
// quantities alone, one per vertex where the cut branches or a singularity sits, e.g.
// t = (1 - i^k) psi(s) at a cut arc ending at singularity s, or 2 t_a = (1 - i) t_b where two
// handle loops with rotations i and -1 meet. In such a relation the quantity whose
// coefficient divides all the others can be expressed in the others with Gaussian-integer
// coefficients: it is integer whenever they are. Eliminating those (translations first,
// copies last) leaves a set of free quantities: any integer values of them make every other
// quantity an integer. The rounding fixes the free quantities and lets the others follow
// (fixing t_b above first would allow only half of its integer values).
//
// A relation where no coefficient divides the others is left unresolved (counted); its
// quantities stay free and the rounding's check of the values it implies still applies.
#ifndef IPVF_QUAD_INTEGER_RELATIONS_H_
#define IPVF_QUAD_INTEGER_RELATIONS_H_

#include <vector>

#include "integrate/seamless_integration.h"

namespace ipvf {

struct IntegerRelations {
  // Per cut-mesh copy and per seam edge: determined by the free quantities.
  std::vector<bool> copy_determined, translation_determined;
  int relations = 0;   // relations among integer quantities after eliminating the real copies
  int unresolved = 0;  // of those, left with no coefficient dividing the others
};

// `integral_copy`: per cut-mesh copy, whether it must be an integer (a singular vertex's copy).
// `preferred_free_translation` / `preferred_free_copy`: quantities to keep free when another of
// the same kind can go instead (the rounding's candidates: one seam edge per cut arc, one copy
// per singular vertex).
IntegerRelations ComputeIntegerRelations(const Parameterization& param,
                                         const std::vector<bool>& integral_copy,
                                         const std::vector<bool>& preferred_free_copy,
                                         const std::vector<bool>& preferred_free_translation);

}  // namespace ipvf

#endif  // IPVF_QUAD_INTEGER_RELATIONS_H_
