#include "cell/PartArrivalGenerator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "cell/PolygonGeometry.h"

namespace visguide {

PartArrivalGenerator::PartArrivalGenerator(
    const ArrivalConfig& config, const Conveyor& conveyor,
    std::map<std::string, std::shared_ptr<const PartShape>> shapes)
    : config_(config), shapes_(std::move(shapes)) {
    if (config.class_mix.empty()) throw std::invalid_argument("arrival class mix is empty");
    for (const auto& [name, weight] : config.class_mix) {
        if (!(weight > 0))
            throw std::invalid_argument("class '" + name + "' has weight " +
                                        std::to_string(weight) + ", must be > 0");
        auto it = shapes_.find(name);
        if (it == shapes_.end() || !it->second || it->second->outline.size() < 3)
            throw std::invalid_argument("no part shape for class '" + name + "'");
    }
    if (!(config.rate_per_min > 0) || !std::isfinite(config.rate_per_min))
        throw std::invalid_argument("arrival rate must be > 0 parts/min, got " +
                                    std::to_string(config.rate_per_min));
    if (!(config.touching_share >= 0 && config.touching_share <= 1))
        throw std::invalid_argument("touching share must be in [0, 1], got " +
                                    std::to_string(config.touching_share));
    if (!(config.belt_width_mm >= 0)) throw std::invalid_argument("belt width must be >= 0 mm");
    along_ = conveyor.direction();
    across_ = Eigen::Vector2d(along_.y(), -along_.x());  // +x for a belt along +y
    // Arrivals per minute become a mean spacing along the belt.
    mean_spacing_mm_ = conveyor.speed() * 60.0 / config.rate_per_min;
}

const std::shared_ptr<const PartShape>& PartArrivalGenerator::shape(const std::string& name) const {
    auto it = shapes_.find(name);
    if (it == shapes_.end()) throw std::invalid_argument("no part shape for class '" + name + "'");
    return it->second;
}

std::vector<PartArrival> PartArrivalGenerator::generate(
    int count, const std::function<void(int laid_out)>& laid_out) const {
    if (count < 0) throw std::invalid_argument("part count must be >= 0");
    std::mt19937_64 rng(config_.seed);
    std::vector<std::string> names;
    std::vector<double> weights;
    for (const auto& [name, weight] : config_.class_mix) {
        names.push_back(name);
        weights.push_back(weight);
    }
    std::discrete_distribution<int> pick_class(weights.begin(), weights.end());
    std::exponential_distribution<double> gap(1.0 / mean_spacing_mm_);
    std::uniform_real_distribution<double> unit(0.0, 1.0);

    std::vector<PartArrival> out;
    std::vector<Polygon2d> outlines;  // placed at travel 0, same order as out
    out.reserve(count);
    // Upstream is -along: each new part lies further upstream than the last (in the mean).
    double cursor_along = config_.entry_along_mm;

    auto overlapsOthers = [&](const Polygon2d& candidate, int except, double min_gap) {
        const polygon::Bounds b = polygon::bounds(candidate);
        // Only the last few parts can be near: they are ordered along the belt.
        for (int k = static_cast<int>(outlines.size()) - 1, seen = 0; k >= 0 && seen < 12;
             --k, ++seen) {
            if (k == except) continue;
            if (!b.overlaps(polygon::bounds(outlines[k]), min_gap)) continue;
            if (polygon::closerThan(candidate, outlines[k], min_gap)) return true;
        }
        return false;
    };

    for (int i = 0; i < count; ++i) {
        PartArrival a;
        a.id = i + 1;
        a.class_name = names[pick_class(rng)];
        const PartShape& shape = *shapes_.at(a.class_name);
        const Eigen::Vector2d c_local = shape.centroid();
        const double theta = 360.0 * unit(rng) - 180.0;
        auto poseWithCentroidAt = [&](const Eigen::Vector2d& p_C) {
            const double c = cosDeg(theta), s = sinDeg(theta);
            const Eigen::Vector2d rc(c * c_local.x() - s * c_local.y(),
                                     s * c_local.x() + c * c_local.y());
            return PlanarPose{p_C.x() - rc.x(), p_C.y() - rc.y(), theta};
        };
        const bool touching = !out.empty() && unit(rng) < config_.touching_share;
        bool placed = false;
        if (touching) {
            // Slide the new part towards the previous one along a random upstream-ish direction
            // until the gap between the outlines is the drawn one (bisection on the distance).
            const PartArrival& prev = out.back();
            const PartShape& prev_shape = *shapes_.at(prev.class_name);
            const Polygon2d& prev_outline = outlines.back();
            const Eigen::Vector2d prev_C =
                polygon::placed({prev_shape.centroid()}, prev.pose_at_zero)[0];
            // A gap of a few micrometres still counts as touching for the camera, and keeps the
            // outlines from overlapping.
            const double want_gap = std::max(0.005, config_.touching_gap_max_mm * unit(rng));
            for (int attempt = 0; attempt < 8 && !placed; ++attempt) {
                const double phi = (unit(rng) - 0.5) * 200.0;  // within +/-100 deg of upstream
                const Eigen::Vector2d dir =
                    -(cosDeg(phi) * along_ + sinDeg(phi) * across_).normalized();
                double lo = 0, hi = 200;  // distance of the centroid from prev_C
                auto at = [&](double r) {
                    return polygon::placed(shape.outline, poseWithCentroidAt(prev_C + r * dir));
                };
                if (polygon::closerThan(at(hi), prev_outline, want_gap)) continue;
                for (int it = 0; it < 28; ++it) {  // 200 mm / 2^28: under a micrometre
                    const double mid = (lo + hi) / 2;
                    (polygon::closerThan(at(mid), prev_outline, want_gap) ? lo : hi) = mid;
                }
                const PlanarPose pose = poseWithCentroidAt(prev_C + hi * dir);
                const Polygon2d outline = polygon::placed(shape.outline, pose);
                const double lateral = across_.dot(prev_C + hi * dir) - config_.lateral_centre_mm;
                if (std::abs(lateral) > config_.belt_width_mm / 2) continue;
                if (overlapsOthers(outline, static_cast<int>(outlines.size()) - 1,
                                   config_.min_gap_mm))
                    continue;
                a.pose_at_zero = pose;
                a.touching_neighbour = prev.id;
                a.neighbour_gap_mm = polygon::distance(outline, prev_outline);
                outlines.push_back(outline);
                placed = true;
            }
        }
        if (!placed) {
            cursor_along -= gap(rng);
            for (int attempt = 0;; ++attempt) {
                const double lateral =
                    config_.lateral_centre_mm + (unit(rng) - 0.5) * config_.belt_width_mm;
                const Eigen::Vector2d p_C = cursor_along * along_ + lateral * across_;
                const PlanarPose pose = poseWithCentroidAt(p_C);
                const Polygon2d outline = polygon::placed(shape.outline, pose);
                if (!overlapsOthers(outline, -1, config_.min_gap_mm)) {
                    a.pose_at_zero = pose;
                    outlines.push_back(outline);
                    break;
                }
                cursor_along -= config_.min_gap_mm + 2.0 * (attempt + 1);  // make room upstream
            }
        }
        const Eigen::Vector2d p_C = polygon::placed({c_local}, a.pose_at_zero)[0];
        a.arrival_travel_mm = config_.entry_along_mm - along_.dot(p_C);
        cursor_along = std::min(cursor_along, along_.dot(p_C));
        out.push_back(a);
        if (laid_out) laid_out(static_cast<int>(out.size()));
    }
    return out;
}

}  // namespace visguide
