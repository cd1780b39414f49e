#pragma once
// The one place that decides what a failure says to the surgeon, for every module. Our own
// errors (a module's UserError, ParameterError, ExportError, the readers' and geometry's
// std::runtime_error and std::invalid_argument) carry a message written for a person; anything else (a JSON library's
// type error, std::bad_alloc, std::out_of_range from .at(), ...) is a bug or an exhausted
// machine: the user reads "internal error in WHERE" and the detail goes to the log.
#include <exception>
#include <functional>
#include <string>

#include "planner/export.h"

namespace planner::sdk {

// The message for the user; calls `logDetail` (may be empty) with the detail of an internal error.
PLANNER_API std::string userMessageFor(const std::exception& e, const std::string& where,
                           const std::function<void(const std::string&)>& logDetail);
// The same for anything caught (std::current_exception()): a std::exception as above, anything
// else (`throw 42`, a foreign library's own type) is an internal error whose detail says so.
PLANNER_API std::string userMessageFor(std::exception_ptr caught, const std::string& where,
                                       const std::function<void(const std::string&)>& logDetail);

}  // namespace planner::sdk
