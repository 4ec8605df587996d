// Mesh variants for the robustness experiments (Diamanti et al. 2015, Fig. 8 and 9): a coarser
// copy and a noisy copy of a mesh, written as OBJ, to run ipvf on and compare with field_stats.
//   mesh_variants --mesh=IN --decimated=OUT.obj --decimate_fraction=0.5
//                 --noisy=OUT2.obj --noise=0.2 --seed=1  (one command line)
// Decimated: src/mesh/mesh_decimation.h (OpenMesh's Decimater, quadric error priority, collapses
// that would turn a face normal by more than 90 degrees or leave a thinner triangle refused) down
// to --decimate_fraction of the faces, or as close as legal collapses get; then rebuilt through
// the input checks, so the vertices and faces are renumbered (face ids, and so constraints files,
// do not carry over). The aspect-ratio bound came with the proxy solve (bd08ca7); the Fig. 8
// decimated row in benchmarks/README.md was measured again with it.
// Noisy: each vertex moved along its vertex normal (OpenMesh's, from the face normals) by a
// uniform random amount in [-noise, noise] times the mean edge length (std::mt19937 seeded with
// --seed, vertices in order); same connectivity, same vertex and face order, so the input's
// constraints files still apply.
// Either output may be omitted. Each written file is read back through ipvf's mesh reader (the
// validation every ipvf run does) and rejected with its message if it does not pass. Prints one
// line per written file: `path vertices=V faces=F`.
#include <gflags/gflags.h>

#include <OpenMesh/Core/System/omstream.hh>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "mesh/mesh_decimation.h"
#include "mesh/tri_mesh.h"

DEFINE_string(mesh, "", "Input mesh (OBJ, OFF, PLY or STL; read and validated as ipvf does).");
DEFINE_string(decimated, "", "Output OBJ of the decimated copy (omit to skip).");
DEFINE_double(decimate_fraction, 0.5, "Fraction of the input's faces the decimated copy keeps.");
DEFINE_string(noisy, "", "Output OBJ of the noisy copy (omit to skip).");
DEFINE_double(noise, 0.2, "Largest displacement along the vertex normal, in mean edge lengths.");
DEFINE_int32(seed, 1, "Seed of the noise (std::mt19937).");

namespace {

double MeanEdgeLength(const ipvf::TriMesh& mesh) {
  double sum = 0.0;
  for (const auto& eh : mesh.edges()) sum += mesh.calc_edge_length(eh);
  return mesh.n_edges() > 0 ? sum / mesh.n_edges() : 0.0;
}

void AddNoise(ipvf::TriMesh* mesh, double noise, int seed) {
  const double scale = noise * MeanEdgeLength(*mesh);
  mesh->request_face_normals();
  mesh->request_vertex_normals();
  mesh->update_normals();
  std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const auto& vh : mesh->vertices()) {
    const double t = uniform(rng);  // drawn for every vertex, so the sequence is per vertex id
    mesh->set_point(vh, mesh->point(vh) + mesh->normal(vh) * (t * scale));
  }
  mesh->release_vertex_normals();
  mesh->release_face_normals();
}

// Writes the mesh and reads it back through ipvf's reader; prints the line or the error.
bool WriteChecked(const ipvf::TriMesh& mesh, const std::string& path) {
  omlog().disable();  // OpenMesh's "[OBJWriter] : write file"; its errors still go to omerr
  const bool written = OpenMesh::IO::write_mesh(mesh, path, OpenMesh::IO::Options(), 17);
  omlog().enable();
  if (!written) {
    std::fprintf(stderr, "mesh_variants: %s: cannot write\n", path.c_str());
    return false;
  }
  ipvf::TriMesh check;
  std::string error;
  if (!ipvf::ReadTriMesh(path, &check, &error)) {
    std::fprintf(stderr, "mesh_variants: written mesh rejected by ipvf's reader: %s\n",
                 error.c_str());
    return false;
  }
  std::printf("%s vertices=%zu faces=%zu\n", path.c_str(), check.n_vertices(), check.n_faces());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "mesh_variants --mesh=IN [--decimated=OUT.obj --decimate_fraction=0.5] "
      "[--noisy=OUT2.obj --noise=0.2 --seed=1]");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_mesh.empty() || (FLAGS_decimated.empty() && FLAGS_noisy.empty())) {
    std::fprintf(stderr,
                 "mesh_variants: --mesh and at least one of --decimated, --noisy are required\n");
    return 1;
  }
  if (!(FLAGS_decimate_fraction > 0.0 && FLAGS_decimate_fraction <= 1.0)) {
    std::fprintf(stderr, "mesh_variants: --decimate_fraction must be in (0, 1]\n");
    return 1;
  }
  if (!(FLAGS_noise >= 0.0) || !std::isfinite(FLAGS_noise)) {
    std::fprintf(stderr, "mesh_variants: --noise must be a finite number >= 0\n");
    return 1;
  }
  ipvf::TriMesh input;
  std::string error;
  if (!ipvf::ReadTriMesh(FLAGS_mesh, &input, &error)) {
    std::fprintf(stderr, "mesh_variants: %s\n", error.c_str());
    return 1;
  }
  if (!FLAGS_decimated.empty()) {
    ipvf::TriMesh mesh;
    if (!ipvf::DecimateMesh(input, std::lround(FLAGS_decimate_fraction * input.n_faces()), &mesh,
                            &error)) {
      std::fprintf(stderr, "mesh_variants: %s\n", error.c_str());
      return 1;
    }
    if (!WriteChecked(mesh, FLAGS_decimated)) return 1;
  }
  if (!FLAGS_noisy.empty()) {
    ipvf::TriMesh mesh = input;
    AddNoise(&mesh, FLAGS_noise, FLAGS_seed);
    if (!WriteChecked(mesh, FLAGS_noisy)) return 1;
  }
  return 0;
}
