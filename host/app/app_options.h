#pragma once
// planner's command line (parsed before any Q*Application exists: the mode decides which).
#include <string>

namespace planner::app {

struct AppOptions {
    bool help = false;
    bool panelServer = false;  // --panel-server: no window, bridge over a WebSocket
    int port = 0;              // --port N (WebSocket; the HTTP server takes any free port)
    std::string module;        // --module ID
    std::string model;         // --model FILE
    std::string units;         // --units mm|cm|dm|m (empty: the file's, else asked / dm)
    double scale = 1.0;        // --scale S
    std::string session;       // --session FILE
    std::string script;        // --script SCRIPT.json
    std::string screenshot;    // --screenshot OUT.png
    std::string saveSession;   // --save-session FILE (after the script; batch)
};

// Throws std::invalid_argument with a readable message.
AppOptions parseOptions(int argc, char** argv);
const char* usageText();

}  // namespace planner::app
