// Directional constraints (paper §5, Eq. 23 and its "Note").
//
// Users give the directions that the parameterization's iso-lines should follow. The
// optimized field is the gradient field, so every constraint vector is projected to its
// face plane and rotated by +pi/2 about the face normal before it reaches the solver
// (paper §5 "Note", docs/paper_notes.md item 5). A full constraint gives both vectors (alpha,
// beta); a partial one gives only alpha and leaves beta free.
//
// Input formats:
//  - text (--constraints): one line per constrained face, `face_id ax ay az` (partial) or
//    `face_id ax ay az bx by bz` (full); world coordinates; `#` starts a comment; 0-based
//    face ids in input order.
//  - libigl DMAT pair (--constraints_dmat=B.dmat,BC.dmat): B #b by 1 face ids, BC #b by 6;
//    or one #b by 7 DMAT (--constraints_dmat=C.dmat), see ReadConstraintsDmatTable.
#ifndef IPVF_FIELD_CONSTRAINTS_H_
#define IPVF_FIELD_CONSTRAINTS_H_

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "mesh/mesh_geometry.h"

namespace ipvf {

// As read: world coordinates, iso-line convention.
struct RawConstraint {
  int face = -1;
  bool full = false;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  int line = 0;  // for messages
};

// As the solver uses them: local complex frame of the face, gradient convention
// (rotated by pi/2), ordered so that Im(beta conj(alpha)) > 0 for full constraints.
struct FaceConstraint {
  int face = -1;
  bool full = false;
  std::complex<double> alpha, beta;  // beta meaningful only when full
};

bool ParseConstraintsText(const std::string& path, std::vector<RawConstraint>* out,
                          std::string* error);

// level 2: both vectors (full); level 1: the first vector only (partial), as libigl's
// tutorial 510 "constraint level 1".
bool ReadConstraintsDmat(const std::string& b_path, const std::string& bc_path, int level,
                         std::vector<RawConstraint>* out, std::string* error);

// One DMAT of #b by 7 rows [face id, a (3), b (3)] (libigl tutorial 506's frame constraints,
// e.g. bumpy-cube.dmat), or #F by 7 rows [is constrained (0/1), a, b] when it has one row per
// face and a 0/1 first column (inspired_mesh.dmat). Level as above.
bool ReadConstraintsDmatTable(const std::string& path, int num_faces, int level,
                              std::vector<RawConstraint>* out, std::string* error);

// Validates ids and vectors against the mesh and converts them (projection, pi/2 rotation,
// ordering). Constraint vectors are scaled by one global factor to unit mean length, which
// keeps their relative lengths (anisotropic frames). `source` names the file in messages.
bool PrepareConstraints(const std::vector<RawConstraint>& raw, const MeshGeometry& geometry,
                        const std::string& source, std::vector<FaceConstraint>* out,
                        std::string* error);

// The text format above, one line per constraint in the given order (%.17g: reads back equal),
// with a comment line first; ParseConstraintsText reads it.
std::string FormatConstraintsText(const std::vector<RawConstraint>& raw);

}  // namespace ipvf

#endif  // IPVF_FIELD_CONSTRAINTS_H_
