#pragma once
// Experiments: reproductions of the thesis' figures, run by `cog experiment NAME`.
// Each subsystem registers its own with a register_<subsystem>_experiments(registry)
// function; an experiment returns its metrics as JSON (the keys the checks
// read) and writes its figures under ctx.out_dir.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cog {

struct ExperimentContext {
  std::uint64_t seed = 1;
  std::string out_dir = "build/experiments";  // figures go to out_dir/<name>/...
  bool fast = false;                         // the short variant used by the test suite
  std::string body;                          // pamet's experiments: "cog" | "kinematic" (empty: the file's)
  std::string db;                            // pamet's experiments: checkpoint sok space into db/<name> (empty: none)
  std::ostream* progress = nullptr;          // pamet's experiments: progress lines as robot time passes (null: none)
};

struct Experiment {
  std::string name;
  std::string description;
  std::function<nlohmann::json(const ExperimentContext&)> run;
};

class ExperimentRegistry {
 public:
  /// Adds an experiment; a second of the same name is an invariant error.
  void add(Experiment e);
  /// The experiment; throws cog::InputError listing the known ones when absent.
  const Experiment& get(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, Experiment> items_;
};

}  // namespace cog
