# Google Benchmark programs (FLEXGRAPH_BUILD_BENCHMARKS). Results and how to
# run them: docs/performance.md.
find_package(benchmark 1.7 REQUIRED)

# Assembly and factorisation of a 3D spring lattice (~30k DOFs) with every
# linear solver component.
add_executable(bench_linear_solvers bench_linear_solvers.cpp)
target_link_libraries(bench_linear_solvers PRIVATE flexgraph_components benchmark::benchmark)

# Steps per second of the paper's O-ring success scene.
add_executable(bench_oring bench_oring.cpp)
target_link_libraries(bench_oring PRIVATE flexgraph_components benchmark::benchmark nlohmann_json::nlohmann_json)
target_compile_definitions(bench_oring PRIVATE FLEXGRAPH_SOURCE_DIR="${FLEXGRAPH_ROOT}")

# Energy, gradient and Hessian assembly and one Newton iteration of the
# tetrahedral FEM on the paper's 1088-node torus.
add_executable(bench_fem_torus bench_fem_torus.cpp)
target_link_libraries(bench_fem_torus PRIVATE flexgraph_components benchmark::benchmark)
target_compile_definitions(bench_fem_torus PRIVATE FLEXGRAPH_SOURCE_DIR="${FLEXGRAPH_ROOT}")

# The TrajectoryOptimizer on the paper's tetrahedral ring: total plan time,
# time per Newton iteration against T, 1 and 2 threads.
add_executable(bench_trajopt bench_trajopt.cpp)
target_link_libraries(bench_trajopt PRIVATE flexgraph_components benchmark::benchmark nlohmann_json::nlohmann_json)
target_compile_definitions(bench_trajopt PRIVATE FLEXGRAPH_SOURCE_DIR="${FLEXGRAPH_ROOT}")

# Snapshot frames (1280 x 720) of the paper's tetrahedral ring: gather, render, PNG.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE flexgraph_components benchmark::benchmark)
target_compile_definitions(bench_render PRIVATE FLEXGRAPH_SOURCE_DIR="${FLEXGRAPH_ROOT}")

# The corotational beam force field alone on the paper's 40-node ring:
# energy, force, stiffness per evaluation.
add_executable(bench_beam bench_beam.cpp)
target_link_libraries(bench_beam PRIVATE flexgraph_components benchmark::benchmark)

# Mappings: a BarycentricMapping's apply and J^T (10,000 points in 3,000
# tetrahedra), and the overhead of springs on a mapped state.
add_executable(bench_mappings bench_mappings.cpp)
target_link_libraries(bench_mappings PRIVATE flexgraph_components benchmark::benchmark)

# The clamped bar of issue 15 (RegularGridTopology + Hexa2TetraTopologicalMapping,
# TetrahedronFEMForceField large, EulerImplicitSolver dt = 10 ms) at 3k, 31k and
# 171k tetrahedra: time per step and peak memory, CHOLMOD and CG, one Newton
# iteration per step and converged, 1 and 2 threads.
add_executable(bench_clamped_bar bench_clamped_bar.cpp)
target_link_libraries(bench_clamped_bar PRIVATE flexgraph_components benchmark::benchmark nlohmann_json::nlohmann_json)

# Surface contact: time per step of two rings on a slab and of a liver-like
# body on a floor, with and without the continuous check, and without contact.
add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE flexgraph_components benchmark::benchmark)
target_compile_definitions(bench_contact PRIVATE FLEXGRAPH_SOURCE_DIR="${FLEXGRAPH_ROOT}")

# Time per step of SOFA's Lagrangian route (FreeMotionAnimationLoop): rigid
# cubes dropped on a floor, and a deformable block sliding on an incline.
add_executable(bench_lagrangian bench_lagrangian.cpp)
target_link_libraries(bench_lagrangian PRIVATE flexgraph_components benchmark::benchmark)
