# Tests. Every tests/<area>/test_*.cpp becomes one GoogleTest program; its
# tests are registered with ctest under "<area>.<Suite>.<Test>".
find_package(GTest REQUIRED)
include(GoogleTest)

# AllocationCounter.cpp replaces operator new in the programs that call it
# (not under ThreadSanitizer, which owns operator new: no count there).
add_library(flexgraph_test_support STATIC support/TestScene.cpp support/AllocationCounter.cpp)
target_include_directories(flexgraph_test_support PUBLIC ${FLEXGRAPH_ROOT} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexgraph_test_support PUBLIC flexgraph_components GTest::gtest)
target_compile_definitions(flexgraph_test_support PUBLIC
  FLEXGRAPH_SOURCE_DIR="${FLEXGRAPH_ROOT}"
  FLEXGRAPH_BINARY="$<TARGET_FILE:flexgraph>")
# The test programs compile with this library's PCH (REUSE_FROM below), which
# GCC accepts only if built with their -fPIE, not a library's -fPIC.
set_target_properties(flexgraph_test_support PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_compile_options(flexgraph_test_support PRIVATE -fPIE)
flexgraph_precompile_headers(flexgraph_test_support TESTS)

# Programs whose tests take over 20 s on the 2-core machine: ctest label "slow"
# (ctest -LE slow leaves them out).
set(FLEXGRAPH_SLOW_TESTS planner_test_trajopt_replay)

foreach(area unit verification cli planner render)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/test_*.cpp)
  foreach(source ${tests})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${area}_${name} ${source})
    target_link_libraries(${area}_${name} PRIVATE flexgraph_test_support GTest::gtest_main)
    flexgraph_reuse_precompiled_headers(${area}_${name} flexgraph_test_support)
    add_dependencies(${area}_${name} flexgraph)
    set(labels "")
    if(${area}_${name} IN_LIST FLEXGRAPH_SLOW_TESTS)
      set(labels slow)
    endif()
    # PRE_TEST: tests are listed when ctest runs, so new data files (bad scenes) count at once.
    gtest_discover_tests(${area}_${name} TEST_PREFIX "${area}." DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS "${labels}")
  endforeach()
endforeach()

# --video end to end (render/video.sh): ffmpeg is optional, so without it the test is skipped (77).
add_test(NAME render.Video.FramesBecomeAnMp4 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/render/video.sh
         $<TARGET_FILE:flexgraph> ${FLEXGRAPH_ROOT} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(render.Video.FramesBecomeAnMp4 PROPERTIES SKIP_RETURN_CODE 77)

# tools/sofa-compatibility.py on scenes written for it (tests/data/sofa-compat*), Debian's python3.
# EndToEnd and Faults run the program under the script's address-space limit
# (RLIMIT_AS); a sanitizer runtime cannot start under it (it reserves terabytes
# of shadow memory), so those two run in the plain builds only.
set(sofa_compatibility_cases Classification Families Fragments)
if(NOT FLEXGRAPH_SANITIZE)
  list(APPEND sofa_compatibility_cases EndToEnd Faults)
endif()
foreach(case ${sofa_compatibility_cases})
  add_test(NAME tools.SofaCompatibility.${case}
           COMMAND ${CMAKE_COMMAND} -E env FLEXGRAPH_BINARY=$<TARGET_FILE:flexgraph>
                   /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_sofa_compatibility.py ${case})
endforeach()

# The Python module (tools/python): pytest on each file of tests/python, with
# Debian's python3 and the package in the build tree. -p no:cacheprovider:
# pytest writes nothing into the source tree.
if(FLEXGRAPH_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(source ${python_tests})
    get_filename_component(name ${source} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                     FLEXGRAPH_CLI=$<TARGET_FILE:flexgraph>
                     /usr/bin/python3 -m pytest -p no:cacheprovider -q ${source})
  endforeach()
endif()

# The C++ sources are formatted as .clang-format says (clang-format-14, as tools/install-deps.sh installs).
add_test(NAME format.ClangFormat COMMAND bash ${FLEXGRAPH_ROOT}/tools/check-format.sh ${FLEXGRAPH_ROOT})

# Plugins: the loader's error cases (plugins/), and the SDK installed into a
# temporary prefix with plugins/example built against it out of tree (install/).
add_subdirectory(plugins)
target_compile_definitions(unit_test_plugin_loader PRIVATE FLEXGRAPH_TEST_PLUGIN_DIR="${FLEXGRAPH_TEST_PLUGIN_DIR}")
add_dependencies(unit_test_plugin_loader ${FLEXGRAPH_TEST_PLUGINS})
add_subdirectory(install)

# Benchmarks (tools/bench): each program runs one of its cheapest benchmarks
# once, so that a scene a benchmark loads (and its includes) cannot break
# unnoticed; these are not timings. bench_linear_solvers is left out: its
# set-up alone checks every solver on a 30k-DOF lattice (minutes).
if(FLEXGRAPH_BUILD_BENCHMARKS)
  foreach(smoke "bench_oring;OringSuccess/physics" "bench_fem_torus;Fem/energy"
                "bench_trajopt;NewtonIteration/5/1" "bench_render;BM_Gather/0" "bench_beam;Beam/energy"
                "bench_clamped_bar;Bar/6x6x20/cholmod/one/threads:2")
    list(GET smoke 0 program)
    list(GET smoke 1 filter)
    add_test(NAME bench.${program}.Runs
             COMMAND ${program} --benchmark_filter=^${filter} --benchmark_min_time=0.001 --benchmark_repetitions=1)
  endforeach()
endif()

if(FLEXGRAPH_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The VTK format test writes zlib-compressed arrays.
find_package(ZLIB REQUIRED)
target_link_libraries(unit_test_mesh_vtk_formats PRIVATE ZLIB::ZLIB)
