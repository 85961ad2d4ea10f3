#pragma once
// Figures of chapters 6-7 drawn from pamet's models with cog::SvgChart: the mover fit
// (Fig. 7-4), CDF comparisons (Figs. 6-3, 7-6, 7-10), action-model ellipses (Fig. 7-7)
// and the trigger's distributions with P(T|s) (Fig. 7-11).
#include <string>
#include <vector>

#include "common/svg_plot.hpp"
#include "pamet/action_model.hpp"
#include "pamet/mover_modeller.hpp"
#include "pamet/trigger_model.hpp"

namespace cog::pamet {

/// Fig. 7-4: state velocity vs activation for the given axes (scatter of the pairs the
/// modeller used, and the fitted line m_k·A), with R² in the legend. axis_names labels axes.
SvgChart mover_fit_figure(const MoverModellerParams& p, const std::vector<MoverEpisode>& episodes,
                          const MoverModel& m, const std::vector<std::size_t>& axes,
                          const std::vector<std::string>& axis_names);
/// The same from the (A, velocity row) pairs themselves (e.g. fit_pairs' sample of them).
SvgChart mover_fit_figure(const std::vector<double>& a, const std::vector<std::vector<double>>& v, const MoverModel& m,
                          const std::vector<std::size_t>& axes, const std::vector<std::string>& axis_names);

/// Figs. 6-3/7-6/7-10: the empirical CDFs of T and F samples of one axis; the title
/// carries the CDF area.
SvgChart cdf_figure(const std::string& title, const std::vector<double>& t_samples, const std::vector<double>& f_samples);

/// Fig. 7-7: rewarded means (crosshair points) and 1-σ ellipses of action models in two
/// state axes (full-dimension indices; every model must claim both).
SvgChart action_models_figure(const std::vector<ActionModel>& models, std::size_t ax, std::size_t ay,
                              const std::string& x_label, const std::string& y_label);

/// Fig. 7-11: along one claimed axis (full index `axis`, other claimed axes held at the
/// stimulus mean), the stimulus and background densities and P(T|s) over [lo, hi],
/// with markers at the decision boundaries (bounded: as a trigger with TriggerParams::bounded).
SvgChart trigger_figure(const TriggerModel& m, std::size_t axis, double lo, double hi, const std::string& x_label,
                        bool bounded = false);

/// The points s in [lo, hi] along `axis` (others at the stimulus mean) where P(T|s) = ½
/// (log ratio = λ = 0; bounded: against the background TriggerParams::bounded uses),
/// found by scanning 2000 steps and bisecting sign changes.
std::vector<double> trigger_boundaries(const TriggerModel& m, std::size_t axis, double lo, double hi,
                                       bool bounded = false);

}  // namespace cog::pamet
