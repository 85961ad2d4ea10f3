#include "perception/modules/perception_kinds.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/check.hpp"
#include "common/worker.hpp"
#include "messages/payloads.pb.h"
#include "perception/head_controller.hpp"
#include "perception/touch.hpp"
#include "perception/vision_pipeline.hpp"

namespace cog::perception {
namespace {

using actors::Body;
using actors::BodyContext;
using actors::ModuleDecl;
using actors::Payload;

msg::Vector make_vector(double t, const double* v, std::size_t n) {
  msg::Vector out;
  out.set_t(t);
  out.mutable_v()->Add(v, v + n);
  return out;
}

/// The values of a Vector payload of exactly `dim` finite elements; throws InputError.
std::vector<double> require_vector(const Payload& p, std::size_t dim, const char* port, double& t) {
  std::vector<double> v;
  COG_REQUIRE(actors::payload_values(p, t, v), port << ": expected a vector, got " << p.type_name());
  COG_REQUIRE(dim == 0 || v.size() == dim, port << ": expected " << dim << " values, got " << v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    COG_REQUIRE(std::isfinite(v[i]), port << ": value " << i << " is not finite");
  return v;
}

std::vector<std::string> names_of(const char* const* names, std::size_t n) { return {names, names + n}; }

void refuse(BodyContext& ctx, long& refused, const std::exception& e) {
  ++refused;
  ctx.set_status("refused " + std::to_string(refused) + ": " + e.what());
}

// ------------------------------------------------------------------- touch
TouchParams touch_params(const msg::ModuleSpec& s) {
  TouchParams p;
  p.sample_rate_hz = actors::param_double(s, "sample_rate", p.sample_rate_hz);
  p.lowpass_tau_s = actors::param_double(s, "lowpass_tau", p.lowpass_tau_s);
  p.min_rise_tau_s = actors::param_double(s, "min_rise_tau", p.min_rise_tau_s);
  // An untouched pad's noise (Cog's FSR channels: 5 mV s.d.) must not be stretched to
  // 0..1 before the first real touch: excursions under min_span raw units read 0.
  p.min_span = actors::param_double(s, "min_span", 0.05);
  validate(p);
  return p;
}

class TouchBody : public Body {
 public:
  explicit TouchBody(const msg::ModuleSpec& s) : p_(touch_params(s)) {}
  void start(BodyContext& ctx) override {
    in_ = ctx.port("STATE.raw");
    out_ = ctx.port("STATE.tactile");
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port != in_) return;
    try {
      double t;
      const auto v = require_vector(ctx.take(port), kTactileChannels, "touch STATE.raw", t);
      TouchSample raw;
      std::copy(v.begin(), v.end(), raw.begin());
      const TouchSample y = touch_step(p_, s_, raw);
      ctx.emit(out_, actors::make_payload(make_vector(t, y.data(), y.size())));
    } catch (const InputError& e) {
      refuse(ctx, refused_, e);
    }
  }

 private:
  TouchParams p_;
  TouchState s_;
  std::size_t in_ = 0, out_ = 0;
  long refused_ = 0;
};

ModuleDecl declare_touch(const msg::ModuleSpec& s) {
  touch_params(s);
  ModuleDecl d;
  const auto labels = names_of(kTactileChannelNames.data(), kTactileChannels);
  d.ports.push_back(actors::inport("STATE.raw", actors::vector_type(kTactileChannels, labels)));
  d.ports.push_back(actors::outport("STATE.tactile", actors::vector_type(kTactileChannels, labels)));
  return d;
}

// -------------------------------------------------------------- eye/vision
struct VisionSettings {
  VisionParams p;
  std::array<double, kFilterCount> weights{};
  double left_max_age_s = 0.02;
  double latency_s = 0;  // results this long after their frame, computed meanwhile on a thread
};

VisionSettings vision_settings(const msg::ModuleSpec& s) {
  VisionSettings v;
  v.p = make_vision_params();
  const double fov = actors::param_double(s, "fov_deg", 120.0);
  v.p.camera.fov_x = v.p.camera.fov_y = fov * kPi / 180.0;
  v.p.attention.decay = actors::param_double(s, "decay", v.p.attention.decay);
  for (std::size_t f = 0; f < kFilterCount; ++f) {
    const std::string key = std::string("w_") + kFilterNames[f];
    v.p.attention.initial_weights[f] = actors::param_double(s, key, v.p.attention.initial_weights[f]);
  }
  v.weights = v.p.attention.initial_weights;
  v.left_max_age_s = actors::param_double(s, "left_max_age_s", v.left_max_age_s);
  // The closed-loop settings of perception/rendered_experiments.cpp (loop_vision_params),
  // for a robot in the rendered room: switch ratio, blank-patch refusal, contrast-relative loss.
  v.p.switch_saliency_ratio = actors::param_double(s, "switch_ratio", v.p.switch_saliency_ratio);
  v.p.tracker.min_patch_std = actors::param_double(s, "min_patch_std", v.p.tracker.min_patch_std);
  v.p.tracker.max_relative_error = actors::param_double(s, "max_relative_error", v.p.tracker.max_relative_error);
  v.p.acquire_still_frames = static_cast<int>(actors::param_int(s, "acquire_still_frames", v.p.acquire_still_frames));
  COG_REQUIRE(v.left_max_age_s >= 0, s.name() << ": left_max_age_s must be >= 0, got " << v.left_max_age_s);
  v.latency_s = actors::param_double(s, "latency", v.latency_s);
  COG_REQUIRE(v.latency_s >= 0 && v.latency_s <= 1, s.name() << ": latency must be in [0, 1] s, got " << v.latency_s);
  validate(v.p);  // names the bad field (weights, decay, camera)
  return v;
}

/// Parameter memory of eye/vision: the three current attention weights.
std::string write_weights(const std::array<double, kFilterCount>& w) {
  return std::string(reinterpret_cast<const char*>(w.data()), sizeof(double) * w.size());
}
bool read_weights(const std::string& bytes, std::array<double, kFilterCount>& w) {
  if (bytes.size() != sizeof(double) * w.size()) return false;
  std::array<double, kFilterCount> r;
  std::memcpy(r.data(), bytes.data(), bytes.size());
  for (double x : r)
    if (!std::isfinite(x) || x < 0) return false;
  w = r;
  return true;
}

/// A header over an Image payload's RGB bytes (no copy); throws InputError if malformed.
cv::Mat image_view(const Payload& p, const VisionParams& vp, const char* port, double& t) {
  const auto* im = p.as<msg::Image>();
  COG_REQUIRE(im != nullptr, port << ": expected cog.msg.Image, got " << p.type_name());
  COG_REQUIRE(im->channels() == 3, port << ": expected 3 channels (RGB), got " << im->channels());
  COG_REQUIRE(static_cast<int>(im->width()) == vp.width && static_cast<int>(im->height()) == vp.height,
              port << ": expected " << vp.width << "x" << vp.height << ", got " << im->width() << "x" << im->height());
  COG_REQUIRE(im->data().size() == static_cast<std::size_t>(vp.width) * vp.height * 3,
              port << ": " << im->data().size() << " bytes for a " << vp.width << "x" << vp.height << " RGB image");
  t = im->t();
  return cv::Mat(vp.height, vp.width, CV_8UC3, const_cast<char*>(im->data().data()));
}

class VisionBody : public Body {
 public:
  explicit VisionBody(const msg::ModuleSpec& s) : v_(vision_settings(s)) {
    if (v_.latency_s > 0) worker_ = std::make_unique<Worker>("cog-vision");
  }
  void start(BodyContext& ctx) override {
    right_ = ctx.port("STATE.right_wide");
    left_ = ctx.port("STATE.left_wide");
    head_ = ctx.port("STATE.head");
    weights_in_ = ctx.port("CTL.weights");
    tracker_ = ctx.port("STATE.tracker");
    features_ = ctx.port("STATE.features");
    vergence_ = ctx.port("STATE.vergence");
    for (std::size_t f = 0; f < kFilterCount; ++f)
      saliency_[f] = ctx.port(std::string("STATE.saliency.") + kFilterNames[f]);
    read_weights(ctx.params(), v_.weights);  // a restarted body keeps the weights set at run time
    apply_weights();
    status(ctx);
  }

