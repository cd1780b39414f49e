#pragma once
// Where in a JSON text the number is that the JSON library refuses as "number overflow" (1e400):
// the library says only that, so a reader cannot tell the user which value is wrong.
#include <string>
#include <vector>

#include "planner/export.h"

namespace planner {

struct JsonOverflow {
    bool found = false;
    std::vector<std::string> path;  // object keys and array indices ("0", "1", ...) down to the number
    std::string token;              // the number as written
};

// Parses `text` (SAX, nothing built) and reports the first number too large for a double.
PLANNER_API JsonOverflow findJsonOverflow(const std::string& text);

}  // namespace planner
