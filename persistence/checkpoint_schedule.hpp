#pragma once
// When to take the next periodic checkpoint: every N robot-minutes, measured from the
// last checkpoint taken. Pure: the caller passes robot time in and records what it did.
namespace cog::persistence {

/// Constant once built.
struct CheckpointScheduleParams {
  double period_robot_min = 10.0;  // robot minutes between checkpoints, finite, > 0
};

/// What the schedule remembers.
struct CheckpointScheduleState {
  double last_robot_time_s = 0.0;  // robot time (s) of the last checkpoint, or of the start
};

/// Refuses (cog::InputError) a non-finite or non-positive period.
void validate(const CheckpointScheduleParams& params);

/// True when at robot time now_s (s) at least one period has passed since the last
/// checkpoint. Refuses a non-finite now_s or one earlier than the last checkpoint.
bool checkpoint_due(const CheckpointScheduleParams& params, const CheckpointScheduleState& state, double now_s);

/// Records that a checkpoint was taken at robot time now_s (s); refuses going backwards.
void note_checkpoint(CheckpointScheduleState& state, double now_s);

/// Robot seconds from now_s until the next checkpoint is due (0 when already due).
double seconds_until_due(const CheckpointScheduleParams& params, const CheckpointScheduleState& state, double now_s);

}  // namespace cog::persistence
