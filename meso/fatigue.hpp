#pragma once
// Virtual muscle fatigue (thesis §3.5.2): a short-term store S_S used without
// penalty, then a long-term store S_L whose depletion lowers the efficiency
// φ = (S_L/S_L0)^½ (F_out = φF) and raises the discomfort 1 − S_L/S_L0.
// Energy is in joules of "virtual metabolism" (J), power in watts (W).

namespace cog::meso {

/// Constants of the fatigue model, shared by all of Cog's muscles in the thesis.
/// Tuned (see fatigue.cpp) so that one muscle holding the forearm at 90° exhausts in
/// about two robot-minutes and recovers fully in about fifteen.
struct FatigueParams {
  double alpha = 1.0;     // W per W of mechanical power |F·v| (F in N·m-units, v in units/s)
  double beta = 1.0;      // W per N·m-unit of static force |F|
  double gamma = 0.2;     // W per N·m-unit/unit of stiffness K
  double p_avail = 0.72;  // W, influx from extramuscular metabolism
  double s_s0 = 6.4;      // J, capacity of the short-term store
  double s_l0 = 640.0;    // J, capacity of the long-term store (thesis: 100·S_S0)
};

/// The two energy stores of one muscle (J); both start full.
struct FatigueState {
  double s_s = 6.4;
  double s_l = 640.0;
};

/// What one fatigue step reports for a muscle.
struct FatigueOutput {
  double power = 0;       // W, required power P
  double efficiency = 1;  // φ = (S_L/S_L0)^½, in [0, 1]
  double discomfort = 0;  // 1 − S_L/S_L0, in [0, 1]
};

/// Params with S_L0 = 100·S_S0 as in the thesis (other fields default).
FatigueParams thesis_fatigue_params();

/// A full state for the given params.
FatigueState fatigue_full(const FatigueParams& p);

/// Throws cog::InputError if a field is negative, non-finite or S_S0/S_L0 is not > 0.
void validate(const FatigueParams& p);

/// Required power P = α|F·v| + β|F| + γK (W) for force F (N·m-units), muscle
/// velocity v (units/s) and stiffness K (N·m-units per unit).
double fatigue_power(const FatigueParams& p, double force, double velocity, double stiffness);

/// One step of length dt (s): draws P·dt from the influx, then S_S, then S_L; leftover
/// influx refills S_S first, then S_L (the thesis' algorithm). Throws cog::InputError
/// on non-finite input or dt ≤ 0 and then leaves the state unchanged.
FatigueOutput fatigue_step(const FatigueParams& p, FatigueState& s, double force, double velocity,
                           double stiffness, double dt);

/// Efficiency φ = (S_L/S_L0)^½ of a state.
double fatigue_efficiency(const FatigueParams& p, const FatigueState& s);
/// Discomfort 1 − S_L/S_L0 of a state.
double fatigue_discomfort(const FatigueParams& p, const FatigueState& s);

}  // namespace cog::meso