  void on_input(BodyContext& ctx, std::size_t port) override {
    try {
      if (port == head_) {
        double t;
        const auto q = require_vector(ctx.take(port), kHeadJoints, "eye/vision STATE.head", t);
        HeadPose pose;
        std::copy(q.begin(), q.end(), pose.begin());
        remember_pose(poses_, t, pose, kPoseHistoryS);
      } else if (port == weights_in_) {
        double t;
        const auto w = require_vector(ctx.take(port), kFilterCount, "eye/vision CTL.weights", t);
        for (std::size_t f = 0; f < kFilterCount; ++f)
          COG_REQUIRE(w[f] >= 0, "eye/vision CTL.weights: weight " << kFilterNames[f] << " must be >= 0, got " << w[f]);
        deliver(ctx);  // the pipeline's state changes: the frame in flight goes out first
        std::copy(w.begin(), w.end(), v_.weights.begin());
        apply_weights();
        ctx.save_params(write_weights(v_.weights));
        status(ctx);
      } else if (port == right_) {
        frame(ctx, ctx.take(port));
      }
    } catch (const InputError& e) {
      refuse(ctx, refused_, e);
    }
  }

  void on_timer(BodyContext& ctx, int tag) override {
    if (tag != job_.tag) return;  // a frame delivered early already
    try {
      deliver(ctx);
    } catch (const InputError& e) {
      refuse(ctx, refused_, e);
    }
  }

