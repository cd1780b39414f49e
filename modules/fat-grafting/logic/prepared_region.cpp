#include "logic/prepared_region.h"

#include <algorithm>
#include <cmath>

#include "logic/far_strays.h"
#include "logic/unit_conversion.h"
#include "planner/geometry/grow_region.h"
#include "planner/geometry/min_angle.h"
#include "planner/geometry/remesh_band.h"
#include "planner/geometry/snap_to_surface.h"
#include "planner/geometry/volume.h"

namespace planner::fat_grafting {
namespace {

void poll(const std::atomic<bool>* cancel) {
    if (cancel != nullptr && cancel->load()) throw JobCancelled{};
}

}  // namespace

PreparedRegion prepareRegion(const std::string& modelId, const TriMesh& surfaceDm, const std::vector<Marker>& markers,
                             const Parameters& params, const std::atomic<bool>* cancel) {
    const double targetEdgeMm = params.targetEdgeMm, snapToleranceMm = params.snapToleranceMm;
    if (surfaceDm.empty()) throw RegionProblem("the model has no triangles");
    if (markers.size() < 3)
        throw RegionProblem("a region needs at least 3 markers (there are " + std::to_string(markers.size()) + ")");
    if (!(targetEdgeMm > 0) || !std::isfinite(targetEdgeMm)) throw RegionProblem("the target edge length must be positive");

    PreparedRegion out;
    out.modelId = modelId;
    out.inputVertexCount = surfaceDm.vertexCount();
    out.inputTriangleCount = surfaceDm.triangleCount();
    out.input = surfaceDm;
    out.markers = markers;
    out.targetEdgeMm = targetEdgeMm;
    out.outline = params.outline;

    std::vector<Vec3> positions;
    std::vector<std::string> labels;
    for (const auto& m : markers) {
        positions.push_back(m.position);
        labels.push_back(m.label);
    }
    {
        // Strays far from the rest of the scan: refused when they reach the outlined part (a spike
        // through the region), noted otherwise. Their own message, in mm.
        const FarStrays strays = findFarStrays(surfaceDm);
        if (!strays.vertices.empty()) {
            Vec3 centre = Vec3::Zero();
            for (const auto& p : positions) centre += p;
            centre /= static_cast<double>(positions.size());
            double spread = 0;
            for (const auto& p : positions) spread = std::max(spread, (p - centre).norm());
            const double reach = 2.0 * spread + units::mmToDm(params.featherMm + params.snapToleranceMm);
            const std::string message = farStraysMessage(strays, units::dmToMm(1.0));
            if (straysReach(surfaceDm, strays, centre, reach))
                throw RegionProblem("Far-away stray: " + message +
                                    ", and it is joined to the surface near the outline. Remove it (a scanning artefact) "
                                    "and load the model again.");
            out.warnings.push_back(message + " (away from the outline: it does not take part in the simulation)");
        }
    }
    poll(cancel);
    try {
        out.snapped =
            geometry::snapToSurface(surfaceDm, positions, units::mmToDm(snapToleranceMm), labels, units::dmToMm(1.0));
        poll(cancel);
        geometry::RegionOptions options;
        options.shape = params.outline;
        options.spacing = units::mmToDm(targetEdgeMm);
        options.mmPerUnit = units::dmToMm(1.0);
        const geometry::Region coarse = geometry::buildRegion(surfaceDm, out.snapped, options);
        out.unrefinedRegionVertices = static_cast<long long>(coarse.vertices.size());
        out.unrefinedRegionTriangles = static_cast<long long>(coarse.triangles.size());
        if (coarse.triangles.empty()) throw RegionProblem("the markers enclose no part of the surface (empty region)");
        poll(cancel);
        const double edgeDm = units::mmToDm(targetEdgeMm);
        // A clean rim: the region and a ring that holds the feathering band and the row of
        // triangles beyond it (the tissue model's bending is clamped to them) remeshed to the
        // target edge, angles >= 20°; the scan outside stays as it was.
        geometry::RemeshBandOptions remesh;
        remesh.targetEdge = edgeDm;
        remesh.ringWidth = units::mmToDm(params.featherMm) + 2.0 * edgeDm;
        remesh.inputVertexCount = static_cast<int>(surfaceDm.vertexCount());
        geometry::RemeshBandStats remeshStats;
        out.region = geometry::remeshBand(coarse, remesh, &remeshStats);
        out.rimMinAngleDeg = remeshStats.minAngleDeg;
        poll(cancel);
        const geometry::GrownRegion grown = geometry::growRegion(out.region, units::mmToDm(params.featherMm));
        out.patch = grown.patch;
        out.featherMm = units::dmToMm(grown.width);
        poll(cancel);
        out.fan = geometry::closeRegion(out.patch, geometry::Closing::Fan);
        out.doubleLayer = geometry::closeRegion(out.patch, geometry::Closing::DoubleLayer);
    } catch (const JobCancelled&) {
        throw;
    } catch (const RegionProblem&) {
        throw;
    } catch (const std::exception& e) {
        // Geometry errors (MarkerError, RegionError) are already written for the surgeon.
        throw RegionProblem(e.what());
    }
    if (out.fan.movable.empty())
        throw RegionProblem("the region has no interior vertex that could move (empty region): "
                            "place the markers farther apart");
    out.areaCm2 = units::dm2ToCm2(out.region.area);
    out.fanVolumeCm3 = units::dm3ToCm3(geometry::signedVolume(out.fan.mesh));
    out.doubleLayerVolumeCm3 = units::dm3ToCm3(geometry::signedVolume(out.doubleLayer.mesh));
    // About one fixed point: on an open scan a volume depends on the point, but the change of
    // it does not, as long as the scan's own open edges stay where they are (they do).
    const Vec3 origin = surfaceDm.V.colwise().mean().transpose();
    const double refinedCm3 =
        units::dm3ToCm3(geometry::sixTimesVolumeAbout(out.region.surface.V, out.region.surface.F, origin) / 6.0);
    const double inputCm3 = units::dm3ToCm3(geometry::sixTimesVolumeAbout(surfaceDm.V, surfaceDm.F, origin) / 6.0);
    out.refinementVolumeCm3 = std::isfinite(refinedCm3 - inputCm3) ? refinedCm3 - inputCm3 : 0.0;
    if (!std::isfinite(out.areaCm2) || !(out.areaCm2 > 0)) throw RegionProblem("the region has zero area");
    return out;
}

Json regionStats(const PreparedRegion& p) {
    // Where the outline ended up (mm, the model's frame), for anyone checking it against the
    // markers: the patch's closed model ends at the feathering band's rim, not at the outline.
    Json loop = Json::array();
    for (int v : p.region.boundaryLoop) {
        const Vec3 x = p.region.surface.V.row(v).transpose();
        loop.push_back({units::dmToMm(x.x()), units::dmToMm(x.y()), units::dmToMm(x.z())});
    }
    // The curve it was laid along (the spline through the markers, on the surface; the markers
    // themselves for the polygon outline): what the loop is to follow.
    Json curve = Json::array();
    for (const Vec3& x : p.region.curve) curve.push_back({units::dmToMm(x.x()), units::dmToMm(x.y()), units::dmToMm(x.z())});
    return Json{{"outline_loop_mm", loop},
                {"outline_curve_mm", curve},
                {"model_id", p.modelId},
                {"area_cm2", p.areaCm2},
                {"vertices", p.region.vertices.size()},
                {"triangles", p.region.triangles.size()},
                {"boundary_vertices", p.region.boundaryLoop.size()},
                {"interior_vertices", p.fan.movable.size()},
                {"unrefined_vertices", p.unrefinedRegionVertices},
                {"unrefined_triangles", p.unrefinedRegionTriangles},
                {"model_vertices_before_refinement", p.inputVertexCount},
                {"model_vertices_after_refinement", p.region.surface.vertexCount()},
                {"target_edge_mm", p.targetEdgeMm},
                {"volume_fan_cm3", p.fanVolumeCm3},
                {"volume_double_layer_cm3", p.doubleLayerVolumeCm3},
                {"refinement_volume_cm3", p.refinementVolumeCm3},
                {"markers", p.markers.size()},
                {"outline", p.outline == geometry::OutlineShape::Smooth ? "smooth" : "polygon"},
                {"feather_mm", p.featherMm},
                {"warnings", p.warnings},
                {"min_angle_deg", p.rimMinAngleDeg},
                {"region_min_angle_deg", geometry::minAngleDegrees(p.region.surface.V, p.region.surface.F, p.region.triangles)},
                {"patch_min_angle_deg", geometry::minAngleDegrees(p.patch.surface.V, p.patch.surface.F, p.patch.triangles)},
                {"patch_vertices", p.patch.vertices.size()},
                {"patch_area_cm2", units::dm2ToCm2(p.patch.area)}};
}

}  // namespace planner::fat_grafting
