#include "logic/compare_job.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "planner/geometry/bvh.h"
#include "planner/geometry/graft_retention.h"
#include "planner/geometry/mirror_plane.h"
#include "planner/geometry/region.h"
#include "planner/geometry/rigid_align_icp.h"
#include "planner/geometry/rigid_align_landmarks.h"
#include "planner/geometry/signed_distance_to_surface.h"
#include "planner/geometry/snap_to_surface.h"
#include "planner/geometry/volume_between_surfaces.h"
#include "planner/units.h"

namespace planner::compare {
namespace {

constexpr double kMm3PerCm3 = 1000.0;
constexpr double kMm2PerCm2 = 100.0;
constexpr int kHistogramBins = 40;
constexpr Eigen::Index kChunk = 4096;  // rows between two looks at the cancel flag

Vertices toRows(const std::vector<Vec3>& points, double factor) {
    Vertices out(static_cast<Eigen::Index>(points.size()), 3);
    for (size_t i = 0; i < points.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = factor * points[i].transpose();
    return out;
}

void check(const std::atomic<bool>& cancel) {
    if (cancel.load()) throw Cancelled();
}

// Signed distances of P to `surface` in chunks, looking at the cancel flag in between.
geometry::SignedDistances distancesTo(const Vertices& P, const TriMesh& surface, const std::atomic<bool>& cancel,
                                      const Progress& progress, const std::string& stage) {
    const geometry::TriangleBvh tree(surface);
    const geometry::PseudoNormals normals = geometry::pseudoNormals(surface);
    geometry::SignedDistances all;
    all.distance.resize(P.rows());
    all.closest.resize(P.rows(), 3);
    all.triangle.resize(P.rows());
    all.covered.resize(static_cast<size_t>(P.rows()));
    for (Eigen::Index begin = 0; begin < P.rows(); begin += kChunk) {
        check(cancel);
        const Eigen::Index n = std::min(kChunk, P.rows() - begin);
        const Vertices part = P.middleRows(begin, n);
        const geometry::SignedDistances d = geometry::signedDistanceToSurface(part, surface, tree, normals);
        all.distance.segment(begin, n) = d.distance;
        all.closest.middleRows(begin, n) = d.closest;
        all.triangle.segment(begin, n) = d.triangle;
        std::copy(d.covered.begin(), d.covered.end(), all.covered.begin() + begin);
        if (progress) progress(stage, static_cast<double>(begin + n) / static_cast<double>(P.rows()));
    }
    return all;
}

Json statistics(const std::vector<double>& d, const std::vector<char>& use) {
    double sum = 0.0, sumAbs = 0.0, sum2 = 0.0, lo = 0.0, hi = 0.0, maxAbs = 0.0;
    long long n = 0;
    for (size_t i = 0; i < d.size(); ++i) {
        if (!use[i]) continue;
        if (n == 0) lo = hi = d[i];
        lo = std::min(lo, d[i]);
        hi = std::max(hi, d[i]);
        maxAbs = std::max(maxAbs, std::abs(d[i]));
        sum += d[i];
        sumAbs += std::abs(d[i]);
        sum2 += d[i] * d[i];
        ++n;
    }
    if (n == 0) return Json{{"vertices", 0}};
    const double count = static_cast<double>(n);
    return Json{{"vertices", n},  {"mean_mm", sum / count}, {"mean_abs_mm", sumAbs / count}, {"rms_mm", std::sqrt(sum2 / count)},
                {"min_mm", lo},   {"max_mm", hi},           {"max_abs_mm", maxAbs}};
}

Json histogram(const std::vector<double>& d, const std::vector<char>& use, double range) {
    std::vector<long long> counts(kHistogramBins, 0);
    long long below = 0, above = 0;
    for (size_t i = 0; i < d.size(); ++i) {
        if (!use[i]) continue;
        const double x = (d[i] + range) / (2.0 * range) * kHistogramBins;
        if (x < 0) ++below;
        else if (x >= kHistogramBins) ++above;
        else ++counts[static_cast<size_t>(x)];
    }
    return Json{{"range_mm", {-range, range}}, {"bins", kHistogramBins}, {"counts", counts}, {"below", below},
                {"above", above}};
}

double autoRange(const std::vector<double>& d, const std::vector<char>& use) {
    std::vector<double> a;
    for (size_t i = 0; i < d.size(); ++i)
        if (use[i]) a.push_back(std::abs(d[i]));
    if (a.empty()) return 1.0;
    const size_t k = std::min(a.size() - 1, static_cast<size_t>(0.98 * static_cast<double>(a.size())));
    std::nth_element(a.begin(), a.begin() + static_cast<long>(k), a.end());
    const double r = a[k];
    // Round up to 1, 2 or 5 times a power of ten, so the legend reads well.
    if (!(r > 0)) return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(r)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= r) return m * p;
    return 10.0 * p;
}

// 1 for the vertices of `mesh` within `margin` of the region's triangles (or of their mirror images).
std::vector<char> nearRegion(const TriMesh& mesh, const geometry::Region& region, double margin,
                             const geometry::Plane* mirror) {
    TriMesh part{region.surface.V, Triangles(static_cast<Eigen::Index>(region.triangles.size()), 3)};
    for (size_t k = 0; k < region.triangles.size(); ++k)
        part.F.row(static_cast<Eigen::Index>(k)) = region.surface.F.row(region.triangles[k]);
    const geometry::TriangleBvh tree(part);
    std::vector<char> mask(static_cast<size_t>(mesh.V.rows()), 0);
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
        const Vec3 p = mesh.V.row(v).transpose();
        bool near = tree.closestPoint(p).distance <= margin;
        if (!near && mirror) near = tree.closestPoint(mirror->reflect(p)).distance <= margin;
        mask[static_cast<size_t>(v)] = near;
    }
    return mask;
}

Json transformJson(const geometry::RigidTransform& t) {
    Json m = Json::array();
    for (int r = 0; r < 3; ++r)
        m.push_back({t.rotation(r, 0), t.rotation(r, 1), t.rotation(r, 2), t.translation(r)});
    m.push_back({0.0, 0.0, 0.0, 1.0});
    return m;
}

}  // namespace

