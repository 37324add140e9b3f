# framework/config: the pipeline YAML -> PipelineSpec (every key checked, every problem located),
# and plugin parameters converted by the plugin's own schema. docs/config-reference.md.
# Depends on: sdk, yaml-cpp, world (its spec structs, draws and formations).
add_library(foresight_config STATIC
  config_error.cpp
  raw_param.cpp
  yaml_reader.cpp
  instance_section.cpp
  world_scenarios.cpp
  world_section.cpp
  limits_section.cpp
  agent_generator.cpp
  pipeline_spec.cpp
  pipeline_override.cpp
  params_for.cpp
  bench_spec.cpp)
target_include_directories(foresight_config PUBLIC "${PROJECT_SOURCE_DIR}/framework")
target_link_libraries(foresight_config PUBLIC Foresight::sdk foresight_world
                      PRIVATE yaml-cpp foresight_warnings)

foresight_add_test(config_test
  SOURCES config_error_test.cpp raw_param_test.cpp pipeline_spec_test.cpp
          pipeline_errors_test.cpp world_section_test.cpp world_scenarios_test.cpp
          params_for_test.cpp bench_spec_test.cpp limits_section_test.cpp
  LIBS foresight_config)
