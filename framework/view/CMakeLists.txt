# framework/view: `foresight view`, a run (or two, or a bench's A/B pair) as one self-contained
# HTML page with an interactive 3D replay (docs/viewer.md). The page's sources are in page/; its
# scripts (three.js r111 and its OrbitControls from Debian's libjs-three, and viewer.js) and style
# are inlined into one template at build time, which the program holds (embed_page.cmake).
# Depends on: bench (results directories), config (pipeline files), nlohmann-json, libcsv, zlib,
# CLI11.
find_path(FORESIGHT_CSV_INCLUDE_DIR csv.h REQUIRED)
find_package(ZLIB REQUIRED)
find_library(FORESIGHT_CSV_LIBRARY csv REQUIRED)
set(FORESIGHT_THREE_DIR "/usr/share/javascript/three" CACHE PATH "Debian's libjs-three (three.js r111)")
foreach(asset three.min.js examples/js/controls/OrbitControls.js)
  if(NOT EXISTS "${FORESIGHT_THREE_DIR}/${asset}")
    message(FATAL_ERROR "${FORESIGHT_THREE_DIR}/${asset} is missing: install Debian's libjs-three "
                        "(scripts/install-dependencies.sh does)")
  endif()
endforeach()

set(page_sources
  "${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.html"
  "${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.css")
set(page_scripts
  "${FORESIGHT_THREE_DIR}/three.min.js"
  "${FORESIGHT_THREE_DIR}/examples/js/controls/OrbitControls.js"
  "${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.js")
set(template_source "${CMAKE_CURRENT_BINARY_DIR}/view_template.cpp")
add_custom_command(
  OUTPUT "${template_source}"
  COMMAND "${CMAKE_COMMAND}" "-DHTML=${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.html"
          "-DCSS=${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.css" "-DSCRIPTS=${page_scripts}"
          "-DOUTPUT=${template_source}" -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake"
  DEPENDS ${page_sources} ${page_scripts} "${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake"
  COMMENT "Inlining the replay page's scripts and style"
  VERBATIM)

add_library(foresight_view STATIC
  run_csv.cpp
  recorded_run.cpp
  logged_contacts.cpp
  ellipsoid.cpp
  pipeline_layers.cpp
  page_data.cpp
  view_page.cpp
  bench_selection.cpp
  view_command.cpp
  "${template_source}")
# The generated template is one large translation unit of string literals: not in a unity batch.
set_source_files_properties("${template_source}" PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(foresight_view PUBLIC "${PROJECT_SOURCE_DIR}/framework"
                           PRIVATE "${FORESIGHT_CSV_INCLUDE_DIR}")
target_link_libraries(foresight_view
  PUBLIC foresight_bench foresight_config nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE "${FORESIGHT_CSV_LIBRARY}" ZLIB::ZLIB Boost::boost fmt::fmt foresight_warnings)

foresight_add_test(view_test
  SOURCES run_csv_test.cpp recorded_run_test.cpp logged_contacts_test.cpp ellipsoid_test.cpp
          page_data_test.cpp view_page_test.cpp bench_selection_test.cpp pipeline_layers_test.cpp
  LIBS foresight_view ZLIB::ZLIB Boost::boost)
