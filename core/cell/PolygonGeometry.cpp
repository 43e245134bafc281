#include "cell/PolygonGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/Location.h"

namespace visguide::polygon {

Polygon2d placed(const Polygon2d& local, const PlanarPose& pose, bool mirrored) {
    const double c = cosDeg(pose.theta_deg), s = sinDeg(pose.theta_deg);
    Polygon2d out;
    out.reserve(local.size());
    for (const auto& p : local) {
        const double x = p.x(), y = mirrored ? -p.y() : p.y();
        out.emplace_back(pose.x + c * x - s * y, pose.y + s * x + c * y);
    }
    if (mirrored) std::reverse(out.begin(), out.end());  // keep the winding
    return out;
}

Polygon2d rectangle(const Eigen::Vector2d& centre, double heading_deg, double length,
                    double width) {
    const Eigen::Vector2d ax(cosDeg(heading_deg), sinDeg(heading_deg));
    const Eigen::Vector2d ay(-ax.y(), ax.x());
    const Eigen::Vector2d hx = ax * (length / 2), hy = ay * (width / 2);
    return {centre - hx - hy, centre + hx - hy, centre + hx + hy, centre - hx + hy};
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

bool contains(const Polygon2d& poly, const Eigen::Vector2d& p) {
    const size_t n = poly.size();
    bool inside = false;
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const auto& a = poly[i];
        const auto& b = poly[j];
        if (pointSegmentDistance(p, a, b) < 1e-12) return true;
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < x) inside = !inside;
        }
    }
    return inside;
}

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Lower bound of the distance between the segments' bounding boxes: prunes most pairs.
double boxGap(const Eigen::Vector2d& a1, const Eigen::Vector2d& a2, const Eigen::Vector2d& b1,
              const Eigen::Vector2d& b2) {
    const double dx = std::max({0.0, std::min(b1.x(), b2.x()) - std::max(a1.x(), a2.x()),
                                std::min(a1.x(), a2.x()) - std::max(b1.x(), b2.x())});
    const double dy = std::max({0.0, std::min(b1.y(), b2.y()) - std::max(a1.y(), a2.y()),
                                std::min(a1.y(), a2.y()) - std::max(b1.y(), b2.y())});
    return std::hypot(dx, dy);
}

bool onSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

bool segmentsIntersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                       const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
    const double d1 = cross(q1, q2, p1), d2 = cross(q1, q2, p2);
    const double d3 = cross(p1, p2, q1), d4 = cross(p1, p2, q2);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return true;
    if (d1 == 0 && onSegment(p1, q1, q2)) return true;
    if (d2 == 0 && onSegment(p2, q1, q2)) return true;
    if (d3 == 0 && onSegment(q1, p1, p2)) return true;
    if (d4 == 0 && onSegment(q2, p1, p2)) return true;
    return false;
}

double segmentDistance(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                       const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
    if (segmentsIntersect(p1, p2, q1, q2)) return 0;
    return std::min({pointSegmentDistance(p1, q1, q2), pointSegmentDistance(p2, q1, q2),
                     pointSegmentDistance(q1, p1, p2), pointSegmentDistance(q2, p1, p2)});
}

// The edges of `poly` (edge k runs from vertex k to k + 1) whose box comes within `margin` of
// `other`: no other edge can lie closer than that to any edge inside `other`'s bounds.
std::vector<size_t> edgesNear(const Polygon2d& poly, const Bounds& other, double margin) {
    std::vector<size_t> near;
    for (size_t k = 0; k < poly.size(); ++k) {
        const auto& p = poly[k];
        const auto& q = poly[(k + 1) % poly.size()];
        const Bounds edge{p.cwiseMin(q), p.cwiseMax(q)};
        if (edge.overlaps(other, margin)) near.push_back(k);
    }
    return near;
}

}  // namespace

bool boundariesMeet(const Polygon2d& a, const Polygon2d& b) {
    for (size_t i = 0; i < a.size(); ++i) {
        const auto& a1 = a[i];
        const auto& a2 = a[(i + 1) % a.size()];
        for (size_t j = 0; j < b.size(); ++j) {
            const auto& b1 = b[j];
            const auto& b2 = b[(j + 1) % b.size()];
            if (boxGap(a1, a2, b1, b2) > 0) continue;
            if (segmentsIntersect(a1, a2, b1, b2)) return true;
        }
    }
    return false;
}

bool intersects(const Polygon2d& a, const Polygon2d& b) {
    if (a.empty() || b.empty()) return false;
    if (!bounds(a).overlaps(bounds(b))) return false;
    if (boundariesMeet(a, b)) return true;
    // No edges meet: either disjoint or one wholly inside the other.
    return contains(a, b.front()) || contains(b, a.front());
}

double boundaryDistance(const Polygon2d& a, const Polygon2d& b) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < a.size(); ++i) {
        const auto& a1 = a[i];
        const auto& a2 = a[(i + 1) % a.size()];
        for (size_t j = 0; j < b.size(); ++j) {
            const auto& b1 = b[j];
            const auto& b2 = b[(j + 1) % b.size()];
            if (boxGap(a1, a2, b1, b2) >= best) continue;
            best = std::min(best, segmentDistance(a1, a2, b1, b2));
        }
    }
    return best;
}

bool closerThan(const Polygon2d& a, const Polygon2d& b, double gap_mm) {
    if (a.empty() || b.empty()) return false;
    const Bounds bounds_a = bounds(a), bounds_b = bounds(b);
    if (!bounds_a.overlaps(bounds_b, gap_mm)) return false;
    // Only the edge pairs near the other polygon's bounds are compared: placing a touching part
    // asks this some 200 times, for outlines of up to 96 edges that mostly face away.
    const std::vector<size_t> near_b = edgesNear(b, bounds_a, gap_mm);
    for (const size_t i : edgesNear(a, bounds_b, gap_mm)) {
        const auto& a1 = a[i];
        const auto& a2 = a[(i + 1) % a.size()];
        for (const size_t j : near_b) {
            const auto& b1 = b[j];
            const auto& b2 = b[(j + 1) % b.size()];
            if (boxGap(a1, a2, b1, b2) >= gap_mm) continue;
            if (segmentDistance(a1, a2, b1, b2) < gap_mm) return true;
        }
    }
    return contains(a, b.front()) || contains(b, a.front());
}

double distance(const Polygon2d& a, const Polygon2d& b) {
    if (intersects(a, b)) return 0;
    return boundaryDistance(a, b);
}

bool Bounds::overlaps(const Bounds& o, double margin) const {
    return lo.x() - margin <= o.hi.x() && o.lo.x() - margin <= hi.x() &&
           lo.y() - margin <= o.hi.y() && o.lo.y() - margin <= hi.y();
}

Bounds bounds(const Polygon2d& poly) {
    Bounds b{Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
             Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity())};
    for (const auto& p : poly) {
        b.lo = b.lo.cwiseMin(p);
        b.hi = b.hi.cwiseMax(p);
    }
    return b;
}

}  // namespace visguide::polygon
