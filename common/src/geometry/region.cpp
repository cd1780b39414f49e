#include "planner/geometry/region.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "editable_mesh.h"
#include "planner/geometry/bvh.h"
#include "planner/geometry/connected_components.h"
#include "planner/geometry/outline_curve.h"
#include "surface_paths.h"

namespace planner::geometry {

namespace {
using detail::EditableMesh;
using detail::PathPoint;

std::string markerName(size_t i) { return "marker " + std::to_string(i + 1); }

double meanEdgeLength(const TriMesh& m) {
    double sum = 0;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t)
        for (int k = 0; k < 3; ++k) sum += (m.V.row(m.F(t, k)) - m.V.row(m.F(t, (k + 1) % 3))).norm();
    return m.F.rows() > 0 ? sum / (3.0 * static_cast<double>(m.F.rows())) : 0.0;
}

// The edge length where the outline is: the mean over the markers' triangles. The whole
// mesh's mean would make the outline depend on parts of the scan far away (an open copy of a
// head, cut to the face, would cut its cheeks differently from the whole head).
double outlineEdgeLength(const TriMesh& m, const std::vector<SurfacePoint>& markers) {
    double sum = 0;
    for (const auto& p : markers)
        for (int k = 0; k < 3; ++k) sum += (m.V.row(m.F(p.triangle, k)) - m.V.row(m.F(p.triangle, (k + 1) % 3))).norm();
    return markers.empty() ? meanEdgeLength(m) : sum / (3.0 * static_cast<double>(markers.size()));
}

Vec3 barycentricIn(const EditableMesh& mesh, int t, const Vec3& p) {
    const auto& f = mesh.F[static_cast<size_t>(t)];
    const Vec3 a = mesh.V[static_cast<size_t>(f[0])], b = mesh.V[static_cast<size_t>(f[1])],
               c = mesh.V[static_cast<size_t>(f[2])];
    const Vec3 v0 = b - a, v1 = c - a, v2 = p - a;
    const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
    const double denom = d00 * d11 - d01 * d01;
    if (!(std::abs(denom) > 0)) return Vec3(1, 0, 0);
    const double v = (d11 * d20 - d01 * d21) / denom, w = (d00 * d21 - d01 * d20) / denom;
    return {1 - v - w, v, w};
}

// Makes the marker a vertex of the mesh: an existing vertex when it is (nearly) on one, a new
// vertex on an edge when it is (nearly) on an edge, else a new vertex splitting its triangle.
// snap > 0: a vertex of the triangle within that distance is taken as the point (a curve's
// sample may move that much along the surface; a marker may not).
int insertMarker(EditableMesh& mesh, const SurfacePoint& marker, std::map<int, std::vector<int>>& children,
                 double snap = 0.0) {
    auto& pieces = children[marker.triangle];
    if (pieces.empty()) pieces.push_back(marker.triangle);
    int best = pieces.front();
    Vec3 w = barycentricIn(mesh, best, marker.position);
    for (int t : pieces) {
        const Vec3 wt = barycentricIn(mesh, t, marker.position);
        if (wt.minCoeff() > w.minCoeff()) {
            best = t;
            w = wt;
        }
    }
    const auto f = mesh.F[static_cast<size_t>(best)];
    constexpr double kVertexSnap = 0.05, kEdgeSnap = 0.03;  // barycentric: avoids sliver triangles
    int top = 0;
    w.maxCoeff(&top);
    if (w(top) > 1.0 - kVertexSnap) return f[top];
    for (int v : f)
        if ((mesh.V[static_cast<size_t>(v)] - marker.position).norm() < snap) return v;
    const int before = mesh.triangleCount();
    int low = 0;
    w.minCoeff(&low);
    int x;
    if (w(low) < kEdgeSnap) {
        const int u = f[(low + 1) % 3], v = f[(low + 2) % 3];
        const double s = w((low + 2) % 3) / (w((low + 1) % 3) + w((low + 2) % 3));
        x = mesh.splitEdge(u, v, (1 - s) * mesh.V[static_cast<size_t>(u)] + s * mesh.V[static_cast<size_t>(v)]);
    } else {
        x = mesh.splitTriangle(best, marker.position);
    }
    for (int t = before; t < mesh.triangleCount(); ++t) {
        const int origin = mesh.parent[static_cast<size_t>(t)];
        auto& list = children[origin];
        if (list.empty()) list.push_back(origin);  // the row of the input triangle holds a piece too
        list.push_back(t);
    }
    return x;
}

std::pair<int, int> edgeKey(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// The ordered vertex paths of the outline, segment by segment, kept valid while later
// segments split edges the earlier ones run along.
struct Outline {
    std::vector<std::vector<int>> segments;
    std::set<std::pair<int, int>> edges;

    void add(std::vector<int> segment) {
        for (size_t i = 0; i + 1 < segment.size(); ++i) edges.insert(edgeKey(segment[i], segment[i + 1]));
        segments.push_back(std::move(segment));
    }
    // Edge u-v got vertex x: insert it into the segment that runs along u-v.
    void edgeSplit(int u, int v, int x) {
        if (!edges.erase(edgeKey(u, v))) return;
        edges.insert(edgeKey(u, x));
        edges.insert(edgeKey(x, v));
        for (auto& seg : segments)
            for (size_t i = 0; i + 1 < seg.size(); ++i)
                if (edgeKey(seg[i], seg[i + 1]) == edgeKey(u, v)) {
                    seg.insert(seg.begin() + static_cast<std::ptrdiff_t>(i) + 1, x);
                    return;
                }
    }
};

struct Side {
    std::vector<int> triangles;
    double area = 0.0;
    bool touchesOpenBoundary = false;
    Vec3 openBoundaryPoint = Vec3::Zero();  // a point of the first open edge it touches
    bool hasNonManifoldEdge = false;        // an edge of 3 or more triangles: a fin, a doubled triangle
    Vec3 nonManifoldPoint = Vec3::Zero();   // the middle of the first such edge
    bool hasRepeatedCorner = false;         // a triangle with two corners on one vertex
    Vec3 repeatedCornerPoint = Vec3::Zero();
};

// Flood fill over triangles, never crossing an outline edge.
Side floodFill(const EditableMesh& mesh, const std::vector<int>& seeds, const std::set<std::pair<int, int>>& cut,
               std::vector<int>& label, int id) {
    Side side;
    std::vector<int> stack;
    for (int s : seeds)
        if (label[static_cast<size_t>(s)] == 0) {
            label[static_cast<size_t>(s)] = id;
            stack.push_back(s);
        }
    while (!stack.empty()) {
        const int t = stack.back();
        stack.pop_back();
        side.triangles.push_back(t);
        side.area += mesh.area(t);
        const auto& f = mesh.F[static_cast<size_t>(t)];
        if ((f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) && !side.hasRepeatedCorner) {
            side.hasRepeatedCorner = true;
            side.repeatedCornerPoint = mesh.V[static_cast<size_t>(f[0] == f[1] ? f[0] : f[2])];
        }
        for (int k = 0; k < 3; ++k) {
            const int a = f[k], b = f[(k + 1) % 3];
            if (cut.count(edgeKey(a, b))) continue;  // (an outline edge on the open boundary does not count)
            const auto across = mesh.trianglesWithEdge(a, b);
            if (across.size() == 1 && !side.touchesOpenBoundary) {
                side.touchesOpenBoundary = true;
                side.openBoundaryPoint = 0.5 * (mesh.V[static_cast<size_t>(a)] + mesh.V[static_cast<size_t>(b)]);
            }
            if (across.size() > 2 && !side.hasNonManifoldEdge) {
                side.hasNonManifoldEdge = true;
                side.nonManifoldPoint = 0.5 * (mesh.V[static_cast<size_t>(a)] + mesh.V[static_cast<size_t>(b)]);
            }
            for (int n : across)
                if (label[static_cast<size_t>(n)] == 0) {
                    label[static_cast<size_t>(n)] = id;
                    stack.push_back(n);
                }
        }
    }
    std::sort(side.triangles.begin(), side.triangles.end());
    return side;
}

Vec3 triangleNormal(const TriMesh& m, int t) {
    const Vec3 a = m.V.row(m.F(t, 0)), b = m.V.row(m.F(t, 1)), c = m.V.row(m.F(t, 2));
    const Vec3 n = (b - a).cross(c - a);
    return n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
}

// The area of a fan from the loop's centre to its edges: a surface spanning the outline, the
// yardstick for what an outline can plausibly enclose.
double spanningFanArea(const EditableMesh& mesh, const std::vector<int>& loop) {
    Vec3 centre = Vec3::Zero();
    for (int v : loop) centre += mesh.V[static_cast<size_t>(v)];
    centre /= static_cast<double>(loop.size());
    double area = 0.0;
    for (size_t k = 0; k < loop.size(); ++k) {
        const Vec3 a = mesh.V[static_cast<size_t>(loop[k])], b = mesh.V[static_cast<size_t>(loop[(k + 1) % loop.size()])];
        area += 0.5 * (a - centre).cross(b - centre).norm();
    }
    return area;
}

// The marker nearest to p, for messages.
size_t nearestMarker(const std::vector<SurfacePoint>& markers, const Vec3& p) {
    size_t best = 0;
    for (size_t i = 1; i < markers.size(); ++i)
        if ((markers[i].position - p).squaredNorm() < (markers[best].position - p).squaredNorm()) best = i;
    return best;
}

// ", 4.2 mm from it" when the options give the unit, else nothing.
std::string distanceText(const Vec3& p, const Vec3& marker, const RegionOptions& options) {
    if (!(options.mmPerUnit > 0)) return "";
    char text[48];
    std::snprintf(text, sizeof text, ", %.1f mm from it", (p - marker).norm() * options.mmPerUnit);
    return text;
}

std::string areaText(double area, double mmPerUnit) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g cm²", area * mmPerUnit * mmPerUnit / 100.0);
    return buf;
}

// Dense samples of a smooth outline can make the cut step back through a vertex it has just
// passed (a sample snapped onto a vertex the previous plane section also went through): a
// back-and-forth of a few edges, not a crossing. Cuts out every closed sub-loop of the loop
// shorter than `maxLength` (the loop is then simple there); a real crossing is between two
// parts of the outline far apart along it, and stays for the check that follows.
void pruneExcursions(const EditableMesh& mesh, std::vector<int>& loop, std::vector<size_t>& segmentOf, double maxLength) {
    for (bool changed = true; changed;) {
        changed = false;
        std::map<int, size_t> last;
        for (size_t k = 0; k < loop.size() && !changed; ++k) {
            const auto it = last.find(loop[k]);
            if (it != last.end()) {
                const size_t from = it->second;
                double length = 0;
                for (size_t j = from; j < k; ++j)
                    length += (mesh.V[static_cast<size_t>(loop[j + 1])] - mesh.V[static_cast<size_t>(loop[j])]).norm();
                double rest = -length;
                for (size_t j = 0; j < loop.size(); ++j)
                    rest += (mesh.V[static_cast<size_t>(loop[(j + 1) % loop.size()])] -
                             mesh.V[static_cast<size_t>(loop[j])]).norm();
                if (length <= maxLength && length < rest) {
                    loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(from), loop.begin() + static_cast<std::ptrdiff_t>(k));
                    segmentOf.erase(segmentOf.begin() + static_cast<std::ptrdiff_t>(from),
                                    segmentOf.begin() + static_cast<std::ptrdiff_t>(k));
                    changed = true;
                } else if (rest <= maxLength && rest < length) {  // the short way round passes the loop's start
                    loop = std::vector<int>(loop.begin() + static_cast<std::ptrdiff_t>(from),
                                            loop.begin() + static_cast<std::ptrdiff_t>(k));
                    segmentOf = std::vector<size_t>(segmentOf.begin() + static_cast<std::ptrdiff_t>(from),
                                                    segmentOf.begin() + static_cast<std::ptrdiff_t>(k));
                    changed = true;
                }
            }
            last[loop[k]] = k;
        }
    }
}

