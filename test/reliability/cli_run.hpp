// Runs the texplore executable for the reliability tests: its exit status (or
// -1 when a signal ended it) and everything it wrote.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace reliability {

struct CliRun {
  int status = -1;  // exit code; -1 when a signal ended the process
  int signal = 0;
  std::string output;
};

inline CliRun run_texplore(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string("TEXPLORE_PLUGIN_PATH= ") + TEXPLORE_EXE + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) r.output.append(buf, n);
  const int st = pclose(p);
  if (WIFEXITED(st)) r.status = WEXITSTATUS(st);
  // popen's shell reports a signal that ended its child as 128 + signal.
  if (r.status > 128) r.signal = r.status - 128;
  if (WIFSIGNALED(st)) r.signal = WTERMSIG(st);
  return r;
}

inline bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace reliability
