#include "vision/CoarseSearch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/core/hal/intrin.hpp>

namespace visguide {


CoarseSearch::CoarseSearch(const ShapeModel& model, int level, double angle_step_rad,
                           int angle_count, const std::vector<double>& scales)
    : level_(level)
{
    // Features: the level's edge points, spread out evenly.
    const auto& pts = model.level(level).points;
    std::vector<ModelPoint> chosen;
    const double f = 1.0 / (1 << level);
    const double minDist = std::max(1.0, pts.size() / 64.0) / f;
    for (size_t k = 0; k < pts.size(); ++k) {
        const ModelPoint& q = pts[(k * 7919) % pts.size()];
        bool ok = true;
        for (const auto& c : chosen)
            if (std::hypot(c.x - q.x, c.y - q.y) < minDist) {
                ok = false;
                break;
            }
        if (ok)
            chosen.push_back(q);
    }
    for (int a = 0; a < angle_count; ++a)
        for (double s : scales) {
            Template t;
            t.angle_rad = a * angle_step_rad;
            t.scale = s;
            const double c = std::cos(t.angle_rad), sn = std::sin(t.angle_rad);
            for (const auto& q : chosen) {
                const double x = s * (c * q.x - sn * q.y) * f, y = s * (sn * q.x + c * q.y) * f;
                const Feature ft{static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)),
                                 SpreadResponse::binOf(c * q.nx - sn * q.ny, sn * q.nx + c * q.ny)};
                bool dup = false;
                for (const auto& o : t.features)
                    dup = dup || (o.dx == ft.dx && o.dy == ft.dy && o.bin == ft.bin);
                if (!dup) {
                    t.features.push_back(ft);
                    reach_ = std::max({reach_, std::abs(ft.dx), std::abs(ft.dy)});
                }
            }
            templates_.push_back(std::move(t));
        }
}

