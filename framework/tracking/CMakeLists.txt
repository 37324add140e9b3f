# framework/tracking: the per-agent track manager of the paper's Algorithm 1 (perception gate,
# filter lifecycle, outcome counts). Depends on the SDK only.
add_library(foresight_tracking STATIC track_manager.cpp)
target_include_directories(foresight_tracking PUBLIC "${PROJECT_SOURCE_DIR}/framework")
target_link_libraries(foresight_tracking PUBLIC Foresight::sdk PRIVATE foresight_warnings)

foresight_add_test(track_manager_test SOURCES track_manager_test.cpp LIBS foresight_tracking)
