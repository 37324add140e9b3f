# Pipelines end to end with the built-in plugins, plus fixture planners that break the commit
# protocol on purpose.
set(PIPELINE_FIXTURES "${PROJECT_BINARY_DIR}/tests/pipeline_fixtures")
add_library(misbehaving_planners MODULE fixtures/misbehaving_planners.cpp)
target_link_libraries(misbehaving_planners PRIVATE Foresight::sdk foresight_warnings)
set_target_properties(misbehaving_planners PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${PIPELINE_FIXTURES}")
# Plugins that stop a run part-way (a throwing sensing source, a segfaulting predictor) and a
# planner on a slow machine; the command-line tests use them too.
add_library(failing_plugins MODULE fixtures/failing_plugins.cpp)
target_link_libraries(failing_plugins PRIVATE Foresight::sdk foresight_warnings)
set_target_properties(failing_plugins PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${PIPELINE_FIXTURES}")

foresight_add_test(pipeline_test SOURCES pipeline_test.cpp
                   LIBS foresight_runtime Boost::filesystem nlohmann_json::nlohmann_json)
target_compile_definitions(pipeline_test PRIVATE FORESIGHT_PIPELINE_FIXTURES="${PIPELINE_FIXTURES}")
add_dependencies(pipeline_test misbehaving_planners failing_plugins foresight_mader foresight_kf_cv foresight_hold_last foresight_oracle
                 foresight_direct foresight_sim_mocap foresight_replay foresight_run_log)
