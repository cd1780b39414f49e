#include "planner/sdk/error_boundary.h"

#include <new>
#include <stdexcept>

namespace planner::sdk {

std::string userMessageFor(const std::exception& e, const std::string& where,
                           const std::function<void(const std::string&)>& logDetail) {
    // std::range_error/overflow_error are runtime_errors, but only the standard library throws them.
    const bool ours = (dynamic_cast<const std::runtime_error*>(&e) != nullptr &&
                       dynamic_cast<const std::range_error*>(&e) == nullptr &&
                       dynamic_cast<const std::overflow_error*>(&e) == nullptr) ||
                      dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
    if (ours) return e.what();
    const bool memory = dynamic_cast<const std::bad_alloc*>(&e) != nullptr;
    if (logDetail) logDetail("internal error in " + where + ": " + e.what());
    return "internal error in " + where + (memory ? ": out of memory" : "") + " (the details are in the log)";
}

std::string userMessageFor(std::exception_ptr caught, const std::string& where,
                           const std::function<void(const std::string&)>& logDetail) {
    try {
        if (caught) std::rethrow_exception(caught);
    } catch (const std::exception& e) {
        return userMessageFor(e, where, logDetail);
    } catch (...) {
    }
    if (logDetail) logDetail("internal error in " + where + ": an exception that is not a std::exception");
    return "internal error in " + where + " (the details are in the log)";
}

}  // namespace planner::sdk
