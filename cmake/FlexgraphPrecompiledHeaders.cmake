# Precompiled headers. A typical translation unit here is 150k preprocessed
# lines, nearly all of them the standard library and Eigen: without a PCH the
# compiler's front end spends most of a clean build parsing them again for
# every file (6 of the 8 s of a small force field's -O3 compile).
#
# Only system headers go in: a change to a flexgraph header never rebuilds a
# PCH. Include hygiene is still checked without it: install.HeadersStandalone
# compiles every public header on its own, and FLEXGRAPH_PRECOMPILE_HEADERS=OFF
# builds as before.

set(FLEXGRAPH_PRECOMPILED_HEADERS
    <algorithm> <array> <cmath> <cstdint> <cstdio> <filesystem> <fstream> <functional> <limits> <map>
    <memory> <optional> <sstream> <stdexcept> <string> <string_view> <vector>
    <Eigen/Core> <Eigen/Geometry> <Eigen/SparseCore>)

# flexgraph_precompile_headers(<target> [TESTS]): gives <target> its own PCH of
# the headers above (with GoogleTest's too when TESTS is given).
function(flexgraph_precompile_headers target)
  if(NOT FLEXGRAPH_PRECOMPILE_HEADERS)
    return()
  endif()
  set(headers ${FLEXGRAPH_PRECOMPILED_HEADERS})
  if("TESTS" IN_LIST ARGN)
    list(APPEND headers <gtest/gtest.h>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()

# flexgraph_reuse_precompiled_headers(<target> <from>): <target> compiles with
# <from>'s PCH (same flags: the test programs share the test support's).
function(flexgraph_reuse_precompiled_headers target from)
  if(FLEXGRAPH_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()
