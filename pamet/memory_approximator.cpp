#include "pamet/memory_approximator.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include <nanoflann.hpp>

#include "common/check.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

namespace {

// nanoflann's view of the stored inputs.
struct PointsAdaptor {
  const SampleSet* s = nullptr;
  std::size_t kdtree_get_point_count() const { return s->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return s->x[i * s->dx + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>, PointsAdaptor,
                                                 -1, std::uint32_t>;

// A nanoflann result set that hands every sample within the radius to a callback.
template <typename F>
struct Visit {
  double radius2;
  F fn;
  std::size_t n = 0;
  void init() {}
  std::size_t size() const { return n; }
  bool full() const { return true; }
  double worstDist() const { return radius2; }
  bool addPoint(double d2, std::uint32_t i) {
    if (d2 < radius2) {
      ++n;
      fn(static_cast<std::size_t>(i), d2);
    }
    return true;
  }
};

double dist2(const double* a, const double* b, std::size_t d) {
  double s = 0;
  for (std::size_t k = 0; k < d; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

}  // namespace

struct MemoryData {
  SampleSet samples;
  PointsAdaptor adaptor;
  std::unique_ptr<Tree> tree;
  explicit MemoryData(SampleSet s, std::size_t leaf) : samples(std::move(s)) {
    adaptor.s = &samples;
    tree = std::make_unique<Tree>(static_cast<int>(samples.dx), adaptor,
                                  nanoflann::KDTreeSingleIndexAdaptorParams(leaf));
  }
  // Calls fn(i, d²) for each stored sample with |x − x_i|² < r², through the tree.
  template <typename F>
  void neighbours(const double* x, double r2, F fn) const {
    Visit<F> v{r2, fn};
    tree->findNeighbors(v, x, nanoflann::SearchParams(32, 0.0f, false));
  }
};

namespace {

// The kernel sums of the estimator at x: Σ wK and Σ wK y (into acc, size dy).
struct Sums {
  double wk = 0;
  std::vector<double> wky;
};

template <typename ForEach>
Sums kernel_sums(const MemoryApprox& a, double sigma, ForEach for_each) {
  const SampleSet& s = a.data->samples;
  Sums out{0, std::vector<double>(s.dy, 0.0)};
  const double inv = 1.0 / (2 * sigma * sigma);
  for_each([&](std::size_t i, double d2) {
    const double k = a.w[i] * std::exp(-d2 * inv);
    out.wk += k;
    const double* y = s.y_row(i);
    for (std::size_t j = 0; j < s.dy; ++j) out.wky[j] += k * y[j];
  });
  return out;
}

std::vector<double> finish(const MemoryApprox& a, const Sums& s) {
  if (!(s.wk > 0)) return a.fallback;
  std::vector<double> y(s.wky);
  for (double& v : y) v /= s.wk;
  return y;
}

double radius2(const MemoryApprox& a, double sigma) {
  const double r = a.params.cutoff_sigmas * sigma;
  return r * r;
}

void require_query(const MemoryApprox& a, const std::vector<double>& x) {
  COG_REQUIRE(is_fitted(a), "memory approximator: asked to predict before it has samples");
  COG_REQUIRE(x.size() == a.data->samples.dx,
              "memory approximator: query has " << x.size() << " values, samples have " << a.data->samples.dx);
  require_finite(x, "memory approximator query");
}

// Leave-one-out predictions at every stored sample with kernel width sigma.
std::vector<double> loo(const MemoryApprox& a, double sigma) {
  const SampleSet& s = a.data->samples;
  std::vector<double> out(s.size() * s.dy);
  const double r2 = radius2(a, sigma);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Sums sums = kernel_sums(a, sigma, [&](auto add) {
      a.data->neighbours(s.x_row(i), r2, [&](std::size_t j, double d2) {
        if (j != i) add(j, d2);
      });
    });
    const auto y = finish(a, sums);
    std::copy(y.begin(), y.end(), out.begin() + static_cast<std::ptrdiff_t>(i * s.dy));
  }
  return out;
}

double weighted_sq_error(const MemoryApprox& a, const std::vector<double>& pred) {
  const SampleSet& s = a.data->samples;
  double e = 0, sw = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = 0; j < s.dy; ++j) e += a.w[i] * std::pow(s.y_row(i)[j] - pred[i * s.dy + j], 2);
    sw += a.w[i];
  }
  return e / sw;
}

}  // namespace

void validate(const MemoryParams& p) {
  COG_REQUIRE(std::isfinite(p.sigma) && p.sigma > 0, "memory approximator: sigma must be > 0");
  COG_REQUIRE(std::isfinite(p.cutoff_sigmas) && p.cutoff_sigmas > 0 && p.cutoff_sigmas <= 10,
              "memory approximator: cutoff_sigmas must be in (0, 10]");
  for (double c : p.sigma_candidates)
    COG_REQUIRE(std::isfinite(c) && c > 0, "memory approximator: sigma candidates must be > 0");
  COG_REQUIRE(p.leaf_size >= 1, "memory approximator: leaf_size must be >= 1");
}

MemoryApprox make_memory_approx(const MemoryParams& p) {
  validate(p);
  MemoryApprox a;
  a.params = p;
  return a;
}

bool is_fitted(const MemoryApprox& a) { return a.data != nullptr; }

const SampleSet& stored_samples(const MemoryApprox& a) {
  COG_REQUIRE(is_fitted(a), "memory approximator: has no samples yet");
  return a.data->samples;
}

namespace {
// The weights, the fallback mean and σ over a sample store (shared with a if the same).
MemoryApprox assemble(const MemoryApprox& a, const SampleSet& s, const std::vector<double>& w, double sigma) {
  validate(a.params);
  validate(s, "memory approximator samples");
  validate_weights(s, w, "memory approximator");
  COG_REQUIRE(std::isfinite(sigma) && sigma > 0, "memory approximator: sigma must be > 0");
  COG_REQUIRE(s.size() < std::numeric_limits<std::uint32_t>::max(), "memory approximator: too many samples");
  MemoryApprox next = a;
  const bool same = a.data && a.data->samples.dx == s.dx && a.data->samples.dy == s.dy && a.data->samples.x == s.x &&
                    a.data->samples.y == s.y;
  if (!same) next.data = std::make_shared<const MemoryData>(s, a.params.leaf_size);
  next.w = w;
  next.fallback.assign(s.dy, 0.0);
  double sw = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = 0; j < s.dy; ++j) next.fallback[j] += w[i] * s.y_row(i)[j];
    sw += w[i];
  }
  for (double& v : next.fallback) v /= sw;
  next.sigma = sigma;
  return next;
}
}  // namespace

