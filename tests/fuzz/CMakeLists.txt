# libFuzzer binaries, one per target (configure with clang and -DIPVF_FUZZ=ON; see README):
#   CC=clang CXX=clang++ cmake -B build-fuzz -DIPVF_FUZZ=ON -DIPVF_BUILD_TESTS=OFF
#   cmake --build build-fuzz -j2 --target fuzz_mesh
#   build-fuzz/tests/fuzz/fuzz_mesh -max_total_time=600 tests/fuzz/corpus/mesh
foreach(target constraints rawfield ffield dmat mesh result strokes)
  add_executable(fuzz_${target} fuzz_main.cc fuzz_targets.cc)
  target_compile_definitions(fuzz_${target} PRIVATE IPVF_FUZZ_TARGET="${target}")
  target_link_libraries(fuzz_${target} PRIVATE ipvf_core ipvf_render -fsanitize=fuzzer)
endforeach()
