# persistence: RocksDB checkpoints of sok space (no CAF; the actor side is the integrator's).
cog_library(cog_persistence
  SOURCES store_keys.cpp store_inspect.cpp checkpoint.cpp checkpoint_store.cpp checkpoint_schedule.cpp
  DEPS cog_messages cog_common RocksDB::rocksdb)

# Deterministic synthetic checkpoints for the tests, the crash child and the benchmark.
cog_library(cog_persistence_testkit SOURCES synthetic.cpp DEPS cog_persistence)

cog_test(persistence_test
  SOURCES store_keys_test.cpp checkpoint_test.cpp checkpoint_schedule_test.cpp checkpoint_store_test.cpp
          store_inspect_test.cpp
  DEPS cog_persistence_testkit)

# The crash test forks and execs this child, which writes checkpoints until killed.
add_executable(persistence_crash_child crash_child.cpp)
target_link_libraries(persistence_crash_child PRIVATE cog_persistence_testkit)
set_target_properties(persistence_crash_child PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
cog_test(persistence_crash_test SOURCES crash_test.cpp DEPS cog_persistence_testkit TIMEOUT 120)
target_compile_definitions(persistence_crash_test PRIVATE
  COG_PERSISTENCE_CRASH_CHILD="$<TARGET_FILE:persistence_crash_child>")
add_dependencies(persistence_crash_test persistence_crash_child)

cog_bench(persistence_bench SOURCES checkpoint_bench.cpp DEPS cog_persistence_testkit)
