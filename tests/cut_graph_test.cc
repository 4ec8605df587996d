#include "integrate/cut_graph.h"

#include <gtest/gtest.h>

#include "integrate/seamless_integration.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

// Euler characteristic of the mesh cut open along the seams: V_cut - E_cut + F, with E_cut =
// E + seams (each seam edge becomes two). A disk has 1.
int CutMeshEuler(const TriMesh& mesh, const CutGraph& cut) {
  // Count cut-mesh vertices: wedges between separating edges around each vertex.
  int copies = 0;
  for (const auto& vh : mesh.vertices()) {
    int separating = 0;
    for (const auto& eh : vh.edges()) separating += eh.is_boundary() || cut.seam[eh.idx()];
    copies += vh.is_boundary() ? std::max(1, separating - 1) : std::max(1, separating);
  }
  return copies - static_cast<int>(mesh.n_edges()) - cut.num_seam_edges +
         static_cast<int>(mesh.n_faces());
}

TEST(CutGraphTest, TorusIsCutIntoADiskThroughAllSingularities) {
  const TriMesh mesh = test::MakeTorusMesh(2.0, 0.7, 24, 10);
  const std::vector<int> singular = {3, 57, 130};
  const CutGraph cut = ComputeCutGraph(mesh, singular);
  EXPECT_EQ(CutMeshEuler(mesh, cut), 1);
  for (int s : singular) {
    int seams = 0;
    for (const auto& eh : OpenMesh::make_smart(mesh.vertex_handle(s), mesh).edges())
      seams += cut.seam[eh.idx()];
    EXPECT_GE(seams, 1) << "singularity " << s << " is not on the cut";
  }
  EXPECT_GT(cut.length, 0.0);
}

TEST(CutGraphTest, DiskWithoutSingularitiesNeedsNoSeam) {
  const TriMesh mesh = test::MakeGridMesh(6, 5, [](double x, double y) { return x * y; });
  const CutGraph cut = ComputeCutGraph(mesh, {});
  EXPECT_EQ(cut.num_seam_edges, 0);
  EXPECT_EQ(CutMeshEuler(mesh, cut), 1);
}

TEST(CutGraphTest, InteriorSingularityOfADiskIsJoinedToTheBoundary) {
  const TriMesh mesh = test::MakeGridMesh(8, 8, [](double, double) { return 0.0; });
  const int center = 4 * 9 + 4;
  const CutGraph cut = ComputeCutGraph(mesh, {center});
  EXPECT_EQ(cut.num_seam_edges, 4);  // the shortest path to the boundary
  EXPECT_EQ(CutMeshEuler(mesh, cut), 1);
}

TEST(CutGraphTest, RealMeshesWithHandlesAndHoles) {
  for (const char* name :
       {"3holes.off", "plane_holes.obj", "fertility_tri.obj", "demosthenes-low-res.obj"}) {
    IPVF_TEST_MESH(path, name);
    TriMesh mesh;
    std::string error;
    ASSERT_TRUE(ReadTriMesh(path, &mesh, &error)) << error;
    const CutGraph cut = ComputeCutGraph(mesh, {0, 10, 100});
    EXPECT_EQ(CutMeshEuler(mesh, cut), 1) << name;
  }
}

}  // namespace
}  // namespace ipvf