 private:
  // A frame in the pipeline: its images (the payloads keep their bytes alive), the head
  // pose it was taken with, and the pipeline's output once computed.
  struct Job {
    Payload right, left;
    cv::Mat right_img, left_img;
    HeadPose pose{};
    double t = 0;
    VisionOutput out;
    bool pending = false;
    int tag = 0;
  };

  void apply_weights() {
    for (std::size_t f = 0; f < kFilterCount; ++f) {
      // Before the first frame the state takes its weights from the params.
      v_.p.attention.initial_weights[f] = v_.weights[f];
      if (s_.attention.weights_set) set_weight(v_.p.attention, s_.attention, static_cast<Filter>(f), v_.weights[f]);
    }
  }

  // Takes a frame into the pipeline: at once (latency 0), or on the worker, its results
  // going out `latency` later (a frame still in flight goes out first).
  void frame(BodyContext& ctx, const Payload& p) {
    double t = 0;
    const cv::Mat right = image_view(p, v_.p, "eye/vision STATE.right_wide", t);
    cv::Mat left;
    const Payload& lp = ctx.latest(left_);
    if (!lp.empty()) {
      double tl = 0;
      cv::Mat l = image_view(lp, v_.p, "eye/vision STATE.left_wide", tl);
      if (std::abs(tl - t) <= v_.left_max_age_s) left = l;
    }
    deliver(ctx);
    job_.right = p;
    job_.left = left.empty() ? Payload() : lp;
    job_.right_img = right;
    job_.left_img = left;
    job_.pose = pose_at(poses_, t);  // the head as it was at the frame's moment
    job_.t = t;
    ++job_.tag;
    if (!worker_) {
      job_.out = vision_step(v_.p, s_, job_.right_img, job_.pose, job_.left_img);  // a bad frame throws here
      job_.pending = true;
      deliver(ctx);
      return;
    }
    worker_->post([this] { job_.out = vision_step(v_.p, s_, job_.right_img, job_.pose, job_.left_img); });
    job_.pending = true;
    ctx.after(v_.latency_s, job_.tag);
  }

  // Emits the outputs of the frame in flight, if any (waiting for the worker).
  void deliver(BodyContext& ctx) {
    if (!job_.pending) return;
    job_.pending = false;
    if (worker_) worker_->wait();  // rethrows what the pipeline threw
    emit(ctx, job_.out, job_.t, !job_.left_img.empty());
    job_.right = job_.left = Payload();
  }

  void emit(BodyContext& ctx, const VisionOutput& out, double t, bool with_left) {
    for (std::size_t f = 0; f < kFilterCount; ++f) {
      msg::Regions r;
      r.set_t(t);
      r.set_filter(kFilterNames[f]);
      for (const GazeRegion& g : out.region_gaze[f]) {
        msg::Region* m = r.add_regions();
        m->set_pan(g.centre.pan);
        m->set_tilt(g.centre.tilt);
        m->set_size(std::max(g.width_rad, g.height_rad));
        m->set_strength(g.strength);
      }
      ctx.emit(saliency_[f], actors::make_payload(std::move(r)));
    }
    if (out.target_valid) {
      const double d = std::isfinite(out.target_distance_m) ? out.target_distance_m : 0.0;
      const double tr[3] = {out.target_gaze.pan, out.target_gaze.tilt, d};
      ctx.emit(tracker_, actors::make_payload(make_vector(t, tr, 3)));
      ctx.emit(features_, actors::make_payload(make_vector(t, out.features.data(), out.features.size())));
      if (with_left) {
        const double vv = out.left_eye_vergence_velocity;
        ctx.emit(vergence_, actors::make_payload(make_vector(t, &vv, 1)));
      }
    }
    ++frames_;
    if (out.target_valid) ++frames_on_target_;
    if (frames_ % 30 == 0) status(ctx);
  }

