#pragma once
// File > Patient details…: the name, ID, date of birth and session date the report prints. They
// are kept in the session file only (the dialog says so); nothing is sent anywhere.
#include <optional>

#include "session_file.h"

class QWidget;

namespace planner::app {

// A modal "Patient details" dialog filled with `current` (an empty session date proposes
// today's). Tab moves name → ID → date of birth → session date; Return is OK. nullopt: cancelled.
std::optional<session::PatientFields> askPatientFields(QWidget* parent, const session::PatientFields& current);

}  // namespace planner::app
