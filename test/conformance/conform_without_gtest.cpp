// The GoogleTest-free entry point compiles and runs on its own: this program
// includes texplore/conformance/checks.hpp without GoogleTest, links only
// TexploreSDK::conformance (the host library), and runs the env suite on
// chain_walk and the explorer suite on greedy (with a lighter workload, as a
// run over many plugins may choose). Exit 0 when every check passes or is
// skipped.
#include <iostream>

#include "texplore/conformance/checks.hpp"

#ifdef GTEST_INCLUDE_GTEST_GTEST_H_
#error "texplore/conformance/checks.hpp must not include GoogleTest"
#endif

namespace tc = texplore::conformance;

int main() {
  int failed = 0;
  auto report = [&](const tc::CheckResult& r) {
    std::cout << (r.failed() ? "FAIL " : r.skipped() ? "SKIP " : "PASS ") << r.name;
    if (r.failed()) std::cout << ": " << r.failures.front().message;
    std::cout << "\n";
    failed += r.failed();
  };
  tc::run_suite(TX_KIND_ENV, tc::env_subject("chain_walk", "{length: 4}"), report);
  tc::Subject greedy = tc::explorer_subject("greedy", "{}", "chain_walk", "{}");
  greedy.workload.scale = 0.25;
  greedy.workload.threads = 2;
  tc::run_suite(TX_KIND_EXPLORER, greedy, report);
  std::cout << failed << " checks failed\n";
  return failed == 0 ? 0 : 1;
}
