// A small curved torus (480 faces), no constraints, initial field = the smoothest cross field
// with multiplicative noise: the solver tests' common starting point.
#ifndef IPVF_TESTS_NOISY_TORUS_PROBLEM_H_
#define IPVF_TESTS_NOISY_TORUS_PROBLEM_H_

#include <gtest/gtest.h>

#include <complex>
#include <random>
#include <string>
#include <vector>

#include "field/initial_field.h"
#include "mesh/mesh_geometry.h"
#include "test_meshes.h"

namespace ipvf::test {

struct NoisyTorusProblem {
  NoisyTorusProblem() : mesh(MakeTorusMesh(2.0, 0.8, 24, 10)) {
    std::string error;
    EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error));
    std::vector<int> components;
    const int n = FaceComponents(mesh, &components);
    InitialFieldInfo info;
    std::vector<FaceConstraint> none;
    EXPECT_TRUE(ComputeInitialField(geometry, components, n, none, /*partial_holds_length=*/false,
                                    &field, &info, &error));
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.1);
    for (int f = 0; f < field.num_faces(); ++f)
      field.set(f, field.alpha(f) * std::polar(1.0 + noise(rng), noise(rng)),
                field.beta(f) * std::polar(1.0 + noise(rng), noise(rng)));
    RepairOrientation(&field);
  }
  TriMesh mesh;
  MeshGeometry geometry;
  FrameField field;
};

}  // namespace ipvf::test

#endif  // IPVF_TESTS_NOISY_TORUS_PROBLEM_H_
