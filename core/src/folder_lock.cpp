#include "folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "texplore/sdk/error.hpp"

namespace texplore::detail {
namespace {

std::string owner_text() {
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) std::strcpy(host, "localhost");
  return "pid " + std::to_string(::getpid()) + " on " + host;
}

// What the owner wrote into the lock file, on one line.
std::string read_owner(int fd) {
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  const size_t end = s.find('\n');
  if (end != std::string::npos) s.resize(end);
  return s.empty() ? "pid unknown" : s;
}

}  // namespace

std::unique_ptr<FolderLock> FolderLock::acquire(const std::string& dir,
                                                const std::function<void(const std::string&)>& warn) {
  const std::string path = dir + "/" + kFileName;
  // Close-on-exec: a program texplore starts (gnuplot) must not hold it.
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw tx::Error(TX_ERR_STATE, path + ": cannot create the lock file: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    if (e == EWOULDBLOCK) {
      const std::string owner = read_owner(fd);
      ::close(fd);
      throw tx::Error(TX_ERR_STATE, dir + ": in use by another texplore process (" + owner + ", which holds " +
                                        path + "); wait until it ends or stop it, then try again");
    }
    // Some network file systems offer no locks: go on, but say so.
    if (warn)
      warn("texplore: warning: " + path + ": cannot lock the folder (" + std::strerror(e) +
           "); make sure no other texplore process writes to it");
    return std::unique_ptr<FolderLock>(new FolderLock(fd));
  }
  // Written over the previous owner's note, then cut to length, so a reader
  // never finds the file empty. Should it fail, the lock holds all the same;
  // only another process's refusal would lack the pid.
  const std::string owner = owner_text() + "\n";
  if (::pwrite(fd, owner.data(), owner.size(), 0) == static_cast<ssize_t>(owner.size()))
    (void)!::ftruncate(fd, static_cast<off_t>(owner.size()));
  return std::unique_ptr<FolderLock>(new FolderLock(fd));
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace texplore::detail
