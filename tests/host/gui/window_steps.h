#pragma once
// Steps the window tests share: a temp folder per test process, File > Save session as… typed
// into Qt's file dialog, and waiting for a line in the planner's log.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include <unistd.h>

#include "xdo_window.h"

namespace planner::test {

inline std::filesystem::path windowTestDir() {
    auto dir = std::filesystem::temp_directory_path() / ("planner-window-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

// File > Save session as… (Ctrl+Shift+S) in the window, the path typed into Qt's file dialog
// (over what it proposes). True once the file exists.
inline bool saveSessionByKeys(const std::string& mainWindow, const std::string& path) {
    std::filesystem::remove(path);
    focus(mainWindow);
    xdo("key --delay 50 ctrl+shift+s");
    const std::string dialog = waitForWindow("^Save session$", 20);
    if (dialog.empty()) return false;
    focus(dialog);
    xdo("key --delay 50 ctrl+a");
    xdo("type --delay 20 '" + path + "'");
    xdo("key Return");
    for (int i = 0; i < 100 && !std::filesystem::exists(path); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return std::filesystem::exists(path);
}

// Waits up to `seconds` for `text` in the file `log`.
inline bool waitForLog(const std::string& log, const std::string& text, int seconds = 30) {
    for (int i = 0; i < seconds * 10; ++i) {
        std::ifstream in(log);
        if (std::string(std::istreambuf_iterator<char>(in), {}).find(text) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

}  // namespace planner::test
