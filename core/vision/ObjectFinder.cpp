#include "vision/ObjectFinder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

#include "vision/BeltRegion.h"
#include "vision/CandidateArbiter.h"
#include "vision/CoarseSearch.h"
#include "vision/EdgeSharpness.h"
#include "vision/MatchPose.h"
#include "vision/ModelFootprint.h"
#include "vision/NearSymmetry.h"
#include "vision/PoseRefiner.h"

namespace visguide {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Per-level image data. Kept per thread from one image to the next (see find()).
struct Level {
    cv::Mat grey;
    cv::Mat gx, gy;           // 16-bit Sobel
    cv::Mat grad;             // unit gradient (CV_32FC2: nx, ny), zero where weak
    SpreadResponse response;  // at top levels only
    bool has_response = false;
};

// A level's model edge points as arrays (floats, level-0 model coordinates), for scoreAt.
struct TrackPoints {
    std::vector<float> x, y, nx, ny;
};

TrackPoints trackPointsOf(const std::vector<ModelPoint>& pts) {
    TrackPoints t;
    for (const auto& q : pts) {
        t.x.push_back(q.x);
        t.y.push_back(q.y);
        t.nx.push_back(q.nx);
        t.ny.push_back(q.ny);
    }
    return t;
}

// 16-bit Sobel (the float one scaled by 1/8 gave the same directions, slower).
void computeSobel(Level& L) {
    cv::Sobel(L.grey, L.gx, CV_16S, 1, 0, 3);
    cv::Sobel(L.grey, L.gy, CV_16S, 0, 1, 3);
}

// The unit gradient direction of L's Sobel into L.grad (CV_32FC2), zero where the gradient
// magnitude is below `threshold` grey levels per pixel; one pass for both.
void computeUnitGradient(Level& L, float threshold) {
    const cv::Mat& gx = L.gx;
    const cv::Mat& gy = L.gy;
    const float minSquared = 64.0f * threshold * threshold;
    L.grad.create(L.grey.size(), CV_32FC2);
    for (int y = 0; y < L.grey.rows; ++y) {
        const short* dx = gx.ptr<short>(y);
        const short* dy = gy.ptr<short>(y);
        float* g = L.grad.ptr<float>(y);
        int x = 0;
#if CV_SIMD128
        // The same float operations as the loop below, four pixels at a time.
        const cv::v_float32x4 minV = cv::v_setall_f32(minSquared), one = cv::v_setall_f32(1.0f),
                              zero = cv::v_setzero_f32();
        for (; x + 4 <= L.grey.cols; x += 4) {
            const cv::v_float32x4 fx = cv::v_cvt_f32(cv::v_load_expand(dx + x));
            const cv::v_float32x4 fy = cv::v_cvt_f32(cv::v_load_expand(dy + x));
            const cv::v_float32x4 m2 = fx * fx + fy * fy;
            const cv::v_float32x4 inv = cv::v_select(m2 > minV, one / cv::v_sqrt(m2), zero);
            cv::v_float32x4 lo, hi;
            cv::v_zip(fx * inv, fy * inv, lo, hi);
            cv::v_store(g + 2 * x, lo);
            cv::v_store(g + 2 * x + 4, hi);
        }
#endif
        for (; x < L.grey.cols; ++x) {
            const float fx = dx[x], fy = dy[x];
            const float m2 = fx * fx + fy * fy;
            const float inv = m2 > minSquared ? 1.0f / std::sqrt(m2) : 0.0f;
            g[2 * x] = fx * inv;
            g[2 * x + 1] = fy * inv;
        }
    }
}

// Top-level tracking skips a candidate that starts within this fraction of the model radius and
// this many coarse angle steps of a better candidate's converged pose.
constexpr double kClaimRadius = 0.25;
constexpr double kClaimAngleSteps = 2;

// Tracked candidates this close (fraction of the model radius) are one part.
constexpr double kSamePartRadius = 0.25;
// Another orientation of the same part that tracks within this of the best one's score is kept
// as an alternative for the full-resolution fit to decide: a near-symmetric part (a blade whose
// ends differ a little less than the symmetry test needs to call it symmetric) scores about the
// same either way round at the coarse levels, and taking the wrong end there puts every grip at
// the other end (pca_test1: each blade found turned by 180 degrees, 0.86 in its own image).
constexpr double kAlternativeScoreMargin = 0.05;

double wrapAngle(double a, double modulus) {
    a = std::fmod(a, modulus);
    if (a < 0) a += modulus;
    return a;
}

// The difference a - b of two angles (rad) modulo `modulus`, in [-modulus / 2, modulus / 2).
double angleDifference(double a, double b, double modulus) {
    return wrapAngle(a - b + 0.5 * modulus, modulus) - 0.5 * modulus;
}

// The full-resolution fit of the candidate's pose and of each alternative, the best.
RefineResult bestRefinement(const cv::Mat& grey, const Candidate& fd, const RefineSettings& rs) {
    RefineResult r = PoseRefiner::refine(grey, *fd.model, fd.pose, rs);
    for (const MatchPose& alternative : fd.alternatives) {
        RefineResult a = PoseRefiner::refine(grey, *fd.model, alternative, rs);
        if (a.pose.score > r.pose.score) r = a;
    }
    return r;
}

// A part that the similarity fits worse than this is fitted again with an anisotropic stretch
// of up to kMaxStretch (RefineSettings::max_stretch): perspective, or a part that is not quite
// the trained shape (a sweet's outline, a shadow on one side). Only then: the stretch's two
// extra unknowns doubled the angle's error on parts the similarity fits (VisionBench 0.0045 ->
// 0.0104 degrees).
constexpr double kStretchBelowScore = 0.85;
constexpr double kMaxStretch = 0.06;
// The refit looks this far (px) for its edges at first: a 6% stretch moves the ends of a part of
// radius 130 px by 8 px (pca_test1 through a 5% keystone: the lowest blade 0.63 at 3 px, 0.82).
constexpr double kStretchSearchPx = 8;

// The candidate with only the poses (its own and its alternatives') that pass verification, the
// best remaining one as its pose; none when no pose passes.
std::optional<Candidate> verifiedPoses(const CandidateArbiter& arbiter, Candidate fd) {
    std::vector<MatchPose> poses{fd.pose};
    poses.insert(poses.end(), fd.alternatives.begin(), fd.alternatives.end());
    fd.alternatives.clear();
    bool has_pose = false;
    for (const MatchPose& pose : poses) {
        Candidate c = fd;
        c.pose = pose;
        if (!arbiter.verify(c)) continue;
        if (has_pose)
            fd.alternatives.push_back(pose);
        else
            fd.pose = pose;
        has_pose = true;
    }
    if (!has_pose) return std::nullopt;
    return fd;
}

}  // namespace

