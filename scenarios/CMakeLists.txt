# The trainer's scenarios: schema, runner and chapter 7's experiments (added from
# pamet/CMakeLists.txt). scenario.proto is compiled here with messages' protoc pattern.
set(_protos_out)
foreach(_p scenario life)
  set(_out_cc ${PROJECT_BINARY_DIR}/scenarios/${_p}.pb.cc)
  set(_out_h ${PROJECT_BINARY_DIR}/scenarios/${_p}.pb.h)
  add_custom_command(OUTPUT ${_out_cc} ${_out_h}
    COMMAND protobuf::protoc --proto_path=${PROJECT_SOURCE_DIR} --cpp_out=${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/${_p}.proto
    DEPENDS ${_p}.proto protobuf::protoc
    COMMENT "protoc scenarios/${_p}.proto")
  list(APPEND _protos_out ${_out_cc} ${_out_h})
endforeach()
add_library(cog_scenario_proto STATIC ${_protos_out})
target_include_directories(cog_scenario_proto PUBLIC ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(cog_scenario_proto PUBLIC protobuf::libprotobuf)
target_compile_options(cog_scenario_proto PRIVATE -w)

# Scenario files alone (parse, validate): what the scenario fuzz target needs.
cog_library(cog_scenario_file SOURCES scenario_file.cpp DEPS cog_scenario_proto cog_devices_vocabulary cog_common)
target_compile_definitions(cog_scenario_file PRIVATE COG_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
cog_library(cog_scenarios SOURCES measure.cpp lesson.cpp trainer.cpp trainer_module.cpp sim_effector.cpp
  robot_plan.cpp learner.cpp life.cpp report.cpp runner.cpp experiments.cpp
  DEPS cog_pamet_modules cog_pamet_experiments cog_devices_modules cog_meso_modules cog_perception_modules cog_scenario_file cog_persistence
       nlohmann_json::nlohmann_json)
target_compile_definitions(cog_scenarios PRIVATE COG_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
cog_test(scenarios_test SOURCES scenarios_test.cpp scenario_body_test.cpp trainer_test.cpp life_test.cpp reach_schema_test.cpp measure_test.cpp DEPS cog_scenarios TIMEOUT 900)
cog_bench(lesson_bench SOURCES lesson_bench.cpp DEPS cog_scenarios cog_devices_bench_support cog_perception_bench_support)