Align parseAlign(const std::string& text) {
    if (text == "icp") return Align::Icp;
    if (text == "landmarks") return Align::Landmarks;
    if (text == "landmarks+icp") return Align::LandmarksThenIcp;
    if (text == "none") return Align::None;
    throw std::invalid_argument("the alignment must be icp, landmarks, landmarks+icp or none, not \"" + text + "\"");
}

const char* alignName(Align align) {
    switch (align) {
        case Align::Icp: return "icp";
        case Align::Landmarks: return "landmarks";
        case Align::LandmarksThenIcp: return "landmarks+icp";
        case Align::None: return "none";
    }
    return "none";
}

CompareResult runCompare(const CompareInput& in, const std::atomic<bool>& cancel, const Progress& progress) {
    if (in.aDm.empty()) throw std::invalid_argument("the first model has no triangles");
    if (!in.mirror && in.bDm.empty()) throw std::invalid_argument("choose a second model to compare with (or mirror the first)");
    if (!(in.keepFraction > 0.0 && in.keepFraction <= 1.0)) throw std::invalid_argument("the ICP keep fraction must be in (0, 1]");
    const auto stage = [&](const std::string& name, double f) {
        if (progress) progress(name, f);
    };
    Json report = Json::object();
    TriMesh a{in.aDm.V * kMmPerDm, in.aDm.F};

    // The outline on A: the region whose volume is measured and which the alignment ignores.
    std::optional<geometry::Region> region;
    if (!in.outlineDm.empty()) {
        stage("outline", 0.0);
        std::vector<Vec3> markers;
        for (const Vec3& m : in.outlineDm) markers.push_back(kMmPerDm * m);
        geometry::RegionOptions options;
        options.mmPerUnit = 1.0;
        region = geometry::buildRegion(a, geometry::snapToSurface(a, markers, in.snapToleranceMm, {}, 1.0), options);
        a = region->surface;  // the same surface, its cut triangles split along the outline
        report["region_area_cm2"] = region->area / kMm2PerCm2;
    }
    check(cancel);

    TriMesh b;
    geometry::RigidTransform bToA;  // maps B's frame into A's
    bool converged = true;
    Json alignment{{"method", in.mirror ? "mirror" : alignName(in.align)}};
    if (in.mirror && in.mirrorFromLandmarks) {
        if (in.landmarksADm.size() != in.landmarksBDm.size() || in.landmarksADm.empty())
            throw std::invalid_argument("a mirror plane from landmarks needs pairs: as many points on one side (landmarks A) "
                                        "as on the other (landmarks B), at least one");
        const Vertices one = toRows(in.landmarksADm, kMmPerDm), other = toRows(in.landmarksBDm, kMmPerDm);
        const geometry::Plane plane = geometry::mirrorPlaneFromLandmarks(one, other);
        // How far each point's mirror image is from its partner: the landmarks' own asymmetry.
        double sum = 0.0, worst = 0.0;
        for (Eigen::Index i = 0; i < one.rows(); ++i) {
            const double e = (plane.reflect(one.row(i).transpose()) - other.row(i).transpose()).norm();
            sum += e * e;
            worst = std::max(worst, e);
        }
        b = geometry::reflectMesh(a, plane);
        report["mirror"] = Json{{"plane_from", "landmarks"},
                                {"plane_normal", {plane.normal.x(), plane.normal.y(), plane.normal.z()}},
                                {"plane_offset_mm", plane.offset},
                                {"landmark_pairs", one.rows()},
                                {"landmark_pair_rms_mm", std::sqrt(sum / static_cast<double>(one.rows()))},
                                {"landmark_pair_max_mm", worst}};
    } else if (in.mirror) {
        stage("mirror plane", 0.0);
        geometry::IcpOptions o;
        o.keepFraction = in.keepFraction;
        o.maxIterations = in.maxIterations;
        o.cancel = &cancel;
        geometry::Plane first{in.mirrorAxis.normalized(), in.mirrorAxis.normalized().dot(Vec3(a.V.colwise().mean().transpose()))};
        if (region) o.excluded = nearRegion(a, *region, in.excludeMarginMm, &first);
        o.onIteration = [&](int it, double) { stage("mirror plane", std::min(1.0, it / 30.0)); };
        const geometry::MirrorPlaneFit fit = geometry::mirrorPlaneAutomatic(a, in.mirrorAxis, o);
        check(cancel);
        converged = fit.icp.converged;
        b = geometry::reflectMesh(a, fit.plane);
        report["mirror"] = Json{{"plane_from", "automatic"},
                                {"plane_normal", {fit.plane.normal.x(), fit.plane.normal.y(), fit.plane.normal.z()}},
                                {"plane_offset_mm", fit.plane.offset},
                                {"asymmetry_rms_mm", fit.icp.rmsResidual},
                                {"icp_iterations", fit.icp.iterations},
                                {"icp_converged", fit.icp.converged}};
    } else {
        b = TriMesh{in.bDm.V * kMmPerDm, in.bDm.F};
        if (in.align == Align::Landmarks || in.align == Align::LandmarksThenIcp) {
            const auto l = geometry::rigidAlignLandmarks(toRows(in.landmarksBDm, kMmPerDm), toRows(in.landmarksADm, kMmPerDm));
            bToA = l.transform;
            alignment["landmark_rms_mm"] = l.rmsResidual;
            alignment["landmark_max_mm"] = l.maxResidual;
            alignment["landmark_pairs"] = in.landmarksADm.size();
        }
        if (in.align == Align::Icp || in.align == Align::LandmarksThenIcp) {
            // A moves onto B, so that the outline (known on A) can be kept out of it; B follows the inverse.
            stage("alignment", 0.0);
            geometry::IcpOptions o;
            o.initial = bToA.inverse();
            o.keepFraction = in.keepFraction;
            o.maxIterations = in.maxIterations;
            o.cancel = &cancel;
            if (region) o.excluded = nearRegion(a, *region, in.excludeMarginMm, nullptr);
            o.onIteration = [&](int it, double) { stage("alignment", std::min(1.0, it / 30.0)); };
            const geometry::IcpResult r = geometry::rigidAlignIcp(a, b, o);
            check(cancel);
            bToA = r.transform.inverse();
            converged = r.converged;
            alignment["icp_iterations"] = r.iterations;
            alignment["icp_converged"] = r.converged;
            alignment["icp_rms_mm"] = r.rmsResidual;
            alignment["icp_pairs"] = r.pairsUsed;
            alignment["icp_keep_fraction"] = in.keepFraction;
            alignment["excluded_margin_mm"] = region ? Json(in.excludeMarginMm) : Json(nullptr);
        }
        b = bToA.apply(b);
        alignment["rotation_deg"] = bToA.angleRadians() * 180.0 / M_PI;
        alignment["translation_mm"] = {bToA.translation.x(), bToA.translation.y(), bToA.translation.z()};
        alignment["transform_b_to_a_mm"] = transformJson(bToA);
    }
    report["alignment"] = alignment;

    // The map: every vertex of B to A.
    const geometry::SignedDistances d = distancesTo(b.V, a, cancel, progress, "distances");
    CompareResult out;
    out.converged = converged;
    out.distanceMm.assign(d.distance.data(), d.distance.data() + d.distance.size());
    out.covered = d.covered;
    out.inside.assign(out.covered.size(), 0);
    if (region) {
        const std::set<int> inRegion(region->triangles.begin(), region->triangles.end());
        for (size_t i = 0; i < out.inside.size(); ++i) out.inside[i] = inRegion.count(d.triangle(static_cast<Eigen::Index>(i))) > 0;
    }
    // And back, for the symmetric Hausdorff distance.
    const geometry::SignedDistances back = distancesTo(a.V, b, cancel, progress, "distances back");
    double maxBack = 0.0;
    for (Eigen::Index i = 0; i < back.distance.size(); ++i)
        if (back.covered[static_cast<size_t>(i)]) maxBack = std::max(maxBack, std::abs(back.distance(i)));

    Json distance{{"everywhere", statistics(out.distanceMm, out.covered)}};
    long long uncovered = 0;
    for (char c : out.covered) uncovered += !c;
    distance["uncovered_vertices"] = uncovered;
    std::vector<char> insideCovered(out.covered.size());
    for (size_t i = 0; i < insideCovered.size(); ++i) insideCovered[i] = out.covered[i] && out.inside[i];
    if (region) distance["inside_outline"] = statistics(out.distanceMm, insideCovered);
    const double everywhereMax = distance["everywhere"].value("max_abs_mm", 0.0);
    distance["hausdorff_mm"] = std::max(everywhereMax, maxBack);
    const double range = in.rangeMm > 0 ? in.rangeMm : autoRange(out.distanceMm, region ? insideCovered : out.covered);
    distance["histogram"] = histogram(out.distanceMm, region ? insideCovered : out.covered, range);
    distance["colour_range_mm"] = {-range, range};
    report["distance"] = distance;

    if (region) {
        stage("volume", 0.0);
        check(cancel);
        geometry::VolumeBetweenOptions vo;
        vo.maxDistance = 50.0;  // mm: farther is another part of the head, not the skin over the outline
        const auto v = geometry::volumeBetweenSurfaces(a, region->triangles, b, vo);
        const double cm3 = v.volume / kMm3PerCm3;
        report["volume_between_cm3"] = cm3;
        report["volume_samples"] = v.samples;
        report["volume_uncovered_samples"] = v.uncovered;
        if (in.mirror) report["deficit_cm3"] = cm3;  // what the mirrored healthy side has more
        if (in.injectedCm3 > 0) {
            const auto r = geometry::graftRetention(cm3, in.injectedCm3);
            report["follow_up"] = Json{{"injected_cm3", in.injectedCm3}, {"retained_cm3", r.retainedVolume},
                                       {"retention_percent", r.percent}};
        }
    } else if (in.injectedCm3 > 0) {
        throw std::invalid_argument("the retention needs the graft's outline (markers on the first model)");
    }
    {
        // Over the whole of A as well: on two closed surfaces it is their volume difference; on
        // open scans, the solid between them over A (the same convention as inside the outline).
        stage("volume everywhere", 0.0);
        check(cancel);
        geometry::VolumeBetweenOptions vo;
        vo.maxDistance = 50.0;
        vo.subdivisions = a.V.rows() < 200000 ? 1 : 0;  // a big scan is fine enough as it is
        const auto v = geometry::volumeBetweenSurfaces(a, {}, b, vo);
        report["volume_between_everywhere_cm3"] = v.volume / kMm3PerCm3;
        report["volume_everywhere_uncovered_samples"] = v.uncovered;
    }
    report["converged"] = converged;
    report["vertices_b"] = b.V.rows();
    out.bAlignedDm = TriMesh{b.V / kMmPerDm, b.F};
    out.report = std::move(report);
    return out;
}

}  // namespace planner::compare
