#include <gtest/gtest.h>

#include "logic/state_machine.h"

using namespace planner::fat_grafting;

namespace {
const State kAll[] = {State::Null, State::Ready, State::Process, State::Complete, State::Reset, State::Delete};
}

TEST(StateMachine, StartsInNull) {
    StateMachine m;
    EXPECT_EQ(m.state(), State::Null);
    EXPECT_STREQ(stateName(m.state()), "NULL");
}

TEST(StateMachine, SimulationCycleOfTheThesis) {
    StateMachine m;
    m.transition(State::Process);  // region job
    m.transition(State::Complete);
    m.transition(State::Ready);
    for (State end : {State::Complete, State::Reset}) {
        m.transition(State::Process);
        EXPECT_EQ(m.beforeProcess(), State::Ready);
        m.transition(end);
        m.transition(State::Ready);
        EXPECT_EQ(m.state(), State::Ready);
    }
    m.transition(State::Process);
    m.transition(State::Delete);
    EXPECT_THROW(m.transition(State::Ready), IllegalTransition);  // DELETE goes to NULL only
    m.transition(State::Null);
    EXPECT_EQ(m.state(), State::Null);
}

TEST(StateMachine, ResetReturnsToTheStateBeforeProcess) {
    StateMachine m;
    m.transition(State::Process);  // from NULL: building the region
    m.transition(State::Reset);
    EXPECT_THROW(m.transition(State::Ready), IllegalTransition);
    m.transition(State::Null);
}

TEST(StateMachine, EveryIllegalTransitionIsRefusedAndLeavesTheState) {
    // The full table: from each state, exactly these are legal.
    auto legal = [](State from, State to, State before) { return StateMachine::isLegal(from, to, before); };
    EXPECT_TRUE(legal(State::Null, State::Process, State::Null));
    EXPECT_FALSE(legal(State::Null, State::Ready, State::Null));
    EXPECT_FALSE(legal(State::Null, State::Complete, State::Null));
    EXPECT_TRUE(legal(State::Ready, State::Null, State::Null));
    EXPECT_FALSE(legal(State::Ready, State::Complete, State::Null));
    EXPECT_FALSE(legal(State::Process, State::Ready, State::Ready));
    EXPECT_FALSE(legal(State::Process, State::Null, State::Ready));
    EXPECT_FALSE(legal(State::Complete, State::Null, State::Ready));
    EXPECT_FALSE(legal(State::Complete, State::Process, State::Ready));
    for (State from : kAll)
        EXPECT_FALSE(legal(from, from, State::Ready)) << stateName(from);

    StateMachine m;
    EXPECT_THROW(m.transition(State::Complete), IllegalTransition);
    EXPECT_EQ(m.state(), State::Null);
    try {
        m.transition(State::Ready);
        FAIL();
    } catch (const IllegalTransition& e) {
        EXPECT_NE(std::string(e.what()).find("NULL -> READY"), std::string::npos) << e.what();
    }
}

TEST(StateMachine, TransitionIfMovesOnlyFromTheGivenState) {
    StateMachine m;
    EXPECT_FALSE(m.transitionIf(State::Ready, State::Process));
    EXPECT_TRUE(m.transitionIf(State::Null, State::Process));
    EXPECT_EQ(m.state(), State::Process);
}
