#pragma once
// Markers as 3D Slicer markups JSON (.mrk.json): a ClosedCurve or Fiducial markup whose
// controlPoints[].position are in the model file's own frame ("LPS" in Slicer's terms, read
// here with no axis flip) in the unit `coordinateUnits` names ("mm" when absent).
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

class MarkupsError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct MarkupPoint {
    std::string label;
    Vec3 positionMm = Vec3::Zero();  // converted to millimetres on read
};

struct Markups {
    std::string type = "ClosedCurve";  // or "Fiducial"
    std::vector<MarkupPoint> points;
};

// Throws MarkupsError naming the file and the problem (not JSON, no markup, no points,
// a non-numeric or non-finite position, an unknown unit).
PLANNER_API Markups readMarkups(const std::string& path);
PLANNER_API Markups parseMarkups(const std::string& jsonText, const std::string& nameForErrors);
// Writes positions in mm, atomically (temporary file, then rename).
PLANNER_API void writeMarkups(const std::string& path, const Markups& markups);
PLANNER_API std::string markupsToJson(const Markups& markups);

}  // namespace planner::geometry
