#include "perception/attention.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"

namespace cog::perception {

const std::array<const char*, kFilterCount> kFilterNames = {"vividness", "skin", "motion"};

void validate(const AttentionParams& p) {
  COG_REQUIRE(p.width > 0 && p.height > 0, "AttentionParams: map size must be positive");
  COG_REQUIRE(std::isfinite(p.decay) && p.decay >= 0 && p.decay < 1,
              "AttentionParams.decay must be in [0, 1), got " << p.decay);
  for (std::size_t i = 0; i < kFilterCount; ++i)
    COG_REQUIRE(std::isfinite(p.initial_weights[i]) && p.initial_weights[i] >= 0,
                "AttentionParams.initial_weights[" << kFilterNames[i] << "] must be finite and >= 0");
}

namespace {
void init_if_needed(const AttentionParams& p, AttentionState& s) {
  if (!s.weights_set) {
    s.weights = p.initial_weights;
    s.weights_set = true;
  }
  if (s.map.empty()) s.map = cv::Mat::zeros(p.height, p.width, CV_32F);
}
}  // namespace

void set_weight(const AttentionParams& p, AttentionState& s, Filter f, double weight) {
  const auto i = static_cast<std::size_t>(f);
  COG_REQUIRE(i < kFilterCount, "set_weight: unknown filter index " << i);
  COG_REQUIRE(std::isfinite(weight) && weight >= 0,
              "attention weight for " << kFilterNames[i] << " must be finite and >= 0, got " << weight);
  validate(p);
  init_if_needed(p, s);
  s.weights[i] = weight;
}

AttentionOutput attention_step(const AttentionParams& p, AttentionState& s, const FilterRegions& regions) {
  validate(p);
  for (std::size_t f = 0; f < kFilterCount; ++f)
    for (const Region& r : regions[f])
      COG_REQUIRE(std::isfinite(r.centre.x) && std::isfinite(r.centre.y) && std::isfinite(r.radius) && r.radius >= 0,
                  "attention: " << kFilterNames[f] << " region has a non-finite centre or bad radius");
  init_if_needed(p, s);
  COG_CHECK(s.map.rows == p.height && s.map.cols == p.width, "attention map size changed");
  s.map *= p.decay;
  const cv::Rect frame(0, 0, p.width, p.height);
  for (std::size_t f = 0; f < kFilterCount; ++f) {
    const double add = s.weights[f] * (1.0 - p.decay);
    if (add <= 0) continue;  // lesioned
    for (const Region& r : regions[f]) {
      const cv::Rect roi = r.box & frame;
      if (roi.empty()) continue;
      if (r.shape == Region::Shape::kBox) {
        s.map(roi) += add;
      } else {
        s.disc_mask.create(roi.size(), CV_8U);
        s.disc_mask.setTo(0);
        const cv::Point c(cvRound(r.centre.x) - roi.x, cvRound(r.centre.y) - roi.y);
        cv::circle(s.disc_mask, c, cvRound(r.radius), cv::Scalar(255), cv::FILLED, cv::LINE_8);
        cv::Mat sub = s.map(roi);
        cv::add(sub, cv::Scalar(add), sub, s.disc_mask);
      }
    }
  }
  ++s.frames;
  AttentionOutput out;
  double max_v = 0;
  cv::Point loc;
  cv::minMaxLoc(s.map, nullptr, &max_v, nullptr, &loc);
  if (max_v > 0) {
    // Plateau: pixels within a relative 1e-6 of the maximum (float accumulation); the
    // 8-connected part holding the first maximum is found by flood fill.
    cv::compare(s.map, max_v * (1.0 - 1e-6), s.plateau, cv::CMP_GE);
    cv::Rect rect;
    cv::floodFill(s.plateau, loc, cv::Scalar(128), &rect, cv::Scalar(0), cv::Scalar(0), 8);
    cv::compare(s.plateau(rect), 128, s.disc_mask, cv::CMP_EQ);
    const cv::Moments m = cv::moments(s.disc_mask, true);
    out.centre = cv::Point(rect.x + cvRound(m.m10 / m.m00), rect.y + cvRound(m.m01 / m.m00));
    // A non-convex plateau's centroid may fall outside it; then use the first maximum.
    if (s.plateau.at<unsigned char>(out.centre) != 128) out.centre = loc;
    out.first_max = loc;
    out.value = max_v;
    out.valid = true;
  }
  return out;
}

}  // namespace cog::perception
