# devices/modules: the simulated body as modules (sim/world, glue/*) and boot_body.
cog_library(cog_devices_modules SOURCES sim_world.cpp world_module.cpp glue_modules.cpp robot.cpp
  DEPS cog_devices cog_meso_modules cog_actors)
cog_test(devices_modules_test SOURCES robot_test.cpp DEPS cog_devices_modules cog_meso_modules)
cog_bench(robot_bench SOURCES robot_bench.cpp DEPS cog_devices_modules cog_meso_modules)
