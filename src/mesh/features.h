// Feature curves of a mesh: sharp edges (dihedral angle above a
// threshold) and boundary edges, joined into chains.
//
// A chain is a maximal path of feature edges through vertices where exactly two feature edges
// meet and the curve turns by less than `corner_angle_deg`; it ends at corners (three or more
// feature edges, or a sharper turn: the corners of a cube, a boundary's sharp turns) and at
// open ends. A closed loop without a corner is one closed chain. Sharp chains shorter than
// `min_chain_edges` edges are ignored and counted (a bevel or a scan's noise, not a feature);
// boundary chains are always kept (the boundary is there whatever its length). The turn at a
// vertex is measured between the points at arclength `window` along the curve on either side
// (through vertices where two feature edges of the same kind meet), or the next vertices when
// that is farther.
#ifndef IPVF_MESH_FEATURES_H_
#define IPVF_MESH_FEATURES_H_

#include <string>
#include <vector>

#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

struct FeatureOptions {
  double sharp_angle_deg = 0.0;  // dihedral angle (between the face normals) above it: sharp; 0 off
  bool boundary = false;         // boundary edges are features
  int min_chain_edges = 3;       // shorter sharp chains are ignored
  double corner_angle_deg = 45.0;  // a chain turning by more than this at a vertex ends there
  // The length over which the curve's direction is taken (0: the edges at a vertex). With
  // quads, half the quad edge: a zigzag finer than a quad is not a corner there, and the
  // constraints follow the curve's direction at that scale (AddFeatureConstraints).
  double window = 0.0;
  // When not empty: the sharp edges (per OpenMesh edge; interior edges only), instead of the
  // dihedral-angle test. A decimated copy's features are the mesh's chains it kept
  // (src/mesh/mesh_decimation.h): its dihedral angles are not the mesh's.
  std::vector<bool> given_sharp;
};

struct FeatureChain {
  std::vector<int> edges;     // OpenMesh edge indices, in order along the chain
  std::vector<int> vertices;  // edges.size() + 1 vertices (closed: the first repeated last)
  bool boundary = false;
  bool closed = false;
};

struct Features {
  std::vector<bool> feature_edge;  // per OpenMesh edge: in a kept chain
  std::vector<FeatureChain> chains;
  int sharp_edges = 0, boundary_edges = 0;    // detected
  int ignored_chains = 0, ignored_edges = 0;  // sharp chains too short to keep
  int corners = 0;                            // vertices where chains end at a corner
  double length = 0.0;                        // of the kept chains
  double window = 0.0;                        // FeatureOptions::window
};

Features DetectFeatures(const TriMesh& mesh, const MeshGeometry& geometry,
                        const FeatureOptions& options);

// One line each, for the run's warnings, when the sharp edges look like nothing to follow: none
// above the angle, or more than a quarter of them in chains too short to keep. The second is
// what a smooth surface's tessellation looks like (rounded edges, a scan): its dihedral angles
// fall off continuously past any threshold instead of clustering at the creases, so the edges
// above it are scattered short runs, and following the kept chains costs quad quality (CAD parts
// against a part with fillets: benchmarks/README.md, "Quads that follow sharp edges").
std::vector<std::string> FeatureWarnings(const Features& features, const FeatureOptions& options);

// The lengths of the mesh's boundary loops (one per loop of boundary edges), in the order of
// their lowest boundary halfedge.
std::vector<double> BoundaryLoopLengths(const TriMesh& mesh);

// One line when quads of edge `quad_edge` are to follow the boundary and some of its loops are
// shorter than 4 quad edges around (a hole smaller than one quad: no quad edges can run along
// it), with their count and the shortest in quad edges; empty otherwise.
std::string SmallHoleWarning(const TriMesh& mesh, double quad_edge);

}  // namespace ipvf

#endif  // IPVF_MESH_FEATURES_H_
