# supervision: Erlang/OTP-style supervisor actors. Pure decisions (strategy, restart
# intensity, tree rendering) are CAF-free; supervisor.cpp is the thin actor layer.
cog_library(cog_supervision
  SOURCES restart_intensity.cpp strategy.cpp tree.cpp supervisor.cpp
  DEPS CAF::core cog_common)
cog_test(supervision_logic_test
  SOURCES restart_intensity_test.cpp strategy_test.cpp tree_test.cpp
  DEPS cog_supervision)
cog_test(supervisor_test SOURCES supervisor_test.cpp DEPS cog_supervision)
cog_bench(supervision_bench SOURCES supervisor_bench.cpp DEPS cog_supervision)
