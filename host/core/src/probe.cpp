// Checking a module library without trusting it: the lifecycle runs in a child process.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <vector>

#include <cstring>
#include <filesystem>
#include <sstream>

#include "planner/host/child_process.h"
#include "planner/json.h"
#include "probe_protocol.h"

namespace planner::host {
namespace fs = std::filesystem;
namespace {

// The services a probed module gets: enough to create it, nothing that keeps state.
struct ProbeHost {
    static void log(void*, int, const char*) {}
    static void postEvent(void*, const char*) {}
    static void requestMainThread(void*) {}
    static void list(void*, void* ctx, PlannerReplyFn reply) { reply(ctx, 1, "[]"); }
    static int get(void*, const char*, void*, void (*)(void*, const PlannerMeshView*, const char*)) { return 0; }
    static void add(void*, const char*, const PlannerMeshView*, const char*, void* ctx, PlannerReplyFn reply) {
        reply(ctx, 0, "{\"error\":\"the probe has no model store\"}");
    }
    static int remove(void*, const char*) { return 0; }
    static const void* getInterface(void*, const char* id) {
        static const PlannerModelStoreV1 store{&list, &get, &add, &remove};
        return std::strcmp(id, PLANNER_IFACE_MODEL_STORE_V1) == 0 ? &store : nullptr;
    }
};

std::string signalName(int sig) {
    const char* text = strsignal(sig);
    return std::string(text ? text : "signal") + " (signal " + std::to_string(sig) + ")";
}

std::string probeExecutable() {
    if (const char* env = std::getenv("PLANNER_MODULE_PROBE")) return env;
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    const fs::path probe = self.parent_path() / "planner-module-probe";
    return fs::exists(probe, ec) ? probe.string() : std::string();
}

}  // namespace

int probeInThisProcess(const std::string& libraryPath, const std::function<void(const std::string&)>& line) {
    Json result{{"ok", false}};
    auto finish = [&](const std::string& message) {
        if (!message.empty()) result["message"] = message;
        line("result " + result.dump());
        return result["ok"].get<bool>() ? 0 : 1;
    };
    line("stage open");
    std::string error;
    auto library = ModuleLibrary::open(libraryPath, error);
    if (!library) return finish(error);
    const ModuleDescriptor& d = library->descriptor();
    result["descriptor"] = {{"id", d.id}, {"name", d.name}, {"version", d.version}, {"abi_version", d.abiVersion},
                            {"description", d.description}, {"panel_dir", d.panelDir}};
    const std::string who = fs::path(libraryPath).filename().string() + " (" + d.id + ")";
    const PlannerHostV1 host{negotiatedAbiVersion(library->entry().abi_version), nullptr, &ProbeHost::log, &ProbeHost::postEvent,
                             &ProbeHost::requestMainThread, &ProbeHost::getInterface};
    for (int round = 1; round <= 2; ++round) {
        line("stage create");
        void* instance = nullptr;
        try {
            instance = library->entry().create(&host);
        } catch (const std::exception& e) {
            return finish(who + " was refused: create threw '" + e.what() + "'");
        } catch (...) {
            return finish(who + " was refused: create threw an exception");
        }
        if (instance == nullptr) return finish(who + " was refused: create returned no instance");
        line("stage list-commands");
        const auto* commands =
            static_cast<const PlannerCommandsV1*>(library->entry().get_interface(instance, PLANNER_IFACE_COMMANDS_V1));
        if (commands == nullptr || commands->list == nullptr || commands->call == nullptr) {
            library->entry().destroy(instance);
            return finish(who + " was refused: it does not offer " PLANNER_IFACE_COMMANDS_V1);
        }
        std::string listed;
        commands->list(instance, &listed, [](void* ctx, int, const char* json) { *static_cast<std::string*>(ctx) = json ? json : ""; });
        const Json parsed = Json::parse(listed, nullptr, false);
        if (!parsed.is_array()) {
            library->entry().destroy(instance);
            return finish(who + " was refused: its command list is not a JSON array");
        }
        result["commands"] = parsed;
        line("stage destroy");
        library->entry().destroy(instance);
    }
    result["ok"] = true;
    return finish({});
}

namespace {

// The last few lines a library printed, for a refusal message.
std::string tail(const std::string& output) {
    std::string text = output.size() > 300 ? "..." + output.substr(output.size() - 300) : output;
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    for (char& c : text)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    return text;
}

struct Pipe {
    int read = -1, write = -1;
    bool open() {
        int fds[2];
        if (pipe2(fds, O_CLOEXEC) != 0) return false;
        read = fds[0];
        // Above the standard descriptors, so dup2 onto kVerdictFd always makes a new one.
        write = fcntl(fds[1], F_DUPFD_CLOEXEC, 10);
        ::close(fds[1]);
        return write >= 0;
    }
    void closeRead() { if (read >= 0) ::close(read), read = -1; }
    void closeWrite() { if (write >= 0) ::close(write), write = -1; }
    ~Pipe() { closeRead(); closeWrite(); }
};

}  // namespace

ProbeResult probeOutOfProcess(const std::string& libraryPath, double timeoutSeconds) {
    ProbeResult out;
    out.descriptor.path = libraryPath;
    const std::string who = fs::path(libraryPath).filename().string();
    // Two channels: the verdict on a pipe only the probe writes (fd kVerdictFd in the child),
    // and the library's own stdout and stderr on another. A module that prints a result line
    // prints it into the second, where it is only text.
    Pipe verdict, output;
    if (!verdict.open() || !output.open()) {
        out.message = who + " was not checked: no pipe (" + std::strerror(errno) + ")";
        return out;
    }
    const std::string probe = probeExecutable();
    pid_t pid = -1;
    if (!probe.empty()) {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_adddup2(&actions, output.write, STDOUT_FILENO);
        posix_spawn_file_actions_adddup2(&actions, output.write, STDERR_FILENO);
        posix_spawn_file_actions_adddup2(&actions, verdict.write, kVerdictFd);
        posix_spawnattr_t attributes;
        posix_spawnattr_init(&attributes);
        // Its own process group, so a timeout kills whatever the library started too.
        posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
        posix_spawnattr_setpgroup(&attributes, 0);
        sigset_t none, defaults;
        sigemptyset(&none);
        posix_spawnattr_setsigmask(&attributes, &none);
        sigemptyset(&defaults);
        for (int sig : {SIGPIPE, SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, sig);
        posix_spawnattr_setsigdefault(&attributes, &defaults);
        const std::string fdText = std::to_string(kVerdictFd);
        std::vector<char*> argv{const_cast<char*>(probe.c_str()), const_cast<char*>("--verdict-fd"),
                                const_cast<char*>(fdText.c_str()), const_cast<char*>(libraryPath.c_str()), nullptr};
        const int failed = posix_spawn(&pid, probe.c_str(), &actions, &attributes, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attributes);
        if (failed != 0) {
            out.message = who + " was not checked: cannot start " + probe + " (" + std::strerror(failed) + ")";
            return out;
        }
    } else {
        // No probe executable beside us: probe in a forked child of this process.
        pid = fork();
        if (pid < 0) {
            out.message = who + " was not checked: cannot start a process (" + std::strerror(errno) + ")";
            return out;
        }
        if (pid == 0) {
            setpgid(0, 0);
            dup2(output.write, STDOUT_FILENO);
            dup2(output.write, STDERR_FILENO);
            const int fd = verdict.write;
            _exit(probeInThisProcess(libraryPath, [fd](const std::string& text) { writeWholeLine(fd, text); }));
        }
        setpgid(pid, pid);  // also here, whichever of the two runs first
    }
    verdict.closeWrite();
    output.closeWrite();
    fcntl(verdict.read, F_SETFL, O_NONBLOCK);
    fcntl(output.read, F_SETFL, O_NONBLOCK);

    // The verdict's and the output's caps: a library printing without end is cut, not waited for.
    std::string text, printed;
    auto into = [](std::string& kept, std::size_t cap) {
        return [&kept, cap](const char* data, std::size_t size) {
            if (kept.size() < cap) kept.append(data, std::min(size, cap - kept.size()));
        };
    };
    const ChildEnd end =
        awaitChildGroup(pid, timeoutSeconds, {{verdict.read, into(text, 1 << 20)}, {output.read, into(printed, 64 << 10)}}, 50);
    const bool timedOut = end.timedOut;
    const int status = end.status;
    out.output = printed;

    std::string stage = "loading";
    Json result;
    std::istringstream lines(text);
    for (std::string l; std::getline(lines, l);) {
        if (l.rfind("stage ", 0) == 0) stage = l.substr(6);
        if (l.rfind("result ", 0) == 0) result = Json::parse(l.substr(7), nullptr, false);
    }
    const std::string said = printed.empty() ? "" : "; it printed: " + tail(printed);
    if (timedOut) {
        std::ostringstream seconds;
        seconds << timeoutSeconds;
        out.message = who + " was refused: it did not finish '" + stage + "' within " + seconds.str() + " s" + said;
        out.timedOut = true;
        return out;
    }
    if (WIFSIGNALED(status)) {
        out.message = who + " was refused: it crashed during '" + stage + "' with " + signalName(WTERMSIG(status)) + said;
        return out;
    }
    if (!result.is_object()) {
        // A sanitizer's crash handler turns the signal into an exit code.
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        out.message = who + " was refused: it " + (code == 0 ? "exited" : "crashed") + " during '" + stage +
                      "' (exit code " + std::to_string(code) + ") before the probe could finish" + said;
        return out;
    }
    if (result.contains("descriptor") && result["descriptor"].is_object()) {
        const Json& d = result["descriptor"];
        auto text_ = [&](const char* key) { return d.contains(key) && d[key].is_string() ? d[key].get<std::string>() : std::string(); };
        out.descriptor.id = text_("id");
        out.descriptor.name = text_("name");
        out.descriptor.version = text_("version");
        out.descriptor.description = text_("description");
        out.descriptor.abiVersion = d.contains("abi_version") && d["abi_version"].is_number_unsigned() ? d["abi_version"].get<unsigned>() : 0u;
        out.descriptor.panelDir = text_("panel_dir");
    }
    out.ok = result.contains("ok") && result["ok"].is_boolean() && result["ok"].get<bool>();
    out.message = result.contains("message") && result["message"].is_string() ? result["message"].get<std::string>() : "";
    if (!out.ok && out.message.empty()) out.message = who + " was refused";
    return out;
}

}  // namespace planner::host
