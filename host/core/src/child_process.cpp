#include "planner/host/child_process.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>

namespace planner::host {
namespace {

enum class StreamState { Closed, Empty, More };

// Reads what is there, at most 64 KiB (16 reads of 4 KiB); names of this file are unique in
// planner_host_core (unity build).
StreamState readChildStreamOnce(const ChildStream& stream) {
    char buffer[4096];
    for (int reads = 0; reads < 16; ++reads) {
        const ssize_t n = ::read(stream.fd, buffer, sizeof buffer);
        if (n > 0) {
            stream.take(buffer, static_cast<std::size_t>(n));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        return n < 0 ? StreamState::Empty : StreamState::Closed;  // EAGAIN: nothing more now; 0: end of file
    }
    return StreamState::More;  // the caller looks at its clock first
}

}  // namespace

ChildEnd awaitChildGroup(pid_t pid, double timeoutSeconds, const std::vector<ChildStream>& streams, int pollMillis) {
    ChildEnd end;
    std::vector<bool> open(streams.size(), true);
    std::vector<pollfd> pfds(streams.size());
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    for (;;) {
        siginfo_t info{};
        if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid) break;
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            end.timedOut = true;
            break;
        }
        // All ends closed: the exit is near, poll only for it.
        bool anyOpen = false;
        for (std::size_t i = 0; i < streams.size(); ++i) {
            pfds[i] = pollfd{open[i] ? streams[i].fd : -1, POLLIN, 0};
            anyOpen = anyOpen || open[i];
        }
        const long long wait = anyOpen ? pollMillis : std::max(1, pollMillis / 10);
        poll(pfds.data(), static_cast<nfds_t>(pfds.size()), static_cast<int>(std::min<long long>(left.count(), wait)));
        for (std::size_t i = 0; i < streams.size(); ++i)
            if (open[i]) open[i] = readChildStreamOnce(streams[i]) != StreamState::Closed;
    }
    // What is left in the pipes (at most 1 MiB a stream: a process left behind may still print).
    for (std::size_t i = 0; i < streams.size(); ++i)
        for (int calls = 0; calls < 16 && readChildStreamOnce(streams[i]) == StreamState::More; ++calls) {
        }
    kill(-pid, SIGKILL);
    while (waitpid(pid, &end.status, 0) < 0 && errno == EINTR) {
    }
    return end;
}

void writeWholeLine(int fd, const std::string& line) {
    const std::string l = line + "\n";
    std::size_t done = 0;
    while (done < l.size()) {
        const ssize_t n = ::write(fd, l.data() + done, l.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        done += static_cast<std::size_t>(n);
    }
}

}  // namespace planner::host
