# Pipelines end to end with the built-in plugins, plus fixture planners that break the commit
# protocol on purpose.
set(PIPELINE_FIXTURES "${PROJECT_BINARY_DIR}/tests/pipeline_fixtures")
add_library(misbehaving_planners MODULE fixtures/misbehaving_planners.cpp)
target_link_libraries(misbehaving_planners PRIVATE Foresight::sdk foresight_warnings)
set_target_properties(misbehaving_planners PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${PIPELINE_FIXTURES}")

foresight_add_test(pipeline_test SOURCES pipeline_test.cpp LIBS foresight_runtime Boost::filesystem)
target_compile_definitions(pipeline_test PRIVATE FORESIGHT_PIPELINE_FIXTURES="${PIPELINE_FIXTURES}")
add_dependencies(pipeline_test misbehaving_planners foresight_mader foresight_kf_cv foresight_hold_last foresight_oracle
                 foresight_direct foresight_sim_mocap foresight_replay foresight_run_log)
