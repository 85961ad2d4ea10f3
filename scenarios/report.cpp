#include "scenarios/report.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "common/check.hpp"
#include "common/svg_plot.hpp"
#include "pamet/figures.hpp"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {
namespace {

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:60em;margin:1em auto;padding:0 1em}"
    "table{border-collapse:collapse;margin:.5em 0}"
    "td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top}"
    "th{background:#eee}tr:nth-child(even) td{background:#f7f7f7}"
    "td.n{text-align:right;font-variant-numeric:tabular-nums}figure{margin:1em 0}img{max-width:100%}";

// A measurement's value readable in a table cell: numbers to 4 significant digits, an
// object as one "key: value" line per key, a list comma-separated (the first 12).
std::string html_cell(const nlohmann::json& v) {
  if (v.is_number_integer() || v.is_boolean()) return v.dump();
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return html_escape(v.get<std::string>());
  std::string out;
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) out += (out.empty() ? "" : "<br>") + html_escape(it.key()) + ": " + html_cell(*it);
    return out;
  }
  if (v.is_array()) {
    std::size_t n = 0;
    for (const auto& x : v) {
      if (n++ == 12) return out + ", … (" + std::to_string(v.size()) + " in all)";
      out += (out.empty() ? "" : ", ") + html_cell(x);
    }
    return out;
  }
  return html_escape(v.dump());
}

// The transformers (§5.3.5) a lesson left: what each predicts from what, the fit (π, the
// classifier's prior P(T); σ per y axis; the EM's gain over the background), and the
// controller its VEL.out drives; modellers without one, with where they stand.
void write_transformers(std::ostream& f, const nlohmann::json& result) {
  if (!result.contains("transformers") || result["transformers"].empty()) return;
  f << "<h2>transformers</h2><table><tr><th>module</th><th>predicts y from x</th><th>approximator</th>"
       "<th>&pi; = P(T)</th><th>&sigma; per y axis</th><th>fit gain (nats/sample)</th><th>held-out gain</th>"
       "<th>version</th><th>controller</th></tr>";
  auto get = [](const nlohmann::json& j, const char* k) { return j.contains(k) ? html_cell(j[k]) : std::string("–"); };
  for (const auto& t : result["transformers"]) {
    const bool modeller = t.contains("modeller");
    f << "<tr><td>" << html_escape(t[modeller ? "modeller" : "name"].get<std::string>())
      << (modeller ? (t.value("gave_up", false) ? " (gave up)" : " (no model yet)") : "") << "</td><td>"
      << html_escape(t["y"].get<std::string>()) << " from " << html_escape(t["x"].get<std::string>()) << "</td><td>"
      << get(t, "approximator") << "</td><td class=n>" << get(t, "share") << "</td><td class=n>" << get(t, "noise_sd")
      << "</td><td class=n>" << get(t, "gain_nats") << "</td><td class=n>" << get(t, "held_out_gain_nats")
      << "</td><td class=n>" << get(t, "version") << "</td><td>" << get(t, "controller") << "</td></tr>";
  }
  f << "</table>\n";
}

}  // namespace

