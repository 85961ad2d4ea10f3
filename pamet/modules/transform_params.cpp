#include "pamet/modules/transform_params.hpp"

#include <sstream>

#include "actors/module_kind.hpp"
#include "common/check.hpp"

namespace cog::pamet {

using actors::param_double;
using actors::param_int;
using actors::param_list;
using actors::param_string;

namespace {
std::size_t count_param(const msg::ModuleSpec& s, const std::string& key, long dflt, long least) {
  const long v = param_int(s, key, dflt);
  COG_REQUIRE(v >= least, s.name() << ": " << key << " must be >= " << least << ", got " << v);
  return static_cast<std::size_t>(v);
}
}  // namespace

ComotionParams comotion_params(const msg::ModuleSpec& s) {
  ComotionParams p;
  p.window = count_param(s, "window", static_cast<long>(p.window), 10);
  p.min_samples = count_param(s, "min_samples", static_cast<long>(p.min_samples), 10);
  p.threshold = param_double(s, "threshold", p.threshold);
  validate(p);
  return p;
}

TransformModellerParams transform_modeller_params(const msg::ModuleSpec& s) {
  TransformModellerParams p;
  const double hz = param_double(s, "sample_hz", 1.0 / p.period_s);
  COG_REQUIRE(hz > 0 && hz <= 100, s.name() << ": sample_hz must be in (0, 100], got " << hz);
  p.period_s = 1.0 / hz;
  p.stale_s = param_double(s, "stale_s", p.stale_s);
  COG_REQUIRE(p.stale_s > 0, s.name() << ": stale_s must be > 0");
  p.batch = count_param(s, "batch", static_cast<long>(p.batch), 20);
  p.max_samples = count_param(s, "max_samples", static_cast<long>(p.max_samples), static_cast<long>(p.batch));
  p.hold_out = count_param(s, "hold_out", static_cast<long>(p.hold_out), 2);
  p.max_batches = static_cast<int>(count_param(s, "max_batches", p.max_batches, 1));
  p.refine_steps = static_cast<int>(count_param(s, "refine_steps", p.refine_steps, 0));
  p.linger_s = param_double(s, "linger_s", p.linger_s);
  COG_REQUIRE(p.linger_s >= 0, s.name() << ": linger_s must be >= 0");
  return p;
}

TransformEmParams transform_em_params(const msg::ModuleSpec& s) {
  TransformEmParams p;
  p.restarts = static_cast<int>(count_param(s, "restarts", p.restarts, 1));
  p.max_iterations = static_cast<int>(count_param(s, "max_iterations", p.max_iterations, 1));
  p.bootstrap_samples = count_param(s, "bootstrap_samples", static_cast<long>(p.bootstrap_samples), 0);
  p.seed = static_cast<std::uint64_t>(count_param(s, "seed", static_cast<long>(p.seed), 0));
  p.good_share = param_double(s, "good_share", p.good_share);
  p.good_noise = param_double(s, "good_noise", p.good_noise);
  p.good_gain = param_double(s, "good_gain", p.good_gain);
  validate(p);
  return p;
}

TransformControlParams transform_control_params(const msg::ModuleSpec& s) {
  TransformControlParams p;
  p.rcond = param_double(s, "rcond", p.rcond);
  p.max_speed = param_double(s, "max_speed", p.max_speed);
  p.gain = param_double(s, "gain", p.gain);
  validate(p);
  return p;
}

Approximator approximator_of(const msg::ModuleSpec& s) {
  const auto kind = param_string(s, "approximator", "loose");
  if (kind == "loose") {
    LooseParams p;
    p.ridge = param_double(s, "ridge", p.ridge);
    return make_loose_approx(p);
  }
  if (kind == "memory") {
    MemoryParams p;
    p.sigma = param_double(s, "sigma", p.sigma);
    for (const auto& c : param_list(s, "sigmas", "")) {
      try {
        p.sigma_candidates.push_back(std::stod(c));
      } catch (const std::exception&) {
        COG_REQUIRE(false, s.name() << ": sigmas entries are numbers, got '" << c << "'");
      }
    }
    return make_memory_approx(p);
  }
  COG_REQUIRE(kind == "kinematic", s.name() << ": unknown approximator '" << kind << "' (loose, memory, kinematic)");
  KinematicParams p;
  // axes=x y z;x y z;...: each joint's axis in its parent link's frame (the body plan).
  std::stringstream all(param_string(s, "axes", ""));
  for (std::string one; std::getline(all, one, ';');) {
    std::istringstream in(one);
    std::array<double, 3> a{};
    COG_REQUIRE(static_cast<bool>(in >> a[0] >> a[1] >> a[2]), s.name() << ": axes entries are 'x y z', got '" << one << "'");
    p.axes.push_back(a);
  }
  const auto out = param_string(s, "output", "pixels");
  COG_REQUIRE(out == "pixels" || out == "gaze" || out == "point" || out == "gaze_distance",
              s.name() << ": output is pixels, gaze, point or gaze_distance, got '" << out << "'");
  p.output = out == "pixels" ? KinematicOutput::kPixels
             : out == "gaze" ? KinematicOutput::kGaze
             : out == "point" ? KinematicOutput::kPoint
                              : KinematicOutput::kGazeDistance;
  p.cx = param_double(s, "cx", p.cx);
  p.cy = param_double(s, "cy", p.cy);
  p.focal_start_px = param_double(s, "focal_px", p.focal_start_px);
  p.starts = static_cast<int>(count_param(s, "starts", p.starts, 1));
  return make_kinematic_approx(p);
}

}  // namespace cog::pamet
