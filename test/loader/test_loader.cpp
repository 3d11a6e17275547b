// The loader's answers to bad plugin libraries: each refusal is one line that
// names the file and the cause; a folder scan records problems instead of
// throwing; a failing create() reaches the caller as a tx::Error with the
// plugin's own status and message.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

const std::string kBroken = TX_FIXTURE_BROKEN_DIR;

std::string fixture(const std::string& file) { return kBroken + "/" + file; }

texplore::Runtime::Options isolated() {
  texplore::Runtime::Options o;
  o.use_default_paths = false;  // only what a test adds
  o.log = [](texplore::LogLevel, const std::string&, const std::string&) {};
  return o;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The error message of rt.load_file(file); fails the test when it loads.
std::string load_error(texplore::Runtime& rt, const std::string& file) {
  try {
    rt.load_file(file);
  } catch (const tx::Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
    EXPECT_TRUE(contains(msg, file)) << "does not name the file " << file << ": " << msg;
    return msg;
  }
  ADD_FAILURE() << file << " was loaded";
  return "";
}

// What dlopen itself says about a file, to compare verbatim.
std::string dlopen_error(const std::string& file) {
  void* h = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h) {
    dlclose(h);
    return "";
  }
  const char* e = dlerror();
  return e ? e : "";
}

tx::EnvSpecMirror tiny_env() {
  tx::EnvSpec s;
  s.name = "tiny";
  s.features = {{"x", 0, 1, true}};
  s.actions = {"a", "b"};
  s.reward_min = 0;
  s.reward_max = 1;
  return tx::EnvSpecMirror(s);
}

TEST(Loader, MissingEntrySymbolIsRefused) {
  texplore::Runtime rt(isolated());
  const std::string msg = load_error(rt, fixture("tx_fixture_no_entry.so"));
  EXPECT_TRUE(contains(msg, TX_ENTRY_SYMBOL)) << msg;
  EXPECT_TRUE(rt.plugins().empty());
}

// A well-formed ELF library that dlopen refuses (an undefined symbol): the
// loader's file checks pass it, and dlopen's own message reaches the user.
TEST(Loader, FailedDlopenReportsDlerrorVerbatim) {
  const std::string path = fixture("tx_fixture_undefined.so");
  const std::string expected = dlopen_error(path);
  ASSERT_FALSE(expected.empty()) << path << " unexpectedly loads with dlopen";
  // The cause is the one the fixture was built to show.
  EXPECT_TRUE(contains(expected, "texplore_fixture_symbol_that_nobody_defines")) << expected;
  texplore::Runtime rt(isolated());
  const std::string msg = load_error(rt, path);
  EXPECT_TRUE(contains(msg, expected)) << "the message does not carry dlerror() verbatim.\n"
                                       << "  dlerror: " << expected << "\n  message: " << msg;
  EXPECT_FALSE(contains(msg, "not a valid plugin library")) << "the file checks refused a valid ELF file: " << msg;
}

// A file that is not ELF at all never reaches dlopen: the loader's file
// checks name the cause (dlopen would have said "invalid ELF header").
TEST(Loader, NonElfFileIsRefusedBeforeDlopenWithTheCause) {
  const std::string path = fixture("tx_fixture_not_elf.so");
  ASSERT_FALSE(dlopen_error(path).empty()) << path << " unexpectedly loads with dlopen";
  texplore::Runtime rt(isolated());
  const std::string msg = load_error(rt, path);
  EXPECT_TRUE(contains(msg, path + ": not a valid plugin library: not an ELF file")) << msg;
  EXPECT_FALSE(contains(msg, "cannot load")) << "dlopen was reached: " << msg;
}

TEST(Loader, AbiMajorMismatchIsRefusedNamingBothVersions) {
  texplore::Runtime rt(isolated());
  const std::string msg = load_error(rt, fixture("tx_fixture_abi99.so"));
  const std::string host_version = std::to_string(TX_ABI_MAJOR) + "." + std::to_string(TX_ABI_MINOR);
  EXPECT_TRUE(contains(msg, "ABI")) << msg;
  EXPECT_TRUE(contains(msg, "99.0")) << "does not name the plugin's ABI 99.0: " << msg;
  EXPECT_TRUE(contains(msg, host_version)) << "does not name the host's ABI " << host_version
                                           << ": " << msg;
  EXPECT_TRUE(rt.plugins().empty());
}

TEST(Loader, EntryRefusalCarriesThePluginsMessage) {
  texplore::Runtime rt(isolated());
  const std::string msg = load_error(rt, fixture("tx_fixture_entry_refuses.so"));
  EXPECT_TRUE(contains(msg, "this library refuses to load, deliberately")) << msg;
}

TEST(Loader, MissingFileIsRefused) {
  texplore::Runtime rt(isolated());
  load_error(rt, fixture("tx_fixture_that_does_not_exist.so"));
}

