# A planner plugin built out of tree, against the installed Foresight SDK only, with its test:
#
#   cmake -S examples/third_party_planner -B build-planner -DCMAKE_PREFIX_PATH=<foresight prefix>
#   cmake --build build-planner && ctest --test-dir build-planner
#   FORESIGHT_PLUGIN_PATH=$PWD/build-planner foresight plugins --describe potential_field
cmake_minimum_required(VERSION 3.22)
project(third_party_planner VERSION 1.0.0 LANGUAGES CXX)

find_package(ForesightSDK 0.1 REQUIRED)

foresight_add_plugin(potential_field_planner SOURCES plugin.cpp)
set_target_properties(potential_field_planner PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

# The SDK's planner conformance suite (GoogleTest) on the planner class itself.
find_package(GTest REQUIRED)
enable_testing()
add_executable(potential_field_planner_test potential_field_planner_test.cpp)
target_link_libraries(potential_field_planner_test PRIVATE Foresight::sdk_testing GTest::gtest_main)
add_test(NAME potential_field_conformance COMMAND potential_field_planner_test)
