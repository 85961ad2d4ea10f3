# persistence: see cmake/cog.cmake for cog_library / cog_test / cog_bench.