struct ObjectFinder::Prepared {
    ShapeModel model;
    int top = 0;            // pyramid level of the exhaustive search
    double top_radius = 0;  // model radius there, px
    double angle_step = 0, scale_step = 0;
    std::vector<double> scales;
    CoarseSearch coarse;
    std::vector<TrackPoints> track_points;  // per level
    ModelFootprint footprint;
    std::vector<NearTurn> near_turns;  // tried for every candidate
};

ObjectFinder::ObjectFinder(FinderSettings settings) : settings_(settings) {
    if (!(settings_.scale_min > 0) || settings_.scale_min > 1 || settings_.scale_max < 1)
        throw std::invalid_argument("ObjectFinder: scale range must contain 1 and be positive");
}
ObjectFinder::~ObjectFinder() = default;
ObjectFinder::ObjectFinder(ObjectFinder&&) noexcept = default;
ObjectFinder& ObjectFinder::operator=(ObjectFinder&&) noexcept = default;

int ObjectFinder::modelCount() const { return static_cast<int>(models_.size()); }
void ObjectFinder::clear() { models_.clear(); }

void ObjectFinder::addModel(const ShapeModel& model) {
    auto p = std::make_unique<Prepared>();
    p->model = model;
    int top = 0;
    while (top + 1 < model.levels() &&
           model.radius() / (1 << (top + 1)) >= settings_.min_top_radius_px)
        ++top;
    p->top = top;
    p->top_radius = model.radius() / (1 << top);
    // One spread pixel of slack at the rim per step.
    p->angle_step = model.isRound() ? 2 * CV_PI : 1.6 / p->top_radius;
    p->scale_step = 1.6 / p->top_radius;
    for (double s = 1.0; s >= settings_.scale_min - 1e-9; s -= p->scale_step)
        p->scales.push_back(s);
    for (double s = 1.0 + p->scale_step; s <= settings_.scale_max + 1e-9; s += p->scale_step)
        p->scales.push_back(s);

    p->footprint = ModelFootprint(model);

    const double modulus = model.angleModulusDeg() * CV_PI / 180;
    const int nAngles =
        model.isRound() ? 1 : std::max(1, static_cast<int>(std::ceil(modulus / p->angle_step)));
    p->angle_step = model.isRound() ? 0 : modulus / nAngles;
    p->coarse = CoarseSearch(model, top, p->angle_step, nAngles, p->scales);
    for (int l = 0; l < model.levels(); ++l)
        p->track_points.push_back(trackPointsOf(model.level(l).points));
    p->near_turns = nearSymmetricTurns(model);
    for (auto& m : models_)
        if (m->model.name() == model.name()) {
            m = std::move(p);
            return;
        }
    models_.push_back(std::move(p));
}

