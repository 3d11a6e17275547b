// Shared by the experiment tests: temp folders, running the CLI, reading
// results without the columns that measure real time.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace txtest {

namespace fs = std::filesystem;

struct CliRun {
  int status = -1;
  std::string output;
};

// Runs a shell command line with the texplore executable as $T.
inline CliRun shell(const std::string& cmd) {
  CliRun r;
  const std::string full = std::string("T='") + TEXPLORE_EXE + "'; TEXPLORE_PLUGIN_PATH= ; export TEXPLORE_PLUGIN_PATH; " +
                           cmd + " 2>&1";
  FILE* p = popen(full.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline CliRun cli(const std::string& args) { return shell("\"$T\" " + args); }

inline std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

inline bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

// The columns of episodes.csv that measure the machine rather than the
// learning: wall time, act latencies, CPU time, peak memory, model lag.
inline bool measures_the_machine(const std::string& column) {
  for (const char* m : {"wall", "latency", "cpu_time", "peak_rss", "model_lag"})
    if (column.find(m) != std::string::npos) return true;
  return false;
}

// episodes.csv without those columns: what must be identical between runs
// in deterministic mode.
inline std::string deterministic_columns(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header) {
      for (const auto& c : cells)
        keep.push_back(!measures_the_machine(c));
      header = false;
    }
    for (size_t i = 0; i < cells.size() && i < keep.size(); ++i)
      if (keep[i]) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

// Every run folder of an experiment (the folder itself for a single run).
inline std::vector<fs::path> run_dirs(const fs::path& out) {
  std::vector<fs::path> dirs;
  if (fs::exists(out / "episodes.csv")) dirs.push_back(out);
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory() && fs::exists(e.path() / "episodes.csv")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

// The deterministic content of a whole experiment folder, by run name.
inline std::string experiment_fingerprint(const fs::path& out) {
  std::string s;
  for (const auto& d : run_dirs(out))
    s += "== " + (d == out ? std::string(".") : d.filename().string()) + "\n" + deterministic_columns(d / "episodes.csv");
  return s;
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("texplore_exp_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string file(const std::string& name, const std::string& text) {
    write(dir_ / name, text);
    return (dir_ / name).string();
  }
  fs::path dir_;
};

// Starts texplore in the background; its output goes to `log`.
inline pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    setenv("TEXPLORE_PLUGIN_PATH", "", 1);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(TEXPLORE_EXE));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(TEXPLORE_EXE, argv.data());
    _exit(127);
  }
  return pid;
}

inline int wait_exit(pid_t pid, int* signal_out = nullptr) {
  int st = 0;
  waitpid(pid, &st, 0);
  if (signal_out) *signal_out = WIFSIGNALED(st) ? WTERMSIG(st) : 0;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline size_t trial_files(const fs::path& trials) {
  size_t n = 0;
  if (!fs::exists(trials)) return 0;
  for (const auto& e : fs::directory_iterator(trials))
    if (e.path().extension() == ".csv") ++n;
  return n;
}

// Waits (up to two minutes: never a timing assertion) until `n` trials are saved.
inline bool wait_for_trials(const fs::path& trials, size_t n) {
  for (int i = 0; i < 2400; ++i) {
    if (trial_files(trials) >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

inline bool have_program(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace txtest
