// Broken plugin files never reach dlopen: a copy of a real plugin cut short
// (which made dlopen die of SIGBUS), or made for another machine, word size
// or byte order, or not a shared library, is refused with
// "FILE: not a valid plugin library: CAUSE" -- an error when loaded
// explicitly, a problem recorded by a folder scan, and every other plugin
// and command still works.
#include <elf.h>
#include <gtest/gtest.h>
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk/error.hpp"

namespace fs = std::filesystem;
using reliability::contains;
using reliability::one_line;
using reliability::run_texplore;

namespace {

const std::string kRealPlugin = std::string(TEXPLORE_BUILTIN_PLUGIN_DIR) + "/tx_two_rooms.so";

std::string read_bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

ElfW(Ehdr) header_of(const std::string& bytes) {
  ElfW(Ehdr) h{};
  std::memcpy(&h, bytes.data(), sizeof(h));
  return h;
}

// One broken copy of the real plugin and the cause the loader must give.
struct BrokenCopy {
  std::string name;
  std::string bytes;
  std::string cause;  // after "not a valid plugin library: "
};

std::vector<BrokenCopy> broken_copies() {
  const std::string real = read_bytes(kRealPlugin);
  const ElfW(Ehdr) h = header_of(real);
  std::vector<BrokenCopy> out;
  out.push_back({"tx_truncated_20000.so", real.substr(0, 20000), "truncated: segment "});
  // Only the section header table, at the end of the file, is cut.
  out.push_back({"tx_truncated_last_byte.so", real.substr(0, real.size() - 1),
                 "truncated: its section header table"});
  out.push_back({"tx_header_only.so", real.substr(0, sizeof(ElfW(Ehdr))), "truncated: its program header table"});
  out.push_back({"tx_half_header.so", real.substr(0, 40), "truncated: 40 bytes, shorter than the ELF header"});
  out.push_back({"tx_empty.so", "", "not an ELF file (it is empty)"});
  {
    std::string b = real;
    b[EI_CLASS] = sizeof(void*) == 8 ? ELFCLASS32 : ELFCLASS64;
    out.push_back({"tx_other_class.so", b, sizeof(void*) == 8 ? "a 32-bit ELF file, this host is 64-bit"
                                                                : "a 64-bit ELF file, this host is 32-bit"});
  }
  {
    std::string b = real;
    const bool little = b[EI_DATA] == ELFDATA2LSB;
    b[EI_DATA] = little ? ELFDATA2MSB : ELFDATA2LSB;
    out.push_back({"tx_other_byte_order.so", b, little ? "a big-endian ELF file" : "a little-endian ELF file"});
  }
  {
    std::string b = real;
    ElfW(Ehdr) e = h;
    e.e_machine = h.e_machine == EM_AARCH64 ? EM_X86_64 : EM_AARCH64;
    std::memcpy(&b[0], &e, sizeof(e));
    out.push_back({"tx_other_machine.so", b,
                   std::string("built for ") + (e.e_machine == EM_AARCH64 ? "AArch64" : "x86-64")});
  }
  {
    std::string b = real;
    ElfW(Ehdr) e = h;
    e.e_type = ET_EXEC;
    std::memcpy(&b[0], &e, sizeof(e));
    out.push_back({"tx_executable.so", b, "an executable, not a shared library"});
  }
  {
    // Full length, but the first segment claims more bytes than there are.
    std::string b = real;
    ElfW(Phdr) ph{};
    std::memcpy(&ph, &b[h.e_phoff], sizeof(ph));
    ph.p_filesz = b.size() * 2;
    std::memcpy(&b[h.e_phoff], &ph, sizeof(ph));
    out.push_back({"tx_segment_past_end.so", b, "truncated: segment 0 "});
  }
  return out;
}

class PluginFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("texplore_plugin_files_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "broken");
    copies_ = broken_copies();
    for (const auto& c : copies_) std::ofstream(path(c), std::ios::binary) << c.bytes;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const BrokenCopy& c) const { return (dir_ / "broken" / c.name).string(); }
  std::string broken_dir() const { return (dir_ / "broken").string(); }

