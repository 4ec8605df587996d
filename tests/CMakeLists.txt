find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary (links once; 2-core machines). Tests pair 1:1 with what they test.
add_executable(ipvf_tests
  test_meshes.cc
  # cost_functions/
  smoothness_term_test.cc
  polycurl_term_test.cc
  polyquotient_term_test.cc
  barrier_term_test.cc
  closeness_term_test.cc
  matched_curl_term_test.cc
  six_field_terms_test.cc
  # src/
  mesh_geometry_test.cc
  field_io_test.cc
  constraints_test.cc
  strokes_test.cc
  initial_field_test.cc
  six_field_test.cc
  curl_measure_test.cc
  staged_solver_test.cc
  gauss_newton_test.cc
  problem_builder_test.cc
  mesh_io_test.cc
  mesh_validation_test.cc
  fuzz_replay_test.cc
  atomic_file_test.cc
  text_reader_test.cc
  ply_format_test.cc
  fuzz/fuzz_targets.cc
  matchings_test.cc
  cut_graph_test.cc
  seamless_integration_test.cc
  end_to_end_test.cc
  batch_test.cc
  render_test.cc
  integer_grid_map_test.cc
  fixed_value_solver_test.cc
  integer_relations_test.cc
  flip_repair_test.cc
  quad_pipeline_test.cc
  run_pipeline_test.cc
  quad_defects_test.cc
  quad_projection_test.cc
  detail_sizing_test.cc
  quad_extraction_test.cc
  quad_relaxation_test.cc
  mesh_smoothing_test.cc
  field_transfer_test.cc
  proxy_solve_test.cc
  singularity_pairs_test.cc
  curvature_test.cc
  curvature_constraints_test.cc
  features_test.cc
  feature_constraints_test.cc
)
target_link_libraries(ipvf_tests PRIVATE ipvf_core ipvf_render GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(ipvf_tests PRIVATE
  IPVF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IPVF_TEST_MESHES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/meshes"
  IPVF_BINARY="$<TARGET_FILE:ipvf>"
  IPVF_BATCH_BINARY="$<TARGET_FILE:ipvf_batch>"
  IPVF_RENDER_BINARY="$<TARGET_FILE:ipvf_render_tool>")
add_dependencies(ipvf_tests ipvf ipvf_batch ipvf_render_tool)
# The headers (nearly) every test file parses, precompiled once: GoogleTest, OpenMesh (IO first,
# as mesh/tri_mesh.h has it), Eigen and Ceres: the test files compile about a quarter faster
# (benchmarks/README.md, "Build time"), which CI pays twice (Release, ASan).
target_precompile_headers(ipvf_tests PRIVATE
  <gtest/gtest.h> <OpenMesh/Core/IO/MeshIO.hh> <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
  <Eigen/Core> <Eigen/Geometry> <Eigen/SparseCore> <ceres/ceres.h>
  <algorithm> <cmath> <complex> <filesystem> <fstream> <map> <random> <string> <vector>)
ipvf_warnings(ipvf_tests)
if(IPVF_SANITIZE)
  # System-library leaks the render tests meet (see the file); the tools run by the tests
  # inherit the environment.
  gtest_discover_tests(ipvf_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
else()
  gtest_discover_tests(ipvf_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# Source formatting (.clang-format, Google base).
add_test(NAME clang_format COMMAND ${PROJECT_SOURCE_DIR}/tools/check_format.sh)
