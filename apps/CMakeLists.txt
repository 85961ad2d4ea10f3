# The `cog` command line.
# The command line's parsing alone (what the CLI fuzz target needs).
cog_library(cog_cli SOURCES cli_args.cpp help.cpp help_catalog.cpp sok_request.cpp DEPS cog_actors)
# sok space as JSON (cog sok ls/registry --json and the page's API).
cog_library(cog_sok_json SOURCES sok_json.cpp DEPS cog_actors cog_pamet_modules nlohmann_json::nlohmann_json)
cog_library(cog_apps SOURCES tool_client.cpp robot_args.cpp demo_schedule.cpp demo_runner.cpp all_kinds.cpp node_cmd.cpp sok_cmd.cpp sim_cmd.cpp misc_cmd.cpp
  experiment_cmd.cpp demo_cmd.cpp checkpoint_cmd.cpp boot_cmd.cpp cluster_cmd.cpp scenario_cmd.cpp life_cmd.cpp DEPS cog_cli cog_sok_json cog_web cog_actors OpenSSL::Crypto cog_meso cog_devices_modules cog_perception_modules cog_perception_experiments cog_pamet_modules cog_pamet_experiments cog_scenarios nlohmann_json::nlohmann_json)
add_executable(cog cog_main.cpp)
target_link_libraries(cog PRIVATE cog_apps)
cog_test(apps_test SOURCES cli_args_test.cpp help_test.cpp sok_request_test.cpp demo_schedule_test.cpp sok_registry_test.cpp DEPS cog_apps)
# The demo's parallel runner with real `cog` children (stand-in experiments, seconds).
cog_test(demo_runner_test SOURCES demo_runner_test.cpp DEPS cog_apps)
add_dependencies(demo_runner_test cog)
