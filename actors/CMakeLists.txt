# The module runtime: sok on CAF 0.17.
cog_library(cog_actors_core SOURCES payload.cpp arbitrator.cpp robot_clock.cpp module_kind.cpp requests.cpp restore_check.cpp sequence_tally.cpp
  DEPS cog_messages cog_persistence cog_common)
cog_library(cog_actors SOURCES shell.cpp body_core.cpp node.cpp node_modules.cpp node_checkpoints.cpp node_supervision.cpp node_rack.cpp locator.cpp runtime.cpp generic_kinds.cpp sup_tree.cpp cluster.cpp tls.cpp
  DEPS cog_actors_core cog_persistence cog_supervision CAF::core CAF::io OpenSSL::SSL OpenSSL::Crypto)
cog_test(actors_core_test SOURCES payload_test.cpp arbitrator_test.cpp robot_clock_test.cpp restore_check_test.cpp sequence_tally_test.cpp DEPS cog_actors_core cog_persistence)
cog_test(actors_test SOURCES runtime_test.cpp generic_kinds_test.cpp DEPS cog_actors)
cog_bench(actors_bench SOURCES runtime_bench.cpp DEPS cog_actors)
