// A reference return for Vehicle Velocity Control from 2 to 5 m/s (book
// Sec. 5.6; docs/results.md compares the learning curves against it). The
// dynamics are deterministic once the start is drawn; only the start
// throttle target is random (U{0, 0.1, ..., 0.4}, docs/domains/vehicle_velocity.md). For each
// of those five starts, a beam search over action sequences runs on the env
// plugin itself, loaded through the ABI and copied per branch, so the
// reference uses exactly the dynamics the agent faces. Candidates with the
// same observation (to 1e-4 m/s) keep the best return; the `beam` best
// survive each step. The mean over the five starts of the best 100-step
// return found is an achievable return: a lower bound on the optimum, and
// close to it once a larger beam stops improving it.
//
//   build/bin/vehicle_velocity_optimum [beam=2000] [brake_lag=1]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

struct Branch {
  tx::Object env;
  std::vector<double> obs;
  double ret = 0;
};

using Key = std::tuple<long, long, long, long>;

Key key_of(const std::vector<double>& o) {
  return {std::lround(o[0] * 1e4), std::lround(o[1] * 1e4), std::lround(o[2] * 1e4), std::lround(o[3] * 1e4)};
}

double best_return(const tx::Object& start, const std::vector<double>& obs0, uint32_t actions, size_t beam,
                   uint32_t steps) {
  std::vector<Branch> front{{start, obs0, 0.0}};
  for (uint32_t t = 0; t < steps; ++t) {
    std::map<Key, Branch> next;
    for (const Branch& b : front) {
      for (uint32_t a = 0; a < actions; ++a) {
        Branch c{b.env, std::vector<double>(obs0.size()), b.ret};  // a deep copy through the host
        c.ret += tx::EnvRef(c.env).step(a, c.obs.data()).reward;
        const Key k = key_of(c.obs);
        auto it = next.find(k);
        if (it == next.end()) next.emplace(k, std::move(c));
        else if (c.ret > it->second.ret) it->second = std::move(c);
      }
    }
    front.clear();
    for (auto& kv : next) front.push_back(std::move(kv.second));
    std::sort(front.begin(), front.end(), [](const Branch& x, const Branch& y) { return x.ret > y.ret; });
    if (front.size() > beam) front.resize(beam);
  }
  return front.front().ret;
}

}  // namespace

int main(int argc, char** argv) {
  const size_t beam = argc > 1 ? static_cast<size_t>(std::atol(argv[1])) : 2000;
  const bool lag = argc > 2 ? std::atoi(argv[2]) != 0 : true;
  if (beam == 0) {
    std::fprintf(stderr, "usage: vehicle_velocity_optimum [beam>=1] [brake_lag=0|1]\n");
    return 2;
  }
  try {
    texplore::Runtime rt;
    texplore::CreateRequest req;
    req.params_yaml = std::string("{targets: 2to5, brake_lag: ") + (lag ? "true" : "false") + "}";
    tx::Object env = rt.create(TX_KIND_ENV, "vehicle_velocity", req);
    const tx::EnvSpec spec = tx::EnvRef(env).spec();
    size_t accel = spec.features.size();
    for (size_t i = 0; i < spec.features.size(); ++i)
      if (spec.features[i].name == "ACCELERATOR") accel = i;
    if (accel == spec.features.size()) throw tx::Error(TX_ERR_NOT_FOUND, "vehicle_velocity has no ACCELERATOR feature");
    // One start per throttle target: reset with successive seeds until each
    // of the five values has been drawn.
    std::map<long, std::pair<tx::Object, std::vector<double>>> starts;
    std::vector<double> obs(spec.features.size());
    for (uint64_t seed = 1; starts.size() < 5 && seed < 1000; ++seed) {
      tx::EnvRef(env).reset(seed, obs.data());
      const long t = std::lround(obs[accel] * 10);
      if (!starts.count(t)) starts.emplace(t, std::make_pair(env, obs));
    }
    double total = 0;
    for (auto& [t, s] : starts) {
      const double r = best_return(s.first, s.second, spec.num_actions(), beam, spec.max_steps);
      std::printf("start throttle %.1f: best return %.2f\n", t / 10.0, r);
      total += r;
    }
    std::printf("mean over the %zu equally likely starts: %.2f (beam %zu, brake lag %s)\n", starts.size(),
                total / static_cast<double>(starts.size()), beam, lag ? "on" : "off");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vehicle_velocity_optimum: %s\n", e.what());
    return 1;
  }
}
