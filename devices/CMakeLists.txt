# devices: device interfaces and the MuJoCo simulation of Cog and its trainer (no CAF).

# Debian's mujoco::mujoco lists a non-existent /usr/include/libqhull_r/ in its include
# directories, which makes CMake refuse to generate; link the library directly instead
# (its headers are in the default include path as <mujoco/mujoco.h>).
find_library(COG_MUJOCO_LIBRARY NAMES mujoco REQUIRED)
# The names of Cog's joints, groups and tactile channels (pure; scenario files use them).
cog_library(cog_devices_vocabulary SOURCES vocabulary.cpp DEPS cog_common)
cog_library(cog_devices
  SOURCES sea.cpp sensors.cpp cog_sim.cpp renderer.cpp render_thread.cpp skybox.cpp trainer.cpp sim_devices.cpp
  DEPS cog_devices_vocabulary cog_common nlohmann_json::nlohmann_json ${COG_MUJOCO_LIBRARY} OpenGL::EGL OpenGL::OpenGL Threads::Threads)
target_compile_definitions(cog_devices PRIVATE COG_DEVICES_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

cog_test(devices_model_test SOURCES vocabulary_test.cpp sea_test.cpp sensors_test.cpp DEPS cog_devices)
cog_test(devices_sim_test SOURCES cog_sim_test.cpp DEPS cog_devices)
cog_test(devices_render_test SOURCES renderer_test.cpp render_thread_test.cpp skybox_test.cpp DEPS cog_devices)
cog_test(devices_trainer_test SOURCES trainer_test.cpp DEPS cog_devices)
cog_test(devices_adapters_test SOURCES sim_devices_test.cpp DEPS cog_devices)

cog_library(cog_devices_bench_support SOURCES bench_support.cpp DEPS cog_devices)
cog_bench(devices_bench SOURCES sim_bench.cpp DEPS cog_devices_bench_support)

add_subdirectory(modules)