  void status(BodyContext& ctx) {
    std::ostringstream os;
    os << "frames=" << frames_ << " target=" << frames_on_target_ << " weights=" << v_.weights[0] << ","
       << v_.weights[1] << "," << v_.weights[2];
    if (refused_) os << " refused=" << refused_;
    ctx.set_status(os.str());
  }

  VisionSettings v_;
  static constexpr double kPoseHistoryS = 1.0;  // how far back head poses are kept (s)
  VisionState s_;  // the worker's while a job is in flight
  PoseHistory poses_;  // as STATE.head reported them
  Job job_;
  std::size_t right_ = 0, left_ = 0, head_ = 0, weights_in_ = 0, tracker_ = 0, features_ = 0, vergence_ = 0;
  std::array<std::size_t, kFilterCount> saliency_{};
  long frames_ = 0, frames_on_target_ = 0, refused_ = 0;
  std::unique_ptr<Worker> worker_;  // with a latency; last, so it stops before what it uses goes
};

ModuleDecl declare_vision(const msg::ModuleSpec& s) {
  vision_settings(s);
  const std::string image = msg::Image::descriptor()->full_name();
  ModuleDecl d;
  d.ports.push_back(actors::inport("STATE.right_wide", actors::type_of(image)));
  d.ports.push_back(actors::inport("STATE.left_wide", actors::type_of(image)));
  d.ports.push_back(actors::inport("STATE.head", actors::vector_type(kHeadJoints, names_of(kHeadJointNames.data(), kHeadJoints))));
  d.ports.push_back(actors::inport("CTL.weights", actors::vector_type(kFilterCount, names_of(kFilterNames.data(), kFilterCount))));
  d.ports.push_back(actors::outport("STATE.tracker", actors::vector_type(3, {"pan", "tilt", "distance"})));
  for (std::size_t f = 0; f < kFilterCount; ++f)
    d.ports.push_back(actors::outport(std::string("STATE.saliency.") + kFilterNames[f],
                                      actors::type_of(msg::Regions::descriptor()->full_name())));
  d.ports.push_back(actors::outport("STATE.features", actors::vector_type(kFeatureCount, names_of(kFeatureNames.data(), kFeatureCount))));
  d.ports.push_back(actors::outport("STATE.vergence", actors::vector_type(1, {"left_eye_velocity"})));
  return d;
}

// ------------------------------------------------------------ head/control
struct HeadSettings {
  HeadControllerParams p;
  CameraModel camera;
  double rate_hz = 50;
  double target_timeout_s = 0.1;
};

HeadSettings head_settings(const msg::ModuleSpec& s) {
  HeadSettings h;
  h.p.servo.gain = actors::param_double(s, "servo_gain", h.p.servo.gain);
  h.p.centering.gain = actors::param_double(s, "centering_gain", h.p.centering.gain);
  h.p.centering.delay_s = actors::param_double(s, "centering_delay", h.p.centering.delay_s);
  h.p.vor.gain = actors::param_double(s, "vor_gain", h.p.vor.gain);
  const double fov = actors::param_double(s, "fov_deg", 120.0);
  h.camera.fov_x = h.camera.fov_y = fov * kPi / 180.0;
  h.rate_hz = actors::param_double(s, "rate", h.rate_hz);
  h.target_timeout_s = actors::param_double(s, "target_timeout_s", h.target_timeout_s);
  validate(h.p);
  validate(h.camera);
  COG_REQUIRE(h.rate_hz > 0 && h.rate_hz <= 1000, s.name() << ": rate must be in (0, 1000] Hz, got " << h.rate_hz);
  COG_REQUIRE(h.target_timeout_s > 0, s.name() << ": target_timeout_s must be > 0, got " << h.target_timeout_s);
  return h;
}

class HeadControlBody : public Body {
 public:
  explicit HeadControlBody(const msg::ModuleSpec& s) : h_(head_settings(s)) {}
  void start(BodyContext& ctx) override {
    target_ = ctx.port("STATE.target");
    head_ = ctx.port("STATE.head");
    gyro_ = ctx.port("STATE.gyro");
    vergence_ = ctx.port("STATE.vergence");
    out_ = ctx.port("STATE.velocity");
    in_.pose.fill(0.0);
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    try {
      double t;
      if (port == target_) {
        const auto v = require_vector(ctx.take(port), 3, "head/control STATE.target", t);
        target_gaze_ = {v[0], v[1]};
        target_t_ = t;
        has_target_ = true;
      } else if (port == head_) {
        const auto v = require_vector(ctx.take(port), kHeadJoints, "head/control STATE.head", t);
        std::copy(v.begin(), v.end(), in_.pose.begin());
      } else if (port == gyro_) {
        const auto v = require_vector(ctx.take(port), 0, "head/control STATE.gyro", t);
        COG_REQUIRE(v.size() >= 3, "head/control STATE.gyro: expected at least 3 values, got " << v.size());
        in_.gyro = Eigen::Vector3d(v[v.size() - 3], v[v.size() - 2], v[v.size() - 1]);
      } else if (port == vergence_) {
        const auto v = require_vector(ctx.take(port), 1, "head/control STATE.vergence", t);
        vergence_v_ = v[0];
        vergence_t_ = t;
      }
    } catch (const InputError& e) {
      refuse(ctx, refused_, e);
    }
  }
  void on_tick(BodyContext& ctx) override {
    const double t = ctx.now();
    in_.dt = 1.0 / h_.rate_hz;
    in_.target_valid = false;
    if (has_target_ && t - target_t_ <= h_.target_timeout_s) {
      cv::Point2d px;
      in_.target_valid = gaze_to_pixel(h_.camera, in_.pose, Eye::kRight, target_gaze_, px);
      in_.target_pixel = px;
    }
    in_.vergence_velocity = (in_.target_valid && t - vergence_t_ <= h_.target_timeout_s) ? vergence_v_ : 0.0;
    const HeadVelocities v = head_controller_step(h_.p, s_, h_.camera, in_);
    ctx.emit(out_, actors::make_payload(make_vector(t, v.data(), v.size())));
  }

