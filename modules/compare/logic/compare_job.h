#pragma once
// The comparison itself, Qt-free and thread-agnostic: two models (or one and its mirror image)
// in, aligned, the signed distance map, its statistics, the volume between inside an outline,
// the follow-up retention. The logic runs it on its worker thread; tests call it directly.
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/json.h"
#include "planner/mesh.h"

namespace planner::compare {

enum class Align { Icp, Landmarks, LandmarksThenIcp, None };
Align parseAlign(const std::string& text);  // "icp" | "landmarks" | "landmarks+icp" | "none"; throws std::invalid_argument
const char* alignName(Align align);

struct CompareInput {
    TriMesh aDm;                   // the reference (pre-op, or the model to mirror), decimetres
    TriMesh bDm;                   // the compared surface (post-op); empty with `mirror`
    std::vector<Vec3> outlineDm;   // markers of an outline on A (may be empty: everywhere)
    std::vector<Vec3> landmarksADm, landmarksBDm;  // pairs, for Align::Landmarks*
    Align align = Align::Icp;
    bool mirror = false;           // B := A reflected across its mid-sagittal plane (found automatically)
    Vec3 mirrorAxis = Vec3::UnitX();  // the first guess of the plane's normal (the file's left-right axis)
    // The plane from symmetric landmark pairs instead (mirror_plane.h): landmarksADm[i] on one side
    // of A mirrors landmarksBDm[i] on the other (both on A; B is not used when mirroring).
    bool mirrorFromLandmarks = false;
    double keepFraction = 0.9;     // ICP trimming
    // The outline grown by this is kept out of the ICP: the graft moves the skin beyond the outline
    // (fat grafting feathers 10 mm past it, and the tissue spreads further); at 10 mm the mirror
    // plane of the head scan moved 0.2 mm with a 4 cm³ graft (the deficit -5.8 %), at 20 mm 0.005 mm.
    double excludeMarginMm = 20.0;
    int maxIterations = 60;
    double injectedCm3 = 0.0;      // > 0: report the retention (follow-up)
    double rangeMm = 0.0;          // colour range ±rangeMm; 0 = the 98th percentile of |distance|, rounded up
    double snapToleranceMm = 5.0;  // markers farther from A are refused
};

struct CompareResult {
    TriMesh bAlignedDm;            // B (or A's mirror image) in A's frame, decimetres
    std::vector<double> distanceMm;  // #V of bAligned: signed distance to A, > 0 outside A
    std::vector<char> covered;     // #V: 0 where A does not reach under the vertex (left out of the statistics)
    std::vector<char> inside;      // #V: 1 where its closest point on A is inside the outline
    Json report;                   // every number, units in the keys
    bool converged = true;         // the ICP's
};

class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

using Progress = std::function<void(const std::string& stage, double fraction)>;

// Throws std::invalid_argument / std::runtime_error (readable: markers off the surface, too few
// landmarks, an outline that does not close), Cancelled when `cancel` is raised.
CompareResult runCompare(const CompareInput& input, const std::atomic<bool>& cancel, const Progress& progress = {});

}  // namespace planner::compare
