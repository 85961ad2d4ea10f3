#pragma once
// Byte encodings of every learned model, for parameter memory and the model registry.
// Layout: "COGP", type tag (1 byte), version (1 byte), payload length (u32 LE), payload,
// FNV-1a-64 of all preceding bytes (u64 LE). Decoding checks all of it and the model's
// own invariants; bad bytes throw cog::InputError and produce nothing.
#include <string>
#include <string_view>

#include "pamet/action_model.hpp"
#include "pamet/actor.hpp"
#include "pamet/mover.hpp"
#include "pamet/mover_modeller.hpp"
#include "pamet/records.hpp"
#include "pamet/approximator.hpp"
#include "pamet/transform.hpp"
#include "pamet/transform_em.hpp"
#include "pamet/trigger_model.hpp"

namespace cog::pamet {

/// Type tags of the encodings.
enum class ModelTag : std::uint8_t {
  kMoverModel = 1,
  kActionModel = 2,
  kTriggerModel = 3,
  kLooseTransform = 4,
  // 5 (the memory transform before the k-d tree) is retired
  kActionModellerState = 6,
  kTriggerModellerState = 7,
  kMoverGroupState = 8,
  // 9 (the transform model before the transform EM) is retired
  kActorState = 10,
  kTriggerState = 11,
  kMoverModellerRecord = 12,
  kActorRecord = 13,
  kTriggerRecord = 14,
  kApproximator = 15,
  kTransformEmState = 16,
  kTransformModellerRecord = 17,
  kTransformerRecord = 18,
};

/// The tag of an encoding (validates header and checksum; throws InputError otherwise).
ModelTag peek_tag(std::string_view bytes);
/// Whether bytes begin as an encoding of `tag` does (header only, no checksum: cheap).
bool tagged(std::string_view bytes, ModelTag tag);

std::string to_bytes(const MoverModel& m);
std::string to_bytes(const ActionModel& m);
std::string to_bytes(const TriggerModel& m);
std::string to_bytes(const LooseTransform& t);
std::string to_bytes(const ActionModellerState& s);
std::string to_bytes(const TriggerModellerState& s);
std::string to_bytes(const MoverGroupState& s);
std::string to_bytes(const ActorState& s);
std::string to_bytes(const TriggerState& s);
std::string to_bytes(const MoverModellerRecord& r);
std::string to_bytes(const ActorRecord& r);
std::string to_bytes(const TriggerRecord& r);
/// Any approximator: its kind, params and what it learned (a memory approximator its samples).
std::string to_bytes(const Approximator& a);
/// A transform model with its approximator and where its EM stands.
std::string to_bytes(const TransformEmState& s);
std::string to_bytes(const TransformModellerRecord& r);
std::string to_bytes(const TransformerRecord& r);

MoverModel mover_model_from_bytes(std::string_view bytes);
ActionModel action_model_from_bytes(std::string_view bytes);
TriggerModel trigger_model_from_bytes(std::string_view bytes);
LooseTransform loose_transform_from_bytes(std::string_view bytes);
ActionModellerState action_modeller_state_from_bytes(std::string_view bytes);
TriggerModellerState trigger_modeller_state_from_bytes(std::string_view bytes);
MoverGroupState mover_group_state_from_bytes(std::string_view bytes);
ActorState actor_state_from_bytes(std::string_view bytes);
TriggerState trigger_state_from_bytes(std::string_view bytes);
MoverModellerRecord mover_modeller_record_from_bytes(std::string_view bytes);
ActorRecord actor_record_from_bytes(std::string_view bytes);
TriggerRecord trigger_record_from_bytes(std::string_view bytes);

/// Hex encoding of model bytes for ModuleSpec parameters (proto3 strings must be UTF-8).
std::string to_hex(const std::string& bytes);
/// Inverse of to_hex; throws cog::InputError on odd length or a non-hex digit.
std::string from_hex(const std::string& hex);
Approximator approximator_from_bytes(std::string_view bytes);
TransformEmState transform_em_state_from_bytes(std::string_view bytes);
TransformModellerRecord transform_modeller_record_from_bytes(std::string_view bytes);
TransformerRecord transformer_record_from_bytes(std::string_view bytes);

/// Decodes bytes into `out` only if they are valid; on error `out` is untouched.
template <typename T, typename Decode>
void load_into(T& out, std::string_view bytes, Decode decode) {
  T tmp = decode(bytes);
  out = std::move(tmp);
}

}  // namespace cog::pamet
