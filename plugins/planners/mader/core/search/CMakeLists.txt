# core/search: MADER's "octopus" initial-guess search (an A* over the free control points).
# Depends on: problem (which brings spline and separation).
add_library(foresight_mader_search STATIC
  octopus_search.cpp sample_order.cpp sampling_window.cpp voxel_set.cpp)
set_target_properties(foresight_mader_search PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_mader_search PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_mader_search
  PUBLIC Foresight::sdk foresight_mader_problem
  PRIVATE foresight_warnings)

foresight_add_test(mader_search_test
  SOURCES sample_order_test.cpp voxel_set_test.cpp sampling_window_test.cpp
          octopus_search_test.cpp octopus_search_allocation_test.cpp
  LIBS foresight_mader_search)

foresight_add_benchmark(mader_search_benchmark
  SOURCES search_benchmark.cpp LIBS foresight_mader_search)
