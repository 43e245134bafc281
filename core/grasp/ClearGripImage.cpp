#include "grasp/ClearGripImage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace visguide {
namespace {

// The share of a part the segmenter's threshold cap lets a belt pixel hold (vision/Segmenter.h),
// the mask-only constructor's assumption.
constexpr double kCappedEdgeShare = 0.3;

// How far (px) a part may reach from the centre of the nearest solid foreground pixel, when a
// pixel the mask calls belt may hold up to `edge_share` of its area in part: the part's edge runs
// through pixels the mask drops, and a corner of the part pokes furthest past them. For straight
// edges and corners of 90 degrees or wider the reach, found by brute force over corner positions
// and headings, is 1.18 px at a share of 0.2, 1.27 at 0.3 (the segmenter's cap), 1.49 at 0.5,
// 2.09 at 0.9: under this line by 0.09 px or more. A sharper corner reaches further (60 degrees:
// 1.57 px at 0.3). The clearance is measured to that reach, so it is never optimistic.
double reachBeyondMaskPx(double edge_share) { return 1.1 + 1.2 * edge_share; }

// Spacing (px) of the samples along a free window's outline; the distance field is 1-Lipschitz,
// so the outline's true minimum is at most half of it below the samples'.
constexpr double kOutlineStepPx = 0.25;
// Bilinear interpolation of the distance field between pixel centres overshoots the distance at
// d from the nearest centre by at most 1 / (4 d) (the field's curvature is at most 1 / d): a
// quarter pixel wherever the part is not already within reach.
constexpr double kInterpolationSlackPx = 0.25;

void buildPrefix(const cv::Mat& ones, std::vector<int>& prefix) {
    const int w = ones.cols;
    prefix.assign(static_cast<std::size_t>(ones.rows) * (w + 1), 0);
    for (int v = 0; v < ones.rows; ++v) {
        const uchar* src = ones.ptr<uchar>(v);
        int* row = prefix.data() + static_cast<std::size_t>(v) * (w + 1);
        for (int u = 0; u < w; ++u) row[u + 1] = row[u] + (src[u] ? 1 : 0);
    }
}

// The u-interval where the horizontal line at v crosses the convex quad; false if it misses.
bool rowSpan(const FingerQuad& q, double v, double& u_lo, double& u_hi) {
    u_lo = std::numeric_limits<double>::infinity();
    u_hi = -u_lo;
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d& a = q.uv[k];
        const Eigen::Vector2d& b = q.uv[(k + 1) % 4];
        if ((a.y() - v) * (b.y() - v) > 0) continue;
        if (a.y() == b.y()) {
            u_lo = std::min({u_lo, a.x(), b.x()});
            u_hi = std::max({u_hi, a.x(), b.x()});
        } else {
            const double u = a.x() + (v - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            u_lo = std::min(u_lo, u);
            u_hi = std::max(u_hi, u);
        }
    }
    return u_lo <= u_hi;
}

}  // namespace

ClearGripImage::ClearGripImage(const cv::Mat& mask, double mm_per_px, ClearGripTolerance tolerance)
    : ClearGripImage(mask, cv::Mat(), mm_per_px, kCappedEdgeShare, cv::Mat(), tolerance) {}

