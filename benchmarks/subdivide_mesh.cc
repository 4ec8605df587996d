// Makes the large meshes of the scaling study: n rounds of Loop subdivision (OpenMesh's
// Subdivider::Uniform::LoopT, 4x the faces per round) of a mesh, written as OBJ.
//   subdivide_mesh --mesh=IN --rounds=N --output=OUT.obj
#include <gflags/gflags.h>

#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <cstdio>

#include "mesh/tri_mesh.h"

DEFINE_string(mesh, "", "Input mesh (obj, off, ply, stl).");
DEFINE_int32(rounds, 1, "Loop subdivision rounds (each multiplies the faces by 4).");
DEFINE_string(output, "", "Output OBJ.");

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  ipvf::TriMesh mesh;
  std::string error;
  if (!ipvf::ReadTriMesh(FLAGS_mesh, &mesh, &error)) {
    std::fprintf(stderr, "subdivide_mesh: %s\n", error.c_str());
    return 1;
  }
  if (FLAGS_output.empty() || FLAGS_rounds < 0) {
    std::fprintf(stderr, "subdivide_mesh: --output is required and --rounds must be >= 0\n");
    return 1;
  }
  OpenMesh::Subdivider::Uniform::LoopT<ipvf::TriMesh, double> loop;
  loop.attach(mesh);
  loop(static_cast<size_t>(FLAGS_rounds));
  loop.detach();
  if (!OpenMesh::IO::write_mesh(mesh, FLAGS_output, OpenMesh::IO::Options(), 10)) {
    std::fprintf(stderr, "subdivide_mesh: %s: cannot write\n", FLAGS_output.c_str());
    return 1;
  }
  std::printf("%s: %zu faces\n", FLAGS_output.c_str(), mesh.n_faces());
  return 0;
}
