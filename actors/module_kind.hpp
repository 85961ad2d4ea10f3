#pragma once
// Module kinds, registered by name in one registry so the command line, checkpoint
// restore and remote nodes all spawn modules the same way.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "actors/body.hpp"

namespace cog::actors {

struct ModuleKind {
  std::string name;         // "lowpass", "motor/msprings", ...
  std::string description;  // one line for `cog kinds`
  /// Declares the ports for a spec; throws cog::InputError for bad parameters.
  std::function<ModuleDecl(const msg::ModuleSpec&)> declare;
  /// Makes a fresh body for a spec (called at every (re)spawn).
  std::function<std::unique_ptr<Body>(const msg::ModuleSpec&)> make_body;
  /// A node service this kind's bodies use (e.g. "cog.sim", the MuJoCo instance the
  /// body's glue shares): the node refuses to spawn such a module unless the service is
  /// there or a module of a kind that `provides` it runs on the node (a placement rule).
  /// `needs` may depend on the spec (a trainer needs the sim only on the Cog body).
  std::function<std::string(const msg::ModuleSpec&)> needs;
  /// The node service this kind's bodies create (sim/world makes "cog.sim"); "" for none.
  std::string provides;
};

class KindRegistry {
 public:
  /// Adds a kind; a second kind of the same name is an invariant error.
  void add(ModuleKind kind);
  /// The kind, or throws cog::InputError "unknown module kind 'X'".
  const ModuleKind& get(const std::string& name) const;
  bool has(const std::string& name) const { return kinds_.count(name) != 0; }
  std::vector<std::string> names() const;

 private:
  std::map<std::string, ModuleKind> kinds_;
};

/// Parameter access for kinds' declare/make_body: typed, validated, with defaults.
double param_double(const msg::ModuleSpec& spec, const std::string& key, double dflt);
long param_int(const msg::ModuleSpec& spec, const std::string& key, long dflt);
std::string param_string(const msg::ModuleSpec& spec, const std::string& key, const std::string& dflt);
/// A comma-separated parameter as its items (empty items dropped); `dflt` when absent.
std::vector<std::string> param_list(const msg::ModuleSpec& spec, const std::string& key, const std::string& dflt);

}  // namespace cog::actors
