# framework/cli: the `foresight` program (CLI11). Depends on: bench, runtime, view.
add_executable(foresight main.cpp run_report.cpp)
target_include_directories(foresight PRIVATE "${PROJECT_SOURCE_DIR}/framework")
target_link_libraries(foresight PRIVATE foresight_bench foresight_runtime foresight_view CLI11::CLI11 spdlog::spdlog fmt::fmt Boost::filesystem
                      foresight_warnings)
install(TARGETS foresight RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
