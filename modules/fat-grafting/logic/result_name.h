#pragma once
// The name of a result model, so that runs on one model can be told apart in the model list
// and the compare views: "<model> + 8 cm³ · run 2 · 14:05" (liposuction "− 3 cm³").
#include <string>

namespace planner::fat_grafting {

// `run` counts from 1 (the results already derived from the model, plus one); `clock` is
// "HH:MM" (localClockHHMM()).
std::string resultName(const std::string& modelName, double volumeCm3, int run, const std::string& clock);
// The local time of day, "HH:MM".
std::string localClockHHMM();

}  // namespace planner::fat_grafting