namespace {

// Mean |cos| between model and image gradient directions at level l (nearest pixel), over all
// model points (points outside the image count as misses).
double scoreAt(const Level& L, int l, const TrackPoints& pts, const MatchPose& p) {
    const double f = 1.0 / (1 << l), off = 0.5 * ((1 << l) - 1);
    const float c = static_cast<float>(std::cos(p.theta)),
                s = static_cast<float>(std::sin(p.theta));
    const float a = static_cast<float>(p.s * f) * c, b = static_cast<float>(p.s * f) * s;
    // +kShift so that truncation is floor for every position that can be in the image.
    constexpr float kShift = 4096;
    const float tx = static_cast<float>((p.u - off) * f + 0.5) + kShift;
    const float ty = static_cast<float>((p.v - off) * f + 0.5) + kShift;
    const unsigned W = static_cast<unsigned>(L.grad.cols), H = static_cast<unsigned>(L.grad.rows);
    const float* grad = L.grad.ptr<float>();
    const size_t stride = L.grad.step1();
    const size_t n = pts.x.size();
    double sum = 0;
    for (size_t k = 0; k < n; ++k) {
        const float qx = pts.x[k], qy = pts.y[k];
        const unsigned x = static_cast<unsigned>(static_cast<int>(a * qx - b * qy + tx) -
                                                 static_cast<int>(kShift));
        const unsigned y = static_cast<unsigned>(static_cast<int>(b * qx + a * qy + ty) -
                                                 static_cast<int>(kShift));
        if (x >= W || y >= H) continue;
        const float* g = grad + y * stride + 2 * x;
        const float qnx = pts.nx[k], qny = pts.ny[k];
        sum += std::fabs(g[0] * (c * qnx - s * qny) + g[1] * (s * qnx + c * qny));
    }
    return sum / static_cast<double>(n);
}

struct TrackLimits {
    double radius;  // of the model at this level, px
    bool round;
    double scale_min, scale_max;
};

// Pattern search on scoreAt from `c`, first steps of `start_step` level-l pixels (and the angle
// and scale that move the rim as far), halved until below half a pixel. `c.score` is the end's.
void patternSearch(const Level& L, int l, const TrackPoints& pts, const TrackLimits& limits,
                   double start_step, MatchPose& c) {
    double stepPos = start_step * (1 << l), stepA = limits.round ? 0 : start_step / limits.radius,
           stepS = start_step / limits.radius;
    c.score = scoreAt(L, l, pts, c);
    // The reverse of the last accepted move leads back to a pose that scored lower.
    int lastD = -1, lastSgn = 0;
    for (int it = 0; it < 40 && stepPos >= 0.49 * (1 << l); ++it) {
        bool improved = false;
        for (int d = 0; d < 4; ++d) {
            for (int sgn : {-1, 1}) {
                if (d == lastD && sgn == -lastSgn) continue;
                if (d == 2 && limits.round) continue;
                MatchPose q = c;
                if (d == 0) q.u += sgn * stepPos;
                if (d == 1) q.v += sgn * stepPos;
                if (d == 2) q.theta += sgn * stepA;
                if (d == 3) {
                    q.s += sgn * stepS;
                    if (q.s < limits.scale_min - 0.01 || q.s > limits.scale_max + 0.01) continue;
                }
                q.score = scoreAt(L, l, pts, q);
                if (q.score > c.score + 1e-9) {
                    c = q;
                    improved = true;
                    lastD = d;
                    lastSgn = sgn;
                }
            }
        }
        if (!improved) {
            lastD = -1;
            stepPos *= 0.5;
            stepA *= 0.5;
            stepS *= 0.5;
        }
    }
}

// `c` turned by each near-symmetric turn and tracked at level l: those that score within
// kAlternativeScoreMargin of c. A turned pose that fits better is turned again: the coarse search
// may have put the right way round off along the part, where its turn lines up the features the
// two ways share, and turning that back lands on the part.
std::vector<MatchPose> turnedAlternatives(const Level& L, int l, const TrackPoints& pts,
                                          const TrackLimits& limits, double start_step,
                                          const std::vector<NearTurn>& turns, const MatchPose& c) {
    std::vector<MatchPose> out;
    MatchPose from = c;
    for (int round_trip = 0; round_trip < 2; ++round_trip) {
        MatchPose better = from;
        for (const NearTurn& near : turns) {
            MatchPose q = from;
            q.theta += near.turn;
            patternSearch(L, l, pts, limits, start_step, q);
            if (q.score >= c.score - kAlternativeScoreMargin) out.push_back(q);
            if (q.score > better.score) better = q;
        }
        if (better.score <= from.score) break;
        from = better;
    }
    return out;
}

// Which side of the belt's grey a candidate lies on, +1 brighter, -1 darker (a two-sided
// frame's parts are of either): the sign of the summed difference from the belt model over its
// interior samples at level 1.
int sideOfBelt(const Candidate& fd, const cv::Mat& grey1, const cv::Mat& belt1) {
    const double c = std::cos(fd.pose.theta), s = std::sin(fd.pose.theta);
    double sum = 0;
    for (const auto& q : fd.model->interiorSamples()) {
        const double x = fd.pose.s * (c * q.x - s * q.y) + fd.pose.u;
        const double y = fd.pose.s * (s * q.x + c * q.y) + fd.pose.v;
        const int xi = static_cast<int>(std::floor((x - 0.5) * 0.5 + 0.5));
        const int yi = static_cast<int>(std::floor((y - 0.5) * 0.5 + 0.5));
        if (xi < 0 || yi < 0 || xi >= grey1.cols || yi >= grey1.rows) continue;
        sum += grey1.at<uchar>(yi, xi) - belt1.at<float>(yi, xi);
    }
    return sum >= 0 ? 1 : -1;
}

}  // namespace

