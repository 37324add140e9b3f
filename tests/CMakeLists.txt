# tests/: integration suites (each subfolder is one concern). Unit tests live beside the code.
add_subdirectory(loader)
