#pragma once
// Minimal SVG charts for experiment figures: line series, scatter points, ellipses
// and vertical markers on linear axes. One chart per file; no external tools.
#include <string>
#include <utility>
#include <vector>

namespace cog {

struct SvgSeries {
  std::string label;
  std::string color = "#1f77b4";
  std::vector<std::pair<double, double>> points;  // (x, y) in data units
  bool scatter = false;                           // dots instead of a polyline
};

struct SvgEllipse {
  double cx = 0, cy = 0, rx = 1, ry = 1;  // data units
  double angle_rad = 0;                   // rotation of rx from the x axis
  std::string color = "#d62728";
  std::string label;
};

class SvgChart {
 public:
  SvgChart(std::string title, std::string x_label, std::string y_label);
  SvgChart& add(SvgSeries s);
  SvgChart& add(SvgEllipse e);
  /// Adds a labelled vertical line at x (e.g. a stage boundary).
  SvgChart& marker(double x, std::string label);
  /// Equal scaling of both axes (for ellipses, geometry).
  SvgChart& equal_aspect(bool on = true);
  /// Renders to an SVG document.
  std::string render(int width = 720, int height = 420) const;
  /// Renders and writes to path, creating parent folders; throws cog::InputError on failure.
  void write(const std::string& path, int width = 720, int height = 420) const;

 private:
  std::string title_, x_label_, y_label_;
  std::vector<SvgSeries> series_;
  std::vector<SvgEllipse> ellipses_;
  std::vector<std::pair<double, std::string>> markers_;
  bool equal_aspect_ = false;
};

}  // namespace cog