TEST(Loader, DuplicateNameIsRefusedNamingBothFiles) {
  texplore::Runtime rt(isolated());
  const std::string a = fixture("tx_fixture_dup_a.so"), b = fixture("tx_fixture_dup_b.so");
  rt.load_file(a);
  const std::string msg = load_error(rt, b);
  EXPECT_TRUE(contains(msg, "fixture_duplicate")) << "does not name the plugin: " << msg;
  EXPECT_TRUE(contains(msg, a)) << "does not name the file that already offers it: " << msg;
  const texplore::PluginInfo* info = rt.find("fixture_duplicate");
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(contains(info->file, "tx_fixture_dup_a.so")) << "the first one loaded stays";
}

TEST(Loader, ScanningAFolderOfBrokenLibrariesRecordsProblems) {
  texplore::Runtime rt(isolated());
  ASSERT_NO_THROW(rt.add_search_path(kBroken));
  const auto problems = rt.problems();
  for (const char* file : {"tx_fixture_no_entry.so", "tx_fixture_undefined.so", "tx_fixture_not_elf.so",
                           "tx_fixture_abi99.so", "tx_fixture_entry_refuses.so", "tx_fixture_major2.so",
                           "tx_fixture_short.so", "tx_fixture_null_step.so", "tx_fixture_unknown_kind.so",
                           "tx_fixture_features.so"}) {
    const auto hits = std::count_if(problems.begin(), problems.end(), [&](const std::string& p) {
      return contains(p, fixture(file));
    });
    EXPECT_EQ(hits, 1) << "expected one problem naming " << file;
  }
  const auto dups = std::count_if(problems.begin(), problems.end(), [](const std::string& p) {
    return contains(p, "fixture_duplicate");
  });
  EXPECT_EQ(dups, 1) << "expected one problem for the second library offering fixture_duplicate";
  EXPECT_EQ(problems.size(), 11u);
  for (const auto& p : problems) EXPECT_EQ(p.find('\n'), std::string::npos) << p;
  // The loadable libraries of the folder are registered all the same.
  EXPECT_NE(rt.find("fixture_create_fails"), nullptr);
  EXPECT_NE(rt.find("fixture_ctor_throws"), nullptr);
  EXPECT_NE(rt.find("fixture_duplicate"), nullptr);
  EXPECT_NE(rt.find("fixture_unknown_kind"), nullptr);
  EXPECT_NE(rt.find("fixture_features"), nullptr);
  // Scanning the same folder again changes nothing and throws nothing.
  ASSERT_NO_THROW(rt.add_search_path(kBroken));
  EXPECT_NE(rt.find("fixture_duplicate"), nullptr);
}

TEST(Loader, FailingCreateGivesThePluginsStatusAndMessage) {
  texplore::Runtime rt(isolated());
  rt.load_file(fixture("tx_fixture_create_fails.so"));
  texplore::CreateRequest req;
  try {
    tx::Object o = rt.create(TX_KIND_ENV, "fixture_create_fails", req);
    FAIL() << "create succeeded";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_STATE) << e.what();
    EXPECT_TRUE(contains(e.what(), "fixture_create_fails: the simulated device is not connected"))
        << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST(Loader, ThrowingConstructorGivesTheExceptionsMessage) {
  texplore::Runtime rt(isolated());
  rt.load_file(fixture("tx_fixture_ctor_throws.so"));
  const tx::EnvSpecMirror env = tiny_env();
  texplore::CreateRequest req;
  req.env = env.c();
  try {
    tx::Object o = rt.create(TX_KIND_EXPLORER, "fixture_ctor_throws", req);
    FAIL() << "create succeeded";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_INTERNAL) << e.what();
    EXPECT_TRUE(contains(e.what(), "fixture_ctor_throws: the constructor failed, deliberately"))
        << e.what();
  }
  req.params_yaml = "{refuse_level: true}";
  try {
    tx::Object o = rt.create(TX_KIND_EXPLORER, "fixture_ctor_throws", req);
    FAIL() << "create succeeded";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_PARAMETER) << e.what();
    EXPECT_TRUE(contains(e.what(), "level")) << e.what();
    EXPECT_TRUE(contains(e.what(), "refuses every level, deliberately")) << e.what();
  }
}

