# sdk/: what a plugin author compiles against. Header-only; depends on the C++17 standard library
# and Eigen alone (no yaml-cpp, Boost or framework type appears here).
configure_file(version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/include/foresight/version.hpp" @ONLY)

add_library(foresight_sdk INTERFACE)
add_library(Foresight::sdk ALIAS foresight_sdk)
target_include_directories(foresight_sdk INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(foresight_sdk INTERFACE Eigen3::Eigen)
target_compile_features(foresight_sdk INTERFACE cxx_std_17)
set_target_properties(foresight_sdk PROPERTIES EXPORT_NAME sdk)

# sdk/testing: conformance checks (GoogleTest) that plugin authors run on their own plugins.
add_library(foresight_sdk_testing INTERFACE)
add_library(Foresight::sdk_testing ALIAS foresight_sdk_testing)
target_include_directories(foresight_sdk_testing INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/testing/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(foresight_sdk_testing INTERFACE foresight_sdk)
set_target_properties(foresight_sdk_testing PROPERTIES EXPORT_NAME sdk_testing)

foresight_add_test(sdk_test
  SOURCES tests/trajectory_test.cpp tests/forecast_test.cpp tests/params_test.cpp tests/param_binding_test.cpp
          tests/geometry_test.cpp tests/manifest_test.cpp tests/commit_check_test.cpp
          tests/peak_norm_test.cpp tests/kinematic_limits_test.cpp tests/minimum_jerk_test.cpp
          tests/predictor_helpers_test.cpp tests/configured_test.cpp tests/septic_hermite_test.cpp
          tests/world_bounds_test.cpp
  LIBS foresight_sdk)

# The conformance suites must be able to fail: each runs against deliberately broken plugins.
foresight_add_test(sdk_conformance_test
  SOURCES testing/tests/predictor_conformance_test.cpp testing/tests/planner_conformance_test.cpp
          testing/tests/sensing_conformance_test.cpp testing/tests/output_conformance_test.cpp
  LIBS foresight_sdk_testing)
