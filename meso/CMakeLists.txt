# meso: the virtual muscles as pure code (no CAF). See cmake/cog.cmake.
cog_library(cog_meso
  SOURCES fatigue.cpp jlimits.cpp simple_coupling.cpp complex_coupling.cpp cog_body.cpp muscle.cpp msprings.cpp body_muscles.cpp forearm.cpp experiments.cpp
  DEPS cog_common Eigen3::Eigen nlohmann_json::nlohmann_json)
cog_test(meso_fatigue_test SOURCES fatigue_test.cpp DEPS cog_meso)
cog_test(meso_jlimits_test SOURCES jlimits_test.cpp DEPS cog_meso)
cog_test(meso_simple_coupling_test SOURCES simple_coupling_test.cpp DEPS cog_meso)
cog_test(meso_complex_coupling_test SOURCES complex_coupling_test.cpp DEPS cog_meso)
cog_test(meso_cog_body_test SOURCES cog_body_test.cpp DEPS cog_meso)
cog_test(meso_muscle_test SOURCES muscle_test.cpp DEPS cog_meso)
cog_test(meso_msprings_test SOURCES msprings_test.cpp DEPS cog_meso)
cog_test(meso_body_muscles_test SOURCES body_muscles_test.cpp DEPS cog_meso)
cog_test(meso_forearm_test SOURCES forearm_test.cpp DEPS cog_meso)
cog_test(meso_experiments_test SOURCES experiments_test.cpp DEPS cog_meso)
cog_bench(meso_bench SOURCES msprings_bench.cpp DEPS cog_meso)

add_subdirectory(modules)
