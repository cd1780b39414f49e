// Atomic replacement: the new content goes to a temporary file in the same folder (same file
// system, so rename is atomic), is flushed to disk, then renamed over the target. A crash or a
// full disk leaves either the old file or the new one, never half of one.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "mesh_io_detail.h"

namespace planner::io::detail {

void writeFileAtomically(const std::string& path, const std::string& bytes) {
    std::vector<char> tempName(path.begin(), path.end());
    const std::string suffix = ".tmp-XXXXXX";
    tempName.insert(tempName.end(), suffix.begin(), suffix.end());
    tempName.push_back('\0');
    const int fd = ::mkstemp(tempName.data());
    if (fd < 0)
        throw MeshFileError(path + ": cannot create a temporary file beside it (" + std::strerror(errno) + ")");
    const std::string temp(tempName.data());
    auto failWith = [&](const std::string& what) {
        const int saved = errno;
        ::close(fd);
        ::unlink(temp.c_str());
        throw MeshFileError(path + ": " + what + " (" + std::strerror(saved) + ")");
    };
    // mkstemp makes the file private (0600); a mesh is an ordinary document.
    if (::fchmod(fd, 0644) != 0) failWith("cannot set permissions");
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            failWith("cannot write");
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) failWith("cannot flush to disk");
    if (::close(fd) != 0) {
        const int saved = errno;
        ::unlink(temp.c_str());
        throw MeshFileError(path + ": cannot close (" + std::strerror(saved) + ")");
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const int saved = errno;
        ::unlink(temp.c_str());
        throw MeshFileError(path + ": cannot replace (" + std::strerror(saved) + ")");
    }
    // Make the rename itself durable.
    std::string folder = std::filesystem::path(path).parent_path().string();
    if (folder.empty()) folder = ".";
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

}  // namespace planner::io::detail