// Where a sample lands next to a vertex that the section to it went through, the cut steps
// past the sample and back (u -> v -> w with v beyond w: a spike, the outline reversing by more
// than 90 degrees), or makes a kink of a tiny step (v within a fifth of the sample spacing of
// u or w): one sliver triangle (u, v, w) that the remeshing cannot mend, since the outline must
// keep its vertices' places. Where that triangle exists, its edge u-w is the outline there.
void pruneKinks(const EditableMesh& mesh, std::vector<int>& loop, std::vector<size_t>& segmentOf, double spacing) {
    const double tiny = 0.2 * spacing;
    for (size_t k = 0; k < loop.size() && loop.size() > 3;) {
        const size_t n = loop.size();
        const int u = loop[(k + n - 1) % n], v = loop[k], w = loop[(k + 1) % n];
        const Vec3 in = mesh.V[static_cast<size_t>(v)] - mesh.V[static_cast<size_t>(u)];
        const Vec3 out = mesh.V[static_cast<size_t>(w)] - mesh.V[static_cast<size_t>(v)];
        bool kink = false;
        if (u != w && (in.dot(out) < 0 || std::min(in.norm(), out.norm()) < tiny))
            for (int t : mesh.trianglesWithEdge(u, w)) {
                const auto& f = mesh.F[static_cast<size_t>(t)];
                kink = kink || f[0] == v || f[1] == v || f[2] == v;
            }
        if (!kink) {
            ++k;
            continue;
        }
        loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(k));
        segmentOf.erase(segmentOf.begin() + static_cast<std::ptrdiff_t>(k));
        if (k > 0) --k;  // the turn at u changed
    }
}

