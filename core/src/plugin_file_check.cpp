#include "plugin_file_check.hpp"

#include <elf.h>
#include <fcntl.h>
#include <link.h>  // ElfW: the ELF structures of this host's word size
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace texplore::detail {
namespace {

constexpr unsigned char kHostClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
constexpr unsigned char kHostData = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;

// 0 where this file does not know the host's machine: dlopen then decides.
constexpr uint16_t host_machine() {
#if defined(__x86_64__)
  return EM_X86_64;
#elif defined(__i386__)
  return EM_386;
#elif defined(__aarch64__)
  return EM_AARCH64;
#elif defined(__arm__)
  return EM_ARM;
#elif defined(__riscv)
  return EM_RISCV;
#elif defined(__powerpc64__)
  return EM_PPC64;
#elif defined(__s390x__)
  return EM_S390;
#else
  return 0;
#endif
}

std::string machine_name(uint16_t m) {
  switch (m) {
    case EM_X86_64: return "x86-64";
    case EM_386: return "i386";
    case EM_AARCH64: return "AArch64";
    case EM_ARM: return "ARM";
    case EM_RISCV: return "RISC-V";
    case EM_PPC64: return "PowerPC 64";
    case EM_PPC: return "PowerPC";
    case EM_S390: return "s390";
    case EM_MIPS: return "MIPS";
  }
  return "ELF machine " + std::to_string(m);
}

std::string type_name(uint16_t t) {
  switch (t) {
    case ET_REL: return "a relocatable object (.o)";
    case ET_EXEC: return "an executable";
    case ET_CORE: return "a core dump";
  }
  return "ELF type " + std::to_string(t);
}

// Reads exactly `size` bytes at `offset`; false when the file has fewer.
bool read_at(int fd, void* out, size_t size, uint64_t offset) {
  auto* p = static_cast<char*>(out);
  while (size > 0) {
    const ssize_t n = ::pread(fd, p, size, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
    offset += static_cast<uint64_t>(n);
  }
  return true;
}

// "" when [offset, offset + count * entry) lies within a file of `file_size`
// bytes, else why not (`what` names the table).
std::string table_problem(const char* what, uint64_t offset, uint64_t count, uint64_t entry, uint64_t file_size) {
  // Divided, not multiplied: counts from extended numbering are not 16-bit.
  if (offset <= file_size && (entry == 0 || count <= (file_size - offset) / entry)) return "";
  return "truncated: its " + std::string(what) + " (" + std::to_string(count) + " entries at byte " +
         std::to_string(offset) + ") ends past the end of the file (" + std::to_string(file_size) + " bytes)";
}

}  // namespace

std::string plugin_file_problem(const std::string& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    return std::string("cannot open it: ") + std::strerror(err);
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    return std::string("cannot read it: ") + std::strerror(err);
  }
  if (!S_ISREG(st.st_mode)) return "not a regular file";
  const uint64_t size = static_cast<uint64_t>(st.st_size);

  unsigned char ident[EI_NIDENT] = {};
  const bool has_ident = read_at(fd, ident, sizeof(ident), 0);
  if (size < SELFMAG || std::memcmp(ident, ELFMAG, SELFMAG) != 0)
    return size == 0 ? "not an ELF file (it is empty)" : "not an ELF file (it does not start with the ELF magic number)";
  if (!has_ident) return "truncated: " + std::to_string(size) + " bytes, shorter than an ELF identification";
  if (ident[EI_CLASS] != kHostClass)
    return std::string("a ") + (ident[EI_CLASS] == ELFCLASS32 ? "32-bit" : ident[EI_CLASS] == ELFCLASS64 ? "64-bit" : "unknown-class") +
           " ELF file, this host is " + (kHostClass == ELFCLASS64 ? "64-bit" : "32-bit");
  if (ident[EI_DATA] != kHostData)
    return std::string("a ") + (ident[EI_DATA] == ELFDATA2MSB ? "big-endian" : ident[EI_DATA] == ELFDATA2LSB ? "little-endian" : "unknown-byte-order") +
           " ELF file, this host is " + (kHostData == ELFDATA2LSB ? "little-endian" : "big-endian");
  if (ident[EI_VERSION] != EV_CURRENT) return "unknown ELF version " + std::to_string(ident[EI_VERSION]);

  ElfW(Ehdr) eh{};
  if (!read_at(fd, &eh, sizeof(eh), 0))
    return "truncated: " + std::to_string(size) + " bytes, shorter than the ELF header (" +
           std::to_string(sizeof(eh)) + " bytes)";
  if (eh.e_type != ET_DYN) return type_name(eh.e_type) + ", not a shared library";
  if (host_machine() != 0 && eh.e_machine != host_machine())
    return "built for " + machine_name(eh.e_machine) + ", this host is " + machine_name(host_machine());

  // The section header table: its first entry holds the real counts when
  // they do not fit the header's 16-bit fields (ELF's extended numbering).
  uint64_t num_sections = eh.e_shnum;
  uint64_t num_segments = eh.e_phnum;
  if (eh.e_shoff != 0) {
    if (eh.e_shentsize != sizeof(ElfW(Shdr)))
      return "malformed: section header entries of " + std::to_string(eh.e_shentsize) + " bytes, expected " +
             std::to_string(sizeof(ElfW(Shdr)));
    if (eh.e_shnum == 0 || eh.e_phnum == PN_XNUM) {
      ElfW(Shdr) first{};
      if (!read_at(fd, &first, sizeof(first), eh.e_shoff))
        return table_problem("section header table", eh.e_shoff, 1, sizeof(first), size);
      if (eh.e_shnum == 0) num_sections = first.sh_size;
      if (eh.e_phnum == PN_XNUM) num_segments = first.sh_info;
    }
  } else if (eh.e_phnum == PN_XNUM) {
    return "malformed: extended program header count without a section header table";
  }

  if (num_segments == 0) return "malformed: no program headers (nothing to load)";
  if (eh.e_phentsize != sizeof(ElfW(Phdr)))
    return "malformed: program header entries of " + std::to_string(eh.e_phentsize) + " bytes, expected " +
           std::to_string(sizeof(ElfW(Phdr)));
  if (std::string p = table_problem("program header table", eh.e_phoff, num_segments, sizeof(ElfW(Phdr)), size);
      !p.empty())
    return p;
  for (uint64_t i = 0; i < num_segments; ++i) {
    ElfW(Phdr) ph{};
    if (!read_at(fd, &ph, sizeof(ph), eh.e_phoff + i * sizeof(ph)))
      return "cannot read program header " + std::to_string(i);
    if (ph.p_offset > size || ph.p_filesz > size - ph.p_offset)
      return "truncated: segment " + std::to_string(i) + " (" + std::to_string(ph.p_filesz) + " bytes at byte " +
             std::to_string(ph.p_offset) + ") ends past the end of the file (" + std::to_string(size) + " bytes)";
  }
  if (eh.e_shoff != 0) {
    if (std::string p = table_problem("section header table", eh.e_shoff, num_sections, sizeof(ElfW(Shdr)), size);
        !p.empty())
      return p;
  }
  return "";
}

}  // namespace texplore::detail
