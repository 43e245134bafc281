#include "vision/CandidateArbiter.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace visguide {

namespace {

// A weaker instance whose material is largely claimed by a stronger one is the same part seen
// again (shifted by a hole pitch, or another class fitting a piece of it).
bool sameMaterial(const Candidate& fd, const Candidate& a) {
    const double c = std::cos(fd.pose.theta), s = std::sin(fd.pose.theta);
    const double ca = std::cos(a.pose.theta), sa = std::sin(a.pose.theta);
    int inside = 0, n = 0;
    for (const auto& q : fd.model->interiorSamples()) {
        const double x = fd.pose.s * (c * q.x - s * q.y) + fd.pose.u - a.pose.u;
        const double y = fd.pose.s * (s * q.x + c * q.y) + fd.pose.v - a.pose.v;
        ++n;
        inside += a.footprint->covers((ca * x + sa * y) / a.pose.s, (-sa * x + ca * y) / a.pose.s)
                      ? 1
                      : 0;
    }
    return n > 0 && inside > 0.3 * n;
}

}  // namespace

bool CandidateArbiter::showsEdgesInside(const Candidate& weak, const Candidate& strong) const {
    const ShapeModel& M = *weak.model;
    const auto& pts = M.level(std::min(1, M.levels() - 1)).points;
    const double c = std::cos(weak.pose.theta), s = std::sin(weak.pose.theta);
    const double cs = std::cos(strong.pose.theta), ss = std::sin(strong.pose.theta);
    int shown = 0;
    for (const auto& q : pts) {
        const double x = weak.pose.s * (c * q.x - s * q.y) + weak.pose.u;
        const double y = weak.pose.s * (s * q.x + c * q.y) + weak.pose.v;
        const double dx = x - strong.pose.u, dy = y - strong.pose.v;
        // Inside the stronger one's material or on its holes' rims; well inside one of its
        // holes, the weak candidate's edge may be seen lying under it.
        const double xs = (cs * dx + ss * dy) / strong.pose.s,
                     ys = (-ss * dx + cs * dy) / strong.pose.s;
        if (!strong.footprint->deepInside(xs, ys) || strong.footprint->inHole(xs, ys)) continue;
        // A segmentation boundary at the point, running as the weak candidate's edge would
        // (the mask's gradient along its normal): its edge is seen there. Another part's edge
        // merely crossing it does not count.
        const int xi = static_cast<int>(std::floor((x - 0.5) * 0.5 + 0.5));
        const int yi = static_cast<int>(std::floor((y - 0.5) * 0.5 + 0.5));
        if (xi < 2 || yi < 2 || xi >= mask_.cols - 2 || yi >= mask_.rows - 2) continue;
        double gx = 0, gy = 0;
        maskGradient(xi, yi, gx, gy);
        const double g = std::hypot(gx, gy);
        if (g < 0.15) continue;
        const double nx = c * q.nx - s * q.ny, ny = s * q.nx + c * q.ny;
        shown += std::abs(nx * gx + ny * gy) > 0.8 * g ? 1 : 0;
    }
    return shown > kMaxEdgesShownInside * static_cast<double>(pts.size());
}

CandidateArbiter::CandidateArbiter(cv::Mat mask_level1, double max_belt_fraction,
                                   double max_filled_holes)
    : mask_(std::move(mask_level1)),
      max_belt_fraction_(max_belt_fraction),
      max_filled_holes_(max_filled_holes) {}

CandidateArbiter::CandidateArbiter(const Segmentation& level1, cv::Mat grey_level1,
                                   double max_belt_fraction, double max_filled_holes)
    : CandidateArbiter(level1.mask, max_belt_fraction, max_filled_holes) {
    if (level1.polarity < 0) {
        normalized_ = level1.normalized;
        grey_ = std::move(grey_level1);
        // Clearly brighter than the belt: 3 noise sigmas or 5 grey levels, on N's part-level
        // scale (N = 1 - I / B for dark parts).
        const double margin =
            std::max(3 * level1.noise_sigma, 5.0 / std::max(1.0, level1.background_level));
        saturated_glare_below_ = -margin / std::max(1e-6, level1.part_contrast);
    }
}

