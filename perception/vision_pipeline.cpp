#include "perception/vision_pipeline.hpp"

#include <cmath>

#include "common/check.hpp"

namespace cog::perception {

VisionParams make_vision_params(int width, int height) {
  VisionParams p;
  p.width = p.vividness.width = p.skin.width = p.motion.width = p.attention.width = p.tracker.width =
      p.vergence.width = width;
  p.height = p.vividness.height = p.skin.height = p.motion.height = p.attention.height = p.tracker.height =
      p.vergence.height = height;
  p.camera.width = width;
  p.camera.height = height;
  return p;
}

GazeRegion region_to_gaze(const CameraModel& camera, const HeadPose& pose, const Region& r) {
  GazeRegion g;
  const cv::Point2d c(r.centre.x, r.centre.y);
  g.centre = pixel_to_gaze(camera, pose, Eye::kRight, c);
  // Edges at the pixel boundaries: box x .. x + width covers pixels x .. x + width - 1.
  const double half_w = r.shape == Region::Shape::kDisc ? r.radius : 0.5 * r.box.width;
  const double half_h = r.shape == Region::Shape::kDisc ? r.radius : 0.5 * r.box.height;
  const double cx = r.shape == Region::Shape::kDisc ? c.x : r.box.x - 0.5 + half_w;
  const double cy = r.shape == Region::Shape::kDisc ? c.y : r.box.y - 0.5 + half_h;
  g.width_rad = pixel_to_camera_angles(camera, {cx - half_w, cy}).pan - pixel_to_camera_angles(camera, {cx + half_w, cy}).pan;
  g.height_rad = pixel_to_camera_angles(camera, {cx, cy - half_h}).tilt - pixel_to_camera_angles(camera, {cx, cy + half_h}).tilt;
  g.strength = r.strength;
  return g;
}

void validate(const VisionParams& p) {
  validate(p.vividness);
  validate(p.skin);
  validate(p.motion);
  validate(p.attention);
  validate(p.tracker);
  validate(p.features);
  validate(p.camera);
  validate(p.vergence);
  if (p.log_polar_fovea) validate(p.log_polar);
  COG_REQUIRE(std::isfinite(p.still_shift_px) && p.still_shift_px >= 0,
              "VisionParams.still_shift_px must be >= 0, got " << p.still_shift_px);
  COG_REQUIRE(p.acquire_still_frames >= 0 && p.acquire_still_frames <= 300,
              "VisionParams.acquire_still_frames must be in [0, 300], got " << p.acquire_still_frames);
  COG_REQUIRE(std::isfinite(p.switch_saliency_ratio) && p.switch_saliency_ratio >= 0 && p.switch_saliency_ratio <= 1,
              "VisionParams.switch_saliency_ratio must be in [0, 1], got " << p.switch_saliency_ratio);
  auto same = [&](int w, int h, const char* what) {
    COG_REQUIRE(w == p.width && h == p.height,
                "VisionParams: " << what << " size " << w << "x" << h << " differs from " << p.width << "x" << p.height);
  };
  same(p.vividness.width, p.vividness.height, "vividness");
  same(p.skin.width, p.skin.height, "skin");
  same(p.motion.width, p.motion.height, "motion");
  same(p.attention.width, p.attention.height, "attention");
  same(p.tracker.width, p.tracker.height, "tracker");
  same(p.camera.width, p.camera.height, "camera");
  same(p.vergence.width, p.vergence.height, "vergence");
}

double target_saliency(const VisionParams& p, const VisionState& s) {
  COG_REQUIRE(s.tracker.tracking && !s.attention.map.empty(), "target_saliency: no target or no attention map yet");
  double best = 0;
  cv::minMaxLoc(s.attention.map(patch_rect(p.tracker, s.tracker.position)), nullptr, &best);
  return best;
}

VisionOutput vision_step(const VisionParams& p, VisionState& s, const cv::Mat& rgb, const HeadPose& pose,
                         const cv::Mat& left) {
  // Validate everything first, so no stage is left half-updated by bad input.
  validate(p);
  require_rgb_frame(rgb, p.width, p.height, "vision frame");
  if (!left.empty()) require_rgb_frame(left, p.width, p.height, "vision left frame");
  for (std::size_t i = 0; i < kHeadJoints; ++i)
    COG_REQUIRE(std::isfinite(pose[i]), "vision: head joint " << kHeadJointNames[i] << " is not finite");

  VisionOutput out;
  if (s.has_pose) {
    const cv::Point2d centre(0.5 * (p.width - 1), 0.5 * (p.height - 1));
    out.head_still = cv::norm(expected_pixel_shift(p.camera, s.last_pose, pose, Eye::kRight, centre)) <= p.still_shift_px;
  }
  if (!s.has_pose) s.still_frames = p.acquire_still_frames;  // before the first frame the head counts as having been still
  s.still_frames = out.head_still ? s.still_frames + 1 : 0;
  out.may_acquire = s.still_frames >= p.acquire_still_frames;
  out.regions[static_cast<std::size_t>(Filter::kVividness)] = vividness_step(p.vividness, s.vividness, rgb);
  out.regions[static_cast<std::size_t>(Filter::kSkin)] = skin_step(p.skin, s.skin, rgb);
  out.regions[static_cast<std::size_t>(Filter::kMotion)] = motion_step(p.motion, s.motion, rgb);
  out.motion_suppressed = s.motion.suppressed;
  if (p.gate_motion && !out.head_still) {
    out.regions[static_cast<std::size_t>(Filter::kMotion)].clear();
    out.motion_gated = true;
  }
  out.attention = attention_step(p.attention, s.attention, out.regions);

  if (s.tracker.tracking && out.attention.valid && p.switch_saliency_ratio > 0 &&
      target_saliency(p, s) < p.switch_saliency_ratio * out.attention.value) {
    tracker_release(s.tracker);
    out.switched = true;
  }
  if (s.has_pose && s.tracker.tracking)
    out.expected_shift = expected_pixel_shift(p.camera, s.last_pose, pose, Eye::kRight, s.tracker.position);
  out.tracker = tracker_step(p.tracker, s.tracker, rgb, out.attention.centre, out.attention.valid && out.may_acquire,
                             out.expected_shift);
  s.last_pose = pose;
  s.has_pose = true;

  for (std::size_t f = 0; f < kFilterCount; ++f)
    for (const Region& r : out.regions[f])
      out.region_gaze[f].push_back(region_to_gaze(p.camera, pose, r));
  out.target_valid = out.tracker.tracking;
  if (out.target_valid) {
    out.target_gaze = pixel_to_gaze(p.camera, pose, Eye::kRight, out.tracker.position);
    out.features = target_features(p.features, rgb, s.vividness.chroma, s.skin.skin, s.motion.moving,
                                   out.tracker.position);
    if (p.log_polar_fovea) to_log_polar(p.log_polar, rgb, out.tracker.position, out.fovea);
    if (!left.empty()) {
      out.disparity = measure_disparity(p.vergence, rgb, left, out.tracker.position);
      if (out.disparity.valid) {
        const cv::Point2d right_px(out.tracker.position.x, out.tracker.position.y);
        out.left_eye_vergence_velocity = vergence_velocity(p.vergence, p.camera, out.disparity, right_px);
        const double right_pan = pose[static_cast<std::size_t>(HeadJoint::kEyeRightPan)] +
                                 pixel_to_camera_angles(p.camera, right_px).pan;
        const double left_pan = pose[static_cast<std::size_t>(HeadJoint::kEyeLeftPan)] +
                                pixel_to_camera_angles(p.camera, out.disparity.left_pixel).pan;
        out.target_distance_m = target_distance(p.vergence.baseline_m, left_pan, right_pan);
      }
    }
  }
  ++s.frames;
  return out;
}

}  // namespace cog::perception
