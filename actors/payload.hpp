#pragma once
// Payload: what a port carries. Within a node it is a shared pointer to an immutable
// Protobuf message (zero copy on fan-out); between nodes CAF serializes it as the
// message's full type name plus its Protobuf bytes (see payload_inspect.hpp).
// This header does not include CAF, so module bodies compile fast.
#include <google/protobuf/message.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace cog::actors {

struct Payload {
  std::shared_ptr<const google::protobuf::Message> msg;

  bool empty() const { return msg == nullptr; }
  /// Full Protobuf type name ("cog.msg.Vector"), or "" when empty.
  std::string type_name() const;
  /// The message as T, or nullptr when empty or of another type.
  template <class T>
  const T* as() const {
    return dynamic_cast<const T*>(msg.get());
  }
};

/// Wraps a message (moved in) as a payload.
template <class T>
Payload make_payload(T&& m) {
  using M = std::decay_t<T>;
  return Payload{std::make_shared<const M>(std::forward<T>(m))};
}

/// Same type and same bytes.
bool operator==(const Payload& a, const Payload& b);
inline bool operator!=(const Payload& a, const Payload& b) { return !(a == b); }

/// Serializes to (type name, bytes). Empty payloads give ("", "").
std::pair<std::string, std::string> payload_to_bytes(const Payload& p);
/// Rebuilds a payload from a type name and Protobuf bytes, looking the type up in the
/// generated descriptor pool. Throws cog::InputError for an unknown type or bytes that
/// do not parse.
Payload payload_from_bytes(const std::string& type_name, const std::string& bytes);

/// Numeric view of the vector-like payloads (Vector, VelocityDrive, Activation):
/// the timestamp and the values. Returns false for other types.
bool payload_values(const Payload& p, double& t, std::vector<double>& values);
/// Builds a payload of the given vector-like type from a timestamp and values.
Payload payload_with_values(const std::string& type_name, double t, const std::vector<double>& values);

/// The payload's timestamp field `t` (all cog payloads have one), or NaN.
double payload_time(const Payload& p);

/// One line of text for humans (Protobuf text format, compacted).
std::string payload_to_text(const Payload& p);

}  // namespace cog::actors
