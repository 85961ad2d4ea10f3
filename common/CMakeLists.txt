# Layer-0 utilities shared by every subsystem: checks, stable hashes, the portable
# random generator, SVG figures. No CAF here.
cog_library(cog_common SOURCES check.cpp cpu_time.cpp hash.cpp rng.cpp svg_plot.cpp experiment.cpp worker.cpp DEPS nlohmann_json::nlohmann_json Threads::Threads)
cog_test(common_test SOURCES common_test.cpp DEPS cog_common Threads::Threads)
