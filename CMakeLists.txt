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

# COG_SANITIZE=address (ASan + UBSan) or thread (TSan): `make test SAN=...` builds into its
# own folder (docs/sanitizers.md); frames kept for the reports. UBSan's checks stay
# recoverable so that its suppression file applies; UBSAN_OPTIONS=halt_on_error=1
# (scripts/san-env.sh, scripts/fuzz.sh) stops the program at any other report.
set(COG_SANITIZE "" CACHE STRING "address or thread: build with sanitizers")
if(COG_SANITIZE STREQUAL "address")
  set(_san -fsanitize=address,undefined)
elseif(COG_SANITIZE STREQUAL "thread")
  set(_san -fsanitize=thread)
elseif(NOT COG_SANITIZE STREQUAL "")
  message(FATAL_ERROR "COG_SANITIZE must be address or thread, not '${COG_SANITIZE}'")
endif()
# COG_FUZZ=ON (clang only; `make fuzz` configures build-fuzz/ so): libFuzzer's coverage
# with ASan and UBSan on every library, and the targets of fuzz/.
option(COG_FUZZ "build the libFuzzer targets of fuzz/ (clang)" OFF)
if(COG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COG_FUZZ needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(_san -fsanitize=fuzzer-no-link,address,undefined)
endif()
if(_san)
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -g")
  add_compile_options(${_san} -fno-omit-frame-pointer)
  add_link_options(${_san})
endif()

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

# COG_SKIP: folders to leave out of this build tree (for working on one subsystem
# while another is mid-edit), e.g. -DCOG_SKIP="devices;pamet".
set(COG_SKIP "" CACHE STRING "folders to leave out of the build")
set(COG_FOLDERS
  messages common                             # layer 0-1: schemas, utilities
  meso perception pamet devices persistence   # layer 2: pure models (no CAF)
  actors supervision                          # layer 3-4: module runtime and above
  web                                         # layer 5: the page (HTTP server, API, bundled page)
  apps tests fuzz)                            # layer 6: command line, cross-cutting tests, fuzz targets
foreach(f ${COG_FOLDERS})
  if(NOT f IN_LIST COG_SKIP)
    add_subdirectory(${f})
  endif()
endforeach()

get_property(_benches GLOBAL PROPERTY COG_BENCHES)
add_custom_target(benches DEPENDS ${_benches})
