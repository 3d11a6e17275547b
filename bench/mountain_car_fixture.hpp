// Shared by the planning benchmarks: Mountain Car, a texplore_model forest
// (M5 members when m5_tree is built, else C4.5) trained on 2000 random-action
// steps, and a UCT(λ) planner with nbins [20, 20] and max_depth 200, all
// loaded through the real ABI.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace txbench {

struct Fixture {
  texplore::Runtime rt;
  tx::Object env, model, planner;
  std::unique_ptr<tx::EnvSpecMirror> spec;
  std::vector<double> start;
  std::string learner;

  Fixture() {
    texplore::CreateRequest env_req;
    env_req.params_yaml = "{}";
    env_req.seed = 1;
    env = rt.create(TX_KIND_ENV, "mountain_car", env_req);
    tx::EnvRef e(env);
    spec = std::make_unique<tx::EnvSpecMirror>(e.spec());
    const uint32_t n = spec->spec().num_features(), na = spec->spec().num_actions();

    // 2000 random-action steps (episodes restart on termination).
    std::vector<tx::Experience> data;
    tx::Rng rng(3);
    std::vector<double> s(n), next(n);
    e.reset(11, s.data());
    start = {-0.5, 0.0};  // plan from the valley floor, the classic start
    for (int t = 0; t < 2000; ++t) {
      const uint32_t a = rng.index(na);
      const tx::StepResult r = e.step(a, next.data());
      tx::Experience x;
      x.state = s;
      x.action = a;
      x.next_state = next;
      x.reward = r.reward;
      x.terminal = r.terminated;
      data.push_back(x);
      s = next;
      if (r.terminated || r.truncated) e.reset(100 + t, s.data());
    }

    learner = rt.find("m5_tree") ? "m5_tree" : "c45_tree";
    texplore::CreateRequest m_req;
    m_req.params_yaml = "{learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, "
                        "feature_drop: 0.2, tree: " + learner + "}}}";
    m_req.seed = 5;
    m_req.env = spec->c();
    model = rt.create(TX_KIND_MODEL, "texplore_model", m_req);
    tx::ModelRef(model).update(data);
    reset_planner();
  }

  void reset_planner() {
    texplore::CreateRequest p_req;
    p_req.params_yaml = "{nbins: [20, 20], max_depth: 200}";  // max_depth: the code's default
    p_req.seed = 7;
    p_req.env = spec->c();
    planner = rt.create(TX_KIND_PLANNER, "uct_planner", p_req);
  }
};

inline Fixture& fixture() {
  static Fixture f;  // built once, before the timed threads start
  return f;
}

}  // namespace txbench
