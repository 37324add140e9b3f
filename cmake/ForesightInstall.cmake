# Installation: the SDK (headers, the CMake package ForesightSDK with foresight_add_plugin()), the
# `foresight` program and the built-in plugins (installed by foresight_add_plugin()).
include(CMakePackageConfigHelpers)
set(FORESIGHT_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ForesightSDK")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/sdk/include/foresight" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(FILES "${PROJECT_BINARY_DIR}/sdk/include/foresight/version.hpp"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/foresight")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/sdk/testing/include/foresight/testing"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/foresight")
install(TARGETS foresight_sdk foresight_sdk_testing EXPORT ForesightSDKTargets)
install(EXPORT ForesightSDKTargets NAMESPACE Foresight:: DESTINATION "${FORESIGHT_CMAKE_INSTALL_DIR}")

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/ForesightSDKConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/ForesightSDKConfig.cmake" INSTALL_DESTINATION "${FORESIGHT_CMAKE_INSTALL_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/ForesightSDKConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/ForesightSDKConfig.cmake" "${PROJECT_BINARY_DIR}/ForesightSDKConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/ForesightPlugin.cmake"
        DESTINATION "${FORESIGHT_CMAKE_INSTALL_DIR}")