bool CandidateArbiter::nearBrightPixel(const cv::Point& p, double rim) const {
    const int r = static_cast<int>(std::floor(rim));
    const double rim2 = rim * rim;
    for (int y = std::max(0, p.y - r); y <= std::min(grey_.rows - 1, p.y + r); ++y) {
        const float* n = normalized_.ptr<float>(y);
        const uchar* g = grey_.ptr<uchar>(y);
        const double dy2 = double(y - p.y) * (y - p.y);
        for (int x = std::max(0, p.x - r); x <= std::min(grey_.cols - 1, p.x + r); ++x) {
            if (dy2 + double(x - p.x) * (x - p.x) > rim2) continue;
            if (n[x] < -kGlareContrast || (g[x] >= kClippedGrey && n[x] < saturated_glare_below_))
                return true;
        }
    }
    return false;
}

bool CandidateArbiter::isGlare(const cv::Point& p, double max_patch, double rim) const {
    if (!normalized_.empty() && nearBrightPixel(p, rim)) return true;
    labelBackground();
    const int area = enclosed_area_[static_cast<size_t>(background_labels_.at<int>(p))];
    return area >= 0 && area <= max_patch;
}

double CandidateArbiter::partLevel(const std::vector<cv::Point>& material) const {
    std::vector<float> levels;
    for (const cv::Point& p : material) levels.push_back(normalized_.at<float>(p));
    if (levels.empty()) return 0;
    auto mid = levels.begin() + static_cast<std::ptrdiff_t>(levels.size() / 2);
    std::nth_element(levels.begin(), mid, levels.end());
    return *mid;
}

int CandidateArbiter::notBesideSoftLight(const Candidate& fd, const std::vector<cv::Point>& belt,
                                         const std::vector<cv::Point>& material) const {
    if (normalized_.empty()) return static_cast<int>(belt.size());
    const ShapeModel& M = *fd.model;
    const double half = M.radius() * fd.pose.s / 2 + kSoftDepthPx + 1;
    const cv::Rect box =
        cv::Rect(cv::Point(cvFloor(fd.pose.u / 2 - half), cvFloor(fd.pose.v / 2 - half)),
                 cv::Point(cvCeil(fd.pose.u / 2 + half) + 1, cvCeil(fd.pose.v / 2 + half) + 1)) &
        cv::Rect(0, 0, mask_.cols, mask_.rows);
    if (box.empty()) return static_cast<int>(belt.size());
    const cv::Mat deep = deepMaterial(box);
    const float lit_below = static_cast<float>((1 - kLitFraction) * partLevel(material));
    const double reach = kGlareReach * std::sqrt(M.area()) * fd.pose.s / 2;
    int open = 0;
    for (const cv::Point& p : belt) {
        const bool beside =
            box.contains(p) && nearestDeepIsLit(deep, box.tl(), p, reach, lit_below);
        open += beside ? 0 : 1;
    }
    return open;
}

cv::Mat CandidateArbiter::deepMaterial(const cv::Rect& box) const {
    cv::Mat deep;
    const int d = 2 * kSoftDepthPx + 1;
    cv::erode(mask_(box), deep, cv::getStructuringElement(cv::MORPH_RECT, {d, d}), {-1, -1}, 1,
              cv::BORDER_CONSTANT, cv::Scalar(0));
    return deep;
}

bool CandidateArbiter::nearestDeepIsLit(const cv::Mat& deep, const cv::Point& box_tl,
                                        const cv::Point& p, double reach, float lit_below) const {
    const cv::Point q = p - box_tl;
    const int r = static_cast<int>(std::floor(reach));
    double best = reach * reach;
    bool found = false, lit = false;
    auto consider = [&](int x, int y) {
        if (x < 0 || y < 0 || x >= deep.cols || y >= deep.rows || !deep.at<uchar>(y, x)) return;
        const double d2 = double(x - q.x) * (x - q.x) + double(y - q.y) * (y - q.y);
        if (d2 > best || (found && d2 == best)) return;
        best = d2;
        found = true;
        lit = normalized_.at<float>(box_tl.y + y, box_tl.x + x) < lit_below;
    };
    // Square rings of radius k hold no pixel nearer than k: stop once k passes the best.
    for (int k = 0; k <= r && !(found && double(k) * k > best); ++k) {
        if (k == 0) {
            consider(q.x, q.y);
            continue;
        }
        for (int t = -k; t <= k; ++t) {
            consider(q.x + t, q.y - k);
            consider(q.x + t, q.y + k);
            if (t != -k && t != k) {
                consider(q.x - k, q.y + t);
                consider(q.x + k, q.y + t);
            }
        }
    }
    return found && lit;
}

