// Region workflow on the head scan after two 1->4 subdivisions (~140k vertices): snap the
// left-cheek markers, build the region, close it both ways, and measure area, volume and the
// fan closing's volume. Target: under 0.5 s for the whole chain. Skips (with a message) where
// the shared scan is absent.
#include <benchmark/benchmark.h>

#include <memory>

#include "planner/geometry/area.h"
#include "planner/geometry/bvh.h"
#include "planner/geometry/closing.h"
#include "planner/geometry/markups.h"
#include "planner/geometry/refine_region.h"
#include "planner/geometry/region.h"
#include "planner/geometry/snap_to_surface.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "planner/geometry/volume.h"
#include "read_ply_for_tests.h"
#include "test_paths.h"

namespace {

using namespace planner;
using namespace planner::geometry;

struct Fixture {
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
        out->dense = subdivideMidpoint(subdivideMidpoint(test::readPlyForTests(*path)));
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

}  // namespace

BENCHMARK_MAIN();
