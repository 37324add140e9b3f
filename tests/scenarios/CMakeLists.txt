# The MADER planner in the paper's scenarios, seeded (the acceptance bar of issue 3).
foresight_add_test(mader_scenarios_test SOURCES mader_scenarios_test.cpp LIBS foresight_runtime)
add_dependencies(mader_scenarios_test foresight_mader foresight_kf_cv foresight_hold_last foresight_oracle
                 foresight_sim_mocap)

# The EGO planner in the paper's crossing scenario, seeded (the acceptance bar of issue 5).
foresight_add_test(ego_scenarios_test SOURCES ego_scenarios_test.cpp LIBS foresight_runtime)
add_dependencies(ego_scenarios_test foresight_ego foresight_oracle foresight_sim_mocap)

# RMADER (and MADER) under communication delays, seeded (issue 6).
foresight_add_test(rmader_scenarios_test SOURCES rmader_scenarios_test.cpp LIBS foresight_runtime)
add_dependencies(rmader_scenarios_test foresight_mader foresight_hold_last foresight_sim_mocap)
