# foresight_add_plugin(NAME SOURCES... [LIBS ...] [NO_INSTALL])
#
# Builds one plugin shared library against the Foresight SDK. The same function serves the
# in-tree plugins and third-party plugins built with find_package(ForesightSDK). The library:
#   - is a MODULE (loaded with dlopen, never linked against);
#   - hides every symbol but the manifest (-fvisibility=hidden), so two plugins never resolve
#     each other's code;
#   - refuses undefined symbols at link time, so a missing symbol is a build error rather than
#     a load failure;
#   - is installed to <prefix>/lib/foresight/plugins, the loader's last search location.
if(NOT DEFINED FORESIGHT_SDK_TARGET)
  set(FORESIGHT_SDK_TARGET Foresight::sdk)
endif()

function(foresight_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${FORESIGHT_SDK_TARGET} ${ARG_LIBS})
  if(TARGET foresight_warnings)
    target_link_libraries(${name} PRIVATE foresight_warnings)
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON)
  if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize" AND NOT FORESIGHT_SANITIZE AND NOT FORESIGHT_SANITIZE_THREAD)
    target_link_options(${name} PRIVATE "LINKER:--no-undefined")
  endif()
  if(DEFINED FORESIGHT_PLUGIN_BUILD_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${FORESIGHT_PLUGIN_BUILD_DIR}")
  endif()
  if(NOT ARG_NO_INSTALL)
    if(NOT DEFINED FORESIGHT_PLUGIN_INSTALL_SUBDIR)
      include(GNUInstallDirs)
      set(FORESIGHT_PLUGIN_INSTALL_SUBDIR "${CMAKE_INSTALL_LIBDIR}/foresight/plugins")
    endif()
    install(TARGETS ${name} LIBRARY DESTINATION "${FORESIGHT_PLUGIN_INSTALL_SUBDIR}")
  endif()
endfunction()
