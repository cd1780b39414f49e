#pragma once
// Waiting for a child process that may hang, crash or leave processes behind: one
// implementation for every host-side runner of untrusted code (planner-cli's contained run,
// the module probe). The caller starts the child (fork or posix_spawn) as the leader of its
// own process group and keeps the read ends of its pipes non-blocking.
#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace planner::host {

// A pipe from the child (its read end, O_NONBLOCK) and what to do with the bytes read from it.
// `take` sees every byte that arrives; a cap on what is kept is the caller's.
struct ChildStream {
    int fd = -1;
    std::function<void(const char* data, std::size_t size)> take;
};

struct ChildEnd {
    bool timedOut = false;  // the time was up before the child exited
    int status = 0;         // waitpid's status of the child (after a timeout: killed by SIGKILL)
};

// Until `pid` exits or `timeoutSeconds` pass, reads `streams` as data arrives (polling at most
// every `pollMillis` ms while a stream is open, a tenth of that once all are at end of file).
// Not until end of file: a process the child started may hold a pipe open for ever, and a
// child printing without end cannot keep the caller from its deadline (at most 64 KiB a
// stream between two looks at the clock). Then reads what is left, kills the child's whole
// process group (the child at a timeout, and whatever it left running) and reaps the child.
// The exit is seen without reaping (WNOWAIT), so the group's id cannot be reused before the kill.
ChildEnd awaitChildGroup(pid_t pid, double timeoutSeconds, const std::vector<ChildStream>& streams, int pollMillis);

// Writes `line` and a newline to `fd` whole, through EINTR; stops at an error (a reader that is
// gone). Async-signal-safe enough for a forked child.
void writeWholeLine(int fd, const std::string& line);

}  // namespace planner::host
