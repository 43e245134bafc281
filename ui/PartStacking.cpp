#include "PartStacking.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cell/PolygonGeometry.h"

namespace visguide::ui {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

// Segments pq and rs cross at a point inside both (not at an end, not collinear): the regions on
// either side then share area.
bool crossProperly(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                   const Eigen::Vector2d& s) {
    constexpr double eps = 1e-9;
    const double d1 = cross(q - p, r - p), d2 = cross(q - p, s - p);
    const double d3 = cross(s - r, p - r), d4 = cross(s - r, q - r);
    return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) &&
           ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

// Some vertex of a lies inside b and off its boundary (by more than a micrometre).
bool vertexStrictlyInside(const Polygon2d& a, const Polygon2d& b) {
    for (size_t i = 0; i < a.size(); ++i) {
        if (!polygon::contains(b, a[i])) continue;
        double d = INFINITY;
        for (size_t j = 0; j < b.size(); ++j)
            d = std::min(d, polygon::pointSegmentDistance(a[i], b[j], b[(j + 1) % b.size()]));
        if (d > 1e-3) return true;
    }
    return false;
}

}  // namespace

bool PartStacking::overlap(const ScenePart& a, const ScenePart& b) {
    const Polygon2d pa = a.outlineInBase(), pb = b.outlineInBase();
    if (pa.size() < 3 || pb.size() < 3) return false;
    if (!polygon::bounds(pa).overlaps(polygon::bounds(pb))) return false;
    for (size_t i = 0; i < pa.size(); ++i)
        for (size_t j = 0; j < pb.size(); ++j)
            if (crossProperly(pa[i], pa[(i + 1) % pa.size()], pb[j], pb[(j + 1) % pb.size()]))
                return true;
    // No crossing edges: overlapping only if one lies inside the other (or they coincide).
    return vertexStrictlyInside(pa, pb) || vertexStrictlyInside(pb, pa) ||
           (polygon::contains(pb, pa[0]) && polygon::contains(pa, pb[0]) &&
            polygon::contains(pb, (pa[0] + pa[pa.size() / 2]) / 2));
}

void PartStacking::settle(std::vector<ScenePart>& parts, int laid) {
    std::vector<size_t> order(parts.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) {
        const bool li = parts[i].id == laid, lj = parts[j].id == laid;
        if (li != lj) return lj;  // the part laid goes last
        return parts[i].base_height_mm < parts[j].base_height_mm;
    });
    std::vector<size_t> settled;
    for (size_t i : order) {
        double h = 0;
        for (size_t j : settled)
            if (overlap(parts[i], parts[j]))
                h = std::max(h, parts[j].base_height_mm + parts[j].shape->thickness_mm);
        parts[i].base_height_mm = h;
        settled.push_back(i);
    }
}

}  // namespace visguide::ui