FindResult ObjectFinder::find(const cv::Mat& image) const { return find(image, cv::Mat()); }

SegmenterSettings ObjectFinder::segmenterSettings() const {
    SegmenterSettings out = settings_.segmentation;
    if (!settings_.both_polarities || models_.empty()) return out;
    double smallest = std::numeric_limits<double>::infinity();
    for (const auto& m : models_) smallest = std::min(smallest, m->model.area());
    const double scale = std::min(settings_.scale_min, settings_.refine_scale_min);
    out.min_part_area_px = 0.5 * smallest * scale * scale;
    return out;
}

FindResult ObjectFinder::find(const cv::Mat& image, const cv::Mat& roi, EmptyRegion empty) const {
    const auto t0 = Clock::now();
    FindResult result;
    const cv::Mat grey = toGrey8(image, "ObjectFinder::find");
    if (grey.cols < 16 || grey.rows < 16)
        throw std::invalid_argument("ObjectFinder::find: image of " + std::to_string(grey.cols) +
                                    "x" + std::to_string(grey.rows) +
                                    " px is too small (min 16x16)");
    if (!roi.empty() && (roi.type() != CV_8UC1 || roi.size() != grey.size()))
        throw std::invalid_argument(
            "ObjectFinder::find: the region of interest must be an 8-bit "
            "mask of the image's size");
    const cv::Mat roiMask = empty == EmptyRegion::FindTable ? beltRegionOr(roi, grey) : roi;
    int maxLevel = 1;
    for (const auto& m : models_) maxLevel = std::max(maxLevel, m->top);
    // The level images live on per thread: rebuilt in place, their buffers (about 6 MB at
    // 1280x1024) are not faulted in afresh for every image, which cost up to 30 ms per image
    // on VisionBench's virtual machine once the allocator had handed them back to the system.
    thread_local std::vector<Level> levelScratch;
    const size_t nLevels = static_cast<size_t>(maxLevel + 1);
    if (levelScratch.size() < nLevels) levelScratch.resize(nLevels);
    std::vector<Level>& levels = levelScratch;
    for (auto& L : levels) L.has_response = false;
    // Level 0 is the caller's image: not held on to after the call.
    struct ReleaseInput {
        cv::Mat& m;
        ~ReleaseInput() { m.release(); }
    } releaseInput{levels[0].grey};
    result.per_level_ms.assign(nLevels, 0.0);
    levels[0].grey = grey;
    for (size_t l = 1; l < nLevels; ++l) {
        const auto tl = Clock::now();
        const cv::Mat& prev = levels[l - 1].grey;
        cv::resize(prev, levels[l].grey, cv::Size(prev.cols / 2, prev.rows / 2), 0, 0,
                   cv::INTER_AREA);
        result.per_level_ms[l] += msSince(tl);
    }
    // The region of interest at each level: pixels wholly inside it (edges at its border, such
    // as a light table's frame, are not the parts').
    std::map<int, cv::Mat> roiCache;
    auto roiAt = [&](int l) -> const cv::Mat& {
        auto it = roiCache.find(l);
        if (it != roiCache.end()) return it->second;
        cv::Mat r;
        cv::resize(roiMask, r, levels[static_cast<size_t>(l)].grey.size(), 0, 0, cv::INTER_AREA);
        cv::erode(r > 250, r, cv::Mat());
        return roiCache.emplace(l, std::move(r)).first->second;
    };
    // The mask for verification, at level 1 (half resolution is plenty for sample tests).
    SegmenterSettings level1 = segmenterSettings();
    level1.min_part_area_px /= 4;
    const Segmenter segmenter(level1);
    const Segmentation seg = roiMask.empty() ? segmenter.segment(levels[1].grey)
                                             : segmenter.segment(levels[1].grey, roiAt(1));
    const double contrast = seg.part_contrast * seg.background_level;
    if (models_.empty() || contrast <= 0) {
        result.prepare_ms = msSince(t0);
        result.total_ms = result.prepare_ms;
        return result;
    }
    // Level 0 is searched only for parts too small for a pyramid (radius < 2 x
    // min_top_radius_px, as in small real photographs); its gradient costs a full-size pass.
    int lowest = 1;
    for (const auto& m : models_) lowest = std::min(lowest, m->top);
    const auto ts = Clock::now();
    for (size_t l = static_cast<size_t>(lowest); l < nLevels; ++l) computeSobel(levels[l]);
    const EdgeThresholds edge = edgeThresholds(
        contrast, weakEdgeSlope(levels[1].grey, levels[1].gx, levels[1].gy, seg.mask),
        seg.faintest_contrast * seg.background_level);
    result.per_level_ms[1] += msSince(ts);
    for (size_t l = static_cast<size_t>(lowest); l < nLevels; ++l) {
        const auto tl = Clock::now();
        computeUnitGradient(levels[l], l == 1 ? edge.level1 : edge.other_levels);
        if (!roiMask.empty()) levels[l].grad.setTo(0, roiAt(static_cast<int>(l)) == 0);
        result.per_level_ms[l] += msSince(tl);
    }
    result.prepare_ms = msSince(t0);

    // The foreground at a top level: a top-level pixel is foreground when any level-1 mask
    // pixel inside it is.
    std::map<int, cv::Mat> fgCache;
    auto foregroundAt = [&](int l) -> const cv::Mat& {
        auto it = fgCache.find(l);
        if (it != fgCache.end()) return it->second;
        const cv::Size sz = levels[static_cast<size_t>(l)].grey.size();
        cv::Mat fg = cv::Mat::zeros(sz, CV_8U);
        if (l == 0) {
            cv::resize(seg.mask, fg, sz, 0, 0, cv::INTER_NEAREST);
            return fgCache.emplace(l, std::move(fg)).first->second;
        }
        const int sh = l - 1;
        for (int y = 0; y < seg.mask.rows; ++y) {
            const uchar* m = seg.mask.ptr<uchar>(y);
            const int yt = y >> sh;
            if (yt >= sz.height) break;
            uchar* o = fg.ptr<uchar>(yt);
            for (int x = 0; x < seg.mask.cols; ++x)
                if (m[x] && (x >> sh) < sz.width) o[x >> sh] = 255;
        }
        return fgCache.emplace(l, std::move(fg)).first->second;
    };

    // Response maps at each top level in use, padded for the farthest-reaching model there.
    auto ensureResponse = [&](int l) {
        Level& L = levels[static_cast<size_t>(l)];
        if (L.has_response) return;
        const auto tl = Clock::now();
        int pad = 0;
        for (const auto& m : models_)
            if (m->top == l) pad = std::max(pad, m->coarse.reach() + 1);
        L.response.compute(L.grad, pad);
        L.has_response = true;
        result.per_level_ms[static_cast<size_t>(l)] += msSince(tl);
    };

    std::vector<Candidate> found;

    for (const auto& mp : models_) {
        const Prepared& P = *mp;
        const ShapeModel& M = P.model;
        ClassTiming timing;
        timing.model = M.name();
        const auto tc = Clock::now();
        const int top = P.top;
        ensureResponse(top);
        const Level& T = levels[static_cast<size_t>(top)];
        // Search region: positions that can hold this model's origin, i.e. the foreground
        // dilated by the origin's distance to material (+2 top-level px for the pixel grid and
        // the spread). Template sums are skipped elsewhere.
        const cv::Mat& fgTop = foregroundAt(top);
        cv::Mat roi;
        {
            const int rad = static_cast<int>(std::ceil(P.footprint.originToMaterial() *
                                                       settings_.scale_max / (1 << top))) +
                            2;
            cv::dilate(fgTop, roi,
                       cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * rad + 1, 2 * rad + 1}));
        }
        std::vector<MatchPose> cands = P.coarse.search(T.response, roi, settings_.coarse_score,
                                                       settings_.max_candidates_per_class);
        std::sort(cands.begin(), cands.end(),
                  [](const MatchPose& a, const MatchPose& b) { return a.score > b.score; });
        if (static_cast<int>(cands.size()) > settings_.max_candidates_per_class)
            cands.resize(static_cast<size_t>(settings_.max_candidates_per_class));
        timing.candidates = static_cast<int>(cands.size());
        timing.coarse_ms = msSince(tc);
        result.per_level_ms[static_cast<size_t>(top)] += timing.coarse_ms;

        // Track down the pyramid by pattern search.
        const bool round = M.isRound();
        // A top-level candidate converged onto a part claims it: the coarse candidates near it
        // are not tracked (they would reach the same pose). When the claimer then fails lower
        // down (a glare spot's edges drew it off the part), they are tracked after all.
        struct Claim {
            MatchPose claimer;
            std::vector<MatchPose> suppressed;
        };
        // Starting at the top level itself: the spread response is flat over +-1 px there, and
        // the unspread score's basin at the next level is only about as wide.
        auto trackDown = [&](std::vector<MatchPose>& cands, std::vector<Claim>& claims) {
            for (int l = top; l >= std::min(1, top); --l) {
                const auto tl = Clock::now();
                const Level& L = levels[static_cast<size_t>(l)];
                const TrackPoints& pts =
                    P.track_points[static_cast<size_t>(std::min(l, M.levels() - 1))];
                const double r = M.radius() / (1 << l);
                // At the top level, in coarse score order: a candidate starting near (position and
                // angle) where a better one has converged onto a part is not tracked; it would
                // reach the same pose and be dropped as a duplicate below.
                // Tracked candidates turned by a near-symmetric turn.
                std::vector<MatchPose> turned;
                const TrackLimits track{r, round, settings_.scale_min, settings_.scale_max};
                const double modulus = M.angleModulusDeg() * CV_PI / 180;
                const double same_angle = kClaimAngleSteps * P.angle_step;
                auto claimOf = [&](const MatchPose& c) -> Claim* {
                    for (Claim& k : claims) {
                        const MatchPose& o = k.claimer;
                        if (std::hypot(o.u - c.u, o.v - c.v) >= kClaimRadius * M.radius()) continue;
                        if (round ||
                            std::fabs(angleDifference(c.theta, o.theta, modulus)) <= same_angle)
                            return &k;
                    }
                    return nullptr;
                };
                for (auto& c : cands) {
                    if (l == top) {
                        if (Claim* k = claimOf(c)) {
                            k->suppressed.push_back(c);
                            c.score = -1;
                            continue;
                        }
                    }
                    // Below the top level the pose comes from the level above to within about half
                    // a pixel here: the search starts at half the top level's steps.
                    const double start_step = l == top ? 2.0 : 1.0;
                    patternSearch(L, l, pts, track, start_step, c);
                    if (l != top || c.score < settings_.track_score_top) continue;
                    claims.push_back({c, {}});
                    for (const MatchPose& q :
                         turnedAlternatives(L, l, pts, track, start_step, P.near_turns, c))
                        turned.push_back(q);
                }
                cands.insert(cands.end(), turned.begin(), turned.end());
                // Drop weak candidates and duplicates that converged onto one part, keeping another
                // orientation of it that scores nearly as well (kAlternativeScoreMargin).
                std::sort(cands.begin(), cands.end(),
                          [](const MatchPose& a, const MatchPose& b) { return a.score > b.score; });
                std::vector<MatchPose> kept;
                for (const auto& c : cands) {
                    if (c.score < (l == top ? settings_.track_score_top : settings_.track_score))
                        continue;
                    bool dup = false;
                    for (const auto& k : kept) {
                        if (std::hypot(k.u - c.u, k.v - c.v) >= kSamePartRadius * M.radius())
                            continue;
                        // Over the whole turn: a symmetric part's turns fit its edges differently.
                        dup = dup || round || c.score < k.score - kAlternativeScoreMargin ||
                              std::fabs(angleDifference(c.theta, k.theta, 2 * CV_PI)) <= same_angle;
                    }
                    if (!dup) kept.push_back(c);
                }
                cands = std::move(kept);
                const double ms = msSince(tl);
                result.per_level_ms[static_cast<size_t>(l)] += ms;
                timing.track_ms += ms;
            }
        };
        std::vector<Claim> claims;
        trackDown(cands, claims);
        std::vector<MatchPose> retry;
        for (const Claim& k : claims) {
            const bool survived = std::any_of(cands.begin(), cands.end(), [&](const MatchPose& c) {
                return std::hypot(c.u - k.claimer.u, c.v - k.claimer.v) <
                       kSamePartRadius * M.radius();
            });
            if (!survived) retry.insert(retry.end(), k.suppressed.begin(), k.suppressed.end());
        }
        if (!retry.empty()) {
            std::vector<Claim> retry_claims;
            trackDown(retry, retry_claims);
            cands.insert(cands.end(), retry.begin(), retry.end());
            std::sort(cands.begin(), cands.end(),
                      [](const MatchPose& a, const MatchPose& b) { return a.score > b.score; });
        }

        for (const auto& c : cands) {  // best first: a part's alternatives follow its best pose
            auto same = std::find_if(found.begin(), found.end(), [&](const Candidate& f) {
                return f.model == &P.model &&
                       std::hypot(f.pose.u - c.u, f.pose.v - c.v) < kSamePartRadius * M.radius();
            });
            if (same != found.end())
                same->alternatives.push_back(c);
            else
                found.push_back({&P.model,
                                 &P.footprint,
                                 c,
                                 {},
                                 0.0,
                                 0.0,
                                 static_cast<int>(result.per_class.size())});
        }
        result.per_class.push_back(timing);
    }

    // Verification against the mask at the level-1 pose, then NMS across classes, both before
    // the full-resolution refinement, which then runs on real parts only.
    const auto tv = Clock::now();
    const CandidateArbiter arbiter(seg, levels[1].grey, settings_.max_belt_fraction,
                                   settings_.max_filled_holes);
    std::vector<Candidate> verified;
    for (const auto& fd : found)
        if (auto v = verifiedPoses(arbiter, fd)) verified.push_back(*v);
    verified = arbiter.suppress(std::move(verified));
    result.per_level_ms[1] += msSince(tv);

    // Full resolution: least squares on the image edges (PoseRefiner), real parts only.
    RefineSettings rs;
    rs.scale_min = std::min(settings_.scale_min, settings_.refine_scale_min);
    rs.scale_max = std::max(settings_.scale_max, settings_.refine_scale_max);
    rs.min_slope = edge.refine;
    std::vector<Candidate> refined;
    for (auto fd : verified) {
        const auto ti = Clock::now();
        const int side =
            seg.two_sided ? sideOfBelt(fd, levels[1].grey, seg.background) : seg.polarity;
        rs.sign = static_cast<float>(fd.model->polarity() * side);
        RefineResult r = bestRefinement(grey, fd, rs);
        if (r.pose.score < kStretchBelowScore) {
            RefineSettings stretched = rs;
            stretched.max_stretch = kMaxStretch;
            stretched.initial_range_px = kStretchSearchPx;
            RefineResult s = bestRefinement(grey, fd, stretched);
            if (s.pose.score > r.pose.score) r = s;
        }
        fd.pose = r.pose;
        fd.coverage = r.coverage;
        fd.ms = msSince(ti);
        result.per_class[static_cast<size_t>(fd.cls)].track_ms += fd.ms;
        result.per_level_ms[0] += fd.ms;
        if (fd.pose.score >= settings_.min_score) refined.push_back(fd);
    }

    const auto tn = Clock::now();
    std::map<std::string, int> counts;
    for (const auto& fd : arbiter.suppress(std::move(refined))) {
        Instance inst;
        const ShapeModel& M = *fd.model;
        inst.model = M.name();
        inst.score = std::min(1.0, fd.pose.score);
        const cv::Point2d at = M.reportedAt(fd.pose.u, fd.pose.v, fd.pose.theta, fd.pose.s);
        inst.u = at.x;
        inst.v = at.y;
        inst.angle_deg =
            M.isRound() ? 0.0 : wrapAngle(fd.pose.theta * 180 / CV_PI, M.angleModulusDeg());
        inst.scale = fd.pose.s;
        inst.symmetry_order = M.symmetryOrder();
        inst.coverage = fd.coverage;
        inst.time_ms = fd.ms;
        result.instances.push_back(inst);
        counts[inst.model]++;
    }
    for (auto& t : result.per_class) t.instances = counts[t.model];
    result.per_level_ms[0] += msSince(tn);
    result.total_ms = msSince(t0);
    return result;
}

}  // namespace visguide
