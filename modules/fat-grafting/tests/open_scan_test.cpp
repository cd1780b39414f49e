// Open scans (what 3D photo systems deliver): the shared head cut to a face with eye holes and
// a neck cut. Every volume comes from the region's own closed model, so both cheeks take the
// requested volume exactly (measured here independently, as the change of the whole mesh's
// signed volume about one fixed point: exact for a patch that moves with a fixed rim, on an
// open mesh too), and the result equals the closed head's (to rounding on the face-only copy,
// within a few tenths of a mm with eye holes near the rim). Skipped where ../shared is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "fake_host.h"
#include "logic/fat_grafting_logic.h"
#include "logic/unit_conversion.h"
#include "planner/geometry/bvh.h"
#include "planner/geometry/hausdorff.h"
#include "planner/geometry/markups.h"
#include "planner/geometry/volume.h"
#include "planner/io/mesh_io.h"
#include "test_paths.h"

using namespace planner;
using namespace planner::fat_grafting;
using planner::fat_grafting::test::FakeHost;

namespace {

TriMesh loadHead(const std::string& path) {
    io::ImportOptions options;
    options.unit = LengthUnit::Decimetre;
    options.scale = 0.5;
    return io::readMesh(path, options).mesh;
}

// The face only: the back of the head and below the chin gone, and holes at both eyes when
// `eyes` (dm; the face looks along +z, +y is up, the eyes are at x = ±0.33, y = 0.82, found on a
// render). Vertices are kept (unreferenced where their triangles went), so indices match the
// closed head; the triangles are renumbered.
TriMesh openFace(const TriMesh& head, bool eyes) {
    TriMesh out = head;
    Eigen::Index kept = 0;
    for (Eigen::Index t = 0; t < head.F.rows(); ++t) {
        const Vec3 c = (head.V.row(head.F(t, 0)) + head.V.row(head.F(t, 1)) + head.V.row(head.F(t, 2))) / 3.0;
        const bool back = c.z() < 0.3, neck = c.y() < -0.5;
        const bool eye = eyes && c.z() > 0.6 && std::abs(std::abs(c.x()) - 0.33) < 0.14 && std::abs(c.y() - 0.83) < 0.06;
        if (!back && !neck && !eye) out.F.row(kept++) = head.F.row(t);
    }
    out.F.conservativeResize(kept, 3);
    return out;
}

// The left-cheek fixture, or its mirror image x -> -x put onto the face along the view
// direction (-z), as a surgeon would place it on the right cheek of this asymmetric face.
std::string cheekMarkers(const TriMesh& head, bool right) {
    const std::string left = planner::test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json";
    if (!right) return left;
    geometry::Markups m = geometry::readMarkups(left);
    const geometry::TriangleBvh bvh(head);
    for (auto& p : m.points) {
        const Vec3 from(-p.positionMm.x() / 100.0, p.positionMm.y() / 100.0, 3.0);  // dm
        geometry::RayHit hit;
        EXPECT_TRUE(bvh.rayCast(from, Vec3(0, 0, -1), hit));
        p.positionMm = 100.0 * hit.point.position;
    }
    const std::string path = (std::filesystem::temp_directory_path() / "open-scan-right-cheek.mrk.json").string();
    geometry::writeMarkups(path, m);
    return path;
}

struct Outcome {
    TriMesh result;
    double injectedCm3 = 0;  // measured here
    Json report;
};

Outcome graft(const TriMesh& input, const std::string& markers, double volumeCm3) {
    FakeHost host;
    FatGraftingLogic logic{host};
    const std::string id = host.add("head", input, {{"source", {{"unit", "dm"}, {"scale", 0.5}, {"to_dm", 0.5}}}});
    logic.call("select_model", {{"model_id", id}});
    logic.call("markers.load", {{"path", markers}});
    logic.call("params.set", {{"volume_cm3", volumeCm3}});
    logic.call("region.confirm", Json::object());
    Outcome out;
    if (!host.waitIdle(logic, 120) || logic.state() != State::Ready) {
        ADD_FAILURE() << logic.stateJson().dump();
        return out;
    }
    logic.call("simulate.start", Json::object());
    EXPECT_TRUE(host.waitIdle(logic, 300));
    Json done;
    for (const auto& e : host.events)
        if (e.value("type", "") == "completed" || e.value("type", "") == "error") done = e;
    if (done.value("type", "") != "completed") {
        ADD_FAILURE() << done.dump();
        return out;
    }
    out.report = done["report"];
    out.result = host.model(done["result_model_id"]).mesh;
    const Vec3 o = input.V.colwise().mean().transpose();
    out.injectedCm3 = units::dm3ToCm3((geometry::sixTimesVolumeAbout(out.result.V, out.result.F, o) -
                                       geometry::sixTimesVolumeAbout(input.V, input.F, o)) /
                                      6.0);
    return out;
}

// The triangles of `m` within `radius` of `centre`, as a mesh of their own (only their vertices).
TriMesh crop(const TriMesh& m, const Vec3& centre, double radius) {
    std::vector<int> local(static_cast<size_t>(m.V.rows()), -1);
    std::vector<Eigen::Index> keptTriangles;
    int count = 0;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        const Vec3 c = (m.V.row(m.F(t, 0)) + m.V.row(m.F(t, 1)) + m.V.row(m.F(t, 2))) / 3.0;
        if ((c - centre).norm() >= radius) continue;
        keptTriangles.push_back(t);
        for (int k = 0; k < 3; ++k)
            if (local[static_cast<size_t>(m.F(t, k))] < 0) local[static_cast<size_t>(m.F(t, k))] = count++;
    }
    TriMesh out;
    out.V.resize(count, 3);
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
        if (local[static_cast<size_t>(v)] >= 0) out.V.row(local[static_cast<size_t>(v)]) = m.V.row(v);
    out.F.resize(static_cast<Eigen::Index>(keptTriangles.size()), 3);
    for (size_t i = 0; i < keptTriangles.size(); ++i)
        for (int k = 0; k < 3; ++k)
            out.F(static_cast<Eigen::Index>(i), k) = local[static_cast<size_t>(m.F(keptTriangles[i], k))];
    return out;
}

}  // namespace

