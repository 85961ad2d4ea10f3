#include "actors/payload.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/text_format.h>

#include <cmath>

#include "common/check.hpp"
#include "messages/payloads.pb.h"

namespace cog::actors {
namespace pb = google::protobuf;

std::string Payload::type_name() const { return msg ? msg->GetDescriptor()->full_name() : std::string(); }

bool operator==(const Payload& a, const Payload& b) {
  if (a.msg == b.msg) return true;
  if (!a.msg || !b.msg) return false;
  return a.type_name() == b.type_name() && a.msg->SerializeAsString() == b.msg->SerializeAsString();
}

std::pair<std::string, std::string> payload_to_bytes(const Payload& p) {
  if (!p.msg) return {};
  return {p.type_name(), p.msg->SerializeAsString()};
}

Payload payload_from_bytes(const std::string& type_name, const std::string& bytes) {
  if (type_name.empty()) {
    COG_REQUIRE(bytes.empty(), "payload without a type name carries " << bytes.size() << " bytes");
    return {};
  }
  const pb::Descriptor* d = pb::DescriptorPool::generated_pool()->FindMessageTypeByName(type_name);
  COG_REQUIRE(d != nullptr, "unknown payload type '" << type_name << "'");
  const pb::Message* proto = pb::MessageFactory::generated_factory()->GetPrototype(d);
  COG_REQUIRE(proto != nullptr, "no factory for payload type '" << type_name << "'");
  std::shared_ptr<pb::Message> m(proto->New());
  COG_REQUIRE(m->ParseFromString(bytes), "payload bytes do not parse as " << type_name);
  return Payload{std::move(m)};
}

bool payload_values(const Payload& p, double& t, std::vector<double>& values) {
  if (auto v = p.as<msg::Vector>()) {
    t = v->t();
    values.assign(v->v().begin(), v->v().end());
    return true;
  }
  if (auto v = p.as<msg::VelocityDrive>()) {
    t = v->t();
    values.assign(v->v().begin(), v->v().end());
    return true;
  }
  if (auto a = p.as<msg::Activation>()) {
    t = a->t();
    values.assign(1, a->a());
    return true;
  }
  return false;
}

Payload payload_with_values(const std::string& type_name, double t, const std::vector<double>& values) {
  if (type_name == msg::Vector::descriptor()->full_name()) {
    msg::Vector v;
    v.set_t(t);
    v.mutable_v()->Add(values.begin(), values.end());
    return make_payload(std::move(v));
  }
  if (type_name == msg::VelocityDrive::descriptor()->full_name()) {
    msg::VelocityDrive v;
    v.set_t(t);
    v.mutable_v()->Add(values.begin(), values.end());
    return make_payload(std::move(v));
  }
  if (type_name == msg::Activation::descriptor()->full_name()) {
    COG_REQUIRE(values.size() == 1, "an activation has one value, not " << values.size());
    msg::Activation a;
    a.set_t(t);
    a.set_a(values[0]);
    return make_payload(std::move(a));
  }
  throw InputError("payload type '" + type_name + "' is not vector-like");
}

double payload_time(const Payload& p) {
  if (!p.msg) return NAN;
  const pb::Descriptor* d = p.msg->GetDescriptor();
  const pb::FieldDescriptor* f = d->FindFieldByName("t");
  if (!f || f->cpp_type() != pb::FieldDescriptor::CPPTYPE_DOUBLE || f->is_repeated()) return NAN;
  return p.msg->GetReflection()->GetDouble(*p.msg, f);
}

std::string payload_to_text(const Payload& p) {
  if (!p.msg) return "(empty)";
  pb::TextFormat::Printer printer;
  printer.SetSingleLineMode(true);
  std::string out;
  printer.PrintToString(*p.msg, &out);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return p.msg->GetDescriptor()->name() + " { " + out + " }";
}

}  // namespace cog::actors
