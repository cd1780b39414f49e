// Region workflow on the head scan after two 1->4 subdivisions (~140k vertices): snap the
// left-cheek markers, build the region, close it both ways, and measure area, volume and the
// fan closing's volume. Target: under 0.5 s for the whole chain. Skips (with a message) where
// the shared scan is absent.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "planner/geometry/area.h"
#include "planner/geometry/bvh.h"
#include "planner/geometry/closing.h"
#include "planner/geometry/grow_region.h"
#include "planner/geometry/markups.h"
#include "planner/geometry/refine_region.h"
#include "planner/geometry/region.h"
#include "planner/geometry/remesh_band.h"
#include "planner/geometry/snap_to_surface.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "planner/geometry/volume.h"
#include "read_ply_for_tests.h"
#include "test_paths.h"

namespace {

using namespace planner;
using namespace planner::geometry;

struct Fixture {
    TriMesh raw;  // as read
    TriMesh dense;
    std::vector<Vec3> positions;
    std::vector<std::string> labels;
};

// Loaded once: reading and subdividing are not what is measured.
const Fixture* fixture() {
    static std::unique_ptr<Fixture> f = [] {
        std::unique_ptr<Fixture> out;
        const auto path = test::sharedHeadScan();
        if (!path) return out;
        out = std::make_unique<Fixture>();
        out->raw = test::readPlyForTests(*path);
        out->dense = subdivideMidpoint(subdivideMidpoint(out->raw));
        for (const auto& p : readMarkups(test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json").points) {
            out->positions.push_back(p.positionMm / 50.0);  // 1 file unit = 50 mm
            out->labels.push_back(p.label);
        }
        return out;
    }();
    return f.get();
}

void BM_RegionClosingMeasures(benchmark::State& state) {
    const Fixture* f = fixture();
    if (!f) {
        state.SkipWithError("the shared head scan is not available");
        return;
    }
    for (auto _ : state) {
        const auto markers = snapToSurface(f->dense, f->positions, 1.0 / 50.0, f->labels);
        const Region region = buildRegion(f->dense, markers);
        const ClosedRegion fan = closeRegion(region, Closing::Fan);
        const ClosedRegion layer = closeRegion(region, Closing::DoubleLayer);
        benchmark::DoNotOptimize(region.area);
        benchmark::DoNotOptimize(signedVolume(fan.mesh));
        benchmark::DoNotOptimize(signedVolume(layer.mesh));
        benchmark::DoNotOptimize(vertexMasses(fan.mesh, 1.0));
        state.counters["region_vertices"] = static_cast<double>(region.vertices.size());
        state.counters["edge_path_segments"] = region.edgePathSegments;
    }
    state.counters["mesh_vertices"] = static_cast<double>(f->dense.V.rows());
}
BENCHMARK(BM_RegionClosingMeasures)->Unit(benchmark::kMillisecond);

void BM_BuildBvh(benchmark::State& state) {
    const Fixture* f = fixture();
    if (!f) {
        state.SkipWithError("the shared head scan is not available");
        return;
    }
    for (auto _ : state) {
        TriangleBvh bvh(f->dense);
        benchmark::DoNotOptimize(bvh.empty());
    }
}
BENCHMARK(BM_BuildBvh)->Unit(benchmark::kMillisecond);

void BM_SurfaceMeasures(benchmark::State& state) {
    const Fixture* f = fixture();
    if (!f) {
        state.SkipWithError("the shared head scan is not available");
        return;
    }
    for (auto _ : state) {
        benchmark::DoNotOptimize(surfaceArea(f->dense));
        benchmark::DoNotOptimize(signedVolume(f->dense));
    }
}
BENCHMARK(BM_SurfaceMeasures)->Unit(benchmark::kMillisecond);

void BM_RefineCheek(benchmark::State& state) {
    const Fixture* f = fixture();
    if (!f) {
        state.SkipWithError("the shared head scan is not available");
        return;
    }
    const Region region = buildRegion(f->dense, snapToSurface(f->dense, f->positions, 1.0 / 50.0, f->labels));
    for (auto _ : state) {
        const Region refined = refineRegion(region, 0.012, 0.05);  // 0.6 mm edges
        state.counters["refined_region_vertices"] = static_cast<double>(refined.vertices.size());
    }
}
BENCHMARK(BM_RefineCheek)->Unit(benchmark::kMillisecond);

// remeshBand on the scan as read (the region preparation's input), 1.5 mm edges and a ring of
// Arg mm: the cut's slivers become a mesh of >= 20 degree angles. Target: well under 0.5 s.
void BM_RemeshBandHeadCheek(benchmark::State& state) {
    const Fixture* f = fixture();
    if (!f) {
        state.SkipWithError("the shared head scan is not available");
        return;
    }
    const Region region = buildRegion(f->raw, snapToSurface(f->raw, f->positions, 1.0 / 50.0, f->labels));
    RemeshBandOptions options;
    options.targetEdge = 1.5 / 50.0;
    options.ringWidth = static_cast<double>(state.range(0)) / 50.0;
    for (auto _ : state) {
        RemeshBandStats stats;
        const Region remeshed = remeshBand(region, options, &stats);
        state.counters["region_vertices"] = static_cast<double>(remeshed.vertices.size());
        state.counters["min_angle_deg"] = stats.minAngleDeg;
        state.counters["bad_triangles"] = stats.badTriangles;
    }
}
BENCHMARK(BM_RemeshBandHeadCheek)->Arg(5)->Arg(15)->Unit(benchmark::kMillisecond);

// The same on the project's phantom (mm; always available): its cheek, and a 40-marker ellipse.
void remeshPhantom(benchmark::State& state, bool ellipse) {
    static const TriMesh phantom = test::readPlyForTests(test::phantomHead());
    std::vector<Vec3> markers;
    for (const auto& p : readMarkups(test::sourceDir() + "/resources/models/phantom-left-cheek.mrk.json").points)
        markers.push_back(p.positionMm);
    if (ellipse) {
        Vec3 centre = Vec3::Zero();
        for (const Vec3& m : markers) centre += m;
        centre /= static_cast<double>(markers.size());
        const ClosestPoint c = TriangleBvh(phantom).closestPoint(centre);
        const auto f = phantom.F.row(c.point.triangle);
        const Vec3 a = phantom.V.row(f(0)), b = phantom.V.row(f(1)), d = phantom.V.row(f(2));
        const Vec3 n = (b - a).cross(d - a).normalized(), u = n.unitOrthogonal(), w = n.cross(u);
        markers.clear();
        for (int i = 0; i < 40; ++i) {
            const double phi = 0.1 + 2 * 3.14159265358979323846 * i / 40;
            markers.push_back(c.point.position + 22.0 * std::cos(phi) * u + 15.0 * std::sin(phi) * w);
        }
    }
    const Region region = buildRegion(phantom, snapToSurface(phantom, markers, 15.0));
    RemeshBandOptions options;
    options.targetEdge = 1.5;
    options.ringWidth = 5.0;
    for (auto _ : state) {
        RemeshBandStats stats;
        const Region remeshed = remeshBand(region, options, &stats);
        state.counters["region_vertices"] = static_cast<double>(remeshed.vertices.size());
        state.counters["min_angle_deg"] = stats.minAngleDeg;
        state.counters["bad_triangles"] = stats.badTriangles;
    }
}
void BM_RemeshBandPhantomCheek(benchmark::State& state) { remeshPhantom(state, false); }
void BM_RemeshBandPhantomEllipse40(benchmark::State& state) { remeshPhantom(state, true); }
BENCHMARK(BM_RemeshBandPhantomCheek)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RemeshBandPhantomEllipse40)->Unit(benchmark::kMillisecond);

// The region preparation as the module runs it on the shared head's cheek (1 unit = 50 mm):
// the smooth outline (spline along the polygon's surface paths) cut in, the rim remeshed to
// 1.5 mm with a 13 mm ring (the default 10 mm feathering band + 2 edges), the band grown, the
// patch closed.
// Target: the whole preparation under 0.5 s.
void BM_SmoothRegionPreparationHeadCheek(benchmark::State& state) {
    const Fixture* f = fixture();
    if (!f) {
        state.SkipWithError("the shared head scan is not available");
        return;
    }
    const auto markers = snapToSurface(f->raw, f->positions, 1.0 / 50.0, f->labels);
    RegionOptions outline;
    outline.spacing = 1.5 / 50.0;
    outline.mmPerUnit = 50.0;
    RemeshBandOptions remesh;
    remesh.targetEdge = 1.5 / 50.0;
    remesh.ringWidth = 13.0 / 50.0;
    remesh.inputVertexCount = static_cast<int>(f->raw.vertexCount());
    for (auto _ : state) {
        const Region region = buildRegion(f->raw, markers, outline);
        const Region remeshed = remeshBand(region, remesh);
        const GrownRegion grown = growRegion(remeshed, 10.0 / 50.0);
        benchmark::DoNotOptimize(closeRegion(grown.patch, Closing::Fan));
        state.counters["patch_vertices"] = static_cast<double>(grown.patch.vertices.size());
    }
}
BENCHMARK(BM_SmoothRegionPreparationHeadCheek)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
