# framework/comm: the broadcast channel between agents (delay, jitter, drops), deterministic per
# seed. Depends on the SDK only.
add_library(foresight_comm STATIC comm_bus.cpp)
target_include_directories(foresight_comm PUBLIC "${PROJECT_SOURCE_DIR}/framework")
target_link_libraries(foresight_comm PUBLIC Foresight::sdk PRIVATE foresight_warnings)

foresight_add_test(comm_bus_test SOURCES comm_bus_test.cpp LIBS foresight_comm)

foresight_add_benchmark(comm_benchmark SOURCES comm_bus_benchmark.cpp LIBS foresight_comm)
