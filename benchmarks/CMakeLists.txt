add_executable(factorization_floor factorization_floor.cc)
target_include_directories(factorization_floor PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(factorization_floor PRIVATE ipvf_core gflags ${CHOLMOD_LIBRARY})
ipvf_warnings(factorization_floor)

add_executable(subdivide_mesh subdivide_mesh.cc)
target_link_libraries(subdivide_mesh PRIVATE ipvf_core gflags)
ipvf_warnings(subdivide_mesh)

add_executable(hausdorff hausdorff.cc)
target_link_libraries(hausdorff PRIVATE ipvf_core gflags)
ipvf_warnings(hausdorff)

add_executable(quad_quality quad_quality.cc)
target_link_libraries(quad_quality PRIVATE ipvf_core gflags)
ipvf_warnings(quad_quality)

add_executable(feature_alignment feature_alignment.cc)
target_link_libraries(feature_alignment PRIVATE ipvf_core gflags)
ipvf_warnings(feature_alignment)

add_executable(mesh_variants mesh_variants.cc)
target_link_libraries(mesh_variants PRIVATE ipvf_core gflags)
ipvf_warnings(mesh_variants)

add_executable(field_stats field_stats.cc)
target_link_libraries(field_stats PRIVATE ipvf_core gflags)
ipvf_warnings(field_stats)

add_executable(edit_constraints edit_constraints.cc)
target_link_libraries(edit_constraints PRIVATE ipvf_core gflags)
ipvf_warnings(edit_constraints)

add_executable(curl_map curl_map.cc)
target_link_libraries(curl_map PRIVATE ipvf_core gflags)
ipvf_warnings(curl_map)
