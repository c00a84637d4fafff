cmake_minimum_required(VERSION 3.25)
project(flexgraph VERSION 0.1.0 LANGUAGES CXX)

# flexgraph: a SOFA-style scene-graph simulation framework for deformable objects.
# See docs/architecture.md for the layout and README.md for the two commands.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLEXGRAPH_BUILD_TESTS "Build the test suite" ON)
option(FLEXGRAPH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FLEXGRAPH_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
set(FLEXGRAPH_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(FLEXGRAPH_PRECOMPILE_HEADERS "Precompile the standard, Eigen and GoogleTest headers once per target" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict inside std::string's operator+ (GCC bug
  # 105651). With a precompiled header the same false positive also comes out
  # as -Wstringop-overflow and -Warray-bounds: code restored from a PCH loses
  # its system-header mark, so libstdc++'s inlined memcpy is diagnosed. The
  # clang builds (asan, tsan) keep their own bounds checks, and
  # -DFLEXGRAPH_PRECOMPILE_HEADERS=OFF brings GCC's back.
  add_compile_options(-Wno-restrict)
  if(FLEXGRAPH_PRECOMPILE_HEADERS)
    add_compile_options(-Wno-stringop-overflow -Wno-array-bounds)
  endif()
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # The libraries are shared: without this, every call between two functions
  # of one library goes through the PLT and is never inlined (interposition).
  add_compile_options(-fno-semantic-interposition)
endif()
if(FLEXGRAPH_SANITIZE)
  add_compile_options(-fsanitize=${FLEXGRAPH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${FLEXGRAPH_SANITIZE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(ZLIB REQUIRED) # compressed VTK XML meshes (components/loader/VtkXmlReader.cpp)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Cholmod REQUIRED)
find_package(Metis REQUIRED)
# Bullet (libbullet-dev) in double precision, through pkg-config: Debian's
# BulletConfig.cmake is broken, and the float64 libraries need
# BT_USE_DOUBLE_PRECISION (which bullet-float64.pc carries) in every file that
# includes Bullet; a mismatch links and then crashes at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# Off-screen rendering (framework/render): OSMesa alone, never libGL beside it
# (with both, every frame is black and no error is raised); PNG through libpng.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
# Colour bars' text (framework/render/ColorBar): FreeType and DejaVu Sans (fonts-dejavu-core).
find_package(Freetype REQUIRED)
# The Python module (tools/python): Debian's python3 and pybind11, found
# through /usr/bin/python3 (a pyenv python first on PATH has no numpy).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python of the flexgraph module and its tests")
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.10 CONFIG QUIET)
if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(FLEXGRAPH_PYTHON "Build the Python module (needs python3-dev, python3-numpy, pybind11-dev)" ${python_default})
if(FLEXGRAPH_PYTHON AND NOT (Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "FLEXGRAPH_PYTHON needs python3-dev, python3-numpy and pybind11-dev (tools/install-deps.sh)")
endif()
set(FLEXGRAPH_FONT_FILE /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf CACHE FILEPATH "the colour bars' font")

set(FLEXGRAPH_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
include(FlexgraphPrecompiledHeaders) # flexgraph_precompile_headers(): the build's front-end time
include(GNUInstallDirs)

add_subdirectory(framework)
add_subdirectory(components)
add_subdirectory(tools)
include(FlexgraphInstall) # cmake --install: headers, libraries, the flexgraph package (docs/plugins.md)
if(FLEXGRAPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
