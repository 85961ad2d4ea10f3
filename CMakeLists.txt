cmake_minimum_required(VERSION 3.18)
project(cog VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(cog)

find_package(CAF 0.17 REQUIRED)
find_package(Protobuf REQUIRED)
find_package(RocksDB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(mujoco REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
enable_testing()

# Layer 0-1: schemas and shared utilities.
add_subdirectory(messages)
add_subdirectory(common)
# Layer 2: pure models (no CAF).
add_subdirectory(meso)
add_subdirectory(perception)
add_subdirectory(pamet)
add_subdirectory(devices)
add_subdirectory(persistence)
# Layer 3-4: module runtime and what stands on it.
add_subdirectory(actors)
add_subdirectory(supervision)
# Layer 6: the command line, cross-cutting tests.
add_subdirectory(apps)
add_subdirectory(tests)

get_property(_benches GLOBAL PROPERTY COG_BENCHES)
add_custom_target(benches DEPENDS ${_benches})