void validateMarkers(const TriMesh& surface, const std::vector<SurfacePoint>& markers) {
    const size_t count = markers.size();
    if (count < 3)
        throw RegionError("An outline needs at least 3 markers; " + std::to_string(count) + " given.");
    if (surface.empty()) throw RegionError("The model has no surface to outline a region on.");
    for (size_t i = 0; i < count; ++i)
        if (markers[i].triangle < 0 || markers[i].triangle >= surface.F.rows() || !markers[i].position.allFinite())
            throw RegionError(markerName(i) + " is not on the model (place it on the surface again).");
    const double h = meanEdgeLength(surface);
    for (size_t i = 0; i < count; ++i) {
        const size_t j = (i + 1) % count;
        if ((markers[i].position - markers[j].position).norm() <= 1e-9 * std::max(h, 1e-300))
            throw RegionError(markerName(i) + " and " + markerName(j) +
                              " are at the same place; remove one of them.");
    }
    const Eigen::VectorXi component = connectedComponents(surface);
    for (size_t i = 1; i < count; ++i)
        if (component(surface.F(markers[i].triangle, 0)) != component(surface.F(markers[0].triangle, 0)))
            throw RegionError(markerName(0) + " and " + markerName(i) +
                              " are on different parts of the model; an outline must stay on one connected surface.");
}

