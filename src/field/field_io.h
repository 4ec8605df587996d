// Field and matrix file formats.
//  - Directional .rawfield: first line `N #F`, then per face N 3-D vectors (3N numbers),
//    world coordinates, tangent to the face.
//  - libigl DMAT: ASCII (`cols rows`, then the entries column-major, one per line or
//    whitespace separated) or binary (`0 0`, then `cols rows`, then cols*rows little-endian
//    float64, column-major).
// All readers return false with a one-line message naming the file, the line and the problem.
#ifndef IPVF_FIELD_FIELD_IO_H_
#define IPVF_FIELD_FIELD_IO_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"

namespace ipvf {

struct RawField {
  int n = 0;                                          // vectors per face
  std::vector<std::vector<Eigen::Vector3d>> vectors;  // #F by N
};

bool ReadRawField(const std::string& path, RawField* field, std::string* error);

// The Myles et al. 2014 benchmark's reference field (.ffield): a `#` comment line, possibly a
// `target_frame` line, a line with the face count, one header line, then per face
// `k1 k2 d1x d1y d1z d2x d2y d2z` (two curvature values and two directions). Read as a
// 2-vector raw field (d1, d2); the curvature values are not used.
bool ReadFfield(const std::string& path, RawField* field, std::string* error);

// Writes the frame field as a 4-field: per face alpha, beta, -alpha, -beta in world
// coordinates (counter-clockwise about the face normal when Im(beta conj(alpha)) > 0).
std::string FormatRawField(const FrameField& field, const MeshGeometry& geometry);

// Writes a 6-field (alpha, beta and gamma = -alpha - beta in a FrameField, docs/n_polyvectors.md)
// as Directional's N = 6 raw field: per face the six vectors in counter-clockwise order
// alpha, -gamma, beta, -alpha, gamma, -beta (SixFieldVector), world coordinates.
std::string FormatSixRawField(const FrameField& field, const MeshGeometry& geometry);

// Reads an N = 6 raw field back into alpha and beta: the vectors sorted by angle about the
// face normal from the first; each opposite pair averaged (alpha from 0 and 3, -gamma from 1 and
// 4, beta from 2 and 5). Fails, naming the face, when they are not three pairs of opposite
// vectors summing to zero (|alpha + beta + gamma| > 1e-6 of their mean length): ipvf's 6-fields
// have alpha + beta + gamma = 0 by construction, and a general 6-field is not projected onto
// them. Also fails on vectors not tangent to the face or of zero length.
bool RawFieldToSixField(const RawField& raw, const MeshGeometry& geometry, const std::string& path,
                        FrameField* field, std::string* error);

// Converts a 4-vector raw field (any order, possibly not exactly symmetric) into a frame
// field: alpha = the first vector (averaged with the negation of its most opposite vector),
// beta = the remaining pair's member with Im(beta conj(alpha)) > 0 (averaged likewise).
// Fails if a face's vectors are not tangent to it or degenerate.
bool RawFieldToFrameField(const RawField& raw, const MeshGeometry& geometry,
                          const std::string& path, FrameField* field, std::string* error);

bool ReadDmat(const std::string& path, Eigen::MatrixXd* matrix, std::string* error);

}  // namespace ipvf

#endif  // IPVF_FIELD_FIELD_IO_H_
