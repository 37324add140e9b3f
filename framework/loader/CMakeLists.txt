# framework/loader: finds plugin libraries, checks manifests, makes instances (Boost.DLL).
# Depends on: sdk, Boost.DLL/filesystem, libdl.
add_library(foresight_loader STATIC plugin_registry.cpp crash_guard.cpp plugin_probe.cpp)
target_include_directories(foresight_loader PUBLIC "${PROJECT_SOURCE_DIR}/framework")
target_link_libraries(foresight_loader PUBLIC Foresight::sdk PRIVATE Boost::filesystem ${CMAKE_DL_LIBS}
                      foresight_warnings)
target_compile_definitions(foresight_loader PRIVATE
  FORESIGHT_PLUGIN_INSTALL_SUBDIR="${FORESIGHT_PLUGIN_INSTALL_SUBDIR}")
