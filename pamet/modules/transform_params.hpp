#pragma once
// The transform pathway's module parameters (kinds_transforms.cpp), read from a spawn's
// ModuleSpec with their defaults; a bad value throws cog::InputError naming the module.
//   proto-transform-modeller  window, min_samples, threshold (comotion.hpp), sample_hz
//   transform-modeller        sample_hz, stale_s, batch, max_samples, hold_out, max_batches,
//                             refine_steps, linger_s; EM: restarts, max_iterations,
//                             bootstrap_samples, seed, good_share, good_noise, good_gain;
//                             approximator=loose|memory|kinematic with ridge (loose),
//                             sigma, sigmas=a,b,... (memory), axes=x y z;x y z;...,
//                             output=pixels|gaze|point|gaze_distance, cx, cy, focal_px, starts (kinematic)
//   transformer               rcond, max_speed, gain (transform_controller.hpp)
#include <cstddef>

#include "messages/ports.pb.h"
#include "pamet/approximator.hpp"
#include "pamet/comotion.hpp"
#include "pamet/transform_controller.hpp"
#include "pamet/transform_em.hpp"

namespace cog::pamet {

/// How a transform modeller collects and judges its samples.
struct TransformModellerParams {
  double period_s = 0.1;          // sampling period (1/sample_hz), s
  double stale_s = 0.2;           // a value older than this is not sampled (s)
  std::size_t batch = 400;        // new pairs per analysis, ≥ 20
  std::size_t max_samples = 2000; // the newest pairs analysed, ≥ batch
  std::size_t hold_out = 5;       // every hold_out-th pair is held out for good_enough, ≥ 2
  int max_batches = 10;           // batches without a model before giving up, ≥ 1
  int refine_steps = 20;          // most EM steps per batch once a model exists (to convergence), ≥ 0
  double linger_s = 10;           // a modeller that gave up stays this long (s), ≥ 0
};

ComotionParams comotion_params(const msg::ModuleSpec& s);
TransformModellerParams transform_modeller_params(const msg::ModuleSpec& s);
TransformEmParams transform_em_params(const msg::ModuleSpec& s);
TransformControlParams transform_control_params(const msg::ModuleSpec& s);
/// The unfitted approximator the spec asks for (default: loose).
Approximator approximator_of(const msg::ModuleSpec& s);

}  // namespace cog::pamet
