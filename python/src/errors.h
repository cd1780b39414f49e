#pragma once
// What the binding throws from its C++ side; module.cpp turns them into Python exceptions.
#include <stdexcept>
#include <string>

namespace planner::python {

// Input the planner refuses, with the message planner-cli gives for it (surgery_planner.InputError,
// a ValueError).
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The user pressed Ctrl-C during a run: Python's KeyboardInterrupt is already pending.
class Interrupted : public std::runtime_error {
public:
    Interrupted() : std::runtime_error("interrupted") {}
};

}  // namespace planner::python
