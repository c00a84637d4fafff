add_subdirectory(flexgraph)
if(FLEXGRAPH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
