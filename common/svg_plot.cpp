#include "common/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/check.hpp"

namespace cog {
namespace {
struct Box {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  void pad() {
    if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
    if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
    const double py = 0.05 * (y1 - y0);
    y0 -= py;
    y1 += py;
  }
};

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

double nice_step(double span) {
  const double raw = span / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return mag * (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10);
}
}  // namespace

SvgChart::SvgChart(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

SvgChart& SvgChart::add(SvgSeries s) {
  series_.push_back(std::move(s));
  return *this;
}
SvgChart& SvgChart::add(SvgEllipse e) {
  ellipses_.push_back(std::move(e));
  return *this;
}
SvgChart& SvgChart::marker(double x, std::string label) {
  markers_.emplace_back(x, std::move(label));
  return *this;
}
SvgChart& SvgChart::equal_aspect(bool on) {
  equal_aspect_ = on;
  return *this;
}

namespace {
// Width (px) of a label at 12 px sans-serif, roughly: 0.6 em a character.
double text_width(const std::string& s) { return 7.2 * static_cast<double>(s.size()); }
}  // namespace

std::string SvgChart::render(int width, int height) const {
  Box b;
  for (const auto& s : series_)
    for (const auto& [x, y] : s.points) b.add(x, y);
  for (const auto& e : ellipses_) {
    const double r = std::max(e.rx, e.ry);
    b.add(e.cx - r, e.cy - r);
    b.add(e.cx + r, e.cy + r);
  }
  b.pad();
  const double ml = 70, mr = 160, mt = 40, mb = 50;
  const double pw = width - ml - mr, ph = height - mt - mb;
  if (equal_aspect_) {
    const double sx = pw / (b.x1 - b.x0), sy = ph / (b.y1 - b.y0);
    if (sx > sy) {
      const double extra = (pw / sy - (b.x1 - b.x0)) / 2;
      b.x0 -= extra, b.x1 += extra;
    } else {
      const double extra = (ph / sx - (b.y1 - b.y0)) / 2;
      b.y0 -= extra, b.y1 += extra;
    }
  }
  auto X = [&](double x) { return ml + (x - b.x0) / (b.x1 - b.x0) * pw; };
  auto Y = [&](double y) { return mt + ph - (y - b.y0) / (b.y1 - b.y0) * ph; };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << width / 2 << "' y='22' text-anchor='middle' font-size='15'>" << esc(title_) << "</text>\n";
  o << "<rect x='" << ml << "' y='" << mt << "' width='" << pw << "' height='" << ph
    << "' fill='none' stroke='#444'/>\n";
  const double xs = nice_step(b.x1 - b.x0), ys = nice_step(b.y1 - b.y0);
  for (double x = std::ceil(b.x0 / xs) * xs; x <= b.x1 + 1e-9; x += xs)
    o << "<line x1='" << X(x) << "' y1='" << mt + ph << "' x2='" << X(x) << "' y2='" << mt + ph + 5
      << "' stroke='#444'/><text x='" << X(x) << "' y='" << mt + ph + 18 << "' text-anchor='middle'>"
      << (std::fabs(x) < 1e-12 ? 0.0 : x) << "</text>\n";
  for (double y = std::ceil(b.y0 / ys) * ys; y <= b.y1 + 1e-9; y += ys)
    o << "<line x1='" << ml - 5 << "' y1='" << Y(y) << "' x2='" << ml << "' y2='" << Y(y)
      << "' stroke='#444'/><text x='" << ml - 8 << "' y='" << Y(y) + 4 << "' text-anchor='end'>"
      << (std::fabs(y) < 1e-12 ? 0.0 : y) << "</text>\n";
  o << "<text x='" << ml + pw / 2 << "' y='" << height - 12 << "' text-anchor='middle'>" << esc(x_label_) << "</text>\n";
  o << "<text transform='translate(16," << mt + ph / 2 << ") rotate(-90)' text-anchor='middle'>" << esc(y_label_)
    << "</text>\n";
  // Marker labels in rows: each takes the first row where it clears the labels before it.
  std::vector<double> row_end;  // x (px) where each row's last label ends
  auto sorted = markers_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [x, label] : sorted) {
    if (x < b.x0 || x > b.x1) continue;
    const double lx = X(x) + 3, w = text_width(label);
    std::size_t row = 0;
    while (row < row_end.size() && row_end[row] > lx - 4) ++row;
    if (row == row_end.size()) row_end.push_back(0);
    row_end[row] = lx + w;
    o << "<line x1='" << X(x) << "' y1='" << mt << "' x2='" << X(x) << "' y2='" << mt + ph
      << "' stroke='#999' stroke-dasharray='4,3'/><text x='" << lx << "' y='" << mt + 12 + 13 * row
      << "' fill='#666'>" << esc(label) << "</text>\n";
  }
  int legend = 0;
  for (const auto& s : series_) {
    if (s.scatter) {
      for (const auto& [x, y] : s.points)
        if (std::isfinite(x) && std::isfinite(y))
          o << "<circle cx='" << X(x) << "' cy='" << Y(y) << "' r='2.5' fill='" << s.color << "'/>\n";
    } else {
      o << "<polyline fill='none' stroke-width='1.6' stroke='" << s.color << "' points='";
      for (const auto& [x, y] : s.points)
        if (std::isfinite(x) && std::isfinite(y)) o << X(x) << ',' << Y(y) << ' ';
      o << "'/>\n";
    }
    if (!s.label.empty()) {
      const double ly = mt + 10 + 18 * legend++;
      o << "<rect x='" << ml + pw + 12 << "' y='" << ly - 8 << "' width='14' height='4' fill='" << s.color
        << "'/><text x='" << ml + pw + 32 << "' y='" << ly << "'>" << esc(s.label) << "</text>\n";
    }
  }
  for (const auto& e : ellipses_) {
    const double sx = pw / (b.x1 - b.x0), sy = ph / (b.y1 - b.y0);
    o << "<ellipse cx='" << X(e.cx) << "' cy='" << Y(e.cy) << "' rx='" << e.rx * sx << "' ry='" << e.ry * sy
      << "' transform='rotate(" << -e.angle_rad * 180.0 / M_PI << ' ' << X(e.cx) << ' ' << Y(e.cy)
      << ")' fill='none' stroke-width='1.8' stroke='" << e.color << "'/>\n";
    if (!e.label.empty()) {
      const double ly = mt + 10 + 18 * legend++;
      o << "<rect x='" << ml + pw + 12 << "' y='" << ly - 8 << "' width='14' height='4' fill='" << e.color
        << "'/><text x='" << ml + pw + 32 << "' y='" << ly << "'>" << esc(e.label) << "</text>\n";
    }
  }
  o << "</svg>\n";
  return o.str();
}

void SvgChart::write(const std::string& path, int width, int height) const {
  const std::filesystem::path p(path);
  std::error_code ec;
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  std::ofstream f(path);
  COG_REQUIRE(f, "cannot write figure " << path);
  f << render(width, height);
  COG_REQUIRE(f.good(), "cannot write figure " << path);
}

}  // namespace cog