void CandidateArbiter::maskGradient(int x, int y, double& gx, double& gy) const {
    // The 0/1 mask smoothed over 3x3 (so that a boundary reads over a pixel each side), then
    // the Sobel derivative / 8, at one pixel: only the few points deep inside another candidate
    // ask, so no gradient image is made per frame.
    double b[3][3];
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
            int n = 0;
            for (int v = y + j - 1; v <= y + j + 1; ++v) {
                const uchar* row = mask_.ptr<uchar>(v);
                for (int u = x + i - 1; u <= x + i + 1; ++u) n += row[u] ? 1 : 0;
            }
            b[j + 1][i + 1] = n / 9.0;
        }
    gx = (b[0][2] + 2 * b[1][2] + b[2][2] - b[0][0] - 2 * b[1][0] - b[2][0]) / 8;
    gy = (b[2][0] + 2 * b[2][1] + b[2][2] - b[0][0] - 2 * b[0][1] - b[0][2]) / 8;
}

void CandidateArbiter::labelBackground() const {
    if (!background_labels_.empty()) return;
    cv::Mat stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask_ == 0, background_labels_, stats, centroids,
                                                   4, CV_32S);
    enclosed_area_.assign(static_cast<size_t>(std::max(n, 1)), -1);
    for (int i = 1; i < n; ++i) {
        const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
        const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
        const bool onBorder = x == 0 || y == 0 || x + w == mask_.cols || y + h == mask_.rows;
        if (!onBorder) enclosed_area_[static_cast<size_t>(i)] = stats.at<int>(i, cv::CC_STAT_AREA);
    }
}

bool CandidateArbiter::verify(const Candidate& fd) const {
    const ShapeModel& M = *fd.model;
    const double c = std::cos(fd.pose.theta), s = std::sin(fd.pose.theta);
    // The sample's level-1 pixel, or false when out of view.
    auto pixelOf = [&](const cv::Point2f& q, int& xi, int& yi) {
        const double x = fd.pose.s * (c * q.x - s * q.y) + fd.pose.u;
        const double y = fd.pose.s * (s * q.x + c * q.y) + fd.pose.v;
        xi = static_cast<int>(std::floor((x - 0.5) * 0.5 + 0.5));
        yi = static_cast<int>(std::floor((y - 0.5) * 0.5 + 0.5));
        return xi >= 0 && yi >= 0 && xi < mask_.cols && yi < mask_.rows;
    };
    auto onMaterial = [&](const cv::Point2f& q, bool& inside) {
        int xi = 0, yi = 0;
        inside = pixelOf(q, xi, yi);
        return inside && mask_.at<uchar>(yi, xi) != 0;
    };
    int n = 0;
    std::vector<cv::Point> belt, material;
    for (const auto& q : M.interiorSamples()) {
        int xi = 0, yi = 0;
        if (!pixelOf(q, xi, yi)) continue;
        ++n;
        (mask_.at<uchar>(yi, xi) ? material : belt).emplace_back(xi, yi);
    }
    if (n > 0 && static_cast<double>(belt.size()) > max_belt_fraction_ * n) {
        // Unless the belt is glare: enclosed patches, each small against the model.
        const double maxPatch = kMaxGlarePatch * M.area() * fd.pose.s * fd.pose.s / 4;
        const double rim = std::max(2.0, kGlareRim * M.radius() * fd.pose.s / 2);
        std::vector<cv::Point> unexplained;
        for (const cv::Point& p : belt)
            if (!isGlare(p, maxPatch, rim)) unexplained.push_back(p);
        const bool needSoftLight = static_cast<double>(unexplained.size()) > max_belt_fraction_ * n;
        const int open = needSoftLight ? notBesideSoftLight(fd, unexplained, material)
                                       : static_cast<int>(unexplained.size());
        if (open > max_belt_fraction_ * n ||
            static_cast<double>(belt.size()) > kMaxGlareFraction * n)
            return false;
    }
    int nh = 0, filled = 0;
    for (const auto& q : M.holeSamples()) {
        bool inside = false;
        const bool mat = onMaterial(q, inside);
        if (inside) {
            ++nh;
            filled += mat ? 1 : 0;
        }
    }
    return !(nh > 0 && filled > max_filled_holes_ * nh);
}

std::vector<Candidate> CandidateArbiter::suppress(std::vector<Candidate> in) const {
    std::sort(in.begin(), in.end(),
              [](const Candidate& a, const Candidate& b) { return a.pose.score > b.pose.score; });
    std::vector<Candidate> out;
    for (const auto& fd : in) {
        bool dup = false;
        for (const auto& a : out) dup = dup || sameMaterial(fd, a) || showsEdgesInside(fd, a);
        if (!dup) out.push_back(fd);
    }
    return out;
}

}  // namespace visguide