 private:
  HeadSettings h_;
  HeadControllerState s_;
  HeadControllerInput in_;
  GazeAngles target_gaze_;
  double target_t_ = 0, vergence_v_ = 0, vergence_t_ = -1e9;
  bool has_target_ = false;
  std::size_t target_ = 0, head_ = 0, gyro_ = 0, vergence_ = 0, out_ = 0;
  long refused_ = 0;
};

ModuleDecl declare_head_control(const msg::ModuleSpec& s) {
  const HeadSettings h = head_settings(s);
  const auto joints = names_of(kHeadJointNames.data(), kHeadJoints);
  ModuleDecl d;
  d.ports.push_back(actors::inport("STATE.target", actors::vector_type(3, {"pan", "tilt", "distance"})));
  d.ports.push_back(actors::inport("STATE.head", actors::vector_type(kHeadJoints, joints)));
  d.ports.push_back(actors::inport("STATE.gyro", actors::vector_type(0)));
  d.ports.push_back(actors::inport("STATE.vergence", actors::vector_type(1, {"left_eye_velocity"})));
  d.ports.push_back(actors::outport("STATE.velocity", actors::vector_type(kHeadJoints, joints)));
  d.rate_hz = h.rate_hz;
  return d;
}

}  // namespace

void register_perception_kinds(actors::KindRegistry& reg) {
  reg.add(actors::ModuleKind{"touch", "tactile channels (Vector[6], 50 Hz) -> STATE.tactile normalised 0..1 (§4.1)",
                             declare_touch, [](const msg::ModuleSpec& s) { return std::make_unique<TouchBody>(s); }});
  reg.add(actors::ModuleKind{
      "eye/vision",
      "vision front end on the right wide camera: STATE.tracker, STATE.saliency.*, STATE.features (§4.2.6)",
      declare_vision, [](const msg::ModuleSpec& s) { return std::make_unique<VisionBody>(s); }});
  reg.add(actors::ModuleKind{"head/control",
                             "eye servo, centering reflex, VOR, vergence -> head joint velocities (§4.2.1)",
                             declare_head_control,
                             [](const msg::ModuleSpec& s) { return std::make_unique<HeadControlBody>(s); }});
}

}  // namespace cog::perception
