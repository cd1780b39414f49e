#pragma once
// The shared fake LogicHost (tests/support), and when CompareLogic is idle: no job running.
#include "fake_logic_host.h"
#include "logic/compare_logic.h"

namespace planner::compare::test {

class FakeHost final : public planner::test::FakeLogicHost {
public:
    bool waitIdle(CompareLogic& logic, double timeoutSeconds = 120.0) {
        return waitUntil([&logic] { return !logic.busy(); }, timeoutSeconds);
    }
};

}  // namespace planner::compare::test
