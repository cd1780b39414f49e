#pragma once
// Markers as 3D Slicer markups JSON (.mrk.json): a markup (ClosedCurve, Fiducial, ...) of a file
// that may hold several, whose controlPoints[].position are in the model file's own frame ("LPS"
// in Slicer's terms, read here with no axis flip; "RAS" is turned into it) in the unit
// `coordinateUnits` names ("mm" when absent).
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

// A value Slicer shows with the markup (its "measurements"), e.g. {"area", 12.3, "cm2"}.
struct MarkupMeasurement {
    std::string name;
    double value = 0.0;
    std::string units;  // UCUM ("mm", "cm2", "cm3")
};

struct Markups {
    std::string name;                  // the markup's name ("" when it has none)
    std::string type = "ClosedCurve";  // or "Fiducial", "Curve", ...
    std::vector<MarkupPoint> points;
    std::vector<MarkupMeasurement> measurements;
    std::vector<std::string> notes;    // what reading left out, a sentence each (undefined points)
};

// Which markup of a file to read: by name, or by number (1 = the first). Neither given: the
// only markup, or the only closed curve among several; anything else is ambiguous (an error
// that lists the markups). Both given: the markup of that name if there is one, else that number.
struct MarkupsChoice {
    std::string name;
    int number = 0;
};

// What a user typed (--markup "left cheek", --markup 2): a name, and also a number when it is
// one (a markup named "2" still wins). Empty text: no choice.
PLANNER_API MarkupsChoice markupsChoiceFrom(const std::string& text);

// Throws MarkupsError naming the file and the problem (not JSON, no markup, an ambiguous or
// unknown choice, no defined points, a non-numeric or non-finite position, an unknown unit).
// Units: "mm", "um", "cm", "dm", "m", or a coded entry ["mm", "UCUM", "millimeter"]. Points whose
// positionStatus is "undefined" are skipped, with a note.
PLANNER_API Markups readMarkups(const std::string& path, const MarkupsChoice& choice = {});
PLANNER_API Markups parseMarkups(const std::string& jsonText, const std::string& nameForErrors,
                                 const MarkupsChoice& choice = {});
// Writes positions in mm in the frame they were read in (see above), with the name, type and
// measurements, atomically (planner/files/write_file_atomically.h).
PLANNER_API void writeMarkups(const std::string& path, const Markups& markups);
PLANNER_API std::string markupsToJson(const Markups& markups);

}  // namespace planner::geometry
