#include "app_options.h"

#include <stdexcept>
#include <string>

namespace planner::app {

const char* usageText() {
    return "usage: planner [--model FILE [--units mm|cm|dm|m] [--scale S]] [--session FILE]\n"
           "               [--module ID] [--script SCRIPT.json] [--save-session FILE] [--screenshot OUT.png]\n"
           "       planner --panel-server [--port N] [--module ID] [--model FILE --units U --scale S]\n"
           "  --screenshot  render, write the whole window as PNG and exit (runs --script first)\n"
           "  --panel-server  no window: the panel bridge over ws://127.0.0.1, panels over http;\n"
           "                  prints PANEL_URL http://127.0.0.1:P/modules/ID/index.html?ws=... when ready\n";
}

AppOptions parseOptions(int argc, char** argv) {
    AppOptions o;
    auto value = [&](int& i, const std::string& flag) -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
        return argv[++i];
    };
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") o.help = true;
        else if (a == "--panel-server") o.panelServer = true;
        else if (a == "--port") {
            const std::string v = value(i, a);
            try {
                o.port = std::stoi(v);
            } catch (const std::exception&) {
                throw std::invalid_argument("--port needs a number, not '" + v + "'");
            }
            if (o.port < 0 || o.port > 65535) throw std::invalid_argument("--port out of range: " + v);
        } else if (a == "--module") o.module = value(i, a);
        else if (a == "--model") o.model = value(i, a);
        else if (a == "--units") o.units = value(i, a);
        else if (a == "--scale") {
            const std::string v = value(i, a);
            try {
                o.scale = std::stod(v);
            } catch (const std::exception&) {
                throw std::invalid_argument("--scale needs a number, not '" + v + "'");
            }
            if (!(o.scale > 0)) throw std::invalid_argument("--scale must be positive");
        } else if (a == "--session") o.session = value(i, a);
        else if (a == "--script") o.script = value(i, a);
        else if (a == "--screenshot") o.screenshot = value(i, a);
        else if (a == "--save-session") o.saveSession = value(i, a);
        else if (a.rfind("-", 0) == 0) {
            throw std::invalid_argument("unknown option " + a);
        } else {
            throw std::invalid_argument("unexpected argument " + a);
        }
    }
    return o;
}

}  // namespace planner::app
