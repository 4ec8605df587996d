// Quad extraction from an integer-grid map: the integer points of the
// map are the quad vertices; from each, the four (at a singularity 4 - index) integer
// iso-lines are traced across the cut mesh, through the seam transitions, to the next integer
// point; the quads are the faces of that graph, found by walking it with the rotation order
// around every vertex. Degenerate positions (integer points on mesh edges and vertices,
// iso-lines through mesh vertices or along edges) are resolved by one symbolic perturbation:
// every traced line is moved infinitesimally to its left.
//
// Boundaries: a line that leaves the mesh ends at a boundary vertex placed where it crosses
// the boundary, and consecutive boundary vertices along every boundary loop are joined by a
// boundary edge (a traced line when the boundary runs on an iso-line, as in an exact planar
// grid). Faces along a boundary that the iso-lines do not cut into quads are polygons; they
// are counted as non-quad faces (and separately as boundary faces), never hidden.
//
// Everything that goes wrong is counted, not hidden: lines lost inside the mesh, lines whose
// reverse is not found, faces that are not quads, edges used by more than two faces, and what
// the clean-up of the walks removed or split (dangling lines, digons, pinched walks, pillows,
// polygons split into quads; docs/quads.md section 4). The written mesh is a pure quad mesh
// (QuadExtractionReport::IsPureQuadMesh) when it has only quads, no hole and manifold edges; a
// map without flips, with every rounded quantity integer (and, with boundaries, a boundary that
// follows the iso-lines) gives one with nothing to clean.
//
// The steps, a file each: the iso-line graph (iso_line_graph.h), its faces and the clean-up of
// each walk (face_walks.h), the quad mesh's pillows and holes (quad_mesh_cleanup.h), and the
// quads of a polygon (polygon_quadrangulation.h). ExtractQuads (quad_extraction.cc) runs them.
#ifndef IPVF_QUAD_QUAD_EXTRACTION_H_
#define IPVF_QUAD_QUAD_EXTRACTION_H_

#include "integrate/seamless_integration.h"
#include "mesh/tri_mesh.h"
#include "quad/quad_mesh.h"

namespace ipvf {

struct QuadExtractionReport {
  int vertices = 0, quads = 0;
  // A walk of the face graph that runs into a lost or unmatched iso-line and cannot close is
  // `unclosed_faces` (not written). A closed walk loses its dangling lines and is split where
  // it comes back to a vertex (below); each part is a quad (written), a digon
  // (`collapsed_digons`), an interior polygon split into quads (`split_polygons`), another
  // polygon (`polygons`, written), or at the boundary one of fewer than 3 corners
  // (`degenerate_faces`, not written: no OBJ reader takes it). non_quad_faces = polygons +
  // split_polygons + collapsed_digons + degenerate_faces + unclosed_faces.
  int non_quad_faces = 0;           // faces with other than 4 corners (boundary ones included)
  int non_quad_boundary_faces = 0;  // of those, the ones with a boundary edge
  int polygons = 0;                 // of those, written as the polygon they are
  int degenerate_faces = 0;
  int unclosed_faces = 0;
  int open_lines = 0;                       // iso-lines lost inside the mesh (gave up tracing)
  int unmatched_lines = 0;                  // traced lines whose reverse line was not found
  int non_manifold_edges = 0;               // edges of the written mesh with over two faces
  int irregular_vertices = 0;               // interior vertices of valence != 4
  int boundary_vertices = 0;                // on the mesh boundary (regular: valence 3; corners 2)
  int boundary_crossings = 0;               // of those, where an iso-line leaves the mesh
  int boundary_loops_without_vertices = 0;  // boundary loops no iso-line reaches
  // Holes: loops of edges with a face on one side only, away from the input's boundary, that
  // the walks not written leave in the quad mesh (around a fold the rounding left, a walk runs
  // into a lost line). One with 4 distinct corners is the quad the walk missed and is written
  // as that quad; one with 6 to 12 (even) as 2 to 5 quads (by diagonals); the others stay
  // holes (holes_left; holes_left_edges: the edges with a face on one side only, off the
  // input's boundary, that are left).
  int holes_filled = 0, hole_quads = 0;
  // Interior polygons of 6 to 12 (even) corners among those the walks found, written as quads
  // the same way; not in `polygons`, in non_quad_faces.
  int split_polygons = 0, split_quads = 0;
  // Iso-lines to a vertex with no other line, where rounding put singularities together: a
  // walk runs along both sides and turns back. Not written (nor the vertex at their far end);
  // the walk without them is the face (a quad, or a polygon as any other). A defect.
  int dangling_lines = 0;
  // Walks of two corners away from the boundary: two lines between the same two vertices with
  // no face between them. Not written; the faces on their other sides share the one edge
  // between the two (its ends lose one edge each). In non_quad_faces.
  int collapsed_digons = 0;
  // Closed walks that came back to a vertex: split there into the faces that touch at it,
  // each counted as what it is.
  int pinched_walks = 0;
  // Pairs of quads with the same corners in opposite orders (a pocket of no area where the
  // rounding folded the map): both dropped, not in `quads`.
  int pillows = 0;
  int holes_left = 0, holes_left_edges = 0;
  double seconds = 0.0;
  // What went wrong in the extraction itself: non-quad faces, lost and unmatched lines,
  // non-manifold edges; without the non-quad faces at the boundary when interior_only. The
  // pipeline rounds again while this is not 0 (ComputeQuads).
  int Defects(bool interior_only = false) const {
    return non_quad_faces - (interior_only ? non_quad_boundary_faces : 0) + open_lines +
           unmatched_lines + non_manifold_edges + dangling_lines + pinched_walks + pillows;
  }
  // The mesh written: quads only, no hole (after the filling), manifold edges, every boundary
  // loop of the input reached.
  bool IsPureQuadMesh() const {
    return polygons == 0 && holes_left == 0 && non_manifold_edges == 0 &&
           boundary_loops_without_vertices == 0;
  }
};

QuadExtractionReport ExtractQuads(const TriMesh& mesh, const Parameterization& igm,
                                  QuadMesh* quads);

}  // namespace ipvf

#endif  // IPVF_QUAD_QUAD_EXTRACTION_H_
