// Principal curvatures and directions per face, for curvature constraints (paper §6 "Robustness
// to input mesh quality", Fig. 8: "curvature constraints highlighted with red crosses"; the paper
// does not say how it estimated them).
//
// Estimator: Rusinkiewicz 2004, "Estimating curvatures and their derivatives on triangle meshes",
// §3, the per-face step. The second fundamental form of a face is the linear map from a tangent
// vector to the change of the unit normal along it, II e = dn(e). Written in the face's own
// frame (u, v) = (face_x, face_y) of MeshGeometry, each edge e_i = p_j - p_i of the face with the
// vertex normals n_i, n_j gives two equations for the three unknowns of the symmetric II,
//   II [e_i . u, e_i . v]^T = [(n_j - n_i) . u, (n_j - n_i) . v]^T,
// six in all, solved in the least-squares sense. The principal curvatures are II's eigenvalues,
// the principal directions its eigenvectors.
//
// Why this estimator: the field lives on faces and this one is per face by construction; it needs
// nothing beyond the vertex normals (one pass over the faces) and the face's own three vertices,
// so it is local, cheap and has no neighbourhood size to tune. With Max's vertex normals it is
// exact on a sphere (whatever the triangulation) and on a regularly triangulated cylinder; on
// smooth surfaces with regular triangulations its error is first order in the edge length (torus,
// saddle); on irregular triangulations it is bounded but does not vanish under refinement (as for
// any estimator from a one-ring; the average below reduces it). tests/curvature_test.cc has the
// measured figures. A local quadric fit needs a neighbourhood (rings or a radius), a
// height-function frame, and degenerates on sparse or one-sided (boundary) neighbourhoods.
//
// Vertex normals: Max 1999 ("Weights for computing vertex normals from facet normals"), as
// Rusinkiewicz and his trimesh2 use: the sum over the incident faces of (a x b) / (|a|^2 |b|^2),
// a and b the face's two edges from the vertex; exact when the vertex and its one-ring lie on a
// sphere. Angle weights (Thürmer and Wüthrich 1998) are offered for meshes with slivers, where
// Max's 1 / |e|^4 can let one very short edge dominate (not measured here); they are not exact on
// a sphere, and the error does not shrink under refinement (tests/curvature_test.cc).
//
// Sign and orientation: the normal is MeshGeometry::face_n (the face's vertex order,
// counter-clockwise), and k = II(d, d) = dn(d) . d for a unit tangent d: k > 0 where the surface
// bends away from its normal, so a sphere of radius R with outward-facing faces has k1 = k2 = 1/R,
// and the inner (hole) side of a torus has k2 < 0.
//
// Departures from Rusinkiewicz 2004: he averages the face tensors into the vertices (Voronoi
// weights, after rotating each face's frame onto the vertex's tangent plane, his §3 "Rotating the
// coordinate system") and reports per vertex; we report per face. The optional average is over
// faces: the tensors of the faces whose centroids lie within `averaging_radius` of the face's
// centroid (reached through shared edges, so a thin gap is not crossed), rotated the same way
// onto the face's plane, weighted by area. He also fits the third derivatives; we do not need them.
//
// Boundaries (a departure from Rusinkiewicz, who uses the one-sided normals as they come): the
// normal of a boundary vertex is a one-sided mean, wrong to first order in the edge length, which
// makes the tensor of a face touching it wrong to zeroth order (an error that does not shrink
// under refinement). Such faces take the mean tensor (rotated, area-weighted) of the nearest
// ring of faces that do not touch the boundary, up to 3 rings away (else they keep their own):
// first order again (tests/curvature_test.cc measures both on a saddle).
//
// Degenerate cases: where II vanishes (flat faces) or is isotropic (umbilics: spheres), k1 = k2
// and the directions are arbitrary, but still unit, orthogonal and in the face plane.
#ifndef IPVF_MESH_CURVATURE_H_
#define IPVF_MESH_CURVATURE_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

enum class VertexNormalWeights {
  kMax,    // Max 1999: face cross product / (|a|^2 |b|^2); exact on spheres (default)
  kAngle,  // face normal times the corner angle (Thürmer and Wüthrich 1998)
};

struct CurvatureOptions {
  VertexNormalWeights normal_weights = VertexNormalWeights::kMax;
  // Radius of the per-face tensor average, in mean edge lengths (MeshGeometry::mean_edge_length);
  // 0 = no average (the raw per-face tensors). The default 1 takes the face and its nearest
  // neighbours (about Rusinkiewicz's own smoothing, a vertex ring): it removes most of the
  // direction error that normal noise brings, and on a clean surface lowers the curvature error
  // at the same direction error. Larger radii smooth more (paper Fig. 8 bottom) but bias where
  // the curvature varies over the radius. tests/curvature_test.cc measures each of these.
  double averaging_radius = 1.0;
};

struct FaceCurvature {
  double k1 = 0.0, k2 = 0.0;  // principal curvatures, k1 >= k2, signed as above
  // Unit principal directions in the face plane, world coordinates: d1 for k1, d2 = n x d1 for k2
  // (so (d1, d2, face_n) is right-handed). Each is a line: its sign is arbitrary.
  Eigen::Vector3d d1 = Eigen::Vector3d::UnitX(), d2 = Eigen::Vector3d::UnitY();
};

// One FaceCurvature per face (face order). False with a message on invalid options (radius
// negative or not finite) or a non-finite tensor (a mesh that did not pass ReadTriMesh's checks).
// `geometry` must be ComputeMeshGeometry(mesh) (CHECKed by size).
bool EstimateFaceCurvatures(const TriMesh& mesh, const MeshGeometry& geometry,
                            const CurvatureOptions& options, std::vector<FaceCurvature>* out,
                            std::string* error);

// Unit vertex normals (vertex order), oriented like the faces; vertices without faces get zero.
// Where the weighted sum cancels (a vertex whose faces fold onto each other) falls back to area
// weights, then to one incident face's normal.
std::vector<Eigen::Vector3d> VertexNormals(const TriMesh& mesh, VertexNormalWeights weights);

}  // namespace ipvf

#endif  // IPVF_MESH_CURVATURE_H_
