# Cross-cutting tests: real processes on loopback, whole-robot scenarios.
cog_library(cog_test_process SOURCES process.cpp DEPS)
cog_test(node_process_test SOURCES node_process_test.cpp DEPS cog_test_process nlohmann_json::nlohmann_json)
add_dependencies(node_process_test cog)
