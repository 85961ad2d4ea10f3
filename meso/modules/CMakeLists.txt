# meso/modules: motor/msprings and motor/jlimits as modules (thin wrappers of meso/).
cog_library(cog_meso_modules SOURCES msprings_module.cpp jlimits_module.cpp meso_kinds.cpp
  DEPS cog_meso cog_actors)
cog_test(meso_modules_test SOURCES meso_modules_test.cpp DEPS cog_meso_modules)
