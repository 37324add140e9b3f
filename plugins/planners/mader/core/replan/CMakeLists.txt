# core/replan: one MADER replan from the host's problem to a candidate (shared by mader and
# rmader), the plugins' parameter schemas, and RMADER's trajectory store and delay-check
# duration. Depends on: search, optimization, and the planners' common evasion.
add_library(foresight_mader_replan STATIC replanner.cpp mader_options.cpp rmader_options.cpp trajectory_store.cpp
            delay_check_duration.cpp)
target_include_directories(foresight_mader_replan PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_mader_replan PUBLIC Foresight::sdk foresight_mader_search foresight_mader_optimization
                      foresight_planner_evasion
                      PRIVATE foresight_warnings)
set_target_properties(foresight_mader_replan PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)

foresight_add_test(mader_replan_test SOURCES replanner_test.cpp plan_geometry_test.cpp mader_options_test.cpp rmader_options_test.cpp
                   trajectory_store_test.cpp delay_check_duration_test.cpp LIBS foresight_mader_replan)
