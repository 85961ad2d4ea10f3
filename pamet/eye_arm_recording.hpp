#pragma once
// The data of thesis §7.4's eye-hand-arm experiment, recorded from the simulated Cog
// (devices/ CogSim, MuJoCo; no actors): the head and eyes held still, the right arm
// babbling (smooth moves between random targets of its four shoulder and elbow joints),
// and at the eye camera's frame rate a pair (x, y): x the four joints' potentiometer
// angles (rad), y where the tracker sees the hand in the 128×128 image (px, the
// projection of a spot on the hand that the tracker holds for a while, then shifts).
// Only frames with the hand in view are kept. Every pair is "tracking" by construction:
// the ground truth the junk of transform_noise.hpp is measured against.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pamet/samples.hpp"

namespace cog::pamet {

/// Constants of a recording session.
struct EyeArmParams {
  std::uint64_t seed = 1;              // the babble, the tracker's spot, the sim's sensor noise
  std::size_t recordings = 10;         // separate data sets (the thesis' ten), ≥ 1
  std::size_t samples = 5000;          // pairs per recording (the thesis' 5000), ≥ 1
  double timestep_s = 0.001;           // physics step (s)
  std::size_t frame_stride = 1;        // a pair every this many camera frames (1: every frame), ≥ 1
  std::string camera = "right_wide";   // the eye camera (120° field)
  std::array<std::string, 4> joints{"r_sh_a", "r_sh_b", "r_sh_c", "r_elbow"};  // x, the four of §7.4
  std::array<double, 4> lo{-0.6, -0.1, -1.2, 0.0};  // babbling range per joint (rad), nearly the stops
  std::array<double, 4> hi{2.2, 1.5, 1.2, 2.1};
  double move_min_s = 0.5, move_max_s = 2.0;  // duration of one move (minimum jerk), s
  double neck_pan = -0.8, neck_tilt = -0.2, eye_tilt = -0.4;  // the fixed gaze, on the right arm (rad)
  double spot_sd_m = 0.02;             // s.d. of the tracked spot about the palm's centre (m, each axis)
  double spot_hold_s = 0.5;            // mean time the tracker holds one spot (s)
  double min_depth_m = 0.12;           // nearer than this the tracker cannot lock (m)
  double settle_s = 1.5;               // the head and arm settle before recording (s)
  bool eye_point = false;              // y: the spot in the camera's frame (m: right, up, forward; what the
                                       // eyes' vergence on it reports) instead of its pixels
};
/// Throws cog::InputError unless usable.
void validate(const EyeArmParams& p);

/// A recorded session.
struct EyeArmRecording {
  SampleSet pairs;                  // x: joint angles (rad), y: image position (px) or eye-frame point (m), in time order
  std::vector<double> t;            // robot time of each pair (s)
  std::vector<std::size_t> start;   // first pair of each recording (recordings + 1 entries, the last = N)
  std::vector<std::array<double, 3>> axes;  // the body plan: each joint's axis in its parent link's frame
  double frame_hz = 30;             // pairs come at most this often (camera frames per s / stride)
  double robot_s = 0;               // robot time simulated (s)
};

/// Runs the session on a fresh simulated Cog (the shipped model). Throws InputError on bad
/// params or when the hand is rarely in view (fewer than 1 frame in 20 over a minute).
EyeArmRecording record_eye_arm(const EyeArmParams& p);

}  // namespace cog::pamet
