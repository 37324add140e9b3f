cmake_minimum_required(VERSION 3.22)
# RelWithDebInfo (the default) with line tables only: enough for perf, backtraces and sanitizer
# reports, and about 15% cheaper to compile than full debug information (CI compiles every file
# twice). Set before project() so that it is the cache's default, which a user may still override.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "Flags of RelWithDebInfo builds")
project(foresight VERSION 0.1.0 LANGUAGES CXX)

# Foresight: a framework in which obstacle predictors and UAV trajectory planners are plugins,
# loaded at run time and wired by a pipeline YAML. See docs/architecture.md.

option(FORESIGHT_BUILD_TESTS "Build the GoogleTest suites and register them with CTest" ON)
option(FORESIGHT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FORESIGHT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FORESIGHT_SANITIZE_THREAD "Build everything with ThreadSanitizer" OFF)

# Unity builds: each target's sources compile in batches of 8 files, so the headers and template
# instantiations they share (Eigen, GoogleTest) are compiled once per batch rather than once per
# file. -DCMAKE_UNITY_BUILD=OFF compiles file by file (quicker rebuilds while editing one file).
# A file's internal names must therefore be unique within its target.
set(CMAKE_UNITY_BUILD ON CACHE BOOL "Compile each target's sources in batches")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
# Where installed plugins live, relative to the install prefix. The `foresight` program finds
# them relative to its own location (bin/../lib/foresight/plugins), in the build tree as installed.
set(FORESIGHT_PLUGIN_INSTALL_SUBDIR "${CMAKE_INSTALL_LIBDIR}/foresight/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(FORESIGHT_PLUGIN_BUILD_DIR "${CMAKE_BINARY_DIR}/${FORESIGHT_PLUGIN_INSTALL_SUBDIR}")

# Three of UBSan's checks are left out, each for its compile time against what it would add:
# - vptr checks a polymorphic object's dynamic type at every downcast and member call. The code has
#   no downcast (no static_cast or dynamic_cast to a derived plugin, motion or filter type), and it
#   cost a quarter of the build (kf_cv_filter_test.cpp at -O1: 75 s with it, 56 s without).
# - null and alignment instrument every reference binding and member access (one check site for
#   both; Eigen's expression templates have thousands). With them the sanitizer pass compiled at
#   twice the cost of the -O2 pass; without them imm's core compiles in 29 s instead of 61 and
#   kf_cv_consistency_test.cpp in 15 s instead of 27. ASan still stops at a null dereference
#   (SEGV at address 0) and at a misaligned vector load (Eigen's aligned SIMD types), naming the
#   line. What goes unchecked: a member call through a null pointer that reads no member, and a
#   misaligned scalar access, which x86-64 performs correctly; no code here reads typed values from
#   byte buffers through casts (the mocap packet is decoded byte by byte, and copied with memcpy).
if(FORESIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr,null,alignment
                      -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# ThreadSanitizer cannot share a process with AddressSanitizer (each lays out the address space's
# shadow memory its own way). scripts/test.sh builds it in a directory of its own, and only the
# tests that plan on several threads (CTest label `threads`, the target `thread_tests`): the rest
# of the program runs on one thread and has nothing for it to find.
if(FORESIGHT_SANITIZE_THREAD)
  if(FORESIGHT_SANITIZE)
    message(FATAL_ERROR "FORESIGHT_SANITIZE_THREAD and FORESIGHT_SANITIZE cannot both be ON: "
                        "ThreadSanitizer and AddressSanitizer cannot be linked into one program; "
                        "configure one build directory for each")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(CLI11 2.1 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(muparser REQUIRED)
find_package(Threads REQUIRED)
if(FORESIGHT_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()
if(FORESIGHT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Warnings are errors in our own code; third-party headers come in as SYSTEM includes.
add_library(foresight_warnings INTERFACE)
target_compile_options(foresight_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
                       -Wconversion -Wno-sign-conversion -Werror)

include(cmake/ForesightTesting.cmake)

add_subdirectory(sdk)
# foresight_add_plugin() is the same function the installed ForesightSDK package provides.
set(FORESIGHT_SDK_TARGET Foresight::sdk)
include(cmake/ForesightPlugin.cmake)
add_subdirectory(framework)
add_subdirectory(plugins)
if(FORESIGHT_BUILD_TESTS)
  add_subdirectory(tests)
  # The executables of the tests labelled `threads` (foresight_add_test's THREAD_TESTS) and, through
  # their dependencies, the plugins they load: all that the ThreadSanitizer pass builds.
  get_property(thread_test_targets GLOBAL PROPERTY FORESIGHT_THREAD_TEST_TARGETS)
  add_custom_target(thread_tests)
  add_dependencies(thread_tests ${thread_test_targets})
endif()

include(cmake/ForesightInstall.cmake)

# Last, once every target exists: no plugin links or includes another plugin's folder or the host.
include(cmake/ForesightPluginBoundaries.cmake)
foresight_check_plugin_boundaries("${PROJECT_SOURCE_DIR}/plugins")
