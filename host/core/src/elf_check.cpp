#include "elf_check.h"

#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>

namespace planner::host {

std::string whyNotALoadableLibrary(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return {};  // dlopen will say why
    struct stat st {};
    Elf64_Ehdr header{};
    const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    const ssize_t n = regular ? ::read(fd, &header, sizeof header) : 0;
    ::close(fd);
    if (!regular) return "it is not a regular file";
    if (n < static_cast<ssize_t>(EI_NIDENT) || std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0)
        return "it is not a shared library (not an ELF file)";
    if (header.e_ident[EI_CLASS] != ELFCLASS64) return "it is not a 64-bit shared library";
    if (n < static_cast<ssize_t>(sizeof header)) return "it is not a shared library (its ELF header is cut short)";
    const unsigned char data = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;
    if (header.e_ident[EI_DATA] != data) return "it is built for a machine of the other byte order";
    if (header.e_type == ET_EXEC) return "it is a program, not a shared library";
    if (header.e_type != ET_DYN) return "it is not a shared library (ELF type " + std::to_string(header.e_type) + ")";
#if defined(__x86_64__)
    constexpr unsigned machine = EM_X86_64;
#elif defined(__aarch64__)
    constexpr unsigned machine = EM_AARCH64;
#else
    constexpr unsigned machine = 0;
#endif
    if (machine != 0 && header.e_machine != machine)
        return "it is built for another processor (ELF machine " + std::to_string(header.e_machine) + ")";
    if (header.e_phentsize != sizeof(Elf64_Phdr) || header.e_phnum == 0 ||
        header.e_phoff > static_cast<std::uint64_t>(st.st_size) ||
        header.e_phnum * sizeof(Elf64_Phdr) > static_cast<std::uint64_t>(st.st_size) - header.e_phoff)
        return "it is not a valid shared library (its ELF program headers are damaged)";
    return {};
}

}  // namespace planner::host
