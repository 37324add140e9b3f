# tests/: integration suites (each subfolder is one concern). Unit tests live beside the code.
add_subdirectory(loader)
add_subdirectory(pipeline)
add_subdirectory(cli)
add_subdirectory(third_party)
add_subdirectory(scenarios)
add_subdirectory(bench)
add_subdirectory(crazyswarm)
