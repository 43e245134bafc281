#include "vision/PoseRefiner.h"

#include <algorithm>
#include <cmath>

#include "vision/EdgeExtractor.h"

namespace visguide {

namespace {
// The stretch's prior, of the data's weight times the squared model radius (its Jacobian's
// scale): weak, a few percent of what the outline says.
constexpr double kStretchPrior = 0.01;
}  // namespace

RefineResult PoseRefiner::refine(const cv::Mat& grey, const ShapeModel& M, const MatchPose& start,
                                 const RefineSettings& settings) {
    // A sparse point set first, all points to finish.
    const bool round = M.isRound();
    const auto& pts0 = M.level(0).points;
    MatchPose c = start;
    double offset = 0;  // of the outline along the model normals (RefineSettings)
    const bool fit_offset = !round && settings.max_outline_offset_px > 0;
    // The anisotropic stretch E = [[a, b], [b, -a]] about the origin, in the image (RefineSettings)
    double stretch_a = 0, stretch_b = 0;
    const bool fit_stretch = settings.max_stretch > 0;
    const int unknowns = fit_stretch ? 7 : 5;  // u, v, angle, scale, offset [, a, b]
    double range = settings.initial_range_px;
    double matched = 0, inView = 0;
    double matched_without_offset = 0;  // the same edges scored against the similarity alone
    const float brightOverDark = static_cast<float>(M.brightOverDark());
    for (int it = 0; it < 9; ++it) {
        const size_t stride = it < 3 ? 4 : 1;
        const double cth = std::cos(c.theta), sth = std::sin(c.theta);
        cv::Matx<double, 7, 7> A = cv::Matx<double, 7, 7>::zeros();
        cv::Vec<double, 7> bvec = cv::Vec<double, 7>::all(0);
        double weight_sum = 0;
        matched = 0;
        matched_without_offset = 0;
        inView = 0;
        const double tukey = std::max(0.5, range * 0.5);
        for (size_t i = 0; i < pts0.size(); i += stride) {
            const ModelPoint& q = pts0[i];
            const double mx = c.s * (cth * q.x - sth * q.y), my = c.s * (sth * q.x + cth * q.y);
            const cv::Point2f n(static_cast<float>(cth * q.nx - sth * q.ny),
                                static_cast<float>(sth * q.nx + cth * q.ny));
            const double dx = mx + offset * n.x, dy = my + offset * n.y;
            const cv::Point2f p(static_cast<float>(c.u + dx + stretch_a * dx + stretch_b * dy),
                                static_cast<float>(c.v + dy + stretch_b * dx - stretch_a * dy));
            if (p.x < 1 || p.y < 1 || p.x > grey.cols - 2 || p.y > grey.rows - 2) continue;
            inView += 1;
            float t = 0, slope = 0;
            if (!EdgeExtractor::searchAlong(grey, p, n, static_cast<float>(range), settings.sign,
                                            settings.min_slope, t, slope, brightOverDark))
                continue;
            if (std::abs(t) <= 1.0) matched += 1;
            if (std::abs(t + offset) <= 1.0) matched_without_offset += 1;
            if (std::abs(t) >= tukey) continue;
            const double w0 = std::pow(1 - (t / tukey) * (t / tukey), 2);
            // Residual along the normal: n . (p(pose + d) - e) with e = p + t n.
            const double J[7] = {n.x,
                                 n.y,
                                 n.x * (-my) + n.y * mx,
                                 n.x * (mx / c.s) + n.y * (my / c.s),
                                 1.0,
                                 n.x * dx - n.y * dy,
                                 n.x * dy + n.y * dx};
            weight_sum += w0;
            for (int r = 0; r < unknowns; ++r) {
                bvec[r] += w0 * J[r] * t;
                for (int k = 0; k < unknowns; ++k) A(r, k) += w0 * J[r] * J[k];
            }
        }
        if (round) A(2, 2) += 1e9;  // a round part has no angle to fit
        // On a near-round part an offset and a change of scale move the outline alike; the prior
        // (a tenth of the data's weight) leaves such a change to the scale.
        A(4, 4) += fit_offset ? 0.1 * weight_sum : 1e9;
        // Without the stretch its rows are empty and solve to 0.
        const double stretch_prior =
            fit_stretch ? kStretchPrior * weight_sum * M.radius() * M.radius() : 1.0;
        A(5, 5) += stretch_prior;
        A(6, 6) += stretch_prior;
        for (int r = 0; r < 7; ++r) A(r, r) += 1e-6;
        cv::Vec<double, 7> d;
        if (!cv::solve(A, bvec, d, cv::DECOMP_CHOLESKY)) break;
        c.u += d[0];
        c.v += d[1];
        c.theta += d[2];
        c.s = std::clamp(c.s + d[3], settings.scale_min - 0.02, settings.scale_max + 0.02);
        offset = std::clamp(offset + d[4], -settings.max_outline_offset_px,
                            settings.max_outline_offset_px);
        stretch_a = std::clamp(stretch_a + d[5], -settings.max_stretch, settings.max_stretch);
        stretch_b = std::clamp(stretch_b + d[6], -settings.max_stretch, settings.max_stretch);
        range = std::max(1.5, range * 0.7);
        if (stride == 1 && it >= 4 && std::abs(d[0]) + std::abs(d[1]) < 2e-4 &&
            std::abs(d[2]) < 2e-6)
            break;
    }
    RefineResult r;
    const double n = static_cast<double>(std::max<size_t>(1, pts0.size()));
    // The score is a count, the fit least squares: where the fitted offset matches fewer edges
    // than none (residual noise on a JPEG), the better of the two counts.
    r.matched_fraction = std::max(matched, matched_without_offset) / n;
    r.coverage = inView / n;
    c.score = r.matched_fraction;
    r.pose = c;
    r.outline_offset_px = offset;
    return r;
}

}  // namespace visguide
