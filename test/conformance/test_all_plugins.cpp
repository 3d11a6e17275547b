// Every built-in plugin (every library in the built-in plugin folder) passes
// its kind's conformance suite with its default parameters, run through the
// GoogleTest-free checks (texplore/conformance/checks.hpp) as `texplore
// conform` runs them: one test per plugin, one failure per broken check.
// The suites run with their full workload: the whole program takes about a
// second (texplore_model most of it), far from the two minutes CI allows it.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "texplore/conformance/checks.hpp"

namespace fs = std::filesystem;
namespace tc = texplore::conformance;

namespace {

// Plugins that cannot be created with {}; each entry says why.
const std::map<std::string, std::string>& required_params() {
  static const std::map<std::string, std::string> table{
      // A wrapper: `env` (the wrapped environment) has no default.
      {"discretized_env", "{env: mountain_car, nbins: [20]}"},
      {"delayed_env", "{env: mountain_car, action_delay: 2}"},
      // MBS simulates `delay` pending actions from the agent's history, which
      // the suite's planner has none of (delay 1 is refused there).
      {"mbs", "{delay: 0}"},
      // V_min, the threshold of Alg. 6.1, depends on the task.
      {"texplore_ee", "{v_min: -10}"},
      // The suite asks about its 60 training inputs over 3 inputs, which the
      // default (strict) KWIK thresholds still answer "unknown" for.
      {"kwik_lr", "{accuracy: 1, coverage: 1}"},
  };
  return table;
}

// Plugins whose objects stand for something outside the process, which the
// suites (copies, seeded determinism) cannot apply to; each says why.
const std::map<std::string, std::string>& remote_plugins() {
  static const std::map<std::string, std::string> table{
      // Built with TEXPLORE_WITH_ROS: needs a ROS master and an environment
      // node, cannot be copied and starts where the remote side says;
      // test/ros runs it against `texplore ros-serve`.
      {"ros_env", "a remote environment over ROS"},
      // The model of model-free agents predicts nothing by design, which the
      // model suite's SensiblePredictions refuses; ModelFree.* (test/core)
      // run it with q_learning.
      {"null_model", "a model that predicts nothing, for model-free agents"},
  };
  return table;
}

bool in_builtin_folder(const texplore::PluginInfo& p) {
  std::error_code ec;
  const fs::path dir = fs::weakly_canonical(texplore::Runtime::builtin_plugin_dir(), ec);
  return fs::path(p.file).parent_path() == dir;
}

std::vector<texplore::PluginInfo> builtin_plugins() {
  std::vector<texplore::PluginInfo> out;
  for (const auto& p : tc::runtime().plugins())
    if (in_builtin_folder(p) && !remote_plugins().count(p.name)) out.push_back(p);
  return out;
}

class BuiltInPlugin : public ::testing::TestWithParam<texplore::PluginInfo> {};

TEST_P(BuiltInPlugin, PassesItsKindsSuite) {
  const texplore::PluginInfo& p = GetParam();
  tc::Subject s;
  s.name = p.name;
  const auto it = required_params().find(p.name);
  if (it != required_params().end()) s.params = it->second;
  const std::vector<tc::CheckResult> results = tc::run_suite(p.kind, s);
  EXPECT_GE(results.size(), 10u) << "the " << texplore::kind_name(p.kind) << " suite is missing checks";
  for (const auto& r : results) {
    for (const auto& f : r.failures) {
      if (f.file.empty()) ADD_FAILURE() << r.name << ": " << f.message;
      else ADD_FAILURE_AT(f.file.c_str(), f.line) << r.name << ": " << f.message;
    }
    if (r.failure_count > r.failures.size())
      ADD_FAILURE() << r.name << ": and " << r.failure_count - r.failures.size() << " more failures";
    if (r.skipped()) std::cout << "[   SKIP   ] " << r.name << ": " << r.skip_reason << "\n";
  }
}

// The YAML map of `given` (a "{k: v, ...}" of required_params(), or "")
// plus every other parameter written out with its default, as
// config.resolved.yaml writes a run's parameters: a plugin must not read a
// default written out as a different request (docs/plugin-guide.md,
// "Parameters"; e.g. the continuing Light World refused its own max_steps).
std::string with_every_default(const texplore::PluginInfo& p, const std::string& given) {
  std::string body = given.empty() ? "" : given.substr(1, given.size() - 2);
  for (const tx::ParamDef& d : p.params) {
    if (d.required || given.find(d.name + ":") != std::string::npos) continue;
    body += (body.empty() ? "" : ", ") + d.name + ": " + (d.default_value.empty() ? "\"\"" : d.default_value);
  }
  return "{" + body + "}";
}

TEST_P(BuiltInPlugin, PassesItsKindsSuiteWithEveryDefaultWrittenOut) {
  const texplore::PluginInfo& p = GetParam();
  tc::Subject s;
  s.name = p.name;
  const auto it = required_params().find(p.name);
  s.params = with_every_default(p, it == required_params().end() ? "" : it->second);
  const std::vector<tc::CheckResult> results = tc::run_suite(p.kind, s);
  for (const auto& r : results)
    for (const auto& f : r.failures) ADD_FAILURE() << r.name << " with " << s.params.yaml << ": " << f.message;
}

// Guards against an empty enumeration passing vacuously.
TEST(BuiltInPlugins, EveryKindIsPresent) {
  std::map<tx_kind, int> kinds;
  for (const auto& p : builtin_plugins()) ++kinds[p.kind];
  for (tx_kind k : {TX_KIND_ENV, TX_KIND_LEARNER, TX_KIND_MODEL, TX_KIND_PLANNER, TX_KIND_EXPLORER})
    EXPECT_GT(kinds[k], 0) << "no built-in " << texplore::kind_name(k) << " in " << texplore::Runtime::builtin_plugin_dir();
}

INSTANTIATE_TEST_SUITE_P(All, BuiltInPlugin, ::testing::ValuesIn(builtin_plugins()),
                         [](const ::testing::TestParamInfo<texplore::PluginInfo>& info) { return info.param.name; });

}  // namespace
