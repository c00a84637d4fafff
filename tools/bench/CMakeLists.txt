# Google Benchmark programs (FLEXGRAPH_BUILD_BENCHMARKS). Results and how to
# run them: docs/performance.md.
find_package(benchmark 1.7 REQUIRED)

# Assembly and factorisation of a 3D spring lattice (~30k DOFs) with every
# linear solver component.
add_executable(bench_linear_solvers bench_linear_solvers.cpp)
target_link_libraries(bench_linear_solvers PRIVATE flexgraph_components benchmark::benchmark)