ClearGripImage::ClearGripImage(const cv::Mat& mask, const cv::Mat& roi, double mm_per_px,
                               double edge_share, const cv::Mat& levels,
                               ClearGripTolerance tolerance)
    : mm_per_px_(mm_per_px), tolerance_(tolerance) {
    if (mask.empty()) throw std::invalid_argument("ClearGripImage: the background mask is empty");
    if (mask.type() != CV_8UC1) {
        std::ostringstream msg;
        msg << "ClearGripImage: the background mask must be CV_8U with one channel, got type "
            << mask.type() << " with " << mask.channels() << " channel(s)";
        throw std::invalid_argument(msg.str());
    }
    if (!(mm_per_px > 0) || !std::isfinite(mm_per_px)) {
        std::ostringstream msg;
        msg << "ClearGripImage: mm per pixel must be positive and finite, got " << mm_per_px;
        throw std::invalid_argument(msg.str());
    }
    if (!(edge_share > 0 && edge_share <= 1)) {
        std::ostringstream msg;
        msg << "ClearGripImage: the mask's edge share must be in (0, 1], got " << edge_share;
        throw std::invalid_argument(msg.str());
    }
    part_reach_px_ = reachBeyondMaskPx(edge_share);
    if (tolerance.max_noise_pixels < 0) {
        std::ostringstream msg;
        msg << "ClearGripImage: max_noise_pixels must be >= 0, got " << tolerance.max_noise_pixels;
        throw std::invalid_argument(msg.str());
    }
    width_ = mask.cols;
    height_ = mask.rows;
    if (!roi.empty()) {
        if (roi.type() != CV_8UC1 || roi.size() != mask.size()) {
            std::ostringstream msg;
            msg << "ClearGripImage: the region of interest must be CV_8U of the mask's size "
                << width_ << "x" << height_ << ", got type " << roi.type() << " of " << roi.cols
                << "x" << roi.rows;
            throw std::invalid_argument(msg.str());
        }
        cv::Mat outside = roi == 0;
        has_roi_ = cv::countNonZero(outside) > 0;
        if (has_roi_) buildPrefix(outside, outside_prefix_);
    }

    cv::Mat fg = mask != 0;               // 255 / 0
    if (has_roi_) fg.setTo(0, roi == 0);  // nothing is seen outside
    cv::Mat fg01;
    fg.convertTo(fg01, CV_8U, 1.0 / 255.0);
    // 3x3 sums (<= 9, no overflow); outside the image counts as background.
    cv::Mat sums;
    cv::boxFilter(fg01, sums, CV_8U, cv::Size(3, 3), cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    solid_ = fg01 & (sums >= 2);  // a foreground pixel plus at least one foreground neighbour
    buildPrefix(fg01, fg_prefix_);
    buildPrefix(solid_, solid_prefix_);
    any_solid_ = cv::countNonZero(solid_) > 0;

    cv::Mat not_solid = solid_ == 0;
    cv::distanceTransform(not_solid, dist_to_solid_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    cv::Mat solid255 = solid_ != 0;
    cv::distanceTransform(solid255, depth_in_solid_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    if (!levels.empty()) {
        if (levels.type() != CV_32FC1 || levels.size() != mask.size()) {
            std::ostringstream msg;
            msg << "ClearGripImage: the levels image must be CV_32F of the mask's size " << width_
                << "x" << height_ << ", got type " << levels.type() << " of " << levels.cols << "x"
                << levels.rows;
            throw std::invalid_argument(msg.str());
        }
        if (any_solid_) prepareDimBlobs(levels, edge_share);
    }
}

// Each solid blob's level is the median of `levels` over its interior (pixels at least 2 px
// inside; over all its pixels when it has too few, which reads low and so errs on the safe
// side). A blob below the frame's level holds a larger share: edge_share / level, at most 1.
void ClearGripImage::prepareDimBlobs(const cv::Mat& levels, double edge_share) {
    constexpr double kInteriorDepthPx = 2;
    constexpr int kMinInteriorPixels = 5;
    constexpr double kNegligibleExtraPx = 0.01;
    cv::Mat labels;
    const int count = cv::connectedComponents(solid_, labels, 8, CV_32S);
    std::vector<std::vector<float>> interior(count), all(count);
    for (int v = 0; v < height_; ++v) {
        const int* label = labels.ptr<int>(v);
        const float* level = levels.ptr<float>(v);
        const float* depth = depth_in_solid_.ptr<float>(v);
        for (int u = 0; u < width_; ++u) {
            if (label[u] == 0) continue;
            const float value = std::isfinite(level[u]) ? level[u] : 0.0f;
            all[label[u]].push_back(value);
            if (depth[u] >= kInteriorDepthPx) interior[label[u]].push_back(value);
        }
    }
    std::vector<uchar> is_dim(count, 0);
    for (int b = 1; b < count; ++b) {
        std::vector<float>& values =
            interior[b].size() >= kMinInteriorPixels ? interior[b] : all[b];
        std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
        const double level = values[values.size() / 2];
        const double share =
            level > edge_share ? std::min(1.0, edge_share / std::min(level, 1.0)) : 1.0;
        const double extra = reachBeyondMaskPx(share) - part_reach_px_;
        if (extra <= kNegligibleExtraPx) continue;
        is_dim[b] = 1;
        dim_extra_reach_px_ = std::max(dim_extra_reach_px_, extra);
    }
    if (dim_extra_reach_px_ == 0) return;
    cv::Mat not_dim(solid_.size(), CV_8U);
    for (int v = 0; v < height_; ++v) {
        const int* label = labels.ptr<int>(v);
        uchar* out = not_dim.ptr<uchar>(v);
        for (int u = 0; u < width_; ++u) out[u] = is_dim[label[u]] ? 0 : 255;
    }
    cv::distanceTransform(not_dim, dist_to_dim_solid_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
}

ClearGripImage ClearGripImage::ofWindow(const cv::Mat& window_mask, cv::Point origin,
                                        double mm_per_px, double edge_share,
                                        const cv::Mat& window_levels, ClearGripTolerance tolerance,
                                        const cv::Mat& window_roi) {
    ClearGripImage out(window_mask, window_roi, mm_per_px, edge_share, window_levels, tolerance);
    out.origin_ = origin;
    return out;
}

namespace {

// Bilinear interpolation of a distance field, clamped to the image.
double fieldAt(const cv::Mat& field, double u, double v) {
    u = std::min(std::max(u, 0.0), static_cast<double>(field.cols - 1));
    v = std::min(std::max(v, 0.0), static_cast<double>(field.rows - 1));
    const int u0 = std::min(static_cast<int>(u), field.cols - 1);
    const int v0 = std::min(static_cast<int>(v), field.rows - 1);
    const int u1 = std::min(u0 + 1, field.cols - 1), v1 = std::min(v0 + 1, field.rows - 1);
    const double fu = u - u0, fv = v - v0;
    const float* r0 = field.ptr<float>(v0);
    const float* r1 = field.ptr<float>(v1);
    return (1 - fv) * ((1 - fu) * r0[u0] + fu * r0[u1]) + fv * ((1 - fu) * r1[u0] + fu * r1[u1]);
}

}  // namespace

// The least of a distance field over a free window: the nearest foreground is nearest to some
// point of its outline (the field is 1-Lipschitz), sampled every kOutlineStepPx within the
// image. A window cut by the image border has part of its in-image outline along the border,
// not on the quad's edges: the nearest of its pixel centres is taken as well.
double ClearGripImage::nearestOnOutline(const cv::Mat& field, const FingerQuad& quad, bool visible,
                                        int row_lo, int row_hi) const {
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d& a = quad.uv[k];
        const Eigen::Vector2d& b = quad.uv[(k + 1) % 4];
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kOutlineStepPx)));
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
            if (p.x() < -0.5 || p.y() < -0.5 || p.x() > width_ - 0.5 || p.y() > height_ - 0.5)
                continue;
            best = std::min(best, fieldAt(field, p.x(), p.y()));
        }
    }
    if (visible) return best;
    for (int v = row_lo; v <= row_hi; ++v) {
        double lo, hi;
        if (!rowSpan(quad, v, lo, hi)) continue;
        const int u0 = std::max(0, static_cast<int>(std::ceil(lo)));
        const int u1 = std::min(width_ - 1, static_cast<int>(std::floor(hi)));
        const float* d = field.ptr<float>(v);
        for (int u = u0; u <= u1; ++u) best = std::min(best, static_cast<double>(d[u]));
    }
    return best;
}

