# pamet: the learning machinery as pure maths (no CAF). Actor wrappers go in modules/.
cog_library(cog_pamet SOURCES
  stats.cpp reward.cpp mover.cpp mover_modeller.cpp controller.cpp action_model.cpp actor.cpp
  trigger_model.cpp emotion.cpp age.cpp transform.cpp serialize.cpp names.cpp figures.cpp
  samples.cpp memory_approximator.cpp loose_approximator.cpp kinematic_chain.cpp kinematic_approximator.cpp approximator.cpp
  transform_em.cpp transform_controller.cpp transform_serialize.cpp transform_cv.cpp comotion.cpp finger.cpp kinematic_body.cpp
  DEPS cog_common Eigen3::Eigen)

cog_test(pamet_test SOURCES
  stats_test.cpp reward_test.cpp mover_test.cpp mover_modeller_test.cpp controller_test.cpp
  action_model_test.cpp actor_test.cpp trigger_model_test.cpp emotion_test.cpp transform_test.cpp
  serialize_test.cpp names_test.cpp figures_test.cpp
  samples_test.cpp memory_approximator_test.cpp loose_approximator_test.cpp kinematic_approximator_test.cpp
  approximator_test.cpp transform_em_test.cpp transform_controller_test.cpp transform_serialize_test.cpp transform_cv_test.cpp comotion_test.cpp finger_test.cpp kinematic_body_test.cpp
  DEPS cog_pamet)
cog_test(pamet_finger_robot_test SOURCES finger_robot_test.cpp DEPS cog_pamet)
cog_test(pamet_arm_movers_test SOURCES arm_movers_test.cpp DEPS cog_pamet)

cog_bench(pamet_bench SOURCES pamet_bench.cpp DEPS cog_pamet)

# The transform experiments on the simulated Cog (devices/ CogSim, no actors).
cog_library(cog_pamet_experiments SOURCES eye_arm_recording.cpp eye_arm_rig.cpp transform_noise.cpp reach.cpp
  DEPS cog_pamet cog_devices nlohmann_json::nlohmann_json)
cog_test(pamet_transform_noise_test SOURCES eye_arm_recording_test.cpp transform_noise_test.cpp
  DEPS cog_pamet_experiments)
cog_test(pamet_reach_test SOURCES reach_test.cpp DEPS cog_pamet_experiments)

# Actor modules, the scenario runner and chapter 7's experiments (they need cog_actors,
# declared later in the top-level folder order; CMake resolves targets at generate time).
add_subdirectory(modules)
add_subdirectory(${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_BINARY_DIR}/scenarios)
