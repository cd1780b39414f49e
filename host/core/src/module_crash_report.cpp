#include "module_crash_report.h"

#include <dlfcn.h>
#include <signal.h>
#include <string.h>
#include <ucontext.h>
#include <unistd.h>

#include <mutex>

namespace planner::host {
namespace {

thread_local const ModuleCallScope* tCurrent = nullptr;
thread_local const char* tModule = nullptr;
thread_local const char* tWhat = nullptr;

constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT};
struct sigaction gPrevious[NSIG];

// Async-signal-safe appending into a fixed buffer.
struct Line {
    char text[768];
    size_t n = 0;
    void add(const char* s) {
        while (s && *s && n + 1 < sizeof text) text[n++] = *s++;
    }
};

const char* signalText(int sig) {
    switch (sig) {
        case SIGSEGV: return "a segmentation fault";
        case SIGBUS: return "a bus error";
        case SIGILL: return "an illegal instruction";
        case SIGFPE: return "an arithmetic exception";
        case SIGABRT: return "an abort";
    }
    return "a signal";
}

void* faultingAddress(void* context) {
    auto* uc = static_cast<ucontext_t*>(context);
#if defined(__x86_64__)
    return reinterpret_cast<void*>(uc->uc_mcontext.gregs[REG_RIP]);
#elif defined(__aarch64__)
    return reinterpret_cast<void*>(uc->uc_mcontext.pc);
#else
    (void)uc;
    return nullptr;
#endif
}

void onCrash(int sig, siginfo_t* info, void* context) {
    Line line;
    line.add("planner: ");
    if (tModule) {
        line.add("module '");
        line.add(tModule);
        line.add("' crashed with ");
        line.add(signalText(sig));
        line.add(" in ");
        line.add(tWhat);
    } else {
        line.add("crashed with ");
        line.add(signalText(sig));
    }
    Dl_info where{};
    if (void* pc = faultingAddress(context); pc && dladdr(pc, &where) && where.dli_fname) {
        line.add(" (in code of ");
        const char* slash = strrchr(where.dli_fname, '/');
        line.add(slash ? slash + 1 : where.dli_fname);
        line.add(")");
    }
    line.add("\n");
    [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, line.text, line.n);
    // Hand the crash on: a fault returns to the faulting instruction, which faults again into
    // the previous handler; a sent signal (abort, kill) is raised again.
    sigaction(sig, &gPrevious[sig], nullptr);
    if (info == nullptr || info->si_code <= 0) raise(sig);
}

}  // namespace

ModuleCallScope::ModuleCallScope(const std::string& moduleId, const std::string& what)
    : module_(moduleId), what_(what), outer_(tCurrent) {
    tCurrent = this;
    tModule = module_.c_str();
    tWhat = what_.c_str();
}

ModuleCallScope::~ModuleCallScope() {
    tCurrent = outer_;
    tModule = outer_ ? outer_->module_.c_str() : nullptr;
    tWhat = outer_ ? outer_->what_.c_str() : nullptr;
}

void installModuleCrashReport() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (int sig : kSignals) {
            struct sigaction action {};
            action.sa_sigaction = &onCrash;
            action.sa_flags = SA_SIGINFO | SA_ONSTACK;
            sigemptyset(&action.sa_mask);
            sigaction(sig, &action, &gPrevious[sig]);
        }
    });
}

}  // namespace planner::host
