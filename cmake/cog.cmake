# Helpers every folder uses, so each subsystem's CMakeLists stays a few lines.
#
#   cog_library(NAME SOURCES a.cpp b.cpp DEPS cog_common ...)   static library
#   cog_test(NAME SOURCES x_test.cpp DEPS ... [LABELS l])        GoogleTest binary + ctest entry
#   cog_bench(NAME SOURCES x_bench.cpp DEPS ...)                 Google Benchmark binary
#
# Includes are rooted at the source tree: #include "meso/fatigue.hpp".

function(cog_library name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${A_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_link_libraries(${name} PUBLIC ${A_DEPS})
endfunction()

function(cog_test name)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  if(COG_SANITIZE)  # sanitized code runs 2-15 times slower (docs/sanitizers.md)
    math(EXPR A_TIMEOUT "${A_TIMEOUT} * 6")
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${A_TIMEOUT}
    ENVIRONMENT "COG_SOURCE_DIR=${PROJECT_SOURCE_DIR};COG_BINARY_DIR=${PROJECT_BINARY_DIR}")
  if(A_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${A_LABELS}")
  endif()
endfunction()

function(cog_bench name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_DEPS} benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench_bin)
  set_property(GLOBAL APPEND PROPERTY COG_BENCHES ${name})
endfunction()
