# foresight_add_test(NAME SOURCES... LIBS...): one GoogleTest executable registered with CTest.
# Tests sit beside the code they test (name_test.cpp); integration suites live in tests/.
# Every test reuses one precompiled header of GoogleTest, GoogleMock and Eigen: parsing them is a
# large part of compiling a test, and CI compiles every test twice.
#
# The tests keep their pass's optimisation level. Compiling their own code at -O0 in the sanitizer
# pass was measured on a fresh clone and dropped: it cut the test code's compile CPU by about 300
# s, but its ctest took 525 s instead of about 390 (reference computations in test bodies, and
# the -O0 copies of inline functions, which the linker gives the libraries too: the delayed
# circle swap took 103 s instead of 38).
if(FORESIGHT_BUILD_TESTS)
  add_library(foresight_test_pch OBJECT "${CMAKE_CURRENT_LIST_DIR}/test_pch.cpp")
  target_link_libraries(foresight_test_pch PRIVATE GTest::gtest GTest::gmock Eigen3::Eigen foresight_warnings)
  target_compile_definitions(foresight_test_pch PRIVATE
    FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORESIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FORESIGHT_PLUGIN_BUILD_DIR="${FORESIGHT_PLUGIN_BUILD_DIR}")
  # The header is compiled as the test executables are (-fPIE, not a library's -fPIC): GCC refuses a
  # precompiled header built with other code-generation flags.
  set_target_properties(foresight_test_pch PROPERTIES POSITION_INDEPENDENT_CODE OFF)
  target_compile_options(foresight_test_pch PRIVATE -fPIE)
  # <Eigen/Eigenvalues>: every SDK forecast includes it (Forecast's largest eigenvalue).
  target_precompile_headers(foresight_test_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Dense>
                            <Eigen/Eigenvalues> <vector> <string> <memory> <map> <functional>
                            <random> <cmath> <optional> <sstream> <algorithm> <limits>)
endif()

# THREAD_TESTS filter: the tests that plan on several threads, as a GoogleTest filter ("*" for
# all of the executable's): they get the CTest label `threads`, which is what the ThreadSanitizer
# pass of scripts/test.sh builds (the target `thread_tests`) and runs (`ctest -L threads`).
# WALL_CLOCK: the executable's tests run loops on the real-time clock (a 100 Hz stream, mocap
# datagrams read as they come), so CTest runs each alone (RUN_SERIAL): a test beside it on a
# 2-core machine starves the loop, and packets then count as late (seen under ctest -j2).
function(foresight_add_test name)
  if(NOT FORESIGHT_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "WALL_CLOCK" "THREAD_TESTS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
                        foresight_warnings)
  target_compile_definitions(${name} PRIVATE
    FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORESIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FORESIGHT_PLUGIN_BUILD_DIR="${FORESIGHT_PLUGIN_BUILD_DIR}")
  target_precompile_headers(${name} REUSE_FROM foresight_test_pch)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  set(discovery WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60)
  if(ARG_WALL_CLOCK)
    gtest_discover_tests(${name} ${discovery} PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
    return()
  endif()
  if(NOT ARG_THREAD_TESTS)
    gtest_discover_tests(${name} ${discovery} PROPERTIES TIMEOUT 600)
    return()
  endif()
  gtest_discover_tests(${name} ${discovery} TEST_FILTER "${ARG_THREAD_TESTS}"
                       PROPERTIES TIMEOUT 600 LABELS threads)
  if(NOT ARG_THREAD_TESTS STREQUAL "*")
    gtest_discover_tests(${name} ${discovery} TEST_FILTER "-${ARG_THREAD_TESTS}"
                         PROPERTIES TIMEOUT 600)
  endif()
  set_property(GLOBAL APPEND PROPERTY FORESIGHT_THREAD_TEST_TARGETS ${name})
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