  static texplore::Runtime::Options isolated() {
    texplore::Runtime::Options o;
    o.use_default_paths = false;
    o.log = [](texplore::LogLevel, const std::string&, const std::string&) {};
    return o;
  }

  fs::path dir_;
  std::vector<BrokenCopy> copies_;
};

TEST_F(PluginFiles, TheRealPluginPassesTheChecksAndLoads) {
  texplore::Runtime rt(isolated());
  ASSERT_NO_THROW(rt.load_file(kRealPlugin));
  EXPECT_NE(rt.find("two_rooms"), nullptr);
}

TEST_F(PluginFiles, AnExplicitLoadOfEachBrokenCopyIsAnErrorNamingTheFileAndTheCause) {
  for (const auto& c : copies_) {
    texplore::Runtime rt(isolated());
    try {
      rt.load_file(path(c));
      ADD_FAILURE() << c.name << " was loaded";
    } catch (const tx::Error& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      EXPECT_TRUE(contains(msg, path(c) + ": not a valid plugin library: " + c.cause))
          << c.name << ": expected cause '" << c.cause << "', got: " << msg;
    }
    EXPECT_TRUE(rt.plugins().empty()) << c.name;
  }
}

TEST_F(PluginFiles, AScanRecordsEachBrokenCopyAsAProblemAndLoadsTheRest) {
  fs::copy_file(kRealPlugin, dir_ / "broken" / "tx_two_rooms.so");
  texplore::Runtime rt(isolated());
  ASSERT_NO_THROW(rt.add_search_path(broken_dir()));
  EXPECT_NE(rt.find("two_rooms"), nullptr) << "the intact plugin beside the broken ones did not load";
  const auto problems = rt.problems();
  EXPECT_EQ(problems.size(), copies_.size());
  for (const auto& c : copies_) {
    const auto hits = std::count_if(problems.begin(), problems.end(), [&](const std::string& p) {
      return contains(p, path(c) + ": not a valid plugin library: " + c.cause);
    });
    EXPECT_EQ(hits, 1) << "no problem for " << c.name << " with cause '" << c.cause << "'";
  }
}

TEST_F(PluginFiles, PluginsListsTheProblemsAndExitsZero) {
  const reliability::CliRun r = run_texplore("plugins --plugin-path " + broken_dir() + " --problems");
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << ": " << r.output;
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "env      two_rooms")) << "the built-in plugins are still listed: " << r.output;
  for (const auto& c : copies_)
    EXPECT_TRUE(contains(r.output, path(c) + ": not a valid plugin library: " + c.cause)) << c.name << ":\n"
                                                                                            << r.output;
}

TEST_F(PluginFiles, CheckStillWorksWithBrokenFilesOnThePluginPath) {
  const std::string exp = (dir_ / "exp.yaml").string();
  std::ofstream(exp) << "env: two_rooms\n"
                        "agent: {model: tabular_model, planner: value_iteration}\n"
                        "experiment: {trials: 1, episodes: 1, output: " << (dir_ / "out").string() << "}\n";
  const reliability::CliRun r = run_texplore("check " + exp + " --plugin-path " + broken_dir());
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << ": " << r.output;
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, exp + ": ok: env two_rooms")) << r.output;
}

TEST_F(PluginFiles, AnExperimentNamingATruncatedFileFailsWithOneLine) {
  const std::string exp = (dir_ / "exp.yaml").string();
  std::ofstream(exp) << "plugins: {files: [broken/tx_truncated_20000.so]}\n"
                        "env: two_rooms\n"
                        "agent: {model: tabular_model, planner: value_iteration}\n";
  const reliability::CliRun r = run_texplore("check " + exp);
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << ": " << r.output;
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_TRUE(contains(r.output, "tx_truncated_20000.so: not a valid plugin library: truncated: segment"))
      << r.output;
}

}  // namespace