// The length of a walk along the surface (a polyline through its points).
double walkLength(const std::vector<PathPoint>& walk) {
    double length = 0;
    for (size_t k = 1; k < walk.size(); ++k) length += (walk[k].position - walk[k - 1].position).norm();
    return length;
}

struct CutLoop {
    std::vector<int> loop;          // closed vertex loop, first not repeated
    std::vector<size_t> segmentOf;  // marker segment of every loop vertex
    std::vector<Vec3> curve;        // the points, as given
    int edgePathSegments = 0;
};

// The outline's points as vertices of the cut, in order: vertex (a mesh vertex), segment (the
// marker segment it lies on) and triangle (the surface triangle it was placed on) for each,
// and curve, every point as given (merged ones included).
struct OutlineVertices {
    std::vector<int> vertex, segment, triangle;
    std::vector<Vec3> curve;
};

// Every outline point becomes a vertex of mesh (in/out). Smooth samples that land on one vertex
// are merged; two markers on one vertex are the surgeon's to fix (a RegionError naming them).
OutlineVertices insertOutlineVertices(const std::vector<OutlinePoint>& points, size_t count, bool smooth,
                                      double spacing, EditableMesh& mesh) {
    OutlineVertices out;
    std::map<int, std::vector<int>> children;
    std::vector<int>& pointVertex = out.vertex;
    std::vector<int>& pointSegment = out.segment;
    std::vector<int>& pointTriangle = out.triangle;
    std::vector<Vec3>& curve = out.curve;
    for (const auto& p : points) {
        // A sample that lands beside a vertex takes the vertex: 0.2 mm along the curve is nothing,
        // a 0.1 mm step in the cut is a sliver the remeshing cannot mend (the outline's vertices
        // must keep to the cut).
        const int x = insertMarker(mesh, p.point, children, smooth && !p.marker ? 0.15 * spacing : 0.0);
        curve.push_back(p.point.position);
        if (!pointVertex.empty() && pointVertex.back() == x) {
            if (!smooth)
                throw RegionError(markerName(static_cast<size_t>(pointSegment.back())) + " and " +
                                  markerName(static_cast<size_t>(p.segment)) +
                                  " are too close together (on the same mesh vertex); remove one of them.");
            continue;
        }
        pointVertex.push_back(x);
        pointSegment.push_back(p.segment);
        pointTriangle.push_back(p.point.triangle);
    }
    while (pointVertex.size() > 1 && pointVertex.back() == pointVertex.front()) {
        if (!smooth)
            throw RegionError(markerName(count - 1) + " and " + markerName(0) +
                              " are too close together (on the same mesh vertex); remove one of them.");
        pointVertex.pop_back();
        pointSegment.pop_back();
        pointTriangle.pop_back();
    }
    if (pointVertex.size() < 3)
        throw RegionError("The markers are too close together to outline a region; place them farther apart.");
    return out;
}

