#include "module_crash_report.h"

#include <dlfcn.h>
#include <errno.h>
#include <signal.h>
#include <string.h>
#include <ucontext.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>

#include "planner/host/module_call_notes.h"

namespace planner::host {
namespace {

std::atomic<int> gNoteFd{-1};

// A whole line to the notes pipe, as one write when it fits the pipe's atomic size. Async-signal-safe.
void writeNote(const char* text, size_t n) {
    const int fd = gNoteFd.load();
    while (fd >= 0 && n > 0) {
        const ssize_t done = ::write(fd, text, n);
        if (done < 0 && errno == EINTR) continue;
        if (done <= 0) return;
        text += done;
        n -= static_cast<size_t>(done);
    }
}

thread_local const ModuleCallScope* tCurrent = nullptr;
thread_local const char* tModule = nullptr;
thread_local const char* tWhat = nullptr;

constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT};
struct sigaction gPrevious[NSIG];

// The module libraries opened so far (never removed: a handler may read them at any time).
constexpr int kMaxLibraries = 64;
std::atomic<const char*> gLibraries[kMaxLibraries];
std::atomic<int> gLibraryCount{0};

bool isModuleLibrary(const char* file) {
    const int n = std::min(gLibraryCount.load(), kMaxLibraries);
    for (int i = 0; i < n; ++i)
        if (const char* known = gLibraries[i].load(); known && strcmp(known, file) == 0) return true;
    return false;
}

// Async-signal-safe appending into a fixed buffer.
struct Line {
    char text[768] = {};
    size_t n = 0;
    void add(const char* s) {
        while (s && *s && n + 1 < sizeof text) text[n++] = *s++;
        text[n] = '\0';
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

void report(int sig, const char* file);

void onCrash(int sig, siginfo_t* info, void* context) {
    Dl_info where{};
    void* pc = faultingAddress(context);
    const bool located = pc && dladdr(pc, &where) && where.dli_fname;
    // Outside a module call only a crash in a module's own code is the module's to report.
    if (tModule || (located && isModuleLibrary(where.dli_fname))) report(sig, located ? where.dli_fname : nullptr);
    // Hand the crash on: a fault returns to the faulting instruction, which faults again into
    // the previous handler; a sent signal (abort, kill) is raised again.
    sigaction(sig, &gPrevious[sig], nullptr);
    if (info == nullptr || info->si_code <= 0) raise(sig);
}

}  // namespace

void registerModuleLibrary(const std::string& path) {
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    if (isModuleLibrary(path.c_str())) return;
    const int slot = gLibraryCount.fetch_add(1);
    if (slot < kMaxLibraries) gLibraries[slot] = strdup(path.c_str());
}

namespace {

void report(int sig, const char* file) {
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
        line.add("a module crashed with ");
        line.add(signalText(sig));
    }
    if (file) {
        line.add(" (in code of ");
        const char* slash = strrchr(file, '/');
        line.add(slash ? slash + 1 : file);
        line.add(")");
    }
    line.add("\n");
    [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, line.text, line.n);
    Line note;
    note.add("crash ");
    note.add(line.text + 9);  // without "planner: "
    writeNote(note.text, note.n);
}

}  // namespace

ModuleCallScope::ModuleCallScope(const std::string& moduleId, const std::string& what)
    : module_(moduleId), what_(what), outer_(tCurrent) {
    tCurrent = this;
    tModule = module_.c_str();
    tWhat = what_.c_str();
    if (outer_ == nullptr && gNoteFd.load() >= 0) {
        std::string note = "enter " + module_ + "\t" + what_;
        std::replace(note.begin(), note.end(), '\n', ' ');  // one line, whatever a command is called
        note += "\n";
        writeNote(note.data(), note.size());
    }
}

ModuleCallScope::~ModuleCallScope() {
    tCurrent = outer_;
    tModule = outer_ ? outer_->module_.c_str() : nullptr;
    tWhat = outer_ ? outer_->what_.c_str() : nullptr;
    if (outer_ == nullptr) writeNote("leave\n", 6);
}

void setModuleCallNoteFd(int fd) { gNoteFd = fd; }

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
