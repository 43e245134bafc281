#include "RandomScene.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "scene/PartLibrary.h"

namespace visguide::ui {

void RandomScene::fill(Scene& scene, const std::vector<std::string>& names,
                       const Calibration& calib, int count, unsigned seed, int touching_pairs) {
    if (names.empty()) throw std::invalid_argument("random scene: no part class to draw");
    if (!calib.imageSizeKnown())
        throw std::invalid_argument("random scene: the calibration knows no image size to fill");
    std::mt19937 rng(seed);
    scene.parts.clear();
    const Eigen::Vector2d lo = calib.pixelToBase({60, 60}),
                          hi = calib.pixelToBase(
                              {calib.image_width - 60.0, calib.image_height - 60.0});
    const double x0 = std::min(lo.x(), hi.x()), x1 = std::max(lo.x(), hi.x());
    const double y0 = std::min(lo.y(), hi.y()), y1 = std::max(lo.y(), hi.y());
    std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1), ua(-180, 180);
    std::uniform_int_distribution<size_t> un(0, names.size() - 1);
    auto radius = [](const PartShape& s) {
        double r = 0;
        const Eigen::Vector2d c = s.centroid();
        for (const auto& p : s.outline) r = std::max(r, (p - c).norm());
        return r;
    };
    auto centreOf = [](const ScenePart& p) {
        const Eigen::Vector2d c = p.shape->centroid();
        const double a = p.pose.theta_deg * M_PI / 180.0;
        return Eigen::Vector2d(p.pose.x + std::cos(a) * c.x() - std::sin(a) * c.y(),
                               p.pose.y + std::sin(a) * c.x() + std::cos(a) * c.y());
    };
    int placed = 0;
    for (int attempt = 0; placed < count && attempt < 500; ++attempt) {
        auto shape = samplePart(names[un(rng)]);
        PlanarPose pose{ux(rng), uy(rng), ua(rng)};
        ScenePart probe;
        probe.shape = shape;
        probe.pose = pose;
        const Eigen::Vector2d c = centreOf(probe);
        bool free = true;
        for (const auto& other : scene.parts)
            if ((centreOf(other) - c).norm() < radius(*other.shape) + radius(*shape) + 12)
                free = false;
        if (!free) continue;
        scene.addPart(shape, pose);
        ++placed;
    }
    // Touching pairs: slide a new part towards an existing one until their outlines meet.
    for (int t = 0; t < touching_pairs && t < int(scene.parts.size()); ++t) {
        const ScenePart anchor = scene.parts[size_t(t)];
        auto shape = samplePart(names[un(rng)]);
        const double dir = ua(rng) * M_PI / 180.0;
        const double theta = ua(rng);
        auto at = [&](double d) {
            ScenePart p;
            p.shape = shape;
            p.pose = PlanarPose{0, 0, theta};
            const Eigen::Vector2d off = centreOf(p);  // the shape's centre at its own origin
            const Eigen::Vector2d target =
                centreOf(anchor) + d * Eigen::Vector2d(std::cos(dir), std::sin(dir));
            p.pose.x = target.x() - off.x();
            p.pose.y = target.y() - off.y();
            return p;
        };
        auto overlaps = [&](const ScenePart& p) {
            // Sample the new outline's points inside the anchor and vice versa (dense enough for
            // MECCANO strips, whose edges are straight).
            auto inside = [](const Polygon2d& poly, const Eigen::Vector2d& q) {
                bool in = false;
                for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
                    if ((poly[i].y() > q.y()) != (poly[j].y() > q.y()) &&
                        q.x() < (poly[j].x() - poly[i].x()) * (q.y() - poly[i].y()) /
                                        (poly[j].y() - poly[i].y()) +
                                    poly[i].x())
                        in = !in;
                return in;
            };
            auto dense = [](const Polygon2d& poly) {
                Polygon2d out;
                for (size_t i = 0; i < poly.size(); ++i) {
                    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
                    const int n = std::max(1, int((b - a).norm() / 0.2));
                    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (double(k) / n));
                }
                return out;
            };
            const Polygon2d a = anchor.outlineInBase(), b = p.outlineInBase();
            for (const auto& q : dense(b))
                if (inside(a, q)) return true;
            for (const auto& q : dense(a))
                if (inside(b, q)) return true;
            return false;
        };
        double lo_d = 0, hi_d = radius(*anchor.shape) + radius(*shape) + 1;
        if (overlaps(at(hi_d))) continue;
        for (int i = 0; i < 30; ++i) {
            const double mid = 0.5 * (lo_d + hi_d);
            (overlaps(at(mid)) ? lo_d : hi_d) = mid;
        }
        const ScenePart p = at(hi_d + 0.05);  // 0.05 mm apart: touching, as the camera sees it
        bool clash = false;
        for (const auto& other : scene.parts)
            if (other.id != anchor.id &&
                (centreOf(other) - centreOf(p)).norm() < radius(*other.shape) + radius(*shape) + 2)
                clash = true;
        if (!clash) scene.addPart(shape, p.pose);
    }
}

}  // namespace visguide::ui
