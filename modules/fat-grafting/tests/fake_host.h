#pragma once
// The shared fake LogicHost (tests/support), and when FatGraftingLogic is idle: NULL or READY.
#include "fake_logic_host.h"
#include "logic/fat_grafting_logic.h"

namespace planner::fat_grafting::test {

class FakeHost final : public planner::test::FakeLogicHost {
public:
    bool waitIdle(FatGraftingLogic& logic, double timeoutSeconds = 120.0) {
        return waitUntil(
            [&logic] {
                const State s = logic.state();
                return s == State::Null || s == State::Ready;
            },
            timeoutSeconds);
    }
};

}  // namespace planner::fat_grafting::test
