// pamet/proto-controller and pamet/controller (thesis §5.3.2).
#include <algorithm>
#include <cmath>

#include "common/hash.hpp"
#include "pamet/controller.hpp"
#include "pamet/modules/kinds_util.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

using namespace kinds_detail;

// --------------------------------------------------------- proto-controller
class ProtoControllerBody : public ProtoBody {
 public:
  explicit ProtoControllerBody(const msg::ModuleSpec& s)
      : ProtoBody(s, "proto-controller"), spec_(s), settle_s_(param_double(s, "settle_s", 300.0)) {}
  void work(BodyContext& ctx, ModelRegistry& reg) override {
    double last_model_t = -1e300;
    for (const auto& [n, d] : reg.mover_diag)
      if (d.found) last_model_t = std::max(last_model_t, d.found_t);
    // Wait until every mover modeller has finished (a model or gave up), or settle_s
    // has passed since the last model, so a controller covers a whole group at once.
    bool all_done = !reg.mover_diag.empty();
    for (const auto& [n, d] : reg.mover_diag) all_done = all_done && (d.found || d.gave_up);
    if (reg.movers.empty() || (!all_done && ctx.now() - last_model_t < settle_s_)) {
      ctx.set_status(std::to_string(reg.controllers.size()) + " controllers" + requests().summary());
      return;
    }
    std::vector<const RegisteredMover*> rm;
    std::vector<MoverModel> models;
    for (const auto& [n, m] : reg.movers) {
      rm.push_back(&m);
      models.push_back(m.model);
    }
    for (const auto& g : group_mover_models(models)) {
      std::vector<std::string> ids;
      for (auto i : g) ids.push_back(rm[i]->mover_module + "/" + rm[i]->model.mover);
      std::sort(ids.begin(), ids.end());
      // A controller over exactly this group exists: nothing to do. Controllers over part
      // of it (made before the rest of its models arrived) are replaced by one over all.
      bool exact = false;
      std::vector<std::string> retire;
      for (const auto& [cn, c] : reg.controllers) {
        auto cm = c.movers;
        std::sort(cm.begin(), cm.end());
        if (cm == ids) exact = true;
        else if (std::includes(ids.begin(), ids.end(), cm.begin(), cm.end())) retire.push_back(cn);
      }
      if (exact) continue;
      std::string csv;
      for (const auto& id : ids) csv += (csv.empty() ? "" : ",") + id;
      const auto& state = rm[g[0]]->state_ref;
      const auto name = hashed_name(prefix::kController, controller_description(state, csv));
      auto params = child_params(spec_);
      std::string hex, movers_csv;
      std::vector<std::string> movers;
      for (auto i : g) {
        hex += (hex.empty() ? "" : ",") + to_hex(to_bytes(rm[i]->model));
        movers.push_back(rm[i]->mover_module + "/" + rm[i]->model.mover);
        movers_csv += (movers_csv.empty() ? "" : ",") + movers.back();
      }
      params["models"] = hex;
      params["state"] = state;
      params["movers"] = movers_csv;  // what the registry reads of it (ids in its ACT.k order)
      for (const auto& old : retire) {
        requests().exit(ctx, old);
        reg.controllers.erase(old);
      }
      requests().spawn(ctx, "pamet/controller", name, params);
      std::vector<bool> axes(models[g[0]].axes.size(), false);
      for (std::size_t k = 0; k < g.size(); ++k) {
        const auto* r = rm[g[k]];
        requests().connect(ctx, name + ":ACT." + std::to_string(k), r->mover_module + ":ACT." + r->model.mover);
        for (std::size_t a = 0; a < axes.size(); ++a) axes[a] = axes[a] || r->model.axes[a];
      }
      for (auto& [an, a] : reg.actors)  // actors of a retired controller drive the new one
        if (std::find(retire.begin(), retire.end(), a.controller) != retire.end() && !a.expired) {
          requests().connect(ctx, an + ":VEL.out", name + ":VEL.in");
          a.controller = name;
        }
      reg.controllers[name] = ModelRegistry::Controller{state, movers, axes};
    }
    ctx.set_status(std::to_string(reg.controllers.size()) + " controllers" + requests().summary());
  }

 private:
  msg::ModuleSpec spec_;
  double settle_s_;
};

// --------------------------------------------------------------- controller
std::vector<MoverModel> decode_models(const msg::ModuleSpec& s) {
  std::vector<MoverModel> out;
  for (const auto& h : param_list(s, "models", "")) out.push_back(mover_model_from_bytes(from_hex(h)));
  COG_REQUIRE(!out.empty(), s.name() << ": a controller needs models=HEX,...");
  return out;
}

class ControllerBody : public Body {
 public:
  explicit ControllerBody(const msg::ModuleSpec& s)
      : p_(make_controller(decode_models(s))), timeout_(param_double(s, "silence_s", 0.06)) {}
  void start(BodyContext& ctx) override {
    vel_ = ctx.port("VEL.in");
    for (std::size_t i = 0; i < p_.models.size(); ++i) out_.push_back(ctx.port("ACT." + std::to_string(i)));
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    if (port != vel_ || !actors::payload_values(ctx.take(port), t, v) || v.size() != p_.axes.size()) return;
    const auto c = control(p_, v);
    if (last_ >= 0 && last_ != c.mover) ctx.emit(out_[static_cast<std::size_t>(last_)], activation(ctx.now(), 0.0));
    last_ = c.mover;
    last_t_ = ctx.now();
    if (c.mover >= 0) ctx.emit(out_[static_cast<std::size_t>(c.mover)], activation(ctx.now(), c.activation));
  }
  void on_tick(BodyContext& ctx) override {
    // §5.3.2: an outport that goes silent sends 0.0 as its last value.
    if (last_ >= 0 && ctx.now() - last_t_ > timeout_) {
      ctx.emit(out_[static_cast<std::size_t>(last_)], activation(ctx.now(), 0.0));
      last_ = -1;
    }
  }

 private:
  ControllerParams p_;
  double timeout_;
  std::size_t vel_ = 0;
  std::vector<std::size_t> out_;
  int last_ = -1;
  double last_t_ = 0;
};

ModuleDecl declare_controller(const msg::ModuleSpec& s) {
  const auto p = make_controller(decode_models(s));
  ModuleDecl d;
  d.ports.push_back(inport("VEL.in", type_of("cog.msg.VelocityDrive", static_cast<std::uint32_t>(p.axes.size())),
                           "grab", {{"timeout", std::to_string(param_double(s, "grab_s", 0.06))}}));
  for (std::size_t i = 0; i < p.models.size(); ++i)
    d.ports.push_back(outport("ACT." + std::to_string(i), type_of("cog.msg.Activation")));
  d.rate_hz = 50;
  return d;
}

}  // namespace

void register_controller_kinds(actors::KindRegistry& reg) {
  reg.add(kind<ProtoControllerBody>("pamet/proto-controller", "groups mover models into controllers",
                                    [](const msg::ModuleSpec& s) { return declare_proto(s, "proto-controller"); }));
  reg.add(kind<ControllerBody>("pamet/controller", "velocity command -> one mover's activation (§5.3.2)",
                               declare_controller));
}

}  // namespace cog::pamet
