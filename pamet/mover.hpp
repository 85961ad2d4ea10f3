#pragma once
// meso movers (thesis §5.3.1, Table 7.1): hard-coded muscle-velocity vectors scaled by
// an activation, spontaneous Poisson activation whose rate falls as external activation
// arrives, and mutual inhibition within a group (at most one mover active at a time).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/rng.hpp"

namespace cog::pamet {

/// One mover: its name and the muscle velocity per unit activation (rad/s of muscle
/// set-point change per unit A), one entry per muscle of its group.
struct MoverSpec {
  std::string name;
  std::vector<double> velocity;
};

/// The right-arm muscle names (Table 7.1 columns): ShA, ShB, ShC, El, WrA, WrB.
const std::vector<std::string>& right_arm_muscles();
/// The hand muscle names (Table 7.1): Paddle, Thumb.
const std::vector<std::string>& hand_muscles();
/// Table 7.1's thirteen right-arm movers, in the thesis' row order.
const std::vector<MoverSpec>& right_arm_movers();
/// Table 7.1's two hand movers: pinch (−1, 1), point (−1, −1) over (Paddle, Thumb).
const std::vector<MoverSpec>& hand_movers();

/// Constants of one mutually-inhibiting group of movers.
struct MoverGroupParams {
  std::string group;                       // e.g. "right_arm", "hand"
  std::vector<std::string> muscles;        // muscle names, the columns of every velocity
  std::vector<MoverSpec> movers;           // the group's movers
  double stiffness = 10.0;                 // fixed stiffness sent with every command (N·m/rad)
  double velocity_scale = 1.0;             // the body's unit: commanded = Table 7.1 velocity × A × this
  double base_rate = 0.2;                  // initial spontaneous activation rate per mover (1/s)
  double rate_halving_s = 60.0;            // external activation time (s) that halves the rate
  double min_duration_s = 0.5;             // spontaneous episode length, uniform in [min, max] (s)
  double max_duration_s = 3.0;
  double max_level = 1.0;                  // spontaneous level uniform in ±[min_level, max_level]
  double min_level = 0.2;
};

/// The right-arm group of Table 7.1 (six muscles, thirteen movers), stiffness 6 N·m/rad.
MoverGroupParams right_arm_group();
/// The hand group of Table 7.1 (Paddle, Thumb; pinch and point), stiffness 2 N·m/rad.
MoverGroupParams hand_group();

/// Builds and validates the params of a group (throws cog::InputError on a malformed
/// table: empty, ragged, non-finite, or more than 64 muscles).
MoverGroupParams make_mover_group(std::string group, std::vector<std::string> muscles,
                                  std::vector<MoverSpec> movers);
/// Throws cog::InputError unless p is consistent (see make_mover_group, rates > 0 etc.).
void validate(const MoverGroupParams& p);

/// Changing state of a group.
struct MoverGroupState {
  std::vector<double> external_s;  // per mover: accumulated external activation time (s)
  int active = -1;                 // index of the active mover, −1 when none
  bool spontaneous = false;        // whether the active episode is spontaneous
  double level = 0.0;              // activation level of a spontaneous episode
  double remaining_s = 0.0;        // time left in a spontaneous episode (s)
  double rate_scale = 1.0;         // extra factor on spontaneous rates, in [0, 1]
};
/// A fresh state for p (nobody active, no external history).
MoverGroupState init_mover_group(const MoverGroupParams& p);

/// Spontaneous activation rate of mover i now (1/s): base_rate·rate_scale/(1 + E_i/halving).
double spontaneous_rate(const MoverGroupParams& p, const MoverGroupState& s, std::size_t i);

/// A masked muscle command for meso, over the group's muscles: bit j of mask set means
/// muscle j is commanded with velocity[j] (rad/s) and stiffness[j] (N·m/rad).
struct MaskedMuscleCommand {
  std::uint64_t mask = 0;
  std::vector<double> velocity;
  std::vector<double> stiffness;
};

/// What a group emits in one step. When nobody is active, mask is 0 (silence).
struct MoverGroupOutput {
  int active = -1;            // active mover index, −1 none
  double activation = 0.0;    // its activation (dimensionless)
  bool spontaneous = false;   // true when self-activated
  MaskedMuscleCommand command;
};

/// Advances the group by dt seconds. external[i] is mover i's external activation this
/// step (nullopt: silent). An externally driven mover holds the group (mutual inhibition);
/// among several, the one already active keeps it, else the lowest index wins; external
/// activation pre-empts a spontaneous episode. With nobody active, each mover may fire
/// spontaneously with probability rate·dt. Throws InputError on bad dt/size/NaN (state
/// unchanged).
MoverGroupOutput step_mover_group(const MoverGroupParams& p, MoverGroupState& s,
                                  const std::vector<std::optional<double>>& external, double dt,
                                  Rng& rng);

/// The command mover i sends at activation a (mask of its non-zero muscles).
MaskedMuscleCommand mover_command(const MoverGroupParams& p, std::size_t i, double a);

}  // namespace cog::pamet
