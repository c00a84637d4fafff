# libFuzzer targets (FLEXGRAPH_BUILD_FUZZERS). They need clang: configure with
# the "fuzz" or "asan" preset, which also build the libraries with sanitizers
# and -fsanitize=fuzzer-no-link, then run tools/fuzz/run-fuzzer.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLEXGRAPH_BUILD_FUZZERS needs clang and libFuzzer: configure with --preset fuzz (or asan)")
endif()

# fuzz_TARGET from fuzz_TARGET.cpp, and a regression test that runs it once
# over its corpus folders (no fuzzing): `ctest --preset fuzz` and `--preset asan` run it.
function(flexgraph_fuzz_target target)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE flexgraph_components)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${target}.corpus COMMAND fuzz_${target} -runs=0 ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# Every scene of the repository, good and bad.
flexgraph_fuzz_target(scene_loader ${FLEXGRAPH_ROOT}/scenes ${FLEXGRAPH_ROOT}/tests/data)
# Trajectory files (JSON and CSV): read, and when read, written back and read again.
flexgraph_fuzz_target(trajectory_file ${FLEXGRAPH_ROOT}/tests/data/bad/trajectory ${FLEXGRAPH_ROOT}/scenes/examples/data)
flexgraph_fuzz_target(rigid_mass_file ${FLEXGRAPH_ROOT}/tests/data/rigid)
# The mesh readers (MeshGmshLoader, MeshVTKLoader, MeshOBJLoader, MeshSTLLoader): the good meshes and the bad ones.
flexgraph_fuzz_target(mesh_gmsh ${FLEXGRAPH_ROOT}/tests/data/meshes ${FLEXGRAPH_ROOT}/tests/data/bad/mesh)
flexgraph_fuzz_target(mesh_vtk ${FLEXGRAPH_ROOT}/tests/data/meshes ${FLEXGRAPH_ROOT}/tests/data/bad/mesh)
flexgraph_fuzz_target(mesh_obj ${FLEXGRAPH_ROOT}/tests/data/meshes ${FLEXGRAPH_ROOT}/tests/data/bad/mesh)
flexgraph_fuzz_target(mesh_stl ${FLEXGRAPH_ROOT}/tests/data/meshes ${FLEXGRAPH_ROOT}/tests/data/bad/mesh)
