#include "contained_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>

#include "cli.h"
#include "planner/host/child_process.h"
#include "planner/host/module_call_notes.h"

namespace planner::cli {
namespace {

// Lines on the pipe, child to parent: "print JSON", "text JSON-STRING", "module ID", and the module-call notes of
// module_call_notes.h ("enter ID\tWHAT", "leave", "crash TEXT").
const char* signalName(int sig) {
    switch (sig) {
        case SIGSEGV: return "SIGSEGV (a segmentation fault)";
        case SIGBUS: return "SIGBUS (a bus error)";
        case SIGILL: return "SIGILL (an illegal instruction)";
        case SIGFPE: return "SIGFPE (an arithmetic exception)";
        case SIGABRT: return "SIGABRT (an abort)";
        case SIGKILL: return "SIGKILL";
        case SIGTERM: return "SIGTERM";
        case SIGINT: return "SIGINT";
    }
    return "a signal";
}

// The child's process group, for the signal forwarder: Ctrl-C reaches only the parent (the
// terminal's foreground group), which passes it on.
volatile sig_atomic_t gChildGroup = 0;
volatile sig_atomic_t gForwarded = 0;

void forward(int sig) {
    gForwarded = sig;
    if (gChildGroup > 0) kill(-static_cast<pid_t>(gChildGroup), sig);
}

// What the parent learns from the pipe.
struct Heard {
    std::string module;      // the run's module id
    std::string callModule;  // the module call the main thread is in: its module and
    std::string call;        // what it is ("its command 'cli.plan'"), or ""
    std::string crash;       // the module's crash report line, or ""
};

void hear(const std::string& line, Heard& heard) {
    if (line.rfind("print ", 0) == 0) {
        // Only whole values reach stdout; the child printed them compact, we print them as before.
        const Json value = Json::parse(line.substr(6), nullptr, false);
        if (!value.is_discarded()) std::cout << value.dump(2) << std::endl;
    } else if (line.rfind("text ", 0) == 0) {
        // Text asked for on stdout (--help, --xml): sent as a JSON string, printed as it is.
        const Json value = Json::parse(line.substr(5), nullptr, false);
        if (value.is_string()) std::cout << value.get<std::string>() << std::flush;
    } else if (line.rfind("module ", 0) == 0) {
        heard.module = line.substr(7);
    } else if (line.rfind("enter ", 0) == 0) {
        const std::string rest = line.substr(6);
        const auto tab = rest.find('\t');
        if (tab != std::string::npos) {
            heard.callModule = rest.substr(0, tab);
            heard.call = rest.substr(tab + 1);
        }
    } else if (line == "leave") {
        heard.call.clear();
    } else if (line.rfind("crash ", 0) == 0) {
        heard.crash = line.substr(6);
    }
}

}  // namespace

void ChildChannel::print(const Json& value) const { host::writeWholeLine(fd_, "print " + value.dump()); }

void ChildChannel::printText(const std::string& text) const { host::writeWholeLine(fd_, "text " + Json(text).dump()); }

void ChildChannel::moduleOpened(const std::string& id) const { host::writeWholeLine(fd_, "module " + id); }

int runContained(double timeoutSeconds, const std::function<int(const ChildChannel&)>& job) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("cannot start a process: ") + std::strerror(errno));
    if (pid == 0) {
        // A parent killed outright (kill -9) takes the run with it, as before the child existed.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(kExitInternal);
        setpgid(0, 0);
        ::close(fds[0]);
        dup2(STDERR_FILENO, STDOUT_FILENO);  // a module's printf never mixes into the JSON on stdout
        host::setModuleCallNoteFd(fds[1]);
        const int code = job(ChildChannel(fds[1]));
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        _exit(code);  // not the static destructors of the module libraries
    }
    setpgid(pid, pid);  // also here, whichever of the two runs first
    ::close(fds[1]);
    fcntl(fds[0], F_SETFL, O_NONBLOCK);
    gChildGroup = pid;
    struct sigaction forwarding {}, previous[3];
    forwarding.sa_handler = &forward;
    sigemptyset(&forwarding.sa_mask);
    const int forwardedSignals[3] = {SIGINT, SIGTERM, SIGHUP};
    for (int i = 0; i < 3; ++i) {
        // An ignored signal (a background job's SIGINT, nohup's SIGHUP) stays ignored, as in the child.
        sigaction(forwardedSignals[i], nullptr, &previous[i]);
        if (previous[i].sa_handler != SIG_IGN) sigaction(forwardedSignals[i], &forwarding, nullptr);
    }

    // Until the child exits or the time is up (child_process.h); whole lines of the pipe are heard as they come.
    Heard heard;
    std::string buffer;
    auto take = [&](const char* data, std::size_t size) {
        buffer.append(data, size);
        for (std::size_t end; (end = buffer.find('\n')) != std::string::npos;) {
            hear(buffer.substr(0, end), heard);
            buffer.erase(0, end + 1);
        }
    };
    const host::ChildEnd end = host::awaitChildGroup(pid, timeoutSeconds, {{fds[0], take}}, 100);
    const bool timedOut = end.timedOut;
    const int status = end.status;
    ::close(fds[0]);
    gChildGroup = 0;
    for (int i = 0; i < 3; ++i) sigaction(forwardedSignals[i], &previous[i], nullptr);

    const std::string id = heard.call.empty() ? heard.module : heard.callModule;
    const std::string module = id.empty() ? std::string("the module") : "module '" + id + "'";
    const std::string in = heard.call.empty() ? std::string() : " in " + heard.call;
    if (timedOut) {
        std::ostringstream seconds;
        seconds << timeoutSeconds;
        std::cerr << "planner-cli: " << module << " did not finish within " << seconds.str() << " s"
                  << (in.empty() ? "" : " (it was" + in + ")") << "; the run was stopped (--timeout-s SECONDS sets the limit)\n";
        return kExitInternal;
    }
    if (gForwarded != 0 && WIFSIGNALED(status) && WTERMSIG(status) == gForwarded) {
        std::cerr << "planner-cli: interrupted by " << signalName(gForwarded) << "; the run was stopped\n";
        return 128 + gForwarded;
    }
    if (!heard.crash.empty() || WIFSIGNALED(status)) {
        // The crash report names the module and its call; without one (a crash outside any
        // module call, or a sanitizer's exit) the signal and the call the main thread was in do.
        std::string what =
            !heard.crash.empty() ? heard.crash : module + " crashed with " + signalName(WTERMSIG(status)) + in;
        const std::string anonymous = "a module crashed";  // on a thread of its own: the run's module
        if (what.rfind(anonymous, 0) == 0 && !heard.module.empty())
            what = "module '" + heard.module + "' crashed" + what.substr(anonymous.size());
        std::cerr << "planner-cli: " << what << "; the run was stopped\n";
        return kExitInternal;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : kExitInternal;
}

}  // namespace planner::cli
