# perception: touch and the vision front end (thesis §4.1-4.2), pure code on OpenCV.
cog_library(cog_perception
  SOURCES touch.cpp region.cpp vividness.cpp skin_tone.cpp motion.cpp attention.cpp tracker.cpp
          gaze.cpp head_control.cpp vergence.cpp features.cpp log_polar.cpp
          vision_pipeline.cpp experiments.cpp head_controller.cpp
  DEPS cog_common ${OpenCV_LIBS} Eigen3::Eigen)

cog_test(perception_test
  SOURCES touch_test.cpp vividness_test.cpp skin_tone_test.cpp motion_test.cpp attention_test.cpp tracker_test.cpp
          gaze_test.cpp head_control_test.cpp vergence_test.cpp features_test.cpp log_polar_test.cpp
          vision_pipeline_test.cpp experiments_test.cpp head_controller_test.cpp
  DEPS cog_perception)

# What perception_bench and perception_modules_bench share (frames, baseline, JSON output).
cog_library(cog_perception_bench_support SOURCES bench_frames.cpp
  DEPS cog_perception benchmark::benchmark nlohmann_json::nlohmann_json)

cog_bench(perception_bench
  SOURCES vision_bench.cpp
  DEPS cog_perception_bench_support)

add_subdirectory(modules)

# The rendered experiments (MuJoCo scene through devices::Renderer).
cog_library(cog_perception_experiments SOURCES rendered_experiments.cpp
  DEPS cog_perception cog_devices nlohmann_json::nlohmann_json)
cog_test(perception_experiments_test SOURCES rendered_experiments_test.cpp DEPS cog_perception_experiments)
