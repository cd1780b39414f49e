#include "planner/parse_number.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace planner {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

std::string quoted(const std::string& text) {
    // A message repeats at most 40 characters of what was typed.
    std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
    return "\"" + shown + "\"";
}

std::string rangeText(double lo, double hi, const std::string& unit) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "between %.15g and %.15g%s%s", lo, hi, unit.empty() ? "" : " ", unit.c_str());
    return buf;
}

}  // namespace

bool looksDecimal(const std::string& s) {
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < s.size() && isDigit(s[i])) ++i, ++digits;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && isDigit(s[i])) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        std::size_t exponent = 0;
        while (i < s.size() && isDigit(s[i])) ++i, ++exponent;
        if (exponent == 0) return false;
    }
    return i == s.size();
}

double parseDecimal(const std::string& text, const std::string& what, double lo, double hi, const std::string& unit) {
    if (!looksDecimal(text))
        throw NumberError(what + " must be a decimal number " + rangeText(lo, hi, unit) + ", not " + quoted(text));
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);  // the syntax is checked: no locale, hex or inf can get here
    if (errno == ERANGE && !std::isfinite(x))
        throw NumberError(what + " is out of range: " + quoted(text) + " (allowed: " + rangeText(lo, hi, unit) + ")");
    if (!std::isfinite(x) || end != text.c_str() + text.size())
        throw NumberError(what + " must be a decimal number " + rangeText(lo, hi, unit) + ", not " + quoted(text));
    if (x < lo || x > hi)
        throw NumberError(what + " must be " + rangeText(lo, hi, unit) + " (got " + quoted(text) + ")");
    return x;
}

long long parseInteger(const std::string& text, const std::string& what, long long lo, long long hi) {
    const std::string range = "between " + std::to_string(lo) + " and " + std::to_string(hi);
    std::size_t i = (!text.empty() && (text[0] == '+' || text[0] == '-')) ? 1 : 0;
    bool digits = i < text.size();
    for (std::size_t k = i; k < text.size(); ++k) digits = digits && isDigit(text[k]);
    if (!digits) throw NumberError(what + " must be a whole number " + range + ", not " + quoted(text));
    errno = 0;
    char* end = nullptr;
    const long long x = std::strtoll(text.c_str(), &end, 10);
    if (errno == ERANGE || x < lo || x > hi) throw NumberError(what + " must be " + range + " (got " + quoted(text) + ")");
    return x;
}

}  // namespace planner
