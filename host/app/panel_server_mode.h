#pragma once
#include "app_options.h"

namespace planner::app {

// --panel-server: no window. The bridge over ws://127.0.0.1:<port>, the panel and host scripts
// over http://127.0.0.1:<any>, then "PANEL_URL <url>" on stdout; runs until killed.
// Needs a QCoreApplication. Returns the exit code.
int runPanelServer(const AppOptions& options);

}  // namespace planner::app
