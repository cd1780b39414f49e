#include "planner/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace planner {
namespace {

std::string typeName(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a plain file";
}

std::string megabytes(std::uint64_t bytes) {
    return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MB";
}

void checkStat(const std::string& path, const struct stat& st, std::uint64_t maxBytes, const std::string& kind) {
    if (!S_ISREG(st.st_mode)) throw FileReadError(path + ": is " + typeName(st.st_mode) + ", not a regular file");
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size > maxBytes)
        throw FileReadError(path + ": is " + std::to_string(size) + " bytes, more than a " + kind + " may be (" +
                            megabytes(maxBytes) + ")");
}

std::string openError(const std::string& path) {
    if (errno == ENOENT) return path + ": no such file";
    return path + ": cannot be opened (" + std::strerror(errno) + ")";
}

struct Fd {
    int fd;
    ~Fd() { if (fd >= 0) ::close(fd); }
};

}  // namespace

void checkRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& kind) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw FileReadError(openError(path));
    checkStat(path, st, maxBytes, kind);
}

std::string readRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& kind) {
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
    Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (file.fd < 0) throw FileReadError(openError(path));
    struct stat st {};
    if (::fstat(file.fd, &st) != 0) throw FileReadError(path + ": " + std::strerror(errno));
    checkStat(path, st, maxBytes, kind);
    std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw FileReadError(path + ": cannot be read (" + std::strerror(errno) + ")");
        if (n == 0) throw FileReadError(path + ": became shorter while being read");
        done += static_cast<std::size_t>(n);
    }
    char extra;
    ssize_t more;
    do more = ::read(file.fd, &extra, 1);
    while (more < 0 && errno == EINTR);
    if (more > 0) throw FileReadError(path + ": grew while being read");
    return bytes;
}

}  // namespace planner
