#include "perception/region.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "common/check.hpp"

namespace cog::perception {

void require_rgb_frame(const cv::Mat& frame, int width, int height, const std::string& what) {
  COG_REQUIRE(!frame.empty(), what << " is empty");
  COG_REQUIRE(frame.type() == CV_8UC3, what << " must be CV_8UC3 (8-bit RGB), got type " << frame.type());
  COG_REQUIRE(frame.cols == width && frame.rows == height,
              what << " must be " << width << "x" << height << ", got " << frame.cols << "x" << frame.rows);
}

int label_components(const cv::Mat& mask, ComponentScratch& sc) {
  const cv::Rect roi = cv::boundingRect(mask);
  sc.offset = roi.tl();
  if (roi.empty()) return 1;
  const int n = cv::connectedComponentsWithStats(mask(roi), sc.labels, sc.stats, sc.centroids, 8, CV_32S);
  for (int i = 0; i < n; ++i) {
    sc.stats.at<int>(i, cv::CC_STAT_LEFT) += roi.x;
    sc.stats.at<int>(i, cv::CC_STAT_TOP) += roi.y;
    sc.centroids.at<double>(i, 0) += roi.x;
    sc.centroids.at<double>(i, 1) += roi.y;
  }
  return n;
}

std::vector<Region> regions_from_mask(const cv::Mat& mask, const cv::Mat& response, int min_area,
                                      double seed_threshold, std::size_t max_regions, ComponentScratch& sc) {
  COG_CHECK(mask.type() == CV_8UC1 && mask.size() == response.size(), "mask/response mismatch");
  const int n = label_components(mask, sc);
  std::vector<Region> out;
  for (int i = 1; i < n; ++i) {
    const int area = sc.stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < min_area) continue;
    const cv::Rect box(sc.stats.at<int>(i, cv::CC_STAT_LEFT), sc.stats.at<int>(i, cv::CC_STAT_TOP),
                       sc.stats.at<int>(i, cv::CC_STAT_WIDTH), sc.stats.at<int>(i, cv::CC_STAT_HEIGHT));
    cv::compare(sc.labels(box - sc.offset), i, sc.component, cv::CMP_EQ);
    double peak = 0;
    cv::minMaxLoc(response(box), nullptr, &peak, nullptr, nullptr, sc.component);
    if (peak < seed_threshold) continue;  // region growing: a component needs a seed pixel
    Region r;
    r.shape = Region::Shape::kBox;
    r.box = box;
    r.centre = cv::Point2f(static_cast<float>(sc.centroids.at<double>(i, 0)),
                           static_cast<float>(sc.centroids.at<double>(i, 1)));
    r.area = area;
    r.strength = cv::mean(response(box), sc.component)[0] * area / 255.0;
    out.push_back(r);
  }
  std::stable_sort(out.begin(), out.end(), [](const Region& a, const Region& b) { return a.strength > b.strength; });
  if (out.size() > max_regions) out.resize(max_regions);
  return out;
}

}  // namespace cog::perception
