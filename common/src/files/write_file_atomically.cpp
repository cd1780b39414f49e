#include "planner/files/write_file_atomically.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace planner::files {
namespace {

std::string folderOf(const std::string& path) {
    const std::string folder = std::filesystem::path(path).parent_path().string();
    return folder.empty() ? "." : folder;
}

}  // namespace

std::string describeWriteError(int error) {
    if (error == ENOSPC || error == EDQUOT) return std::string("the disk is full (") + std::strerror(error) + ")";
    return std::strerror(error);
}

void syncFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int saved = errno;
        if (fd >= 0) ::close(fd);
        throw FileWriteError(path + ": cannot flush to disk (" + describeWriteError(saved) + ")", saved);
    }
    ::close(fd);
}

void syncFolder(const std::string& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        const int saved = errno;
        throw FileWriteError(folder + ": cannot open the folder to flush it (" + describeWriteError(saved) + ")", saved);
    }
    // EINVAL: a file system that does not sync folders (some network ones); nothing to do there.
    if (::fsync(fd) != 0 && errno != EINVAL) {
        const int saved = errno;
        ::close(fd);
        throw FileWriteError(folder + ": cannot flush the folder to disk (" + describeWriteError(saved) + ")", saved);
    }
    ::close(fd);
}

unsigned processUmask() {
    // Linux states it in /proc/self/status ("Umask:\t0022"); elsewhere (or an old kernel) it is read
    // once, the only way there is, by setting it and back.
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("Umask:", 0) == 0) return static_cast<unsigned>(std::stoul(line.substr(6), nullptr, 8));
    static const unsigned once = [] {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        return static_cast<unsigned>(mask);
    }();
    return once;
}

void writeFileAtomically(const std::string& path, std::string_view bytes, const AtomicWriteOptions& options) {
    std::vector<char> name(path.begin(), path.end());
    const std::string suffix = ".tmp-XXXXXX";
    name.insert(name.end(), suffix.begin(), suffix.end());
    name.push_back('\0');
    const int fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd < 0) {
        const int saved = errno;
        throw FileWriteError(path + ": cannot create a temporary file beside it (" + describeWriteError(saved) + ")", saved);
    }
    const std::string temporary(name.data());
    bool open = true;
    auto fail = [&](const std::string& step) {
        const int saved = errno;
        if (open) ::close(fd);
        ::unlink(temporary.c_str());
        throw FileWriteError(path + ": " + step + ": " + describeWriteError(saved) + "; the previous file is untouched", saved);
    };
    if (::fchmod(fd, static_cast<mode_t>(options.mode & ~processUmask())) != 0) fail("cannot set permissions");
    std::size_t done = 0;
    while (done < bytes.size()) {
        const std::size_t chunk = std::min<std::size_t>(bytes.size() - done, std::size_t(1) << 20);
        const long n = options.write ? options.write(fd, bytes.data() + done, chunk)
                                     : static_cast<long>(::write(fd, bytes.data() + done, chunk));
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("cannot write");
        }
        if (n == 0) {
            errno = ENOSPC;  // write(2) that makes no progress: the device takes no more
            fail("cannot write");
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) fail("cannot flush to disk");
    open = false;
    if (::close(fd) != 0) fail("cannot close");
    if (::rename(temporary.c_str(), path.c_str()) != 0) fail("cannot replace");
    syncFolder(folderOf(path));
}

}  // namespace planner::files
