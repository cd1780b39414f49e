#pragma once
// Driving the real `planner` window as a person would (under xvfb-run): start it, find its
// windows by title with xdotool, type, click and grab screenshots. Each test starts its own
// planner with its own settings folder (XDG_CONFIG_HOME), so remembered answers do not leak.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <csignal>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace planner::test {

inline bool haveXdotool() { return std::system("command -v xdotool > /dev/null 2>&1") == 0; }

// Output of a shell command, trailing newline removed.
inline std::string shellOutput(const std::string& command) {
    std::string out;
    if (FILE* p = ::popen(command.c_str(), "r")) {
        char buffer[512];
        while (std::fgets(buffer, sizeof buffer, p)) out += buffer;
        ::pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
}

inline int xdo(const std::string& args) { return std::system(("xdotool " + args + " > /dev/null 2>&1").c_str()); }

// The newest visible window whose title matches `name` (a regex), waited for up to `seconds`.
// 90 s by default: in a full run (ctest -j2, the first window test beside the panel test's
// Chromium) the desktop's window once took longer than 30 s to show; it returns as soon as it does.
inline std::string waitForWindow(const std::string& name, int seconds = 90) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (std::chrono::steady_clock::now() < end) {
        const std::string ids = shellOutput("xdotool search --onlyvisible --name '" + name + "' 2>/dev/null");
        if (!ids.empty()) return ids.substr(ids.rfind('\n') == std::string::npos ? 0 : ids.rfind('\n') + 1);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return {};
}

// Keyboard focus to `window` (no window manager under Xvfb: the pointer goes there too).
inline void focus(const std::string& window) {
    xdo("mousemove --window " + window + " 20 20");
    xdo("windowfocus --sync " + window);
}

inline void screenshot(const std::string& path) { std::system(("import -window root " + path + " 2>/dev/null").c_str()); }

// A `planner` process with its own settings folder; killed when it goes out of scope.
class PlannerProcess {
public:
    PlannerProcess(const std::string& exe, const std::vector<std::string>& args, const std::filesystem::path& home,
                   const std::string& log)
        : log_(log) {
        std::filesystem::create_directories(home);
        for (char** e = environ; *e; ++e)
            if (std::string(*e).rfind("XDG_CONFIG_HOME=", 0) != 0) env_.emplace_back(*e);
        env_.push_back("XDG_CONFIG_HOME=" + home.string());
        argv_.push_back(exe);
        argv_.insert(argv_.end(), args.begin(), args.end());
        // Under a loaded CI machine Xvfb has refused a client now and then ("could not connect to
        // display", in ~2 of 20 window starts of one full run, never when run alone): the program
        // never started, so it is started again, up to three times. Any other early exit stands.
        for (int attempt = 0; attempt < 3; ++attempt) {
            spawn();
            if (!refusedByDisplay()) break;
            std::this_thread::sleep_for(std::chrono::seconds(1));
        }
    }
    ~PlannerProcess() {
        if (pid_ > 0 && !exited_) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
    }
    bool started() const { return pid_ > 0; }
    // The exit code, or -1 if it still runs after `seconds`.
    int waitExit(int seconds) {
        const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
        while (!exited_ && std::chrono::steady_clock::now() < end) {
            reap();
            if (!exited_) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        return exited_ ? code_ : -1;
    }

private:
    void spawn() {
        std::vector<char*> a, e;
        for (auto& s : argv_) a.push_back(s.data());
        a.push_back(nullptr);
        for (auto& s : env_) e.push_back(s.data());
        e.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
        exited_ = false;
        if (posix_spawn(&pid_, argv_[0].c_str(), &actions, nullptr, a.data(), e.data()) != 0) pid_ = -1;
        posix_spawn_file_actions_destroy(&actions);
    }
    void reap() {
        int status = 0;
        if (pid_ > 0 && !exited_ && ::waitpid(pid_, &status, WNOHANG) == pid_) {
            exited_ = true;
            code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
    }
    // Whether the program ended within its first 2 s because the X server refused it.
    bool refusedByDisplay() {
        for (int i = 0; i < 40 && !exited_; ++i) {
            reap();
            if (!exited_) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        if (!exited_) return false;
        std::FILE* f = std::fopen(log_.c_str(), "rb");
        if (!f) return false;
        std::string text(4096, '\0');
        text.resize(std::fread(text.data(), 1, text.size(), f));
        std::fclose(f);
        return text.find("could not connect to display") != std::string::npos;
    }

    std::string log_;
    std::vector<std::string> argv_, env_;
    pid_t pid_ = -1;
    bool exited_ = false;
    int code_ = -1;
};

}  // namespace planner::test