std::vector<MatchPose> CoarseSearch::search(const SpreadResponse& response, const cv::Mat& roi,
                                            double threshold, int max_count) const
{
    const int W = response.width(), H = response.height();
    const int GW = response.gridWidth(), GH = response.gridHeight();
    CV_Assert(roi.type() == CV_8U && roi.cols == W && roi.rows == H && response.pad() >= reach_);

    // Grid points with at least one of their 2x2 pixels in the region, as row spans.
    cv::Mat cells(GH, GW, CV_8U, cv::Scalar(0));
    for (int y = 0; y < H; ++y) {
        const uchar* m = roi.ptr<uchar>(y);
        uchar* c = cells.ptr<uchar>(y >> 1);
        for (int x = 0; x < W; ++x)
            if (m[x])
                c[x >> 1] = 1;
    }
    std::vector<std::vector<std::pair<int, int>>> spans(static_cast<size_t>(GH));
    for (int j = 0; j < GH; ++j) {
        const uchar* m = cells.ptr<uchar>(j);
        for (int i = 0; i < GW;) {
            if (!m[i]) {
                ++i;
                continue;
            }
            const int i0 = i;
            while (i < GW && m[i])
                ++i;
            spans[static_cast<size_t>(j)].push_back({i0, i});
        }
    }

    // Scores are in per mille of the template's maximum.
    const int thr = std::max(0, static_cast<int>(threshold * 1000));
    constexpr int kMaxScore = 1000;
    if (thr > kMaxScore)
        return {};
    // Pass 1: each template's bound on the stride-2 grid; the (grid point, template) pairs that
    // reach the threshold, bucketed by their bound.
    struct Pair {
        int cell;
        int templ;
    };
    std::vector<std::vector<Pair>> byBound(static_cast<size_t>(kMaxScore - thr + 1));
    std::vector<int> scaleK(templates_.size());
    // Per grid row, the spans merged where whole 16-byte vectors from their starts would
    // overlap, summed as whole vectors (8-bit saturating: a sum that reaches 255 is taken as
    // the template's maximum).
    constexpr int kLanes = 16;
    std::vector<std::vector<std::pair<int, int>>> vectorSpans(static_cast<size_t>(GH));
    for (int j = 0; j < GH; ++j) {
        auto& out = vectorSpans[static_cast<size_t>(j)];
        for (const auto& sp : spans[static_cast<size_t>(j)]) {
            if (!out.empty() &&
                sp.first < out.back().first + (out.back().second - out.back().first + kLanes - 1) / kLanes * kLanes)
                out.back().second = sp.second;
            else
                out.push_back(sp);
        }
    }
    const size_t screenStep = response.screenStep();
    std::vector<const uchar*> rowZero;  // per feature, its screen map at grid row 0
    for (size_t ti = 0; ti < templates_.size(); ++ti) {
        const Template& t = templates_[ti];
        const int nf = static_cast<int>(t.features.size());
        const int k = (kMaxScore << 8) / (SpreadResponse::kMaxSimilarity * std::max(1, nf));
        scaleK[ti] = k;
        // The smallest raw sum whose score reaches the threshold.
        int raw = (thr * 256 + k - 1) / k;
        while (raw > 0 && (((raw - 1) * k) >> 8) >= thr)
            --raw;
        while (((raw * k) >> 8) < thr)
            ++raw;
        if (raw > SpreadResponse::kMaxSimilarity * nf)
            continue;
        raw = std::min(raw, 255);
        rowZero.clear();
        for (const auto& f : t.features)
            rowZero.push_back(response.screenRow(f.bin, f.dx & 1, f.dy & 1, f.dy >> 1) + (f.dx >> 1));
        auto keep = [&](int i, int j, int sum) {
            const int bound = sum >= 255 ? kMaxScore : std::min(kMaxScore, (sum * k) >> 8);
            byBound[static_cast<size_t>(bound - thr)].push_back({j * GW + i, static_cast<int>(ti)});
        };
        // Row by row, 16 grid points at a time, the sum over features held in a register.
        for (int j = 0; j < GH; ++j) {
            const uchar* inRegion = cells.ptr<uchar>(j);
            const size_t rowOffset = static_cast<size_t>(j) * screenStep;
            for (const auto& [i0, i1] : vectorSpans[static_cast<size_t>(j)]) {
#if CV_SIMD128
                const cv::v_uint8x16 rawV = cv::v_setall_u8(static_cast<uchar>(raw));
                for (int i = i0; i < i1; i += kLanes) {
                    cv::v_uint8x16 sum = cv::v_setzero_u8();
                    for (const uchar* r : rowZero)
                        sum += cv::v_load(r + rowOffset + i);  // saturating
                    if (!cv::v_check_any(sum >= rawV))
                        continue;
                    uchar lane[kLanes];
                    cv::v_store(lane, sum);
                    for (int q = 0; q < kLanes && i + q < GW; ++q)
                        if (inRegion[i + q] && lane[q] >= raw)
                            keep(i + q, j, lane[q]);
                }
#else
                for (int i = i0; i < i1; ++i) {
                    int sum = 0;
                    for (const uchar* r : rowZero)
                        sum += r[rowOffset + static_cast<size_t>(i)];
                    if (inRegion[i] && sum >= raw)
                        keep(i, j, sum);
                }
#endif
            }
        }
    }

    // Pass 2, best bound first: the dense score at the 2x2 pixels of each pair. Once every pair
    // bounded >= B is done, every pixel scoring >= B holds its exact best score and template,
    // so the local maxima >= B are final; we stop there when there are max_count of them.
    cv::Mat best(H, W, CV_16U, cv::Scalar(0)), bestT(H, W, CV_16U, cv::Scalar(0));
    std::vector<int> touched;  // pixels holding a score (y * W + x)
    std::vector<std::vector<const uchar*>> featurePtr(templates_.size());  // per template, lazily
    const size_t step = response.denseStep();
    auto isLocalMax = [&](int x, int y, ushort v) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int xx = x + dx, yy = y + dy;
                if ((dx || dy) && xx >= 0 && yy >= 0 && xx < W && yy < H) {
                    const ushort n = best.at<ushort>(yy, xx);
                    if (n > v || (n == v && (dy < 0 || (dy == 0 && dx < 0))))
                        return false;
                }
            }
        return true;
    };
    int done = kMaxScore + 1;  // every pair bounded >= done is evaluated
    for (int bound = kMaxScore; bound >= thr; --bound) {
        for (const Pair& pr : byBound[static_cast<size_t>(bound - thr)]) {
            const int k = scaleK[static_cast<size_t>(pr.templ)];
            std::vector<const uchar*>& features = featurePtr[static_cast<size_t>(pr.templ)];
            if (features.empty())
                for (const auto& f : templates_[static_cast<size_t>(pr.templ)].features)
                    features.push_back(response.denseRow(f.bin, f.dy) + f.dx);
            // The 2x2 pixels' sums at once, in four 16-bit lanes (sums are <= 4 x 64). The
            // pixels right of or below the image read the zero padding.
            const int i = pr.cell % GW, j = pr.cell / GW;
            const size_t offset0 = static_cast<size_t>(2 * j) * step + static_cast<size_t>(2 * i);
            const size_t offset1 = offset0 + step;
            uint64_t lanes = 0;
            for (const uchar* p : features) {
                const uint64_t a = p[offset0], b = p[offset0 + 1], c = p[offset1], d = p[offset1 + 1];
                lanes += a | (b << 16) | (c << 32) | (d << 48);
            }
            for (int q = 0; q < 4; ++q) {
                const int x = 2 * i + (q & 1), y = 2 * j + (q >> 1);
                if (x >= W || y >= H || !roi.ptr<uchar>(y)[x])
                    continue;
                const int v = (static_cast<int>((lanes >> (16 * q)) & 0xFFFF) * k) >> 8;
                ushort& b = best.ptr<ushort>(y)[x];
                ushort& bt = bestT.ptr<ushort>(y)[x];
                // Of equal scores the first template, as a dense pass in template order.
                if (v >= thr && (v > b || (v == b && pr.templ < bt))) {
                    if (b == 0)
                        touched.push_back(y * W + x);
                    b = static_cast<ushort>(v);
                    bt = static_cast<ushort>(pr.templ);
                }
            }
        }
        done = bound;
        if (max_count > 0 && bound > thr && bound % 16 == 0) {
            int maxima = 0;
            for (int px : touched) {
                const ushort v = best.at<ushort>(px / W, px % W);
                if (v >= bound && isLocalMax(px % W, px / W, v))
                    ++maxima;
            }
            if (maxima >= max_count)
                break;
        }
    }

    // The final local maxima (3x3; of equal neighbours the first in raster order), in raster
    // order.
    std::sort(touched.begin(), touched.end());
    std::vector<MatchPose> found;
    const double f0 = static_cast<double>(1 << level_), off = 0.5 * (f0 - 1);
    for (int px : touched) {
        const int x = px % W, y = px / W;
        const ushort v = best.at<ushort>(y, x);
        if (v < std::max(thr, done) || !isLocalMax(x, y, v))
            continue;
        const Template& t = templates_[bestT.at<ushort>(y, x)];
        MatchPose p;
        p.u = x * f0 + off;
        p.v = y * f0 + off;
        p.theta = t.angle_rad;
        p.s = t.scale;
        p.score = v / 1000.0;
        found.push_back(p);
    }
    return found;
}

}  // namespace visguide
