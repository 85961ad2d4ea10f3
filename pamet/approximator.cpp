#include "pamet/approximator.hpp"

#include "common/check.hpp"

namespace cog::pamet {

namespace {
template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;
}  // namespace

Approximator blank(const Approximator& a) {
  return std::visit(Overload{[](const MemoryApprox& m) -> Approximator { return make_memory_approx(m.params); },
                             [](const LooseApprox& m) -> Approximator { return make_loose_approx(m.params); },
                             [](const KinematicApprox& m) -> Approximator { return make_kinematic_approx(m.params); }},
                    a);
}

std::string kind_name(const Approximator& a) {
  return std::visit(Overload{[](const MemoryApprox&) { return "memory"; }, [](const LooseApprox&) { return "loose"; },
                             [](const KinematicApprox&) { return "kinematic"; }},
                    a);
}

bool is_fitted(const Approximator& a) {
  return std::visit([](const auto& m) { return is_fitted(m); }, a);
}

std::size_t input_dim(const Approximator& a) {
  return std::visit(Overload{[](const MemoryApprox& m) { return stored_samples(m).dx; },
                             [](const LooseApprox& m) {
                               COG_REQUIRE(m.fitted, "loose approximator: has no data yet");
                               return m.t.joints;
                             },
                             [](const KinematicApprox& m) { return m.params.axes.size(); }},
                    a);
}

std::size_t output_dim(const Approximator& a) {
  return std::visit(Overload{[](const MemoryApprox& m) { return stored_samples(m).dy; },
                             [](const LooseApprox& m) {
                               COG_REQUIRE(m.fitted, "loose approximator: has no data yet");
                               return m.t.outputs;
                             },
                             [](const KinematicApprox& m) { return output_dim(m.params.output); }},
                    a);
}

void fit(Approximator& a, const SampleSet& s, const std::vector<double>& w) {
  std::visit([&](auto& m) { fit(m, s, w); }, a);
}

std::vector<double> predict(const Approximator& a, const std::vector<double>& x) {
  return std::visit([&](const auto& m) { return predict(m, x); }, a);
}

std::vector<double> jacobian(const Approximator& a, const std::vector<double>& x) {
  return std::visit([&](const auto& m) { return jacobian(m, x); }, a);
}

std::vector<double> predict_all(const Approximator& a, const SampleSet& s) {
  validate(s, "approximator samples");
  if (const auto* m = std::get_if<MemoryApprox>(&a); m && is_fitted(*m)) {
    const SampleSet& st = stored_samples(*m);
    if (st.dx == s.dx && st.dy == s.dy && st.x == s.x && st.y == s.y) return leave_one_out(*m);
  }
  std::vector<double> out;
  out.reserve(s.size() * s.dy);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto y = predict(a, s.x_at(i));
    COG_REQUIRE(y.size() == s.dy, "approximator: predicts " << y.size() << " values, samples have " << s.dy);
    out.insert(out.end(), y.begin(), y.end());
  }
  return out;
}

}  // namespace cog::pamet
