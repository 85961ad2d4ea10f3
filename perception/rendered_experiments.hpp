#pragma once
// Perception experiments on the real MuJoCo scene (devices::CogSim + Trainer + Renderer):
//   attention     Figures 4-7 / 4-8: a person walking past, the robot's own arm moving;
//                 per-filter and attention-map frames (PNG) under out_dir/attention/ and the
//                 fraction of frames whose centre of attention lands on the person / the hand.
//   tracking      the trainer carries the red ball through the view; the closed loop (vision
//                 -> head_controller -> head velocities) follows it: time_on_target, rms_error_deg.
//   features      eye/features of the red ball and the green tube held in front of the robot,
//                 and of the background: red_ball, green_tube, background (six-vectors).
//   lesion-color  §8.4: the free-looking robot with and without the vividness filter;
//                 mean_tilt_deg_intact, mean_tilt_deg_lesioned.
// How they run: a plain deterministic loop (no actors) steps the physics at 1 kHz with the
// trainer, renders the right (and where needed left) wide camera at 30 frames per robot
// second (devices::frame_index), runs vision_step on each frame with the head pose read
// from the encoders, and, where the head moves, runs head_controller_step once per frame
// (dt = 1/30 s) and sends the seven velocities to the head board (set_head_velocity). A PD
// torque loop holds the torso and arms at a posture (nothing else holds the robot up).
// Same seed, same run. ctx.fast shortens every run to a few robot seconds.
#include "common/experiment.hpp"

namespace cog::perception {

nlohmann::json attention_experiment(const ExperimentContext& ctx);
nlohmann::json tracking_experiment(const ExperimentContext& ctx);
nlohmann::json features_experiment(const ExperimentContext& ctx);
nlohmann::json lesion_color_experiment(const ExperimentContext& ctx);

/// Registers attention, tracking, features and lesion-color.
void register_perception_experiments(ExperimentRegistry& reg);

}  // namespace cog::perception
