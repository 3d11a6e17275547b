// Experiment-file errors: each gives one line naming the file, the place and
// the cause.
#include <gtest/gtest.h>

#include <string>

#include "texplore/core/config.hpp"
#include "texplore/core/ros_interface.hpp"
#include "texplore/sdk/error.hpp"

using texplore::parse_config;

namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_config(yaml, "exp.yaml");
  } catch (const tx::Error& e) {
    return e.what();
  }
  return "";
}

const char* kValid =
    "env: two_rooms\n"
    "agent:\n"
    "  model: tabular_model\n"
    "  planner: value_iteration\n";

// The ros: block holds the parameters of the ros_env `texplore ros-agent`
// runs the agent on (docs/ros.md); other commands leave it alone.
TEST(Config, RosBlockBecomesTheParametersOfRosEnvForRosAgent) {
  const auto c = parse_config(std::string(kValid) + "ros: {timeout: 2, namespace: car1}\n", "exp.yaml");
  ASSERT_TRUE(c.ros);
  EXPECT_EQ(c.env.name, "two_rooms");
  const auto agent = texplore::ros_agent_config(c);
  EXPECT_EQ(agent.env.name, "ros_env");
  ASSERT_TRUE(agent.env.params);
  ASSERT_NE(agent.env.params->get("namespace"), nullptr);
  EXPECT_EQ(agent.env.params->get("namespace")->scalar, "car1");
  EXPECT_EQ(agent.env.location, "exp.yaml:5:6");
  EXPECT_EQ(agent.model.name, "tabular_model");
  // Without the block, ros_env's defaults.
  const auto plain = texplore::ros_agent_config(parse_config(kValid, "exp.yaml"));
  EXPECT_EQ(plain.env.name, "ros_env");
  ASSERT_TRUE(plain.env.params);
  EXPECT_EQ(plain.env.params->type, TX_NODE_MAP);
}

TEST(Config, RosBlockMustBeAMapAndNotDoubleAnRosEnv) {
  const std::string e = error_of(std::string(kValid) + "ros: 5\n");
  EXPECT_NE(e.find("exp.yaml:5:6: ros: expected a map of ros_env parameters"), std::string::npos) << e;
  const auto both = parse_config(
      "env: {name: ros_env, params: {timeout: 1}}\nagent: {model: tabular_model, planner: value_iteration}\n"
      "ros: {timeout: 2}\n",
      "exp.yaml");
  try {
    texplore::ros_agent_config(both);
    ADD_FAILURE() << "a file with ros_env and a ros: block was accepted";
  } catch (const tx::Error& err) {
    EXPECT_NE(std::string(err.what()).find("exp.yaml:3:6: ros: the env is ros_env already"), std::string::npos)
        << err.what();
  }
}

TEST(Config, ValidMinimalFileGetsDefaults) {
  const auto c = parse_config(kValid, "dir/exp.yaml");
  EXPECT_EQ(c.env.name, "two_rooms");
  EXPECT_EQ(c.model.name, "tabular_model");
  EXPECT_EQ(c.explorer.name, "greedy");
  EXPECT_EQ(c.name, "exp");
  EXPECT_EQ(c.experiment.output, "results/exp");
  EXPECT_EQ(c.architecture.type, texplore::ArchitectureType::sequential);
  EXPECT_TRUE(c.architecture.deterministic);
}

TEST(Config, MapFormOfPluginChoiceKeepsParams) {
  const auto c = parse_config(
      "env: {name: two_rooms, params: {stochastic: false}}\n"
      "agent: {history: 2, model: tabular_model, planner: {name: value_iteration, params: {epsilon: 0.5}}}\n",
      "exp.yaml");
  ASSERT_TRUE(c.env.params);
  ASSERT_NE(c.env.params->get("stochastic"), nullptr);
  EXPECT_EQ(c.env.params->get("stochastic")->scalar, "false");
  EXPECT_EQ(c.history, 2u);
  EXPECT_EQ(c.planner.params->get("epsilon")->location, "exp.yaml:2:94");
}

