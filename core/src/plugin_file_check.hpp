// Internal: what the loader checks in a plugin file before dlopen. The
// dynamic loader maps a library's segments as its headers describe them, so
// a file cut short (a copy interrupted, a full disk) makes it touch pages past
// the end of the file and the host dies of SIGBUS; a file from another
// machine or word size is refused more clearly here than by dlerror().
#pragma once

#include <string>

namespace texplore::detail {

// Empty when `file` is an ELF shared library for this host whose headers,
// program headers (every segment's bytes in the file) and section header
// table all lie within the file; otherwise the cause, e.g. "truncated: ...".
// Says nothing about symbols or dependencies: dlopen still decides those.
std::string plugin_file_problem(const std::string& file);

}  // namespace texplore::detail
