# Fuzz targets for what strangers and files feed cog (docs/fuzzing.md). Each harness
# fuzz/<target>.cpp defines LLVMFuzzerTestOneInput and is built two ways:
#  - in the fuzz tree (clang, -DCOG_FUZZ=ON, `make fuzz`): a libFuzzer executable, every
#    library with coverage, ASan and UBSan;
#  - in every other tree: <target>_replay, a test that runs the harness over its seeds
#    (corpus/<target>/) and over the inputs that once failed (regressions/<target>/), so a
#    fixed finding stays fixed in `make test` (and under SAN=address with its sanitizers).
function(cog_fuzz name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  if(COG_FUZZ)
    add_executable(${name} ${A_SOURCES})
    target_link_libraries(${name} PRIVATE ${A_DEPS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    set_property(GLOBAL APPEND PROPERTY COG_FUZZERS ${name})
  else()
    cog_test(${name}_replay SOURCES ${A_SOURCES} replay_main.cpp DEPS ${A_DEPS})
    target_compile_definitions(${name}_replay PRIVATE COG_FUZZ_TARGET="${name}")
  endif()
endfunction()

cog_fuzz(payload_fuzz SOURCES payload_fuzz.cpp DEPS cog_actors)
cog_fuzz(control_fuzz SOURCES control_fuzz.cpp DEPS cog_actors)
cog_fuzz(rack_fuzz SOURCES rack_fuzz.cpp DEPS cog_actors)
cog_fuzz(scenario_fuzz SOURCES scenario_fuzz.cpp DEPS cog_scenario_file)
cog_fuzz(checkpoint_fuzz SOURCES checkpoint_fuzz.cpp DEPS cog_persistence_testkit cog_actors)
cog_fuzz(cli_fuzz SOURCES cli_fuzz.cpp DEPS cog_cli)

if(COG_FUZZ)
  get_property(_fuzzers GLOBAL PROPERTY COG_FUZZERS)
  add_custom_target(fuzzers DEPENDS ${_fuzzers})
endif()
