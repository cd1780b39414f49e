// Checking a module library without trusting it: the lifecycle runs in a child process.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <sstream>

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
    const PlannerHostV1 host{PLANNER_MODULE_ABI_VERSION, nullptr, &ProbeHost::log, &ProbeHost::postEvent,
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

ProbeResult probeOutOfProcess(const std::string& libraryPath, double timeoutSeconds) {
    ProbeResult out;
    out.descriptor.path = libraryPath;
    const std::string who = fs::path(libraryPath).filename().string();
    int fds[2];
    if (pipe(fds) != 0) {
        out.message = who + " was not checked: no pipe (" + std::strerror(errno) + ")";
        return out;
    }
    const std::string probe = probeExecutable();
    const pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        out.message = who + " was not checked: cannot start a process (" + std::strerror(errno) + ")";
        return out;
    }
    if (pid == 0) {
        close(fds[0]);
        dup2(fds[1], STDOUT_FILENO);
        if (!probe.empty()) {
            execl(probe.c_str(), probe.c_str(), libraryPath.c_str(), static_cast<char*>(nullptr));
        }
        // No probe executable beside us: probe in this forked child.
        const int code = probeInThisProcess(libraryPath, [](const std::string& text) {
            const std::string l = text + "\n";
            [[maybe_unused]] auto written = write(STDOUT_FILENO, l.data(), l.size());
        });
        _exit(code);
    }
    close(fds[1]);
    std::string text;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    bool timedOut = false;
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            timedOut = true;
            break;
        }
        pollfd pfd{fds[0], POLLIN, 0};
        if (poll(&pfd, 1, static_cast<int>(left.count())) <= 0) continue;
        char buffer[4096];
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n <= 0) break;
        text.append(buffer, static_cast<size_t>(n));
    }
    close(fds[0]);
    if (timedOut) kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);

    std::string stage = "loading";
    Json result;
    std::istringstream lines(text);
    for (std::string l; std::getline(lines, l);) {
        if (l.rfind("stage ", 0) == 0) stage = l.substr(6);
        if (l.rfind("result ", 0) == 0) result = Json::parse(l.substr(7), nullptr, false);
    }
    if (timedOut) {
        out.message = who + " was refused: it did not finish '" + stage + "' within " + std::to_string(int(timeoutSeconds)) + " s";
        return out;
    }
    if (WIFSIGNALED(status)) {
        out.message = who + " was refused: it crashed during '" + stage + "' with " + signalName(WTERMSIG(status));
        return out;
    }
    if (!result.is_object()) {
        // A sanitizer's crash handler turns the signal into an exit code.
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        out.message = who + " was refused: it crashed during '" + stage + "' (exit code " + std::to_string(code) + ")";
        return out;
    }
    if (result.contains("descriptor")) {
        const Json& d = result["descriptor"];
        out.descriptor.id = d.value("id", "");
        out.descriptor.name = d.value("name", "");
        out.descriptor.version = d.value("version", "");
        out.descriptor.description = d.value("description", "");
        out.descriptor.abiVersion = d.value("abi_version", 0u);
        out.descriptor.panelDir = d.value("panel_dir", "");
    }
    out.ok = result.value("ok", false);
    out.message = result.value("message", "");
    return out;
}

}  // namespace planner::host
