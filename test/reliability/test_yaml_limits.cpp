// Hostile YAML gets a one-line error naming the file, the place and the limit
// or cause -- never a crash, a hang or unbounded memory: self-referencing
// aliases, alias bombs, deep nesting, long lists, huge values, a second
// document, oversized files and files that are not files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "texplore/core/config.hpp"
#include "texplore/core/param_tree.hpp"
#include "texplore/core/sweep.hpp"
#include "texplore/sdk/error.hpp"

namespace fs = std::filesystem;
using reliability::contains;
using reliability::one_line;
using reliability::run_texplore;
namespace limits = texplore::yaml_limits;

namespace {

const std::string kYamlDir = TEXPLORE_RELIABILITY_YAML_DIR;

const char* kValid =
    "env: two_rooms\n"
    "agent: {model: tabular_model, planner: value_iteration}\n"
    "experiment: {trials: 1, episodes: 1}\n";

// The message of the tx::Error that `f` throws; fails the test when it throws
// none, or a message that is not one line.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const tx::Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
    return msg;
  }
  ADD_FAILURE() << "no error";
  return "";
}

std::string parse_error(const std::string& text) {
  return error_of([&] { texplore::parse_param_text(text, "t.yaml"); });
}

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

std::string nested_lists(size_t depth) { return repeat("[", depth) + repeat("]", depth); }

// Each file under test/reliability/yaml, with what its error must say.
struct BadFile {
  const char* file;
  std::string place;  // "line:col: " after "FILE:"
  std::string cause;
  bool sweep_only = false;  // a Config alone ignores the `sweep:` block
};

std::vector<BadFile> bad_files() {
  return {
      {"self_alias.yaml", "5:18: ", "alias *a refers to a node that contains it (a cycle)"},
      // The values run out on line 10 (9^6 > 200000), in the middle of it.
      {"alias_bomb.yaml", "10:",
       "the YAML expands to more than " + std::to_string(limits::nodes) + " values (the limit"},
      {"two_documents.yaml", "5:1: ", "a second YAML document starts here"},
      // The file's map is the first level, so the 64th list is one too many.
      {"deep_nesting.yaml", "5:" + std::to_string(13 + limits::depth) + ": ",
       "lists and maps nested deeper than " + std::to_string(limits::depth) + " levels (the limit)"},
      {"sweep_bomb.yaml", "6:3: ",
       "sweep: its runs would hold 1234600000 values copied from the sweep, more than " +
           std::to_string(texplore::sweep_copied_values_limit) + " (the limit)",
       true},
  };
}

TEST(YamlFiles, RefusedByTheLibraryWithOneLineNamingTheFileAndTheCause) {
  for (const auto& bad : bad_files()) {
    const std::string file = kYamlDir + "/" + bad.file;
    SCOPED_TRACE(file);
    const std::string where = file + ":" + bad.place;
    std::vector<std::string> errors = {error_of([&] { texplore::load_sweep(file); })};
    if (!bad.sweep_only) {
      errors.push_back(error_of([&] { texplore::load_config(file); }));
      errors.push_back(
          error_of([&] { texplore::parse_config(texplore::read_text_file(file, "test file"), file); }));
    }
    for (const std::string& e : errors) {
      EXPECT_TRUE(contains(e, where)) << "expected " << where << " in: " << e;
      EXPECT_TRUE(contains(e, bad.cause)) << "expected '" << bad.cause << "' in: " << e;
    }
  }
}

TEST(YamlFiles, RefusedByCheckWithExitCodeOneAndOneLine) {
  for (const auto& bad : bad_files()) {
    const std::string file = kYamlDir + "/" + bad.file;
    const reliability::CliRun r = run_texplore("check " + file);
    EXPECT_EQ(r.signal, 0) << file << ": killed by signal " << r.signal;
    EXPECT_EQ(r.status, 1) << file << ": " << r.output;
    EXPECT_TRUE(one_line(r.output)) << file << ": " << r.output;
    EXPECT_TRUE(contains(r.output, file + ":" + bad.place)) << r.output;
    EXPECT_TRUE(contains(r.output, bad.cause)) << r.output;
  }
}

TEST(YamlAliases, AnAliasIsACopyWithItsOwnPathsAndTheAnchorsLocations) {
  auto root = texplore::parse_param_text("base: &b {x: 1, y: [2, 3]}\nuse: *b\n", "t.yaml");
  const texplore::ParamNode* use = root->get("use");
  ASSERT_NE(use, nullptr);
  ASSERT_EQ(use->type, TX_NODE_MAP);
  const texplore::ParamNode* y = use->get("y");
  ASSERT_NE(y, nullptr);
  ASSERT_EQ(y->items.size(), 2u);
  EXPECT_EQ(y->items[1]->scalar, "3");
  EXPECT_EQ(y->items[1]->path, "use.y[1]");
  EXPECT_EQ(use->get("x")->location, root->get("base")->get("x")->location);
  EXPECT_EQ(root->get("base")->get("y")->items[1]->path, "base.y[1]");
}

