#include "logic/state_machine.h"

namespace planner::fat_grafting {

const char* stateName(State state) {
    switch (state) {
        case State::Null: return "NULL";
        case State::Ready: return "READY";
        case State::Process: return "PROCESS";
        case State::Complete: return "COMPLETE";
        case State::Reset: return "RESET";
        case State::Delete: return "DELETE";
    }
    return "?";
}

bool StateMachine::isLegal(State from, State to, State beforeProcess) {
    switch (from) {
        case State::Null: return to == State::Process;                       // start building the data
        case State::Ready: return to == State::Process || to == State::Null;  // run, or drop the data
        case State::Process: return to == State::Complete || to == State::Reset || to == State::Delete;
        case State::Complete: return to == State::Ready;
        case State::Reset: return to == beforeProcess;
        case State::Delete: return to == State::Null;
    }
    return false;
}

State StateMachine::state() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return state_;
}

State StateMachine::beforeProcess() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return beforeProcess_;
}

void StateMachine::transition(State to) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!isLegal(state_, to, beforeProcess_))
        throw IllegalTransition(std::string("illegal state change ") + stateName(state_) + " -> " + stateName(to));
    if (to == State::Process) beforeProcess_ = state_;
    state_ = to;
}

bool StateMachine::transitionIf(State from, State to) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (state_ != from) return false;
    if (!isLegal(state_, to, beforeProcess_))
        throw IllegalTransition(std::string("illegal state change ") + stateName(state_) + " -> " + stateName(to));
    if (to == State::Process) beforeProcess_ = state_;
    state_ = to;
    return true;
}

}  // namespace planner::fat_grafting
