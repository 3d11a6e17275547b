#include <gtest/gtest.h>

#include <cmath>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"

namespace {

TEST(DiscretizedEnv, ReportsBinIndicesOfTheWrappedEnv) {
  texplore::Runtime rt;
  texplore::CreateRequest req;
  req.params_yaml = "{env: {name: mountain_car}, nbins: [50]}";
  tx::Object env = rt.create(TX_KIND_ENV, "discretized_env", req);
  tx::EnvRef e(env);
  const tx::EnvSpec spec = e.spec();
  ASSERT_EQ(spec.num_features(), 2u);
  EXPECT_EQ(spec.name, "discretized(mountain_car)");
  for (const auto& f : spec.features) {
    EXPECT_TRUE(f.is_integer);
    EXPECT_EQ(f.min, 0);
    EXPECT_EQ(f.max, 49);
  }
  std::vector<double> a(2);
  e.reset(5, a.data());
  for (double v : a) {
    EXPECT_EQ(v, std::floor(v));
    EXPECT_GE(v, 0);
    EXPECT_LE(v, 49);
  }
  for (int t = 0; t < 50; ++t) {
    e.step(2, a.data());
    for (double v : a) EXPECT_EQ(v, std::floor(v));
  }
}

TEST(DiscretizedEnv, BinsMatchTheWrappedObservation) {
  texplore::Runtime rt;
  texplore::CreateRequest req;
  req.params_yaml = "{env: {name: mountain_car, params: {stochastic: false}}, nbins: [10, 20], report: center}";
  tx::Object env = rt.create(TX_KIND_ENV, "discretized_env", req);
  req.params_yaml = "{stochastic: false}";
  tx::Object raw = rt.create(TX_KIND_ENV, "mountain_car", req);
  tx::EnvRef d(env), m(raw);
  // The wrapper reseeds its inner env from reset's seed, exactly as the raw one.
  std::vector<double> x(2), y(2);
  d.reset(9, x.data());
  m.reset(9, y.data());
  for (int t = 0; t < 30; ++t) {
    const double pw = (0.6 + 1.2) / 10, vw = 0.14 / 20;
    EXPECT_NEAR(x[0], -1.2 + (std::floor((y[0] + 1.2) / pw) + 0.5) * pw, 1e-9);
    EXPECT_NEAR(x[1], -0.07 + (std::floor((y[1] + 0.07) / vw) + 0.5) * vw, 1e-9);
    d.step(t % 3, x.data());
    m.step(t % 3, y.data());
  }
}

TEST(DiscretizedEnv, RefusesAMissingWrappedEnv) {
  texplore::Runtime rt;
  texplore::CreateRequest req;
  req.params_yaml = "{nbins: [5]}";
  try {
    rt.create(TX_KIND_ENV, "discretized_env", req);
    FAIL();
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("env: missing required parameter"), std::string::npos) << e.what();
  }
  req.params_yaml = "{env: no_such_env}";
  try {
    rt.create(TX_KIND_ENV, "discretized_env", req);
    FAIL();
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown env plugin 'no_such_env'"), std::string::npos) << e.what();
  }
}

}  // namespace

TEXPLORE_ENV_CONFORMANCE(DiscretizedEnvConformance, "discretized_env", "{env: mountain_car, nbins: [50]}");