void write_report(const scenario::Scenario& s, const ModelRegistry& reg, const nlohmann::json& result,
                  const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path html(path);
  const auto fig_dir = html.parent_path() / (html.stem().string() + "_figures");
  fs::create_directories(fig_dir);
  std::vector<std::pair<std::string, std::string>> figs;  // file, caption
  auto add = [&](const SvgChart& c, const std::string& file, const std::string& caption) {
    c.write((fig_dir / file).string());
    figs.emplace_back(fig_dir.filename().string() + "/" + file, caption);
  };
  // Joint traces (the arm over the whole run) with phase markers.
  {
    SvgChart c("arm joints over robot time", "robot time (s)", "joint (rad)");
    static const char* names[] = {"ShA", "ShB", "ShC", "El", "WrA", "WrB"};
    static const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
    for (int j = 0; j < 6; ++j) {
      SvgSeries line;
      line.label = names[j];
      line.color = colors[j];
      for (const auto& x : result["samples"]) {  // [t, arm, hand, acting]
        const auto& arm = x[1];
        if (arm.size() == 6) line.points.emplace_back(x[0].get<double>(), arm[static_cast<std::size_t>(j)].get<double>());
      }
      c.add(line);
    }
    for (const auto& p : result["phases"]) c.marker(p["start_s"].get<double>(), p["name"].get<std::string>());
    add(c, "joints.svg", "Arm joint angles; markers at phase starts.");
  }
  // Fig. 7-4: mover fits of the elbow movers (or the first model found).
  int fits = 0;
  for (const auto& [n, d] : reg.mover_diag) {
    if (!d.found || !d.record || d.record->fit_a.empty() || fits >= 3) continue;
    if (d.mover != "E+" && d.mover != "pinch" && d.mover != "Sa+") continue;
    const auto& m = reg.movers.at(n).model;
    std::vector<std::size_t> axes;
    std::vector<std::string> names;
    for (std::size_t a = 0; a < m.axes.size(); ++a) {
      axes.push_back(a);
      names.push_back("axis " + std::to_string(a));
    }
    add(mover_fit_figure(d.record->fit_a, d.record->fit_v, m, axes, names), "mover_fit_" + std::to_string(fits) + ".svg",
        "Fig. 7-4: velocity vs activation, mover " + d.mover + " on " + d.state_ref);
    ++fits;
  }
  // Fig. 7-7: action models on their first two claimed axes.
  {
    std::map<std::pair<std::size_t, std::size_t>, std::vector<ActionModel>> by_axes;
    for (const auto& [n, a] : reg.actors) {
      const auto ax = claimed_axes(a.model.axes);
      if (ax.size() >= 2) by_axes[{ax[0], ax[1]}].push_back(a.model);
    }
    int k = 0;
    for (const auto& [ax, models] : by_axes) {
      add(action_models_figure(models, ax.first, ax.second, "state axis " + std::to_string(ax.first) + " (rad)",
                               "state axis " + std::to_string(ax.second) + " (rad)"),
          "action_models_" + std::to_string(k++) + ".svg", "Fig. 7-7: action models (rewarded means, 1-sigma ellipses)");
    }
  }
  // Fig. 7-11: each trigger's densities on its first claimed axis.
  int k = 0;
  for (const auto& [n, t] : reg.triggers) {
    const auto ax = claimed_axes(t.model.axes);
    if (ax.empty()) continue;
    add(trigger_figure(t.model, ax[0], -0.2, 1.2, "stimulus axis " + std::to_string(ax[0]) + " (normalised, 0-1)", t.bounded),
        "trigger_" + std::to_string(k++) + ".svg", "Fig. 7-11: trigger " + n + " (" + t.model.stimulus + ")");
  }
  std::ofstream f(path);
  COG_REQUIRE(f, "cannot write report " << path);
  f << "<!doctype html><html><head><meta charset='utf-8'><title>" << html_escape(s.name())
    << "</title><style>" << kStyle << "</style></head><body>\n<h1>scenario " << html_escape(s.name()) << "</h1>\n<p>"
    << html_escape(s.description()) << "</p>\n<p>seed " << result["seed"].get<std::uint64_t>()
    << (result["fast"].get<bool>() ? ", fast variant" : "") << ", body: "
    << (result["body"] == kCogBody ? "the simulated Cog (MuJoCo, meso, touch, vision)" : "kinematic stand-in")
    << ", robot time " << result["robot_time_s"].get<double>() << " s</p>\n<h2>measurements</h2><table><tr><th>measurement</th><th>value</th></tr>";
  for (auto it = result["measurements"].begin(); it != result["measurements"].end(); ++it)
    f << "<tr><td>" << html_escape(it.key()) << "</td><td>" << html_cell(*it) << "</td></tr>";
  f << "</table>\n";
  write_transformers(f, result);
  f << "<h2>figures</h2>\n";
  for (const auto& [file, cap] : figs) f << "<figure><img src='" << file << "'><figcaption>" << html_escape(cap) << "</figcaption></figure>\n";
  f << "<h2>learning events</h2><table><tr><th>robot time (s)</th><th>what</th><th>module</th><th>detail</th></tr>";
  for (const auto& e : result["events"])
    f << "<tr><td class=n>" << html_cell(e["t"]) << "</td><td>" << html_escape(e["what"].get<std::string>()) << "</td><td>"
      << html_escape(e["name"].get<std::string>()) << "</td><td>" << html_escape(e["detail"].get<std::string>()) << "</td></tr>";
  f << "</table></body></html>\n";
}

}  // namespace cog::pamet