TEST(YamlAliases, AnAnchoredKeyCanBeUsedAsAValueAndAsAKey) {
  auto root = texplore::parse_param_text("a: {&k name: 1}\nother: *k\nm: {*k : 2}\n", "t.yaml");
  EXPECT_EQ(root->get("other")->scalar, "name");
  EXPECT_EQ(root->get("m")->get("name")->scalar, "2");
}

TEST(YamlAliases, CyclesThroughMapsAndNestedListsAreRefused) {
  EXPECT_TRUE(contains(parse_error("a: &m {self: *m}\n"), "t.yaml:1:14: alias *m refers to a node that contains it"));
  EXPECT_TRUE(contains(parse_error("a: &x [1, [2, *x]]\n"), "t.yaml:1:15: alias *x refers to a node that contains it"));
}

TEST(YamlAliases, AKeyThatIsNotAPlainNameIsRefusedAlsoThroughAnAlias) {
  EXPECT_TRUE(contains(parse_error("l: &l [1]\nm: {*l : 2}\n"), "t.yaml:2:5: m: map keys must be plain names"));
  EXPECT_TRUE(contains(parse_error("? [1]\n: 2\n"), "document: map keys must be plain names"));
}

TEST(YamlLimits, TheNodeBudgetCountsEveryUseOfAnAlias) {
  // 1000 values used 150 times fit; used 250 times they exceed 200000.
  const std::string base = "a: &a " + std::string("[") + repeat("0, ", 999) + "0]\n";
  auto ok = texplore::parse_param_text(base + "b: [" + repeat("*a, ", 149) + "*a]\n", "t.yaml");
  EXPECT_EQ(ok->get("b")->items.size(), 150u);
  EXPECT_EQ(ok->get("b")->items[149]->items[999]->path, "b[149][999]");
  const std::string e = parse_error(base + "b: [" + repeat("*a, ", 249) + "*a]\n");
  EXPECT_TRUE(contains(e, "t.yaml:2:")) << e;
  EXPECT_TRUE(contains(e, "more than " + std::to_string(limits::nodes) + " values (the limit")) << e;
}

TEST(YamlLimits, NestingUpToTheLimitIsAcceptedOneMoreIsRefused) {
  EXPECT_NO_THROW(texplore::parse_param_text(nested_lists(limits::depth), "t.yaml"));
  const std::string e = parse_error(nested_lists(limits::depth + 1));
  EXPECT_TRUE(contains(e, "t.yaml:1:" + std::to_string(limits::depth + 1) + ": lists and maps nested deeper than " +
                              std::to_string(limits::depth) + " levels (the limit)"))
      << e;
  // Block maps count the same; the map around them is the first level.
  std::string block;
  for (size_t i = 0; i < limits::depth; ++i) block += std::string(i, ' ') + "k:\n";
  EXPECT_TRUE(contains(parse_error(block + std::string(limits::depth, ' ') + "k: 1\n"), "nested deeper than"));
  // An alias whose copy would nest too deep is refused where it is used.
  const std::string deep = "a: &d " + nested_lists(limits::depth - 1) + "\nb: [*d]\n";
  EXPECT_TRUE(contains(parse_error(deep), "t.yaml:2:5: lists and maps nested deeper than")) << parse_error(deep);
}

TEST(YamlLimits, AListOrMapOfMoreThanTheLimitsEntriesIsRefused) {
  EXPECT_NO_THROW(texplore::parse_param_text("[" + repeat("0,", limits::items - 1) + "0]", "t.yaml"));
  const std::string list = parse_error("l: [" + repeat("0,", limits::items) + "0]");
  EXPECT_TRUE(contains(list, ": l: a list with more than " + std::to_string(limits::items) + " entries (the limit)"))
      << list;
  // Keys of four base-36 digits keep the text under the size limit.
  std::string map;
  for (size_t i = 0; i <= limits::items; ++i) {
    std::string key;
    for (size_t v = i, d = 0; d < 4; ++d, v /= 36) key += "0123456789abcdefghijklmnopqrstuvwxyz"[v % 36];
    map += key + ":\n";
  }
  ASSERT_LT(map.size(), limits::text_bytes);
  const std::string e = parse_error(map);
  EXPECT_TRUE(contains(e, ": document: a map with more than " + std::to_string(limits::items) + " entries")) << e;
}

