#pragma once
// The simulation thread's states, exactly as the source system draws them (thesis Fig. 7):
//   NULL     no data                                   (main thread)
//   READY    data present, a run can start             (main thread)
//   PROCESS  computing, from the hand-over to the worker until it ends
//   COMPLETE done: save the result, go to READY        (on the way back to the main thread)
//   RESET    interrupted: go back, discard the result  (on the way back to the main thread)
//   DELETE   cancelled: go to NULL, discard the data   (on the way back to the main thread)
// The same worker also builds the region's data (leaving step 2). That job starts from NULL, so
// its RESET returns to NULL: RESET always returns to the state held before PROCESS.
#include <mutex>
#include <stdexcept>
#include <string>

namespace planner::fat_grafting {

enum class State { Null, Ready, Process, Complete, Reset, Delete };

const char* stateName(State state);  // "NULL", "READY", ...

class IllegalTransition : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

// Thread-safe: the worker moves PROCESS -> COMPLETE/RESET/DELETE while the main thread reads.
class StateMachine {
public:
    State state() const;
    // The state held before the current PROCESS (where RESET returns to).
    State beforeProcess() const;
    // Throws IllegalTransition naming both states when `to` is not reachable from the current state.
    void transition(State to);
    // Moves only if the current state is `from`; returns whether it moved. Lets the worker and
    // the main thread race for the end of PROCESS without a check-then-act gap.
    bool transitionIf(State from, State to);

    static bool isLegal(State from, State to, State beforeProcess);

private:
    mutable std::mutex mutex_;
    State state_ = State::Null;
    State beforeProcess_ = State::Null;
};

}  // namespace planner::fat_grafting
