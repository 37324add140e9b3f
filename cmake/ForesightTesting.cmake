# foresight_add_test(NAME SOURCES... LIBS...): one GoogleTest executable registered with CTest.
# Tests sit beside the code they test (name_test.cpp); integration suites live in tests/.
function(foresight_add_test name)
  if(NOT FORESIGHT_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
                        foresight_warnings)
  target_compile_definitions(${name} PRIVATE
    FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORESIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FORESIGHT_PLUGIN_BUILD_DIR="${FORESIGHT_PLUGIN_BUILD_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  gtest_discover_tests(${name} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# foresight_add_benchmark(NAME SOURCES... LIBS...): a Google Benchmark program (not a test).
function(foresight_add_benchmark name)
  if(NOT FORESIGHT_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark foresight_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
endfunction()
