// What fuzz/fuzz_experiment_yaml found: a run's resolved configuration must
// read back as the same configuration (texplore run parses it before the run
// starts, --resume and MPI ranks run from it), whatever the keys and values.
#include <gtest/gtest.h>

#include <string>

#include "cli_run.hpp"
#include "texplore/core/config.hpp"
#include "texplore/core/param_tree.hpp"
#include "texplore/sdk/error.hpp"

using reliability::contains;

namespace {

bool same_tree(const texplore::ParamNode& a, const texplore::ParamNode& b) {
  if (a.type != b.type || a.scalar != b.scalar || a.keys != b.keys || a.items.size() != b.items.size()) return false;
  for (size_t i = 0; i < a.items.size(); ++i)
    if (!same_tree(*a.items[i], *b.items[i])) return false;
  return true;
}

std::string error_of(const std::string& text) {
  try {
    texplore::parse_param_text(text, "t.yaml");
  } catch (const tx::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return "";
}

// Found first: a key such as "nbins [50]" (a sweep path missing its colon)
// was written unquoted into a flow map, and the resolved file did not parse.
TEST(ResolvedRoundTrip, KeysAndValuesWithFlowIndicatorsReadBack) {
  const std::string text =
      "env: {name: two_rooms, params: {\"nbins [50]\": 1, \"a, b\": \"c, d\", \"x]\": \"y]\", \"{\": \"}\", "
      "\"#k\": \"#v\", \"k: v\": [\"a, b\", \"]\", null, \"null\", \"\"]}}\n"
      "agent: {model: tabular_model, planner: value_iteration}\n";
  const texplore::Config config = texplore::parse_config(text, "t.yaml");
  const std::string resolved = texplore::resolved_config_yaml(config, nullptr);
  texplore::Config back;
  ASSERT_NO_THROW(back = texplore::parse_config(resolved, "config.resolved.yaml")) << resolved;
  EXPECT_TRUE(same_tree(*config.env.params, *back.env.params)) << resolved;
  EXPECT_EQ(texplore::resolved_config_yaml(back, nullptr), resolved);
}

TEST(ResolvedRoundTrip, AScalarOnItsOwnIsWrittenSafeForAFlowList) {
  for (const std::string value : {"a, b", "a]", "[x", "{}", "x: y", "- z", "null", "~", "", " lead", "a\nb"}) {
    texplore::ParamNode n;
    n.type = TX_NODE_SCALAR;
    n.scalar = value;
    const std::string item = texplore::to_yaml_text(n);
    auto list = texplore::parse_param_text("[" + item + ", " + item + "]", "t.yaml");
    ASSERT_EQ(list->items.size(), 2u) << "'" << value << "' written as " << item;
    EXPECT_EQ(list->items[0]->type, TX_NODE_SCALAR) << item;
    EXPECT_EQ(list->items[0]->scalar, value) << item;
  }
}

// Found second: bytes that are not UTF-8 were kept in the tree, and the
// emitter replaced them when the resolved configuration was written.
TEST(Utf8, TextThatIsNotUtf8IsRefusedNamingItsPlace) {
  EXPECT_TRUE(contains(error_of("a: x\xff\n"), "t.yaml:1:4: a: the text is not valid UTF-8 (YAML is Unicode)"));
  EXPECT_TRUE(contains(error_of("m: {k\xc3: 1}\n"), "t.yaml:1:5: m: the text is not valid UTF-8"));
  EXPECT_TRUE(contains(error_of("l: [1, \"\xe2\x82\"]\n"), "t.yaml:1:8: l[1]: the text is not valid UTF-8"));
  for (const char* bad : {"\xc0\xaf",            // overlong "/"
                          "\xe0\x80\xaf",        // overlong "/"
                          "\xed\xa0\x80",        // a UTF-16 surrogate
                          "\xf4\x90\x80\x80",    // above U+10FFFF
                          "\xf8\x88\x80\x80\x80", "\x80"})
    EXPECT_TRUE(contains(error_of(std::string("a: \"") + bad + "\"\n"), "not valid UTF-8")) << bad;
  for (const char* good : {"caf\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\x98\x80", "\xef\xbf\xbd", "\xf4\x8f\xbf\xbf"}) {
    auto root = texplore::parse_param_text(std::string("a: ") + good + "\n", "t.yaml");
    EXPECT_EQ(root->get("a")->scalar, good);
  }
}

}  // namespace
