#pragma once
// Reading a script of module commands (the format is in docs/WRITING_A_MODULE.md). Apart from
// the runner so that the fuzz harness links only this.
#include <string>

#include "planner/json.h"

namespace planner::host {

// A script file: a regular file of at most kMaxScriptFileBytes holding a JSON object with a
// string "module" and an array "steps". Throws std::runtime_error naming the file and the problem.
Json readScriptFile(const std::string& path);
// The same checks on a script's text; `name` names it in messages.
Json parseScript(const std::string& text, const std::string& name);

}  // namespace planner::host
