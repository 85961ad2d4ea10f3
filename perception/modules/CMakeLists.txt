# perception/modules: touch, eye/vision and head/control as sok modules (thin wrappers).
cog_library(cog_perception_modules SOURCES perception_kinds.cpp DEPS cog_perception cog_actors_core cog_messages)
cog_test(perception_modules_test SOURCES perception_kinds_test.cpp DEPS cog_perception_modules cog_actors)
cog_bench(perception_modules_bench SOURCES vision_module_bench.cpp
  DEPS cog_perception_modules cog_actors cog_perception_bench_support)
