#pragma once
// Strict parsing of the numbers a person types (CLI flags, script values): decimal only, the
// whole string, finite, in range, and integers as integers. "0x10", "10abc", " 5", "inf", "nan",
// "1e400" and (for integers) "2.9" or "1e3" are all refused, with a message naming `what`, the
// text and the accepted range. std::stod/stoi accept most of those silently.
#include <stdexcept>
#include <string>

#include "planner/export.h"

namespace planner {

class PLANNER_API NumberError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// `what` names the value in the message (e.g. "--volume-cm3"); `unit` follows the range in it.
PLANNER_API double parseDecimal(const std::string& text, const std::string& what, double lo, double hi,
                    const std::string& unit = "");
PLANNER_API long long parseInteger(const std::string& text, const std::string& what, long long lo, long long hi);

// True when `text` is a decimal number as parseDecimal reads it: [+-]digits[.digits][e[+-]digits].
PLANNER_API bool looksDecimal(const std::string& text);

}  // namespace planner