// Joins each outline vertex to the next by the plane section (see region.h), cutting the
// crossed triangles of mesh (in/out) and recording the cut in outline; falls back to the edge
// path where the section cannot be walked, counted in edgePathSegments (in/out).
void joinOutlineVertices(const TriMesh& surface, const OutlineVertices& points, size_t count, bool smooth, double h,
                         EditableMesh& mesh, Outline& outline, int& edgePathSegments) {
    const std::vector<int>& pointVertex = points.vertex;
    const std::vector<int>& pointSegment = points.segment;
    const std::vector<int>& pointTriangle = points.triangle;
    const double onPlane = 0.05 * h;
    const size_t pointCount = pointVertex.size();
    for (size_t i = 0; i < pointCount; ++i) {
        const size_t j = (i + 1) % pointCount;
        const int a = pointVertex[i], b = pointVertex[j];
        const Vec3 normal = triangleNormal(surface, pointTriangle[i]) + triangleNormal(surface, pointTriangle[j]);
        std::vector<PathPoint> walk;
        std::vector<int> segment;
        // A plane section can run far round the model before it reaches b (a fold, the nose):
        // between close smooth samples that is never meant, and the short edge path is.
        const double chord = (mesh.V[static_cast<size_t>(b)] - mesh.V[static_cast<size_t>(a)]).norm();
        if (detail::planePath(mesh, a, b, normal, onPlane, walk) &&
            (!smooth || walkLength(walk) <= 3.0 * chord + 2.0 * h)) {
            for (const auto& p : walk) {
                if (p.vertex >= 0) {
                    segment.push_back(p.vertex);
                    continue;
                }
                const int x = mesh.splitEdge(p.u, p.v, p.position);
                outline.edgeSplit(p.u, p.v, x);
                segment.push_back(x);
            }
        } else {
            ++edgePathSegments;
            segment = detail::edgePath(mesh, a, b);
            if (segment.empty()) {
                const auto s = static_cast<size_t>(pointSegment[i]);
                throw RegionError("No path on the surface joins " + markerName(s) + " to " +
                                  markerName((s + 1) % count) + ".");
            }
        }
        outline.add(std::move(segment));
    }
}

// A closed loop must be simple: a vertex met twice means the outline crosses or touches itself
// (segmentOf names the marker segments of both passes in the RegionError).
void checkLoopIsSimple(const std::vector<int>& loop, const std::vector<size_t>& segmentOf, size_t count) {
    std::map<int, size_t> seen;
    for (size_t k = 0; k < loop.size(); ++k) {
        const auto [it, fresh] = seen.emplace(loop[k], segmentOf[k]);
        if (!fresh) {
            const size_t s = segmentOf[k];
            throw RegionError("The outline crosses or touches itself: the path from " + markerName(s) + " to " +
                              markerName((s + 1) % count) + " meets the path from " + markerName(it->second) +
                              " to " + markerName((it->second + 1) % count) +
                              ". Place the markers in order around the region.");
        }
    }
}

