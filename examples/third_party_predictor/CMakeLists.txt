# A predictor plugin built out of tree, against the installed Foresight SDK only:
#
#   cmake -S examples/third_party_predictor -B build-example -DCMAKE_PREFIX_PATH=<foresight prefix>
#   cmake --build build-example
#   FORESIGHT_PLUGIN_PATH=$PWD/build-example foresight plugins --describe alpha_beta
cmake_minimum_required(VERSION 3.22)
project(third_party_predictor VERSION 1.0.0 LANGUAGES CXX)

find_package(ForesightSDK 0.1 REQUIRED)

foresight_add_plugin(alpha_beta_predictor SOURCES alpha_beta_predictor.cpp)
set_target_properties(alpha_beta_predictor PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
