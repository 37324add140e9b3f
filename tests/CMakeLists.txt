# tests/: integration suites (each subfolder is one concern). Unit tests live beside the code.
add_subdirectory(loader)
add_subdirectory(pipeline)
add_subdirectory(cli)
add_subdirectory(third_party)
add_subdirectory(scenarios)
add_subdirectory(bench)
add_subdirectory(crazyswarm)
add_subdirectory(fuzz)
add_subdirectory(params)
add_subdirectory(predictors)
add_subdirectory(plugin_boundaries)
add_subdirectory(plots)
add_subdirectory(viewer)

# The formatter is one of the build's checks: every C++ source must match .clang-format
# (scripts/format.sh rewrites them; this test only reads).
find_program(FORESIGHT_CLANG_FORMAT clang-format REQUIRED)
add_test(NAME format COMMAND "${PROJECT_SOURCE_DIR}/scripts/format.sh" --check)