// The outline cut into `mesh` through `points` in order: every point becomes a vertex, each is
// joined to the next by the plane section (see region.h) with the crossed triangles split, or
// by the edge path where the section cannot be walked. Smooth samples that land on one vertex
// are merged (two markers on one vertex are the surgeon's to fix). Throws RegionError for a
// loop that crosses or touches itself.
CutLoop cutLoop(EditableMesh& mesh, const TriMesh& surface, const std::vector<OutlinePoint>& points, size_t count,
                bool smooth, double spacing, double h) {
    OutlineVertices pointsCut = insertOutlineVertices(points, count, smooth, spacing, mesh);
    // Join each point to the next by the plane section (see region.h), cutting the crossed
    // triangles; fall back to the edge path where the section cannot be walked.
    Outline outline;
    int edgePathSegments = 0;
    joinOutlineVertices(surface, pointsCut, count, smooth, h, mesh, outline, edgePathSegments);
    const std::vector<int>& pointSegment = pointsCut.segment;

    std::vector<int> loop;
    std::vector<size_t> segmentOf;  // marker segment of every loop vertex
    for (size_t i = 0; i < outline.segments.size(); ++i) {
        const auto& seg = outline.segments[i];
        for (size_t k = 0; k + 1 < seg.size(); ++k) {
            loop.push_back(seg[k]);
            segmentOf.push_back(static_cast<size_t>(pointSegment[i]));
        }
    }
    if (smooth) {
        pruneExcursions(mesh, loop, segmentOf, 2.0 * spacing + 2.0 * h);
        pruneKinks(mesh, loop, segmentOf, spacing);
    }
    checkLoopIsSimple(loop, segmentOf, count);

    CutLoop out;
    out.loop = std::move(loop);
    out.segmentOf = std::move(segmentOf);
    out.curve = std::move(pointsCut.curve);
    out.edgePathSegments = edgePathSegments;
    return out;
}

// The cut must follow the curve it was laid along: a vertex of it farther than `tolerance` from
// every curve point means a section ran off round a fold or a thin part, and the region it
// would enclose is not the one outlined (a leak). Throws RegionError naming the markers.
void checkCutFollowsCurve(const EditableMesh& mesh, const CutLoop& cut, double tolerance, double mmPerUnit, size_t count) {
    double worst = 0;
    size_t worstAt = 0;
    for (size_t k = 0; k < cut.loop.size(); ++k) {
        const Vec3& x = mesh.V[static_cast<size_t>(cut.loop[k])];
        double nearest = std::numeric_limits<double>::infinity();
        for (const Vec3& c : cut.curve) nearest = std::min(nearest, (c - x).squaredNorm());
        if (nearest > worst) {
            worst = nearest;
            worstAt = k;
        }
    }
    worst = std::sqrt(worst);
    if (worst <= tolerance) return;
    const size_t s = cut.segmentOf[worstAt];
    char away[64];
    if (mmPerUnit > 0) std::snprintf(away, sizeof away, "%.0f mm", worst * mmPerUnit);
    else std::snprintf(away, sizeof away, "%.3g model units", worst);
    throw RegionError("The outline cannot follow the curve from " + markerName(s) + " to " + markerName((s + 1) % count) +
                      " on this surface (it would run " + away +
                      " away from it, round a fold or a thin part): add a marker between them or move them.");
}

// The polygon outline's paths on the surface, marker to marker (each from its marker to the
// next, both included): the base the smooth curve is laid along.
std::vector<std::vector<Vec3>> polygonPaths(const TriMesh& surface, const std::vector<SurfacePoint>& markers, double h) {
    EditableMesh scratch(surface);
    std::vector<OutlinePoint> corners;
    for (size_t i = 0; i < markers.size(); ++i) corners.push_back({markers[i], static_cast<int>(i)});
    const CutLoop polygon = cutLoop(scratch, surface, corners, markers.size(), false, 0.0, h);
    std::vector<std::vector<Vec3>> paths(markers.size());
    for (size_t k = 0; k < polygon.loop.size(); ++k)
        paths[polygon.segmentOf[k]].push_back(scratch.V[static_cast<size_t>(polygon.loop[k])]);
    for (size_t i = 0; i < markers.size(); ++i) paths[i].push_back(markers[(i + 1) % markers.size()].position);
    return paths;
}

// The smooth outline's points: the spline laid along the polygon's surface paths, or, where
// there is no polygon to lay it along (its cut crosses itself, or a path wanders far round a
// fold), the spline projected alone.
std::vector<OutlinePoint> smoothPoints(const TriMesh& surface, const std::vector<SurfacePoint>& markers, double spacing,
                                       double h) {
    const TriangleBvh bvh(surface);
    const size_t count = markers.size();
    try {
        const auto paths = polygonPaths(surface, markers, h);
        for (size_t i = 0; i < paths.size(); ++i) {
            double length = 0;
            for (size_t k = 1; k < paths[i].size(); ++k) length += (paths[i][k] - paths[i][k - 1]).norm();
            const double chord = (markers[(i + 1) % count].position - markers[i].position).norm();
            if (length > 2.0 * chord + 4.0 * h) return smoothOutline(bvh, markers, spacing);
        }
        return smoothOutlineAlong(bvh, markers, paths, spacing);
    } catch (const RegionError&) {
        return smoothOutline(bvh, markers, spacing);
    }
}

