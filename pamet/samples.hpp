#pragma once
// Paired samples (x_i, y_i) of two state parameters, stored row-major in two flat arrays,
// as the transform approximators and the transform EM take them (thesis §6.4).
#include <cstddef>
#include <vector>

namespace cog::pamet {

/// N pairs of an x (dx values) and a y (dy values), in the units of their state parameters.
struct SampleSet {
  std::size_t dx = 0, dy = 0;  // dimensions, fixed by the first sample (0 while empty)
  std::vector<double> x;       // N·dx, sample i at x[i·dx .. i·dx + dx)
  std::vector<double> y;       // N·dy
  std::size_t size() const { return dx == 0 ? 0 : x.size() / dx; }
  bool empty() const { return size() == 0; }
  const double* x_row(std::size_t i) const { return x.data() + i * dx; }
  const double* y_row(std::size_t i) const { return y.data() + i * dy; }
  std::vector<double> x_at(std::size_t i) const { return {x_row(i), x_row(i) + dx}; }
  std::vector<double> y_at(std::size_t i) const { return {y_row(i), y_row(i) + dy}; }
};

/// Appends a pair; the first fixes the dimensions. Empty, NaN/inf or mismatched
/// dimensions throw cog::InputError and leave s unchanged.
void add_sample(SampleSet& s, const std::vector<double>& x, const std::vector<double>& y);
/// Throws cog::InputError unless s is consistent: ≥ 1 sample, dims > 0, array sizes N·dx
/// and N·dy, every value finite. `what` names the caller in the message.
void validate(const SampleSet& s, const char* what);
/// Throws cog::InputError unless w has one finite weight ≥ 0 per sample and Σw > 0.
void validate_weights(const SampleSet& s, const std::vector<double>& w, const char* what);
/// The values of output axis j (< dy) over all samples.
std::vector<double> y_column(const SampleSet& s, std::size_t j);
/// The samples whose indices are listed, in that order (indices must be < s.size()).
SampleSet subset(const SampleSet& s, const std::vector<std::size_t>& indices);

}  // namespace cog::pamet