FingerClearance ClearGripImage::measureFinger(const FingerQuad& quad_in_image) const {
    FingerQuad quad = quad_in_image;
    for (Eigen::Vector2d& p : quad.uv) p -= Eigen::Vector2d(origin_.x, origin_.y);
    double v_min = std::numeric_limits<double>::infinity(), v_max = -v_min;
    double u_min = v_min, u_max = -v_min;
    for (const Eigen::Vector2d& p : quad.uv) {
        if (!p.allFinite())
            throw std::invalid_argument(
                "ClearGripImage::measureFinger: a finger corner is not finite");
        v_min = std::min(v_min, p.y());
        v_max = std::max(v_max, p.y());
        u_min = std::min(u_min, p.x());
        u_max = std::max(u_max, p.x());
    }
    FingerClearance r;
    r.visible = u_min >= -0.5 && v_min >= -0.5 && u_max <= width_ - 0.5 && v_max <= height_ - 0.5;

    // Pixel centres inside the window, row by row, clipped to the image.
    const int row_lo = std::max(0, static_cast<int>(std::ceil(v_min)));
    const int row_hi = std::min(height_ - 1, static_cast<int>(std::floor(v_max)));
    int solid = 0;
    float deepest = 0;
    for (int v = row_lo; v <= row_hi; ++v) {
        double lo, hi;
        if (!rowSpan(quad, v, lo, hi)) continue;
        const int u0 = std::max(0, static_cast<int>(std::ceil(lo)));
        const int u1 = std::min(width_ - 1, static_cast<int>(std::floor(hi)));
        if (u1 < u0) continue;
        const int outside = has_roi_ ? countRow(outside_prefix_, v, u0, u1) : 0;
        if (outside > 0) {
            r.visible = false;
            r.pixels -= outside;  // the unseen pixels are not counted as background
        }
        r.pixels += u1 - u0 + 1;
        r.foreground_pixels += countRow(fg_prefix_, v, u0, u1);
        const int s = countRow(solid_prefix_, v, u0, u1);
        if (s > 0) {
            solid += s;
            const float* depth = depth_in_solid_.ptr<float>(v);
            for (int u = u0; u <= u1; ++u) deepest = std::max(deepest, depth[u]);
        }
    }
    r.noise_pixels = r.foreground_pixels - solid;
    r.background_fraction =
        r.pixels > 0 ? 1.0 - static_cast<double>(r.foreground_pixels) / r.pixels : 1.0;

    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (solid > 0) {
        // The deepest covered pixel centre lies `deepest` from the nearest non-solid centre:
        // the window reaches about that far into the part (its edge lies within a pixel of that
        // centre either way); reported as the overlap.
        const double cap = static_cast<double>(width_ + height_);
        r.clearance_mm = -std::min(static_cast<double>(deepest), cap) * mm_per_px_;
        return r;
    }
    if (!any_solid_) {
        r.clearance_mm = kInf;
        return r;
    }
    // Free window: to the nearest solid pixel centre, less the part's reach from it (the reach
    // of a dim blob measured to it alone).
    double reach = part_reach_px_ + kOutlineStepPx / 2 + kInterpolationSlackPx;
    // Any point of a window cut by the border lies within half a pixel diagonal of a centre.
    if (!r.visible) reach = std::max(reach, part_reach_px_ + M_SQRT1_2);
    double best = nearestOnOutline(dist_to_solid_, quad, r.visible, row_lo, row_hi) - reach;
    if (!dist_to_dim_solid_.empty())
        best =
            std::min(best, nearestOnOutline(dist_to_dim_solid_, quad, r.visible, row_lo, row_hi) -
                               reach - dim_extra_reach_px_);
    r.clearance_mm = std::isfinite(best) ? best * mm_per_px_ : kInf;
    return r;
}

}  // namespace visguide