// The two sides of the outline loop (closed, vertices of mesh): the triangles holding an outline
// edge forwards (left) or backwards (right) seed a flood fill over every edge not on the
// outline. Throws when the left fill reaches a right seed: the outline then runs around a handle
// and has no inside.
std::pair<Side, Side> outlineSides(const EditableMesh& mesh, const std::vector<int>& loop) {
    std::set<std::pair<int, int>> cut;
    std::vector<int> leftSeeds, rightSeeds;
    for (size_t k = 0; k < loop.size(); ++k) {
        const int a = loop[k], b = loop[(k + 1) % loop.size()];
        cut.insert(edgeKey(a, b));
        for (int t : mesh.trianglesWithEdge(a, b)) {
            const auto& f = mesh.F[static_cast<size_t>(t)];
            bool forwards = false;
            for (int e = 0; e < 3; ++e) forwards |= f[e] == a && f[(e + 1) % 3] == b;
            (forwards ? leftSeeds : rightSeeds).push_back(t);
        }
    }
    std::vector<int> label(mesh.F.size(), 0);  // #F: 1 left, 2 right
    const Side left = floodFill(mesh, leftSeeds, cut, label, 1);
    for (int t : rightSeeds)
        if (label[static_cast<size_t>(t)] == 1)
            throw RegionError(
                "The outline does not divide the surface into an inside and an outside (it runs around a "
                "handle or tube of the model); outline a patch that can be cut out.");
    const Side right = floodFill(mesh, rightSeeds, cut, label, 2);
    return {left, right};
}

// Whether the left side is the inside: the only non-empty side, else the only one without an
// open edge (the scan's own border lies outside a patch), else the smaller.
bool insideIsLeft(const Side& left, const Side& right) {
    bool chooseLeft;
    if (left.triangles.empty() || right.triangles.empty()) chooseLeft = !left.triangles.empty();
    else if (left.touchesOpenBoundary != right.touchesOpenBoundary) chooseLeft = !left.touchesOpenBoundary;
    else chooseLeft = left.area <= right.area;
    if (left.triangles.empty() && right.triangles.empty())
        throw RegionError("The outline encloses no part of the surface.");
    return chooseLeft;
}

// Plausibility of the chosen inside: no hole or fin inside, no leak. Throws a RegionError that
// names the defect and the marker nearest to it (a surgeon fixes the scan or moves markers, so
// the message says where); spanning is the area of a fan spanning the outline.
void checkInsidePlausible(const Side& inside, const Side& outside, double spanning,
                          const std::vector<SurfacePoint>& markers, const RegionOptions& options) {
    const size_t count = markers.size();
    const auto implausible = [&](const Side& side) {
        return options.maxAreaRatio > 0 && side.area > options.maxAreaRatio * spanning;
    };
    // A hole or a fin (whose free edges are open edges too) inside the outline of a closed head
    // makes the outside the only side without an open edge, and the whole head the region: when
    // that side is implausibly large and the other one is not, the defect is the other side's.
    const bool defectOutside = implausible(inside) && !inside.touchesOpenBoundary && !inside.hasNonManifoldEdge &&
                               !outside.triangles.empty() && outside.touchesOpenBoundary && !implausible(outside);
    const Side& defective = defectOutside ? outside : inside;
    if (inside.hasRepeatedCorner) {  // (its edges are non-manifold too: the cause, named first)
        const size_t near = nearestMarker(markers, inside.repeatedCornerPoint);
        throw RegionError("The outlined region contains a degenerate triangle of the scan (two of its corners are "
                          "one vertex), nearest to " +
                          markerName(near) + distanceText(inside.repeatedCornerPoint, markers[near].position, options) +
                          ". Repair the scan there (e.g. MeshLab: Remove Zero Area Faces), or outline a patch that "
                          "does not contain it.");
    }
    if (defective.hasNonManifoldEdge) {
        const size_t near = nearestMarker(markers, defective.nonManifoldPoint);
        throw RegionError("The outlined region contains a non-manifold edge of the scan, where three or more "
                          "triangles meet (a fin, or a triangle stored twice), nearest to " +
                          markerName(near) + distanceText(defective.nonManifoldPoint, markers[near].position, options) +
                          ": its surface has no single inside. Repair the scan there (e.g. MeshLab: Repair non "
                          "manifold edges, Remove duplicate faces), or outline a patch that does not contain it.");
    }
    if (defective.touchesOpenBoundary) {
        const size_t near = nearestMarker(markers, defective.openBoundaryPoint);
        throw RegionError("The outlined region contains a hole or an open edge of the scan (nearest to " +
                          markerName(near) + distanceText(defective.openBoundaryPoint, markers[near].position, options) +
                          "): its volume would not be defined. Move the outline off the hole, or outline a patch "
                          "that does not contain it.");
    }
    if (implausible(inside)) {
        const bool units = options.mmPerUnit > 0;
        char ratio[32];
        std::snprintf(ratio, sizeof ratio, "%.0f", spanning > 0 ? inside.area / spanning : 0.0);
        throw RegionError(
            "The outline does not close around a patch of the surface: the side it encloses (" +
            (units ? areaText(inside.area, options.mmPerUnit) : std::string("its area")) + ") is " + ratio +
            " times a surface spanning the outline" +
            (units ? " (" + areaText(spanning, options.mmPerUnit) + ")" : std::string()) +
            ". Check that markers 1 to " + std::to_string(count) +
            " go once around the region, on one side of any fold, hole or thin part.");
    }
}

