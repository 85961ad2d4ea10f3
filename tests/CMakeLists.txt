# Cross-cutting tests: real processes on loopback, whole-robot scenarios.
cog_library(cog_test_process SOURCES process.cpp DEPS)
cog_test(node_process_test SOURCES node_process_test.cpp DEPS cog_test_process nlohmann_json::nlohmann_json)
add_dependencies(node_process_test cog)
cog_test(checkpoint_runtime_test SOURCES checkpoint_runtime_test.cpp DEPS cog_actors)
cog_test(checkpoint_process_test SOURCES checkpoint_process_test.cpp DEPS cog_test_process nlohmann_json::nlohmann_json)
add_dependencies(checkpoint_process_test cog)
cog_test(supervision_runtime_test SOURCES supervision_runtime_test.cpp DEPS cog_actors)
