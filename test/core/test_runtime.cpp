// The loader, registry and host services, through real plugins.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "texplore/core/runtime.hpp"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/handles.hpp"

namespace {

using texplore::CreateRequest;
using texplore::Runtime;

std::string create_error(Runtime& rt, tx_kind kind, const std::string& name, const std::string& params,
                         const tx_env_spec* env = nullptr) {
  CreateRequest req;
  req.params_yaml = params;
  req.env = env;
  req.instance_name = "agent.part";
  try {
    rt.create(kind, name, req);
  } catch (const tx::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Runtime, FindsBuiltinPlugins) {
  Runtime rt;
  for (const char* name : {"two_rooms", "tabular_model", "value_iteration", "greedy", "epsilon_greedy"}) {
    const auto* p = rt.find(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_FALSE(p->version.empty());
    EXPECT_NE(p->file.find("tx_"), std::string::npos);
  }
  EXPECT_EQ(rt.find("greedy")->kind, TX_KIND_EXPLORER);
}

TEST(Runtime, UnknownPluginListsKnownOnesOfThatKind) {
  Runtime rt;
  const std::string e = create_error(rt, TX_KIND_EXPLORER, "gredy", "{}");
  EXPECT_NE(e.find("unknown explorer plugin 'gredy'"), std::string::npos) << e;
  EXPECT_NE(e.find("greedy"), std::string::npos) << e;
  EXPECT_EQ(e.find("two_rooms"), std::string::npos) << "envs are not explorers: " << e;
}

TEST(Runtime, WrongKindIsRefused) {
  Runtime rt;
  const std::string e = create_error(rt, TX_KIND_MODEL, "greedy", "{}");
  EXPECT_NE(e.find("is a explorer, not a model"), std::string::npos) << e;
}

TEST(Runtime, SchemaRefusesUnknownParameterNamingKeyAndPlace) {
  Runtime rt;
  const std::string e = create_error(rt, TX_KIND_EXPLORER, "epsilon_greedy", "{epsilom: 0.2}");
  EXPECT_NE(e.find("epsilom"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown parameter"), std::string::npos) << e;
  EXPECT_NE(e.find(":1:2"), std::string::npos) << "line:col of the key: " << e;
}

TEST(Runtime, SchemaRefusesWrongTypeAndRange) {
  Runtime rt;
  std::string e = create_error(rt, TX_KIND_EXPLORER, "epsilon_greedy", "{epsilon: lots}");
  EXPECT_NE(e.find("epsilon: expected a number, got 'lots'"), std::string::npos) << e;
  e = create_error(rt, TX_KIND_EXPLORER, "epsilon_greedy", "{epsilon: 1.5}");
  EXPECT_NE(e.find("above the maximum 1"), std::string::npos) << e;
}

TEST(Runtime, PluginRefusesSemanticErrorNamingKey) {
  Runtime rt;
  const std::string e = create_error(rt, TX_KIND_EXPLORER, "epsilon_greedy", "{epsilon: 0.1, min_epsilon: 0.5}");
  EXPECT_NE(e.find("min_epsilon"), std::string::npos) << e;
  EXPECT_NE(e.find("must not exceed epsilon"), std::string::npos) << e;
}

TEST(Runtime, ModelWithoutEnvSpecIsRefused) {
  Runtime rt;
  const std::string e = create_error(rt, TX_KIND_MODEL, "tabular_model", "{}");
  EXPECT_NE(e.find("without an environment spec"), std::string::npos) << e;
}

TEST(Runtime, ObjectsKeepTheirLibraryAfterTheRuntimeIsGone) {
  auto rt = std::make_unique<Runtime>();
  CreateRequest req;
  req.seed = 3;
  tx::Object env = rt->create(TX_KIND_ENV, "two_rooms", req);
  tx::Object copy = env;  // deep copy through the host
  rt.reset();
  tx::EnvRef e(copy);
  std::vector<double> obs(e.spec().num_features());
  e.reset(1, obs.data());
  EXPECT_NO_THROW(e.step(0, obs.data()));
}

TEST(Runtime, EnvRefusesOutOfRangeAction) {
  Runtime rt;
  tx::Object env = rt.create(TX_KIND_ENV, "two_rooms", {});
  tx::EnvRef e(env);
  std::vector<double> obs(e.spec().num_features());
  e.reset(1, obs.data());
  try {
    e.step(4, obs.data());
    FAIL() << "action 4 accepted";
  } catch (const tx::Error& err) {
    EXPECT_EQ(err.status(), TX_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(err.what()).find("action 4 is out of range"), std::string::npos) << err.what();
  }
}

TEST(Runtime, MissingPluginFileIsAnError) {
  Runtime rt;
  try {
    rt.load_file("/nonexistent/tx_nothing.so");
    FAIL();
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/tx_nothing.so: no such plugin file"), std::string::npos);
  }
}

TEST(Runtime, VirtualClockIsUnderTheRunnersControl) {
  Runtime rt;
  rt.use_virtual_clock(true);
  const uint64_t t0 = rt.now_ns();
  EXPECT_EQ(rt.host()->now_ns(rt.host()->host_data), t0);
  rt.advance_virtual_clock(100);
  EXPECT_EQ(rt.now_ns(), t0 + 100);
}

}  // namespace
