// Open scans (what 3D photo systems deliver): the shared head cut to a face with eye holes and
// a neck cut. Every volume comes from the region's own closed model, so both cheeks take the
// requested volume exactly (measured here independently, as the change of the whole mesh's
// signed volume about one fixed point: exact for a patch that moves with a fixed rim, on an
// open mesh too), and the result equals the closed head's (to rounding on the face-only copy,
// its graft within 0.1 mm with eye holes in the remeshed zone). Skipped where ../shared is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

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
    TriMesh regionBefore, regionAfter;  // the closed region at rest and solved (dm, same numbering)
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
    const auto folder = std::filesystem::temp_directory_path() / ("open-scan-export-" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder);
    logic.call("export", {{"out", folder.string()}});
    // In result.*'s unit and scale (report.json mesh_files): read into decimetres.
    std::ifstream reportFile(folder / "report.json");
    const Json files = Json::parse(reportFile)["mesh_files"];
    io::ImportOptions inResultUnit;
    inResultUnit.unit = parseLengthUnit(files["unit"].get<std::string>()).value();
    inResultUnit.scale = files["scale"].get<double>();
    out.regionBefore = io::readMesh((folder / "region-before.ply").string(), inResultUnit).mesh;
    out.regionAfter = io::readMesh((folder / "region-after.ply").string(), inResultUnit).mesh;
    std::filesystem::remove_all(folder);
    out.injectedCm3 = units::dm3ToCm3((geometry::sixTimesVolumeAbout(out.result.V, out.result.F, o) -
                                       geometry::sixTimesVolumeAbout(input.V, input.F, o)) /
                                      6.0);
    return out;
}

// The triangles of `m` for which keep(t) holds, as a mesh of their own (only their vertices).
template <typename Keep>
TriMesh keepTriangles(const TriMesh& m, Keep&& keep) {
    std::vector<int> local(static_cast<size_t>(m.V.rows()), -1);
    std::vector<Eigen::Index> keptTriangles;
    int count = 0;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        if (!keep(t)) continue;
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

// The triangles of `m` within `radius` of `centre`.
TriMesh crop(const TriMesh& m, const Vec3& centre, double radius) {
    return keepTriangles(m, [&](Eigen::Index t) {
        const Vec3 c = (m.V.row(m.F(t, 0)) + m.V.row(m.F(t, 1)) + m.V.row(m.F(t, 2))) / 3.0;
        return (c - centre).norm() < radius;
    });
}

// The graft of a result: its triangles whose three vertices lie off the input surface (moved by
// the simulation by more than `minMove`).
TriMesh movedPart(const TriMesh& result, const TriMesh& input, double minMove) {
    const geometry::TriangleBvh bvh(input);
    std::vector<char> moved(static_cast<size_t>(result.V.rows()), 0);
    for (Eigen::Index v = 0; v < result.V.rows(); ++v)
        moved[static_cast<size_t>(v)] = bvh.closestPoint(result.V.row(v).transpose()).distance > minMove;
    return keepTriangles(result, [&](Eigen::Index t) {
        return moved[static_cast<size_t>(result.F(t, 0))] && moved[static_cast<size_t>(result.F(t, 1))] &&
               moved[static_cast<size_t>(result.F(t, 2))];
    });
}

// How far apart two solutions of one graft are as motions of the skin (mm): for every vertex of
// a's region that moved, its displacement against b's interpolated at the same place of b's rest
// surface (its closest point there). Unlike the distance between the two results, this does not
// count how differently the two rest surfaces were triangulated.
double displacementGapMm(const Outcome& a, const Outcome& b) {
    const Vertices ua = a.regionAfter.V - a.regionBefore.V, ub = b.regionAfter.V - b.regionBefore.V;
    // b's skin: its triangles with a moving vertex (not the closing, not the unmoved ring).
    TriMesh skin = b.regionBefore;
    Eigen::Index kept = 0;
    for (Eigen::Index t = 0; t < skin.F.rows(); ++t) {
        bool moves = false;
        for (int k = 0; k < 3; ++k) moves = moves || ub.row(skin.F(t, k)).norm() > 0;
        if (moves) skin.F.row(kept++) = skin.F.row(t);
    }
    skin.F.conservativeResize(kept, 3);
    const geometry::TriangleBvh bvh(skin);
    double gap = 0;
    for (Eigen::Index v = 0; v < ua.rows(); ++v) {
        if (!(ua.row(v).norm() > 1e-7)) continue;  // fixed, or moved by less than 0.01 um (dm)
        const geometry::ClosestPoint c = bvh.closestPoint(a.regionBefore.V.row(v).transpose());
        Vec3 u = Vec3::Zero();
        for (int k = 0; k < 3; ++k) u += c.point.barycentric[k] * ub.row(skin.F(c.point.triangle, k)).transpose();
        gap = std::max(gap, (ua.row(v).transpose() - u).norm());
    }
    return units::dmToMm(gap);
}

}  // namespace

// Where the scan's holes are beyond the remeshed zone (face only), the open head's result is the
// closed head's (the cut, the remeshing and the solve see the same surface, visited in the order
// of its positions, not its numbers): measured 0 mm. Eye holes inside the remeshed zone (about
// 25 mm around the outline) pin their border there, so the greedy remeshing takes other steps and
// the two heads' cheeks are triangulated differently. The skin's motion still matches within
// 0.1 mm: measured 0.091 mm (left) and 0.029 mm (right), after the spring weights (the same
// membrane on any triangulation) and the band's edge as a straight distance to the outline (a path
// along edges depends on the triangulation); 0.134 mm (left) before. The surfaces themselves
// differ by up to 0.27 mm where the two triangulations of one curved, crumpled scan differ at
// rest (in the graft 0.23 mm at a patch where the scan's normals spread by 30-46 degrees).
constexpr double kSameSurfaceToleranceMm = 1e-6;
constexpr double kGraftToleranceMm = 0.1;
constexpr double kRetriangulatedToleranceMm = 0.5;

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
        auto apart = [&](const TriMesh& a, const TriMesh& b) {
            return units::dmToMm(std::max(geometry::hausdorffDistance(a, crop(onClosed.result, centre, 0.4)).maxAToB,
                                          geometry::hausdorffDistance(b, crop(onOpen.result, centre, 0.4)).maxAToB));
        };
        const double cheekMm = apart(crop(onOpen.result, centre, 0.3), crop(onClosed.result, centre, 0.3));
        const double minMove = units::mmToDm(0.01);
        const double graftMm =
            apart(movedPart(onOpen.result, open, minMove), movedPart(onClosed.result, closed, minMove));
        const double motionMm = std::max(displacementGapMm(onOpen, onClosed), displacementGapMm(onClosed, onOpen));
        std::cout << (right ? "right" : "left") << " cheek, " << (eyes ? "eye holes" : "face only")
                  << ": open vs closed: displacement " << motionMm << " mm, graft surface " << graftMm
                  << " mm, cheek surface " << cheekMm << " mm\n";
        EXPECT_LT(motionMm, eyes ? kGraftToleranceMm : kSameSurfaceToleranceMm);
        EXPECT_LT(graftMm, eyes ? kRetriangulatedToleranceMm : kSameSurfaceToleranceMm);
        EXPECT_LT(cheekMm, eyes ? kRetriangulatedToleranceMm : kSameSurfaceToleranceMm);
    }
}
