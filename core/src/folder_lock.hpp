// Internal: one process owns an output folder. `run`, `sweep`, `reproduce`
// and `resume` hold an advisory lock (flock) on DIR/.texplore.lock for their
// whole life; a second process is refused with the owner's pid and host,
// which the lock file holds. The kernel drops the lock when its owner dies,
// so a killed run never blocks the next one. The file is never removed:
// removing a lock file lets two processes lock two different files.
#pragma once

#include <functional>
#include <memory>
#include <string>

namespace texplore::detail {

class FolderLock {
 public:
  static constexpr const char* kFileName = ".texplore.lock";

  // Locks the existing folder `dir`. Throws tx::Error "DIR: in use by
  // texplore (pid N on HOST) ..." when another process holds it. A file
  // system without locks gets a warning through `warn` and no lock.
  static std::unique_ptr<FolderLock> acquire(const std::string& dir,
                                             const std::function<void(const std::string&)>& warn);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace texplore::detail
