#pragma once
// The source system's "helper class": everything a simulation needs that does not depend on
// the step-3 parameters (except the refinement edge length), computed once when the surgeon
// leaves step 2 and reused by every run: the refined region, both closed models, the fixed
// set, the region's area and each closed model's initial volume V0.
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "logic/marker_editor.h"
#include "logic/parameters.h"
#include "planner/geometry/closing.h"
#include "planner/geometry/region.h"
#include "planner/geometry/surface_point.h"
#include "planner/json.h"
#include "planner/mesh.h"

namespace planner::fat_grafting {

// Thrown by a job that saw its cancel flag.
struct JobCancelled {};

// The region could not be built (bad markers, empty region, ...): what() is for the surgeon.
class RegionProblem : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct PreparedRegion {
    std::string modelId;
    long long inputVertexCount = 0;
    long long inputTriangleCount = 0;
    TriMesh input;                                // the step-1 model as it was, dm
    std::vector<Marker> markers;                  // as confirmed, dm
    std::vector<geometry::SurfacePoint> snapped;  // on the input surface
    long long unrefinedRegionVertices = 0;
    long long unrefinedRegionTriangles = 0;
    geometry::Region region;                      // inside the outline, refined; region.surface is the whole model, dm
    // What the simulation moves: the region and the feathering band around it (same surface),
    // its outer loop fixed. The closed models are of the patch.
    geometry::Region patch;
    double featherMm = 0;                         // band width reached (the parameter, or less near a hole)
    double rimMinAngleDeg = 0;                    // smallest triangle angle of the region and its ring
    geometry::ClosedRegion fan;                   // dm
    geometry::ClosedRegion doubleLayer;           // dm
    double areaCm2 = 0;                           // inside the outline
    double fanVolumeCm3 = 0;          // V0 of the fan-closed model
    double doubleLayerVolumeCm3 = 0;  // 0 by construction
    // Volume the refinement itself added to the model (0 for flat midpoint splits): the
    // surgeon's ΔV is relative to the scan as loaded, so a run injects ΔV minus this.
    double refinementVolumeCm3 = 0;
    double targetEdgeMm = 0;
    geometry::OutlineShape outline = geometry::OutlineShape::Smooth;
    std::vector<std::string> warnings;  // what the surgeon should know about the model (e.g. far strays elsewhere)

    const geometry::ClosedRegion& closed(geometry::Closing closing) const {
        return closing == geometry::Closing::Fan ? fan : doubleLayer;
    }
    double v0Cm3(geometry::Closing closing) const {
        return closing == geometry::Closing::Fan ? fanVolumeCm3 : doubleLayerVolumeCm3;
    }
};

// Snaps the markers (dm) to `surfaceDm` (params.snapToleranceMm), builds the region with the
// outline params.outline, remeshes it (and a ring around it that holds the band) to
// params.targetEdgeMm, grows the feathering band (params.featherMm), and closes the patch both
// ways. Polls `cancel` between the stages (throws JobCancelled). Throws RegionProblem with a
// readable message.
PreparedRegion prepareRegion(const std::string& modelId, const TriMesh& surfaceDm, const std::vector<Marker>& markers,
                             const Parameters& params, const std::atomic<bool>* cancel = nullptr);

// For the panel and the report: counts, area (cm²), V0 (cm³).
Json regionStats(const PreparedRegion& prepared);

}  // namespace planner::fat_grafting
