# libFuzzer targets (FLEXGRAPH_BUILD_FUZZERS). They need clang: configure with
# the "fuzz" or "asan" preset, which also build the libraries with sanitizers
# and -fsanitize=fuzzer-no-link, then run tools/fuzz/run-fuzzer.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLEXGRAPH_BUILD_FUZZERS needs clang and libFuzzer: configure with --preset fuzz (or asan)")
endif()

add_executable(fuzz_scene_loader fuzz_scene_loader.cpp)
target_link_libraries(fuzz_scene_loader PRIVATE flexgraph_components)
target_compile_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer)

# Regression test: every scene of the repository, good and bad, runs through
# the target once (no fuzzing). `ctest --preset fuzz` and `--preset asan` run it.
add_test(NAME fuzz.scene_loader.corpus
         COMMAND fuzz_scene_loader -runs=0 ${FLEXGRAPH_ROOT}/scenes ${FLEXGRAPH_ROOT}/tests/data
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Trajectory files (JSON and CSV): read, and when read, written back and read again.
add_executable(fuzz_trajectory_file fuzz_trajectory_file.cpp)
target_link_libraries(fuzz_trajectory_file PRIVATE flexgraph_components)
target_compile_options(fuzz_trajectory_file PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_trajectory_file PRIVATE -fsanitize=fuzzer)
add_test(NAME fuzz.trajectory_file.corpus
         COMMAND fuzz_trajectory_file -runs=0 ${FLEXGRAPH_ROOT}/tests/data/bad/trajectory
                 ${FLEXGRAPH_ROOT}/scenes/examples/data
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
