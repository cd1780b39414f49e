#include "logic/parameters.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "planner/parse_number.h"

namespace planner::compare {
namespace {

std::string shortNumber(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
}

double number(const Json& v, const std::string& key, double lo, double hi) {
    if (v.is_string()) return parseDecimal(v.get<std::string>(), key, lo, hi);
    if (!v.is_number()) throw std::invalid_argument(key + " must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
        throw std::invalid_argument(key + " must be between " + shortNumber(lo) + " and " + shortNumber(hi));
    return x;
}

bool boolean(const Json& v, const std::string& key) {
    if (v.is_boolean()) return v.get<bool>();
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        if (s == "true" || s == "on" || s == "yes") return true;
        if (s == "false" || s == "off" || s == "no") return false;
    }
    throw std::invalid_argument(key + " must be true or false");
}

}  // namespace

Json parameterSchema() {
    return Json{
        {"align", {{"values", {"icp", "landmarks", "landmarks+icp", "none"}}, {"default", "icp"},
                   {"description", "how the second model is brought onto the first"}}},
        {"mirror", {{"values", {true, false}}, {"default", false},
                    {"description", "compare the first model with its own mirror image (mid-sagittal plane found by ICP)"}}},
        {"mirror_plane", {{"values", {"automatic", "landmarks"}}, {"default", "automatic"},
                          {"description", "with mirror: the plane found by ICP, or from symmetric landmark pairs "
                                          "(landmarks A on one side, landmarks B their partners on the other, both on A)"}}},
        {"injected_cm3", {{"unit", "cm3"}, {"min", 0}, {"max", 1000}, {"default", 0},
                          {"description", "the volume injected (follow-up: retention); 0 = none"}}},
        {"keep_fraction", {{"unit", "1"}, {"min", 0.3}, {"max", 1}, {"default", 0.9},
                           {"description", "trimmed ICP: the share of best-matching pairs that drives each step"}}},
        {"exclude_margin_mm", {{"unit", "mm"}, {"min", 0}, {"max", 100}, {"default", 20},
                               {"description", "the outline grown by this is kept out of the alignment"}}},
        {"range_mm", {{"unit", "mm"}, {"min", 0}, {"max", 1000}, {"default", 0},
                      {"description", "colour range ±range; 0 = automatic (98th percentile)"}}},
        {"max_iterations", {{"unit", "1"}, {"min", 1}, {"max", 1000}, {"default", 60}, {"description", "ICP iterations"}}},
    };
}

Json toJson(const Parameters& p) {
    return Json{{"align", alignName(p.align)},      {"mirror", p.mirror},
                {"mirror_plane", p.mirrorFromLandmarks ? "landmarks" : "automatic"},
                {"injected_cm3", p.injectedCm3},    {"keep_fraction", p.keepFraction},
                {"exclude_margin_mm", p.excludeMarginMm}, {"range_mm", p.rangeMm},
                {"max_iterations", p.maxIterations}};
}

Parameters applyParameters(Parameters p, const Json& changes) {
    if (!changes.is_object()) throw std::invalid_argument("parameters must be an object");
    for (auto it = changes.begin(); it != changes.end(); ++it) {
        const std::string& key = it.key();
        const Json& v = it.value();
        if (key == "align") {
            if (!v.is_string()) throw std::invalid_argument("align must be icp, landmarks, landmarks+icp or none");
            try {
                p.align = parseAlign(v.get<std::string>());
            } catch (const std::invalid_argument&) {
                throw std::invalid_argument("align must be icp, landmarks, landmarks+icp or none, not \"" + v.get<std::string>() + "\"");
            }
        } else if (key == "mirror") {
            p.mirror = boolean(v, key);
        } else if (key == "mirror_plane") {
            if (!v.is_string() || (v.get<std::string>() != "automatic" && v.get<std::string>() != "landmarks"))
                throw std::invalid_argument("mirror_plane must be automatic or landmarks");
            p.mirrorFromLandmarks = v.get<std::string>() == "landmarks";
        } else if (key == "injected_cm3") {
            p.injectedCm3 = number(v, key, 0.0, 1000.0);
        } else if (key == "keep_fraction") {
            p.keepFraction = number(v, key, 0.3, 1.0);
        } else if (key == "exclude_margin_mm") {
            p.excludeMarginMm = number(v, key, 0.0, 100.0);
        } else if (key == "range_mm") {
            p.rangeMm = number(v, key, 0.0, 1000.0);
        } else if (key == "max_iterations") {
            p.maxIterations = static_cast<int>(v.is_string() ? parseInteger(v.get<std::string>(), key, 1, 1000)
                                                             : static_cast<long long>(number(v, key, 1, 1000)));
            if (v.is_number() && std::floor(v.get<double>()) != v.get<double>())
                throw std::invalid_argument("max_iterations must be a whole number");
        } else {
            throw std::invalid_argument(key + " is not a parameter of compare");
        }
    }
    return p;
}

}  // namespace planner::compare
