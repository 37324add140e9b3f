# The plugin boundary check (cmake/ForesightPluginBoundaries.cmake) on a fixture tree: every way a
# plugin can reach into another is refused with a message naming it, and a tree within the rules
# configures. Each case is one CMake configure without a compiler (well under a second).
function(plugin_boundary_case name expect)
  add_test(NAME plugin_boundaries.${name}
           COMMAND "${CMAKE_COMMAND}" "-DCASE=${name}" "-DEXPECT=${expect}"
                   "-DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/fixture"
                   "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}"
                   "-DFORESIGHT_CMAKE_DIR=${PROJECT_SOURCE_DIR}/cmake"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake")
endfunction()

plugin_boundary_case(clean accepted)
plugin_boundary_case(links_another_plugin "a_core (plugins/kind/a) links b_core, defined in plugins/kind/b")
plugin_boundary_case(test_links_another_plugin_through_an_alias "a_test (plugins/kind/a) links b_core")
plugin_boundary_case(links_the_host "a_core (plugins/kind/a) links fixture_host, defined in framework")
plugin_boundary_case(include_root_above_its_folder
                     "a_core (plugins/kind/a) has the include root plugins/kind, which exposes")
plugin_boundary_case(include_root_in_another_plugin "a_test (plugins/kind/a) has the include root plugins/kind/b")
plugin_boundary_case(common_root_above_its_folder "kind_common (plugins/kind/common) has the include root plugins/kind,")
plugin_boundary_case(common_links_a_plugin "kind_common (plugins/kind/common) links b_core")
plugin_boundary_case(includes_through_dot_dot "plugins/kind/a/a.hpp: #include \"../b/b.hpp\"")