// Where the scan's holes are beyond the remeshed zone (face only), the open head's result is the
// closed head's (the cut, the remeshing and the solve see the same surface, visited in the order
// of its positions, not its numbers): measured 0 mm. Eye holes inside the remeshed zone (about
// 25 mm around the outline) pin their border there, the greedy remeshing then takes other steps
// and the rim's vertices differ, the shapes by a few tenths of a mm (measured 0.12 and 0.21 mm
// before this ordering change, 0.31 mm after): a bound that still catches a real difference (a
// wrong volume or a wrong region moves the graft by millimetres).
constexpr double kSameSurfaceToleranceMm = 1e-6;
constexpr double kHolesNearToleranceMm = 0.5;

TEST(OpenScan, BothCheeksTakeTheRequestAndMatchTheClosedHead) {
    const auto scan = planner::test::sharedHeadScan();
    if (!scan) GTEST_SKIP() << "the shared head scan is absent";
    const TriMesh closed = loadHead(*scan);
    for (const bool eyes : {false, true})
    for (const bool right : {false, true}) {
        const TriMesh open = openFace(closed, eyes);
        ASSERT_LT(open.F.rows(), closed.F.rows() * 3 / 4);  // really cut: the back, the neck (and the eyes)
        SCOPED_TRACE(std::string(right ? "right cheek" : "left cheek") + (eyes ? ", eye holes" : ", face only"));
        const double request = right ? 8.0 : 6.0;  // the requests
        const std::string markers = cheekMarkers(closed, right);
        const Outcome onClosed = graft(closed, markers, request);
        const Outcome onOpen = graft(open, markers, request);
        ASSERT_FALSE(onOpen.report.is_null());
        ASSERT_FALSE(onClosed.report.is_null());
        EXPECT_NEAR(onOpen.injectedCm3, request, 1e-3 * request) << onOpen.report.dump();
        EXPECT_NEAR(onClosed.injectedCm3, request, 1e-3 * request);
        EXPECT_NEAR(onOpen.report["injected_cm3"].get<double>(), request, 1e-3 * request);
        EXPECT_EQ(onOpen.report["status"], "converged");
        Vec3 centre = Vec3::Zero();
        for (const auto& m : onOpen.report["markers"]) centre += Vec3(m["position_dm"][0], m["position_dm"][1], m["position_dm"][2]);
        centre /= static_cast<double>(onOpen.report["markers"].size());
        // Each result's cheek (3 cm around the outline's centre) against the other's larger
        // crop, so that the crops' own ragged edges do not count.
        const double openToClosed =
            geometry::hausdorffDistance(crop(onOpen.result, centre, 0.3), crop(onClosed.result, centre, 0.4)).maxAToB;
        const double closedToOpen =
            geometry::hausdorffDistance(crop(onClosed.result, centre, 0.3), crop(onOpen.result, centre, 0.4)).maxAToB;
        const double apartMm = units::dmToMm(std::max(openToClosed, closedToOpen));
        std::cout << (right ? "right" : "left") << " cheek, " << (eyes ? "eye holes" : "face only")
                  << ": open vs closed " << apartMm << " mm\n";
        EXPECT_LT(apartMm, eyes ? kHolesNearToleranceMm : kSameSurfaceToleranceMm);
    }
}