TEST(Loader, UnknownNameAndWrongKindAreRefused) {
  texplore::Runtime rt(isolated());
  rt.load_file(fixture("tx_fixture_dup_a.so"));
  const tx::EnvSpecMirror env = tiny_env();
  texplore::CreateRequest req;
  req.env = env.c();
  try {
    tx::Object o = rt.create(TX_KIND_EXPLORER, "no_such_plugin_anywhere", req);
    FAIL() << "create succeeded";
  } catch (const tx::Error& e) {
    EXPECT_TRUE(contains(e.what(), "no_such_plugin_anywhere")) << e.what();
  }
  try {
    tx::Object o = rt.create(TX_KIND_ENV, "fixture_duplicate", req);
    FAIL() << "created an explorer as an environment";
  } catch (const tx::Error& e) {
    EXPECT_TRUE(contains(e.what(), "fixture_duplicate")) << e.what();
  }
  // The right kind works, and the object outlives nothing it needs.
  tx::Object o = rt.create(TX_KIND_EXPLORER, "fixture_duplicate", req);
  tx::Rng rng(1);
  const double values[2] = {0.0, 1.0};
  EXPECT_EQ(tx::ExplorerRef(o).choose(nullptr, values, 2, rng), 1u);
}

// ---- ABI 1.1 load-time rules -------------------------------------------

TEST(Loader, FakedMajorTwoIsRefusedNamingBothVersions) {
  texplore::Runtime rt(isolated());
  const std::string msg = load_error(rt, fixture("tx_fixture_major2.so"));
  EXPECT_TRUE(contains(msg, "built for texplore ABI 2.0")) << msg;
  EXPECT_TRUE(contains(msg, "this host has ABI " + std::to_string(TX_ABI_MAJOR) + "." +
                                std::to_string(TX_ABI_MINOR)))
      << msg;
  EXPECT_TRUE(rt.plugins().empty());
}

TEST(Loader, ShortVtableIsRefusedWithItsSize) {
  texplore::Runtime rt(isolated());
  const std::string msg = load_error(rt, fixture("tx_fixture_short.so"));
  EXPECT_TRUE(contains(msg, "fixture_short")) << "does not name the plugin: " << msg;
  EXPECT_TRUE(contains(msg, "env vtable is " + std::to_string(offsetof(tx_env_vtable, step)) + " bytes"))
      << msg;
  EXPECT_TRUE(contains(msg, "ABI 1.0 needs at least")) << msg;
  EXPECT_TRUE(rt.plugins().empty());
}

TEST(Loader, NullRequiredFunctionIsRefusedNamingIt) {
  texplore::Runtime rt(isolated());
  const std::string msg = load_error(rt, fixture("tx_fixture_null_step.so"));
  EXPECT_TRUE(contains(msg, "lacks the required function 'step'")) << msg;
  EXPECT_TRUE(rt.plugins().empty());
}

TEST(Loader, UnknownKindIsSkippedWithAWarningAndTheRestLoads) {
  std::vector<std::string> warnings;
  texplore::Runtime::Options o = isolated();
  o.log = [&](texplore::LogLevel level, const std::string&, const std::string& message) {
    if (level >= texplore::LogLevel::warning) warnings.push_back(message);
  };
  texplore::Runtime rt(o);
  const std::string file = fixture("tx_fixture_unknown_kind.so");
  ASSERT_NO_THROW(rt.load_file(file));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(contains(warnings[0], file)) << warnings[0];
  EXPECT_TRUE(contains(warnings[0], "'fixture_future_kind' has kind 42, unknown to this host")) << warnings[0];
  EXPECT_EQ(rt.find("fixture_future_kind"), nullptr);
  ASSERT_NE(rt.find("fixture_unknown_kind"), nullptr);
  // The env of the same library works.
  tx::Object env = rt.create(TX_KIND_ENV, "fixture_unknown_kind", {});
  double obs[1];
  tx::EnvRef(env).reset(1, obs);
  EXPECT_TRUE(tx::EnvRef(env).step(0, obs).terminated);
}

TEST(Loader, FeaturesAreReadAndUnknownTexploreOnesIgnoredWithAWarning) {
  std::vector<std::string> warnings;
  texplore::Runtime::Options o = isolated();
  o.log = [&](texplore::LogLevel level, const std::string&, const std::string& message) {
    if (level >= texplore::LogLevel::warning) warnings.push_back(message);
  };
  texplore::Runtime rt(o);
  rt.load_file(fixture("tx_fixture_features.so"));
  const texplore::PluginInfo* info = rt.find("fixture_features");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->id, "org.texplore.test.fixture_features");
  EXPECT_EQ(info->features, std::vector<std::string>{"com.example.fixture.weather"});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(contains(warnings[0], "'org.texplore.env.teleport', unknown to this host; ignored")) << warnings[0];
}

TEST(Loader, SdkPluginsDeclareIdsAndTheFeaturesTheyOverride) {
  texplore::Runtime rt(isolated());
  rt.load_file(TX_FIXTURE_REFERENCE_DIR "/tx_fixture_counting_env.so");
  const texplore::PluginInfo* info = rt.find("fixture_counting_env");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->id, "com.example.fixture.counting_env");
  EXPECT_EQ(info->features, std::vector<std::string>{"com.example.fixture.step_counter"});
  EXPECT_EQ(info->abi_major, TX_ABI_MAJOR);
  EXPECT_EQ(info->abi_minor, TX_ABI_MINOR);
}

}  // namespace
