#include "vision/PoseRefiner.h"

#include <algorithm>
#include <cmath>

#include "vision/EdgeExtractor.h"

namespace visguide {

RefineResult PoseRefiner::refine(const cv::Mat& grey, const ShapeModel& M, const MatchPose& start,
                                 const RefineSettings& settings)
{
    // A sparse point set first, all points to finish.
    const bool round = M.isRound();
    const auto& pts0 = M.level(0).points;
    MatchPose c = start;
    double range = 3.0;
    double matched = 0, inView = 0;
    const float brightOverDark = static_cast<float>(M.brightOverDark());
    for (int it = 0; it < 9; ++it) {
        const size_t stride = it < 3 ? 4 : 1;
        const double cth = std::cos(c.theta), sth = std::sin(c.theta);
        cv::Matx44d A = cv::Matx44d::zeros();
        cv::Vec4d bvec(0, 0, 0, 0);
        matched = 0;
        inView = 0;
        const double tukey = std::max(0.5, range * 0.5);
        for (size_t i = 0; i < pts0.size(); i += stride) {
            const ModelPoint& q = pts0[i];
            const double mx = c.s * (cth * q.x - sth * q.y), my = c.s * (sth * q.x + cth * q.y);
            const cv::Point2f p(static_cast<float>(mx + c.u), static_cast<float>(my + c.v));
            if (p.x < 1 || p.y < 1 || p.x > grey.cols - 2 || p.y > grey.rows - 2)
                continue;
            inView += 1;
            const cv::Point2f n(static_cast<float>(cth * q.nx - sth * q.ny),
                                static_cast<float>(sth * q.nx + cth * q.ny));
            float t = 0, slope = 0;
            if (!EdgeExtractor::searchAlong(grey, p, n, static_cast<float>(range), settings.sign,
                                            settings.min_slope, t, slope, brightOverDark))
                continue;
            if (std::abs(t) <= 1.0)
                matched += 1;
            if (std::abs(t) >= tukey)
                continue;
            const double w0 = std::pow(1 - (t / tukey) * (t / tukey), 2);
            // Residual along the normal: n . (p(pose + d) - e) with e = p + t n.
            const double J[4] = {n.x, n.y, n.x * (-my) + n.y * mx, n.x * (mx / c.s) + n.y * (my / c.s)};
            for (int r = 0; r < 4; ++r) {
                bvec[r] += w0 * J[r] * t;
                for (int k = 0; k < 4; ++k)
                    A(r, k) += w0 * J[r] * J[k];
            }
        }
        if (round)
            A(2, 2) += 1e9;  // a round part has no angle to fit
        for (int r = 0; r < 4; ++r)
            A(r, r) += 1e-6;
        cv::Vec4d d;
        if (!cv::solve(A, bvec, d, cv::DECOMP_CHOLESKY))
            break;
        c.u += d[0];
        c.v += d[1];
        c.theta += d[2];
        c.s = std::clamp(c.s + d[3], settings.scale_min - 0.02, settings.scale_max + 0.02);
        range = std::max(1.5, range * 0.7);
        if (stride == 1 && it >= 4 && std::abs(d[0]) + std::abs(d[1]) < 2e-4 && std::abs(d[2]) < 2e-6)
            break;
    }
    RefineResult r;
    const double n = static_cast<double>(std::max<size_t>(1, pts0.size()));
    r.matched_fraction = matched / n;
    r.coverage = inView / n;
    c.score = r.matched_fraction;
    r.pose = c;
    return r;
}

}  // namespace visguide