TEST(Config, MalformedYamlNamesLineAndColumn) {
  const std::string e = error_of("env: two_rooms\nagent: {model: [unclosed\n");
  EXPECT_NE(e.find("exp.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

TEST(Config, UnknownTopLevelKey) {
  const std::string e = error_of(std::string(kValid) + "experimnet: {trials: 2}\n");
  EXPECT_NE(e.find("exp.yaml:5:1"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'experimnet'"), std::string::npos) << e;
}

TEST(Config, UnknownNestedKey) {
  const std::string e = error_of(std::string(kValid) + "experiment: {trials: 2, episdoes: 3}\n");
  EXPECT_NE(e.find("exp.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("experiment.episdoes"), std::string::npos) << e;
}

TEST(Config, WrongType) {
  const std::string e = error_of(std::string(kValid) + "experiment:\n  trials: many\n");
  EXPECT_NE(e.find("exp.yaml:6:11: experiment.trials: expected an integer, got 'many'"), std::string::npos) << e;
}

TEST(Config, OutOfRangeValue) {
  const std::string e = error_of(std::string(kValid) + "experiment: {trials: 0}\n");
  EXPECT_NE(e.find("experiment.trials"), std::string::npos) << e;
  EXPECT_NE(e.find("outside"), std::string::npos) << e;
}

TEST(Config, MissingRequiredKey) {
  const std::string e = error_of("env: two_rooms\nagent:\n  model: tabular_model\n");
  EXPECT_NE(e.find("exp.yaml:3:3: agent.planner: missing required key 'planner'"), std::string::npos) << e;
}

TEST(Config, MissingEnv) {
  const std::string e = error_of("agent: {model: a, planner: b}\n");
  EXPECT_NE(e.find("env: missing required key 'env'"), std::string::npos) << e;
}

TEST(Config, WrongArchitectureType) {
  const std::string e = error_of(std::string(kValid) + "architecture: {type: parallel}\n");
  EXPECT_NE(e.find("architecture.type: expected sequential or rtmba, got 'parallel'"), std::string::npos) << e;
}

TEST(Config, MoreCpusThanTheProcessMayUse) {
  const std::string e = error_of(std::string(kValid) + "architecture: {type: rtmba, cpus: 1024}\n");
  EXPECT_NE(e.find("architecture.cpus: 1024 CPUs asked for, but this process may use"), std::string::npos) << e;
  EXPECT_EQ(error_of(std::string(kValid) + "architecture: {type: rtmba, cpus: 1}\n"), "");
}

TEST(Config, DuplicateKey) {
  const std::string e = error_of(std::string(kValid) + "env: mountain_car\n");
  EXPECT_NE(e.find("duplicate key"), std::string::npos) << e;
}

TEST(Config, EmptyOrMissingFile) {
  try {
    texplore::load_config("/nonexistent/exp.yaml");
    FAIL();
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/exp.yaml: cannot open"), std::string::npos);
  }
}

TEST(Config, PluginPathsResolveRelativeToTheFile) {
  const auto c = parse_config(std::string(kValid) + "plugins: {paths: [plug]}\n", "/a/b/exp.yaml");
  ASSERT_EQ(c.plugin_paths.size(), 1u);
  EXPECT_EQ(c.plugin_paths[0], "/a/b/plug");
}

}  // namespace

// A fuzz finding: a string with a control character (here a '\r' the file
// had before a flow map's '}') must survive the resolved configuration,
// which texplore run writes and --resume reads back; yaml-cpp left it plain.
TEST(Config, ControlCharactersSurviveTheResolvedConfiguration) {
  const std::string text =
      "env: two_rooms\n"
      "agent: {model: tabular_model, planner: value_iteration}\n"
      "experiment: {output: results/tab\r, seed: 3}\n"
      "plot: {title: \"a\\tb\\u0001c\"}\n";
  const texplore::Config cfg = parse_config(text, "exp.yaml");
  ASSERT_EQ(cfg.experiment.output, "results/tab\r");
  const std::string resolved = texplore::resolved_config_yaml(cfg, nullptr);
  const texplore::Config back = parse_config(resolved, "config.resolved.yaml");
  EXPECT_EQ(back.experiment.output, cfg.experiment.output);
  EXPECT_EQ(back.plot.title, "a\tb\x01" "c");
  EXPECT_EQ(texplore::resolved_config_yaml(back, nullptr), resolved);
}
