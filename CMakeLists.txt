cmake_minimum_required(VERSION 3.16)
project(ipvf VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IPVF_BUILD_TESTS "Build the test suite" ON)
option(IPVF_BUILD_BENCHMARKS "Build the benchmark programs" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer for every target:
#   cmake -B build-asan -DIPVF_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo && cmake --build build-asan -j2
#   (cd build-asan && ctest --output-on-failure)
option(IPVF_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets (tests/fuzz), with ASan + UBSan; needs clang (see README):
#   CC=clang CXX=clang++ cmake -B build-fuzz -DIPVF_FUZZ=ON -DIPVF_BUILD_TESTS=OFF -DIPVF_BUILD_BENCHMARKS=OFF
option(IPVF_FUZZ "Build the libFuzzer targets (clang)" OFF)
# Under ASan, Eigen stops assuming that glibc's malloc is 16-byte aligned (Memory.h checks
# __SANITIZE_ADDRESS__) and switches to its own aligned allocator, whose blocks cannot be freed by
# code built without ASan (Debian's libceres) or the other way round: the gradient-checker tests
# failed with heap-buffer-overflow in handmade_aligned_free. Both builds keep the system
# library's assumption.
set(IPVF_SANITIZER_EIGEN_FLAG -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
if(IPVF_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g
                      ${IPVF_SANITIZER_EIGEN_FLAG})
  add_link_options(-fsanitize=address,undefined)
endif()
if(IPVF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      ${IPVF_SANITIZER_EIGEN_FLAG})
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(gflags REQUIRED)
find_package(glog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_library(OPENBLAS_LIBRARY NAMES openblas REQUIRED)
find_library(CHOLMOD_LIBRARY NAMES cholmod REQUIRED)
find_library(METIS_LIBRARY NAMES metis REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)

# Debian's libceres links ATLAS directly. Linking OpenBLAS first (and keeping it even though
# nothing references it directly) makes CHOLMOD inside Ceres resolve its BLAS symbols to
# OpenBLAS: 1.44x faster factorizations measured here (benchmarks/README.md). One interface
# target carries it.
add_library(ipvf_blas INTERFACE)
# As link options, not libraries: CMake places options ahead of every library on the link line,
# so OpenBLAS comes first among the executable's shared libraries whatever the layers link.
target_link_options(ipvf_blas INTERFACE "LINKER:--no-as-needed" ${OPENBLAS_LIBRARY}
                    "LINKER:--as-needed")

# -Wmaybe-uninitialized is off for GCC: all 18 of its hits in a full build (GCC 12) are at
# std::allocator::construct (new_allocator.h:175); the ones traced come from OpenMesh's
# PropertyT::push_back() appending a default-constructed VectorT (three uninitialized doubles by
# design), inlined into our files, where no pragma or SYSTEM include reaches them.
# -Wuninitialized (definite uses) stays on.
function(ipvf_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endfunction()

# CHOLMOD (SuiteSparse) for the layers that factorize: mesh (smoothing), field (initial field),
# solve (Gauss-Newton), integrate (Poisson).
add_library(ipvf_cholmod INTERFACE)
target_include_directories(ipvf_cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(ipvf_cholmod INTERFACE ${CHOLMOD_LIBRARY})

# ---- Layers ---------------------------------------------------------------------------------
# One static library per folder, bottom to top:
#   common -> util -> cost_functions -> mesh -> field -> solve, integrate -> quad -> pipeline
#   -> report, render
# A layer's sources see only their own folder and the folders of the layers they are allowed to
# use: each gets an include root build/layers/<layer>/ holding symbolic links to exactly those
# folders, so an include of a higher layer (or of a sibling it may not use) fails to compile.
# `cmake --build build --target ipvf_layers` prints the include graph per layer.
set(IPVF_LAYER_ROOTS ${CMAKE_BINARY_DIR}/layers)
function(ipvf_layer_root name)  # ARGN: the folders the layer may include, besides its own
  set(root ${IPVF_LAYER_ROOTS}/${name})
  file(MAKE_DIRECTORY ${root})
  foreach(dir ${name} ${ARGN})
    if(dir STREQUAL "cost_functions")
      set(target_dir ${PROJECT_SOURCE_DIR}/cost_functions)
    else()
      set(target_dir ${PROJECT_SOURCE_DIR}/src/${dir})
    endif()
    if(NOT EXISTS ${root}/${dir})
      file(CREATE_LINK ${target_dir} ${root}/${dir} SYMBOLIC)
    endif()
  endforeach()
endfunction()
# ipvf_layer(NAME USES folder... SOURCES file... LINK target...)
function(ipvf_layer name)
  cmake_parse_arguments(L "" "" "USES;SOURCES;LINK" ${ARGN})
  ipvf_layer_root(${name} ${L_USES})
  add_library(ipvf_${name} STATIC ${L_SOURCES})
  target_include_directories(ipvf_${name} PRIVATE ${IPVF_LAYER_ROOTS}/${name})
  target_link_libraries(ipvf_${name} PUBLIC ${L_LINK})
  target_compile_definitions(ipvf_${name} PUBLIC _USE_MATH_DEFINES)
  ipvf_warnings(ipvf_${name})
endfunction()

# The shared vocabulary (face block size, per-edge constants and transport): headers only.
ipvf_layer_root(common)
ipvf_layer(util SOURCES src/util/atomic_file.cc src/util/blas_threads.cc src/util/ply_format.cc
  src/util/text_reader.cc src/util/string_format.cc
  LINK ipvf_blas Eigen3::Eigen)
# OpenMP for omp_set_max_active_levels (util/blas_threads.cc): private, so no other layer is
# compiled with -fopenmp (Eigen would then parallelize its products); static-library consumers
# still link libgomp.
target_link_libraries(ipvf_util PRIVATE OpenMP::OpenMP_CXX)
# Energy terms (paper Eq. 18-23): no OpenMesh, no flags.
ipvf_layer(cost_functions USES common
  SOURCES cost_functions/smoothness_term.cc cost_functions/polycurl_term.cc
          cost_functions/polyquotient_term.cc cost_functions/barrier_term.cc
          cost_functions/matched_curl_term.cc cost_functions/six_polycurl_term.cc
          cost_functions/six_order_term.cc cost_functions/six_smoothness_term.cc
  LINK Ceres::ceres Eigen3::Eigen)
ipvf_layer(mesh USES common util
  SOURCES src/mesh/tri_mesh.cc src/mesh/mesh_io.cc src/mesh/mesh_validation.cc
          src/mesh/mesh_geometry.cc src/mesh/mesh_smoothing.cc src/mesh/features.cc
          src/mesh/curvature.cc src/mesh/edge_paths.cc src/mesh/triangle_grid.cc
          src/mesh/mesh_decimation.cc
  LINK ipvf_util ipvf_cholmod OpenMeshCore OpenMeshTools Eigen3::Eigen glog::glog)
ipvf_layer(field USES common util mesh
  SOURCES src/field/frame_field.cc src/field/field_io.cc src/field/constraints.cc
          src/field/surface_index.cc src/field/strokes_io.cc src/field/stroke_tracer.cc
          src/field/strokes.cc src/field/initial_field.cc src/field/field_transfer.cc
          src/field/feature_constraints.cc src/field/curl_measure.cc
          src/field/curvature_constraints.cc src/field/field_resample.cc
  LINK ipvf_mesh)
ipvf_layer(solve USES common util cost_functions mesh field
  SOURCES src/solve/solver_options.cc src/solve/problem_builder.cc src/solve/staged_solver.cc
          src/solve/gauss_newton.cc src/solve/normal_equations.cc src/solve/metis_ordering.cc
  LINK ipvf_field ipvf_cost_functions Ceres::ceres glog::glog ${METIS_LIBRARY})
ipvf_layer(integrate USES common util mesh field
  SOURCES src/integrate/matchings.cc src/integrate/cut_graph.cc
          src/integrate/seamless_integration.cc src/integrate/fixed_value_solver.cc
          src/integrate/singularity_pairs.cc src/integrate/param_measures.cc
          src/integrate/param_io.cc
  LINK ipvf_field)
ipvf_layer(quad USES common util cost_functions mesh field integrate
  SOURCES src/quad/integer_grid_map.cc src/quad/integer_relations.cc src/quad/flip_repair.cc
          src/quad/uv_charts.cc src/quad/iso_line_graph.cc src/quad/face_walks.cc src/quad/quad_mesh.cc
          src/quad/quad_mesh_cleanup.cc src/quad/polygon_quadrangulation.cc
          src/quad/quad_extraction.cc src/quad/quad_relaxation.cc src/quad/quad_defects.cc
          src/quad/quad_projection.cc src/quad/detail_sizing.cc
  LINK ipvf_integrate ipvf_cost_functions)
ipvf_layer(pipeline USES common util cost_functions mesh field solve integrate quad
  SOURCES src/pipeline/prepare_inputs.cc src/pipeline/design_copy.cc src/pipeline/solve_field.cc
          src/pipeline/quad_stage.cc src/pipeline/mesh_results.cc src/pipeline/proxy_solve.cc
          src/pipeline/run_pipeline.cc
  LINK ipvf_solve ipvf_quad)
ipvf_layer(report USES common util cost_functions mesh field solve integrate quad pipeline
  SOURCES src/report/report.cc src/report/batch_summary.cc src/report/run_outputs.cc
  LINK ipvf_pipeline PRIVATE nlohmann_json::nlohmann_json)

# Everything below the pictures, with the whole tree as include path: for the tools, the tests
# and the benchmarks, which sit above every layer.
add_library(ipvf_core INTERFACE)
target_include_directories(ipvf_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
                                               ${CMAKE_CURRENT_SOURCE_DIR}/src)
# OpenBLAS first on every link line (see ipvf_blas above).
target_link_libraries(ipvf_core INTERFACE ipvf_blas ipvf_report ipvf_pipeline)

# Pictures: OpenGL through OSMesa (Mesa's off-screen software renderer) for the 3D
# views, Cairo for the 2D UV layout, the overlays and the PNG/SVG files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
ipvf_layer(render USES common util cost_functions mesh field solve integrate quad pipeline
  SOURCES src/render/image.cc src/render/render_scene.cc src/render/surface_render.cc
          src/render/uv_layout.cc src/render/render_results.cc src/render/gl_api.cc
  LINK ipvf_pipeline PRIVATE PkgConfig::CAIRO ${CMAKE_DL_LIBS})
# OSMesa is not linked but loaded with dlopen when the first picture is drawn
# (src/render/gl_api.h says why): its headers only, and the real path of its library.
target_include_directories(ipvf_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
list(GET OSMESA_LINK_LIBRARIES 0 ipvf_osmesa_library)
get_filename_component(ipvf_osmesa_library "${ipvf_osmesa_library}" REALPATH)
set_source_files_properties(src/render/gl_api.cc PROPERTIES
  COMPILE_DEFINITIONS "IPVF_OSMESA_LIBRARY=\"${ipvf_osmesa_library}\"")

# --help in groups for the tools (tools/flag_help.h).
add_library(ipvf_flag_help STATIC tools/flag_help.cc)
target_include_directories(ipvf_flag_help PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ipvf_flag_help PUBLIC gflags)
ipvf_warnings(ipvf_flag_help)
add_executable(ipvf tools/ipvf.cc)
target_link_libraries(ipvf PRIVATE ipvf_core ipvf_render ipvf_flag_help gflags)
ipvf_warnings(ipvf)

add_executable(ipvf_render_tool tools/ipvf_render.cc)
set_target_properties(ipvf_render_tool PROPERTIES OUTPUT_NAME ipvf_render)
target_link_libraries(ipvf_render_tool PRIVATE ipvf_core ipvf_render ipvf_flag_help gflags)
ipvf_warnings(ipvf_render_tool)

add_executable(ipvf_batch tools/ipvf_batch.cc)
target_link_libraries(ipvf_batch PRIVATE ipvf_core ipvf_render ipvf_flag_help gflags)
add_dependencies(ipvf_batch ipvf)
ipvf_warnings(ipvf_batch)

if(IPVF_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(IPVF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(IPVF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

add_custom_target(ipvf_layers COMMAND bash ${PROJECT_SOURCE_DIR}/tools/include_graph.sh
                  COMMENT "the include graph per layer" VERBATIM)
