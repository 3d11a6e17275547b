// What the ROS tests share: a rosmaster of their own on a free localhost
// port (stopped when the test ends), the texplore executable run in the
// foreground or in the background, and small file helpers.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace rostest {

namespace fs = std::filesystem;

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A folder of its own per test, removed at the end.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) {
    path = fs::temp_directory_path() / ("texplore-ros-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

inline int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  socklen_t len = sizeof(a);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

inline bool port_open(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
  ::close(fd);
  return ok;
}

// A child process with its output in a file.
class Process {
 public:
  Process() = default;
  Process(const std::vector<std::string>& argv, const fs::path& log) : log_(log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::setpgid(0, 0);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execvp(args[0], args.data());
      ::_exit(127);
    }
  }
  Process(const Process&) = delete;
  Process& operator=(Process&& o) noexcept {
    std::swap(pid_, o.pid_);
    std::swap(log_, o.log_);
    std::swap(status_, o.status_);
    return *this;
  }
  ~Process() { kill(SIGKILL); }

  // The exit code (128 + signal when a signal ended it); -1 while running
  // after `seconds`.
  int wait(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (pid_ > 0) {
      int st = 0;
      const pid_t r = ::waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        pid_ = -1;
        break;
      }
      if (std::chrono::steady_clock::now() > until) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return status_;
  }
  void signal(int sig) const {
    if (pid_ > 0) ::kill(pid_, sig);
  }
  void kill(int sig) {
    if (pid_ <= 0) return;
    ::kill(-pid_, sig);
    ::kill(pid_, sig);
    wait(5);
  }
  bool running() { return wait(0) == -1 && pid_ > 0; }
  std::string output() const { return read_file(log_); }

 private:
  pid_t pid_ = -1;
  fs::path log_;
  int status_ = -1;
};

// rosmaster --core on a free port; ROS_MASTER_URI points at it for this
// process and its children. Stopped by the destructor.
class Master {
 public:
  explicit Master(const fs::path& dir) : dir_(dir) {
    port_ = free_port();
    uri_ = "http://127.0.0.1:" + std::to_string(port_);
    ::setenv("ROS_MASTER_URI", uri_.c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::setenv("ROS_HOME", dir.c_str(), 1);
    ::setenv("ROS_LOG_DIR", (dir / "log").c_str(), 1);
    start();
  }
  ~Master() { stop(); }
  void start() {
    proc_ = Process({"rosmaster", "--core", "-p", std::to_string(port_)}, dir_ / "rosmaster.log");
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!port_open(port_) && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  void stop() { proc_.kill(SIGKILL); }
  bool up() const { return port_open(port_); }
  const std::string& uri() const { return uri_; }

 private:
  fs::path dir_;
  int port_ = 0;
  std::string uri_;
  Process proc_;
};

inline std::vector<std::string> texplore(std::vector<std::string> args) {
  args.insert(args.begin(), TEXPLORE_EXE);
  return args;
}

// `texplore ros-serve FILE` and `texplore ros-agent FILE` against each other
// for `episodes` episodes, writing under DIR/served and DIR/agent (logs
// DIR/serve.log and DIR/agent.log).
struct ServeAndLearn {
  Process serve, agent;
  ServeAndLearn(const std::string& file, const fs::path& dir, const std::string& episodes) {
    serve = Process(texplore({"ros-serve", file, "--output", (dir / "served").string(), "--episodes", episodes}),
                    dir / "serve.log");
    agent = Process(texplore({"ros-agent", file, "--output", (dir / "agent").string(), "--quiet", "--episodes",
                              episodes}),
                    dir / "agent.log");
  }
};

// The `return` column of an episodes.csv (the agent's or ros-serve's).
inline std::vector<std::string> returns_of(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::vector<std::string> out;
  if (!std::getline(in, line)) return out;
  std::vector<std::string> head;
  {
    std::stringstream h(line);
    std::string c;
    while (std::getline(h, c, ',')) head.push_back(c);
  }
  size_t col = 0;
  while (col < head.size() && head[col] != "return") ++col;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::string c;
    for (size_t i = 0; std::getline(r, c, ','); ++i)
      if (i == col) out.push_back(c);
  }
  return out;
}

// Waits until `done()` or `seconds` passed.
template <class Done>
bool eventually(Done done, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace rostest