// The region: the inside's triangles of mesh (as a TriMesh, V #V x 3, F #F x 3), their
// vertices, and the outline loop as its boundary, turned so the inside is on its left.
Region assembleBuiltRegion(const EditableMesh& mesh, const Side& inside, bool insideLeft, std::vector<int> loop,
                           std::vector<Vec3> curve, int edgePathSegments, double spanning) {
    Region region;
    region.surface = mesh.toTriMesh();
    region.edgePathSegments = edgePathSegments;
    region.triangles = inside.triangles;
    region.area = inside.area;
    region.curve = std::move(curve);
    region.spanningArea = spanning;
    std::vector<int> vertices;
    for (int t : inside.triangles)
        for (int v : mesh.F[static_cast<size_t>(t)]) vertices.push_back(v);
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    region.vertices = std::move(vertices);
    if (!insideLeft) std::reverse(loop.begin(), loop.end());
    region.boundaryLoop = loop;
    region.fixed = loop;
    std::sort(region.fixed.begin(), region.fixed.end());
    return region;
}

}  // namespace

Region buildRegion(const TriMesh& surface, const std::vector<SurfacePoint>& markers) {
    RegionOptions options;
    options.shape = OutlineShape::Polygon;
    return buildRegion(surface, markers, options);
}

Region buildRegion(const TriMesh& surface, const std::vector<SurfacePoint>& markers, const RegionOptions& options) {
    validateMarkers(surface, markers);
    const size_t count = markers.size();
    const bool smooth = options.shape == OutlineShape::Smooth;
    const double h = outlineEdgeLength(surface, markers);
    const double spacing = options.spacing > 0 ? options.spacing : h;
    std::vector<OutlinePoint> points;
    if (smooth) {
        points = smoothPoints(surface, markers, spacing, h);
    } else {
        for (size_t i = 0; i < count; ++i) points.push_back({markers[i], static_cast<int>(i)});
    }
    EditableMesh mesh(surface);
    CutLoop cut0 = cutLoop(mesh, surface, points, count, smooth, spacing, h);
    std::vector<int>& loop = cut0.loop;
    const int edgePathSegments = cut0.edgePathSegments;
    std::vector<Vec3>& curve = cut0.curve;
    // Between samples a spacing apart the cut is a plane section across a triangle or two, or the
    // edge path round them where the section cannot be walked (up to about an edge off): farther
    // from the curve than that, it has run off round a fold.
    if (smooth) checkCutFollowsCurve(mesh, cut0, 2.0 * spacing + h, options.mmPerUnit, count);

    const auto [left, right] = outlineSides(mesh, loop);
    const bool chooseLeft = insideIsLeft(left, right);
    const Side& inside = chooseLeft ? left : right;
    const Side& outside = chooseLeft ? right : left;
    const double spanning = spanningFanArea(mesh, loop);
    checkInsidePlausible(inside, outside, spanning, markers, options);
    return assembleBuiltRegion(mesh, inside, chooseLeft, std::move(loop), std::move(curve), edgePathSegments, spanning);
}

}  // namespace planner::geometry