TEST(YamlLimits, TheTreesTextIsBoundedForAliasesOfALongValue) {
  // 1000 KB used 70 times would be 70 MB of text.
  const std::string text = "a: &a " + std::string(1000 * 1024, 'x') + "\nb: [" + repeat("*a, ", 69) + "*a]\n";
  const std::string e = parse_error(text);
  EXPECT_TRUE(contains(e, "t.yaml:2:")) << e;
  EXPECT_TRUE(contains(e, "expands to more than 64 MiB of text (the limit")) << e;
}

TEST(YamlLimits, TheTreesTextIsBoundedForALongKeyAboveManyValues) {
  // Every value's path repeats the 600 KB key: 120 of them would be 72 MB.
  const std::string text = "? " + std::string(600 * 1024, 'k') + "\n: [" + repeat("0, ", 119) + "0]\n";
  EXPECT_TRUE(contains(parse_error(text), "expands to more than 64 MiB of text (the limit"));
}

TEST(YamlLimits, TextLargerThanTheLimitIsRefusedBeforeParsing) {
  const std::string e = parse_error(std::string(limits::text_bytes + 1, ' '));
  EXPECT_TRUE(contains(e, "t.yaml: the YAML text is larger than 1 MiB (the limit)")) << e;
}

TEST(YamlDocuments, OneDocumentWithOrWithoutMarkersIsAccepted) {
  EXPECT_NO_THROW(texplore::parse_config(std::string("---\n") + kValid, "t.yaml"));
  EXPECT_NO_THROW(texplore::parse_config(std::string(kValid) + "...\n", "t.yaml"));
  EXPECT_NO_THROW(texplore::parse_config(std::string("%YAML 1.2\n---\n") + kValid + "...\n# done\n", "t.yaml"));
}

TEST(YamlDocuments, ASecondDocumentIsRefusedAtItsLineEvenWhenEmpty) {
  EXPECT_TRUE(contains(parse_error("a: 1\n---\nb: 2\n"), "t.yaml:2:1: a second YAML document starts here"));
  EXPECT_TRUE(contains(parse_error("a: 1\n...\n---\n"), "t.yaml:3:1: a second YAML document starts here"));
  EXPECT_TRUE(contains(parse_error("--- a\n--- b\n"), "t.yaml:2:1: a second YAML document starts here"));
}

TEST(YamlOverrides, AnOverrideValueIsHeldToTheSameRules) {
  auto base = texplore::parse_param_text("{}", "t.yaml");
  const std::string e = error_of([&] { texplore::apply_overrides(base, {"k=&a [*a]"}, "--set"); });
  EXPECT_TRUE(contains(e, "--set (override k):1:5: alias *a refers to a node that contains it")) << e;
}

class ExperimentFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("texplore_reliability_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(ExperimentFiles, AFileOfExactlyTheLimitLoadsOneByteMoreIsRefused) {
  std::string text = kValid;
  text += "#" + std::string(limits::text_bytes - text.size() - 2, ' ') + "\n";
  ASSERT_EQ(text.size(), limits::text_bytes);
  const std::string ok = write("ok.yaml", text);
  EXPECT_NO_THROW(texplore::load_config(ok));
  EXPECT_NO_THROW(texplore::load_sweep(ok));
  const std::string big = write("big.yaml", text + "\n");
  const std::string expected = big + ": cannot read experiment file: larger than 1 MiB (the limit)";
  EXPECT_TRUE(contains(error_of([&] { texplore::load_config(big); }), expected));
  EXPECT_TRUE(contains(error_of([&] { texplore::load_sweep(big); }), expected));
  const reliability::CliRun r = run_texplore("check " + big);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_TRUE(contains(r.output, expected)) << r.output;
}

TEST_F(ExperimentFiles, ADeviceOrAFifoIsRefusedWithoutReadingOrWaiting) {
  const std::string fifo = (dir_ / "exp.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& file : {std::string("/dev/zero"), fifo}) {
    const std::string expected =
        file + ": cannot read experiment file: it is not a regular file (a device, FIFO or socket)";
    EXPECT_TRUE(contains(error_of([&] { texplore::load_config(file); }), expected));
    const reliability::CliRun r = run_texplore("check " + file);
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(one_line(r.output)) << r.output;
    EXPECT_TRUE(contains(r.output, expected)) << r.output;
  }
}

TEST_F(ExperimentFiles, AFolderOrAMissingFileIsRefusedNamingIt) {
  const std::string folder = dir_.string();
  EXPECT_TRUE(contains(error_of([&] { texplore::load_config(folder); }),
                       folder + ": cannot read experiment file: it is a folder"));
  const std::string missing = (dir_ / "missing.yaml").string();
  EXPECT_TRUE(contains(error_of([&] { texplore::load_config(missing); }),
                       missing + ": cannot open experiment file: No such file or directory"));
}

}  // namespace