void fit(MemoryApprox& a, const SampleSet& s, const std::vector<double>& w) {
  MemoryApprox next = assemble(a, s, w, a.params.sigma);
  if (!a.params.sigma_candidates.empty()) {
    double best = std::numeric_limits<double>::infinity();
    for (double c : a.params.sigma_candidates) {
      const double e = weighted_sq_error(next, loo(next, c));
      if (e < best) {
        best = e;
        next.sigma = c;
      }
    }
  }
  a = std::move(next);
}

MemoryApprox memory_from_parts(const MemoryParams& p, double sigma, const SampleSet& s, const std::vector<double>& w) {
  return assemble(make_memory_approx(p), s, w, sigma);
}

std::vector<double> predict(const MemoryApprox& a, const std::vector<double>& x) {
  require_query(a, x);
  return finish(a, kernel_sums(a, a.sigma, [&](auto add) { a.data->neighbours(x.data(), radius2(a, a.sigma), add); }));
}

std::vector<double> predict_linear(const MemoryApprox& a, const std::vector<double>& x) {
  require_query(a, x);
  const SampleSet& s = a.data->samples;
  const double r2 = radius2(a, a.sigma);
  return finish(a, kernel_sums(a, a.sigma, [&](auto add) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double d2 = dist2(x.data(), s.x_row(i), s.dx);
      if (d2 < r2) add(i, d2);
    }
  }));
}

std::vector<double> jacobian(const MemoryApprox& a, const std::vector<double>& x) {
  const auto f = predict(a, x);
  const SampleSet& s = a.data->samples;
  std::vector<double> jac(s.dy * s.dx, 0.0);
  double wk = 0;
  const double inv = 1.0 / (2 * a.sigma * a.sigma);
  a.data->neighbours(x.data(), radius2(a, a.sigma), [&](std::size_t i, double d2) {
    const double k = a.w[i] * std::exp(-d2 * inv);
    wk += k;
    for (std::size_t r = 0; r < s.dy; ++r)
      for (std::size_t c = 0; c < s.dx; ++c) jac[r * s.dx + c] += k * (s.y_row(i)[r] - f[r]) * (s.x_row(i)[c] - x[c]);
  });
  if (!(wk > 0)) return std::vector<double>(s.dy * s.dx, 0.0);
  for (double& v : jac) v /= wk * a.sigma * a.sigma;
  return jac;
}

std::vector<double> leave_one_out(const MemoryApprox& a) {
  COG_REQUIRE(is_fitted(a), "memory approximator: has no samples yet");
  return loo(a, a.sigma);
}

}  // namespace cog::pamet
