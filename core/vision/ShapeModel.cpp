#include "vision/ShapeModel.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "limits/InputLimits.h"
#include "limits/TextInput.h"
#include "vision/BeltRegion.h"
#include "vision/BlobAnalyzer.h"
#include "vision/EdgeExtractor.h"

namespace visguide {

namespace {

constexpr double kMinPartArea = 100;         // px; smaller blobs are noise, not parts
constexpr double kSymmetryTolerance = 0.03;  // coverage mismatch allowed for a symmetric part
constexpr int kMaxPointsPerLevel = 1200;
// A hole of the part is at least this big; smaller "holes" in a blob are glare or print.
constexpr double kMinHoleAreaPx = 30;
constexpr double kMinHoleFraction = 0.004;

std::string num(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

template <typename T>
std::vector<T> thin(const std::vector<T>& v, size_t max_n) {
    if (v.size() <= max_n) return v;
    std::vector<T> out;
    const double step = static_cast<double>(v.size()) / static_cast<double>(max_n);
    for (double i = 0; i < static_cast<double>(v.size()) && out.size() < max_n; i += step)
        out.push_back(v[static_cast<size_t>(i)]);
    return out;
}

double mismatchAfterRotation(const cv::Mat& coverage, cv::Point2f c, double deg, double total) {
    cv::Mat rot;
    cv::warpAffine(coverage, rot, cv::getRotationMatrix2D(c, deg, 1.0), coverage.size(),
                   cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    return cv::norm(coverage, rot, cv::NORM_L1) / std::max(1e-9, total);
}

std::vector<cv::Point2f> samplePoints(const cv::Mat& region, size_t max_n) {
    std::vector<cv::Point> nz;
    cv::findNonZero(region, nz);
    std::vector<cv::Point2f> pts;
    pts.reserve(nz.size());
    for (const auto& p : nz) pts.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    return thin(pts, max_n);
}

}  // namespace

double ShapeModel::angleModulusDeg() const {
    return symmetry_order_ <= 1 ? 360.0 : 360.0 / symmetry_order_;
}

double ShapeModel::brightOverDark() const {
    if (!(part_contrast_ > 0)) return 0;
    // Dark parts: I_part = I_belt (1 - c); bright parts: I_part = I_belt (1 + c).
    if (polarity_ < 0) return part_contrast_ < 1 ? 1 / (1 - part_contrast_) : 0;
    return 1 + part_contrast_;
}

namespace {

std::string trainingName(const std::string& name) { return "ShapeModel::train(\"" + name + "\")"; }

bool leavesRoi(const Blob& b, const cv::Mat& labels, const cv::Mat& roi) {
    if (roi.empty()) return false;
    const cv::Mat own = labels(b.bbox) == b.label;
    return cv::countNonZero(own & (roi(b.bbox) == 0)) > 0;
}

// The blob the selection names (see TrainingSelection), or an exception saying why none.
const Blob& selectTrainingBlob(const std::string& name, const std::vector<Blob>& blobs,
                               const cv::Mat& labels, const TrainingSelection& sel) {
    const std::string who = trainingName(name);
    std::vector<const Blob*> whole, cut;
    for (const Blob& b : blobs)
        (b.touches_border || leavesRoi(b, labels, sel.roi) ? cut : whole).push_back(&b);
    if (sel.has_at) {
        const cv::Point p(static_cast<int>(std::lround(sel.at.x)),
                          static_cast<int>(std::lround(sel.at.y)));
        const Blob* best = nullptr;
        double bestD = 5.0;
        for (const Blob& b : blobs) {
            const cv::Rect near(b.bbox.x - 5, b.bbox.y - 5, b.bbox.width + 10, b.bbox.height + 10);
            if (!near.contains(p)) continue;
            cv::Mat own = labels(b.bbox) == b.label, dist;
            cv::copyMakeBorder(own, own, 6, 6, 6, 6, cv::BORDER_CONSTANT, 0);
            cv::distanceTransform(~own, dist, cv::DIST_L2, 3);
            const double d = dist.at<float>(p.y - b.bbox.y + 6, p.x - b.bbox.x + 6);
            if (d <= bestD) best = &b, bestD = d;
        }
        if (!best)
            throw std::runtime_error(who + ": no part at pixel (" + std::to_string(p.x) + ", " +
                                     std::to_string(p.y) + ")");
        if (std::find(cut.begin(), cut.end(), best) != cut.end())
            throw std::runtime_error(who + ": the part at pixel (" + std::to_string(p.x) + ", " +
                                     std::to_string(p.y) +
                                     ") is cut by the image border or the "
                                     "region of interest; it must be wholly in view");
        return *best;
    }
    std::vector<const Blob*> chosen;
    for (const Blob* b : whole)
        if (!sel.has_rect || (b->bbox & sel.rect) == b->bbox) chosen.push_back(b);
    const std::string where = sel.has_rect ? " inside the rectangle" : " wholly in view";
    if (chosen.empty()) {
        std::string why = who + ": the training image holds no whole part" + where;
        if (!cut.empty())
            why += " (" + std::to_string(cut.size()) +
                   " region(s) cut by the image border or the "
                   "region of interest are not taken)";
        throw std::runtime_error(why);
    }
    if (chosen.size() > 1) {
        std::ostringstream os;
        os << who << ": the training image holds " << chosen.size() << " separate parts" << where
           << " (areas";
        for (const Blob* b : chosen) os << " " << static_cast<int>(b->area);
        os << " px); choose one (train --at U,V or --roi X,Y,W,H)";
        throw std::runtime_error(os.str());
    }
    return *chosen.front();
}

// The region of interest at half resolution: pixels wholly inside it.
cv::Mat halfRoi(const cv::Mat& roi, cv::Size size) {
    cv::Mat r;
    cv::resize(roi, r, size, 0, 0, cv::INTER_AREA);
    return r > 250;
}

// `blob` (255 inside) with the holes under kMinHoleFraction of its area filled in.
cv::Mat silhouetteOf(const cv::Mat& blob, double area) {
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(blob.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    cv::Mat out = blob.clone();
    const double minHole = std::max(kMinHoleAreaPx, kMinHoleFraction * area);
    for (size_t i = 0; i < contours.size(); ++i)
        if (hierarchy[i][3] >= 0 && cv::contourArea(contours[i]) < minHole)
            cv::drawContours(out, contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED);
    return out;
}

// A part whose outline is nearly a circle (a sweet, a disc with a flat) gives the fit its angle
// only weakly, and the fitted pose of its C turns with whatever angle the fit settles on; C lies
// off the circle's centre (a shadow or a highlight in the silhouette), so the reported position
// moved with the turn (up to twice the offset: 1.8 px on smarties.png, C 0.84 px off). The centre
// of the circle fitted to such an outline (least squares on the silhouette's outer contour, RMS
// distance within kNearCircle of the radius) is reported instead; it does not move with the turn.
constexpr double kNearCircle = 0.04;
std::optional<cv::Point2d> nearCircleCentre(const cv::Mat& silhouette) {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(silhouette.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours.size() != 1 || contours[0].size() < 16) return std::nullopt;
    const std::vector<cv::Point>& c = contours[0];
    const int n = static_cast<int>(c.size());
    cv::Mat A(n, 3, CV_64F), b(n, 1, CV_64F);
    for (int i = 0; i < n; ++i) {
        const double x = c[static_cast<size_t>(i)].x, y = c[static_cast<size_t>(i)].y;
        A.at<double>(i, 0) = x;
        A.at<double>(i, 1) = y;
        A.at<double>(i, 2) = 1;
        b.at<double>(i) = -(x * x + y * y);
    }
    cv::Mat p;
    if (!cv::solve(A, b, p, cv::DECOMP_SVD)) return std::nullopt;
    const double cx = -p.at<double>(0) / 2, cy = -p.at<double>(1) / 2;
    const double r2 = cx * cx + cy * cy - p.at<double>(2);
    if (!(r2 > 0)) return std::nullopt;
    const double r = std::sqrt(r2);
    double sq = 0;
    for (const cv::Point& q : c) {
        const double d = std::hypot(q.x - cx, q.y - cy) - r;
        sq += d * d;
    }
    if (std::sqrt(sq / n) > kNearCircle * r) return std::nullopt;
    return cv::Point2d(cx, cy);
}

// |I / B - 1| typical of the blob's own material: the median of the flattened image over the
// blob shrunk by 2 px (its rim is partly covered).
double ownPartContrast(const Segmentation& seg, const cv::Mat& labels, const Blob& blob) {
    cv::Mat own = labels(blob.bbox) == blob.label, inner;
    cv::erode(own, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    if (cv::countNonZero(inner) < 16) inner = own;
    std::vector<float> v;
    const cv::Mat N = seg.normalized(blob.bbox);
    for (int y = 0; y < N.rows; ++y)
        for (int x = 0; x < N.cols; ++x)
            if (inner.at<uchar>(y, x)) v.push_back(N.at<float>(y, x));
    if (v.empty()) return seg.part_contrast;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return std::max(1e-3, static_cast<double>(v[v.size() / 2]) * seg.part_contrast);
}

}  // namespace

ShapeModel ShapeModel::train(const std::string& name, const cv::Mat& image,
                             const Segmenter& segmenter, const TrainingSelection& requested) {
    if (name.empty()) throw std::invalid_argument("ShapeModel::train: the part class needs a name");
    const cv::Mat grey = toGrey8(image, "ShapeModel::train");
    TrainingSelection selection = requested;
    selection.roi = beltRegionOr(requested.roi, grey);
    const cv::Rect whole(0, 0, grey.cols, grey.rows);
    if (selection.has_rect &&
        (selection.rect.empty() || (selection.rect & whole) != selection.rect))
        throw std::invalid_argument(
            trainingName(name) + ": the rectangle is empty or not inside the " +
            std::to_string(grey.cols) + "x" + std::to_string(grey.rows) + " image");
    if (selection.has_at &&
        !whole.contains(cv::Point(static_cast<int>(std::lround(selection.at.x)),
                                  static_cast<int>(std::lround(selection.at.y)))))
        throw std::invalid_argument(trainingName(name) + ": the pixel is not inside the " +
                                    std::to_string(grey.cols) + "x" + std::to_string(grey.rows) +
                                    " image");
    Segmentation seg = segmenter.segment(grey, selection.roi);
    BlobAnalyzer analyzer(kMinPartArea);
    const std::vector<Blob> blobs = analyzer.analyze(seg);
    if (blobs.empty())
        throw std::runtime_error(trainingName(name) +
                                 ": the training image holds no part (no foreground region "
                                 "of at least " +
                                 std::to_string(static_cast<int>(kMinPartArea)) + " px)");
    // The part the operator chose may stand out of the belt the other way than most of the
    // frame does (parts of other colours): then it is trained as the other polarity, with a
    // segmenter taking that one (for the half-resolution mask below too).
    std::optional<Segmenter> other_side;
    Blob blob;
    try {
        blob = selectTrainingBlob(name, blobs, analyzer.labels, selection);
    } catch (const std::runtime_error&) {
        if (!(selection.has_at || selection.has_rect) || segmenter.settings().polarity != 0) throw;
        other_side = segmenter.withPolarity(-seg.polarity);
        Segmentation other = other_side->segment(grey, selection.roi);
        BlobAnalyzer other_analyzer(kMinPartArea);
        const std::vector<Blob> other_blobs = other_analyzer.analyze(other);
        if (other_blobs.empty()) throw;
        blob = selectTrainingBlob(name, other_blobs, other_analyzer.labels, selection);
        seg = std::move(other);
        analyzer = std::move(other_analyzer);
    }
    const Segmenter& used = other_side ? *other_side : segmenter;

    ShapeModel m;
    m.name_ = name;
    m.polarity_ = seg.polarity;
    m.area_ = blob.area;
    // The part's own contrast (not the frame's: other parts in view may be of other colours).
    const double contrast = ownPartContrast(seg, analyzer.labels, blob);
    m.edge_contrast_ = contrast * seg.background_level;
    m.part_contrast_ = contrast;
    m.trained_uv_C_ = blob.uv_C;
    const cv::Point2f C(static_cast<float>(blob.uv_C.x), static_cast<float>(blob.uv_C.y));

    // The part's silhouette: its blob with the holes too small to be the part's own filled in (a
    // specular highlight or a print shows as belt in a few pixels; it is not a hole).
    const cv::Mat own = silhouetteOf(analyzer.labels == blob.label, blob.area);
    cv::Mat coverage(grey.size(), CV_32F, cv::Scalar(0));
    {
        cv::Mat grown;
        cv::dilate(own, grown, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
        cv::Mat cov = cv::min(cv::max(seg.normalized, 0.0), 1.0);
        cov.copyTo(coverage, grown);
        cv::Mat solid;  // the silhouette's inside is material, glare or not
        cv::erode(own, solid, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
        coverage.setTo(1.0, solid);
    }
    const double total = cv::sum(coverage)[0];

    // Symmetry: the coverage image rotated about C onto itself.
    int order = 1;
    double roundMismatch = 0;
    for (double a : {7.0, 19.0, 41.0, 73.0, 101.0})
        roundMismatch = std::max(roundMismatch, mismatchAfterRotation(coverage, C, a, total));
    if (roundMismatch < kSymmetryTolerance) {
        order = kRound;
    } else {
        for (int n = 12; n >= 2; --n)
            if (mismatchAfterRotation(coverage, C, 360.0 / n, total) < kSymmetryTolerance) {
                order = n;
                break;
            }
    }
    m.symmetry_order_ = order;

    // Frame angle: the MIA, its two ends told apart by the skew for an asymmetric part.
    double angle = blob.elongation > 1.05 ? blob.mia_deg : 0.0;
    if (order == kRound) {
        angle = 0;
    } else if (order == 1) {
        double skewPerp = 0;
        const double skew = BlobAnalyzer::skewAlong(seg, blob, analyzer.labels, angle, &skewPerp);
        const double r3 = std::pow(std::sqrt(blob.mu20 + blob.mu02), 3);
        if (std::abs(skew) > 1e-3 * r3) {
            if (skew < 0) angle += 180;
        } else if (skewPerp < 0) {
            angle += 180;
        }
    }
    if (angle > 180) angle -= 360;
    m.trained_angle_deg_ = angle;
    if (const std::optional<cv::Point2d> centre = nearCircleCentre(own)) {
        const double dx = centre->x - C.x, dy = centre->y - C.y;
        const double ca0 = std::cos(angle * CV_PI / 180), sa0 = std::sin(angle * CV_PI / 180);
        m.reported_origin_ = {ca0 * dx + sa0 * dy, -sa0 * dx + ca0 * dy};
    }
    const double ca = std::cos(angle * CV_PI / 180), sa = std::sin(angle * CV_PI / 180);
    auto toModel = [&](cv::Point2f p) {
        const double dx = p.x - C.x, dy = p.y - C.y;
        return cv::Point2f(static_cast<float>(ca * dx + sa * dy),
                           static_cast<float>(-sa * dx + ca * dy));
    };
    auto dirToModel = [&](cv::Point2f n) {
        return cv::Point2f(static_cast<float>(ca * n.x + sa * n.y),
                           static_cast<float>(-sa * n.x + ca * n.y));
    };

    // Edge points at each pyramid level, enough levels to bring the part down to ~12 px radius.
    double radius = 0;
    {
        std::vector<cv::Point> nz;
        cv::findNonZero(own, nz);
        for (const auto& p : nz) radius = std::max(radius, std::hypot(p.x - C.x, p.y - C.y) + 1.0);
    }
    if (radius > limits::kMaxModelRadiusPx)
        throw std::runtime_error("ShapeModel::train(\"" + name + "\"): the part's radius " +
                                 num(radius) + " px is over the limit of " +
                                 num(limits::kMaxModelRadiusPx) + " px");
    m.radius_ = radius;
    int nLevels = 1;
    while (nLevels < 6 && radius / (1 << nLevels) >= 10.0) ++nLevels;
    // Edges only along the silhouette's outline and holes: texture, prints, shading and glare
    // inside a real part differ from one part to the next; the silhouette is what they share.
    cv::Mat roi, inside;
    cv::dilate(own, roi, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}));
    cv::erode(own, inside, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}));
    roi &= ~inside;
    cv::Mat img = grey;
    const float minMag = static_cast<float>(std::max(4.0, 0.2 * m.edge_contrast_));
    const float bright_over_dark = static_cast<float>(m.brightOverDark());
    for (int l = 0; l < nLevels; ++l) {
        if (l > 0) {
            cv::resize(img, img, cv::Size(img.cols / 2, img.rows / 2), 0, 0, cv::INTER_AREA);
            cv::Mat r;
            cv::resize(roi, r, img.size(), 0, 0, cv::INTER_AREA);
            roi = r > 0;
        }
        const std::vector<EdgePoint> edges = EdgeExtractor::extract(img, minMag, roi);
        const float scale = static_cast<float>(1 << l), off = 0.5f * (scale - 1.0f);
        ShapeModelLevel level;
        for (const auto& e : edges) {
            cv::Point2f p = e.p;
            if (l == 0) {
                // Re-locate with the run-time edge search (PoseRefiner's, clipped profiles
                // included) so that both carry the same bias.
                float t = 0, slope = 0;
                if (!EdgeExtractor::searchAlong(grey, p, e.n, 1.0f, 1.0f, minMag, t, slope,
                                                bright_over_dark))
                    continue;
                p += t * e.n;
            }
            const cv::Point2f p0(p.x * scale + off, p.y * scale + off);
            const cv::Point2f q = toModel(p0), n = dirToModel(e.n);
            level.points.push_back({q.x, q.y, n.x, n.y});
        }
        level.points = thin(level.points, kMaxPointsPerLevel);
        if (level.points.size() < 8) break;
        m.levels_.push_back(std::move(level));
    }
    if (m.levels_.empty())
        throw std::runtime_error("ShapeModel::train(\"" + name + "\"): the part shows no edges");

    // Verification samples: part material well inside, holes well inside.
    const cv::Mat k5 = cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5});
    // Verification reads the mask at half resolution (ObjectFinder): a sample is kept only where
    // that mask of this very image agrees, so that the part passes in its own training image
    // (thin relief or print shows as belt at one resolution and not at the other).
    cv::Mat half;
    cv::resize(grey, half, cv::Size(grey.cols / 2, grey.rows / 2), 0, 0, cv::INTER_AREA);
    const cv::Mat mask1 =
        used.segment(half, selection.roi.empty() ? cv::Mat() : halfRoi(selection.roi, half.size()))
            .mask;
    // A pixel's whole 3x3 neighbourhood must agree: the tracked pose is within a level-1 pixel.
    cv::Mat solid1, empty1;
    cv::erode(mask1, solid1, cv::Mat());
    cv::dilate(mask1, empty1, cv::Mat());
    auto at1 = [](const cv::Mat& m, const cv::Point2f& p) {
        const int xi = static_cast<int>(std::floor((p.x - 0.5) * 0.5 + 0.5));
        const int yi = static_cast<int>(std::floor((p.y - 0.5) * 0.5 + 0.5));
        return xi >= 0 && yi >= 0 && xi < m.cols && yi < m.rows ? m.at<uchar>(yi, xi) : uchar(0);
    };
    cv::Mat inner;
    cv::erode(own, inner, k5);
    for (const auto& p : samplePoints(inner, 400))
        if (at1(solid1, p)) m.interior_.push_back(toModel(p));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(own.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::Mat filled = cv::Mat::zeros(own.size(), CV_8U);
    cv::drawContours(filled, contours, -1, cv::Scalar(255), cv::FILLED);
    cv::Mat holeRegion = filled & ~own;
    cv::erode(holeRegion, holeRegion, k5);
    for (const auto& p : samplePoints(holeRegion, 200))
        if (!at1(empty1, p)) m.holes_.push_back(toModel(p));
    return m;
}

cv::Point2d ShapeModel::reportedAt(double u, double v, double theta, double scale) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const cv::Point2d& o = reported_origin_;
    return {u + scale * (c * o.x - s * o.y), v + scale * (s * o.x + c * o.y)};
}

cv::Point2d ShapeModel::trainedOrigin() const {
    return reportedAt(trained_uv_C_.x, trained_uv_C_.y, trained_angle_deg_ * CV_PI / 180, 1);
}

std::string ShapeModel::toJson() const {
    nlohmann::json j;
    j["format"] = "visguide.shape_model";
    j["version"] = 1;
    j["name"] = name_;
    j["symmetry_order"] = symmetry_order_;
    j["radius_px"] = radius_;
    j["area_px"] = area_;
    j["polarity"] = polarity_;
    j["edge_contrast"] = edge_contrast_;
    j["part_contrast"] = part_contrast_;
    j["trained_origin"] = {trained_uv_C_.x, trained_uv_C_.y};
    j["trained_angle_deg"] = trained_angle_deg_;
    j["reported_origin"] = {reported_origin_.x, reported_origin_.y};
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& l : levels_) {
        std::vector<float> flat;
        flat.reserve(l.points.size() * 4);
        for (const auto& p : l.points) flat.insert(flat.end(), {p.x, p.y, p.nx, p.ny});
        levels.push_back(flat);
    }
    j["levels"] = levels;
    auto pts = [](const std::vector<cv::Point2f>& v) {
        std::vector<float> flat;
        for (const auto& p : v) flat.insert(flat.end(), {p.x, p.y});
        return flat;
    };
    j["interior"] = pts(interior_);
    j["holes"] = pts(holes_);
    return j.dump();
}

namespace {

[[noreturn]] void badModel(const std::string& what) {
    throw std::runtime_error("ShapeModel::fromJson: " + what);
}

// A flat array of numbers, each finite and within +-limit (so that a float holds it as well).
std::vector<double> finiteNumbers(const nlohmann::json& a, const std::string& what, double limit,
                                  std::size_t max_count) {
    if (!a.is_array()) badModel(what + " is not an array (found " + a.type_name() + ")");
    if (a.size() > max_count)
        badModel(what + " has " + std::to_string(a.size()) + " numbers, more than the limit of " +
                 std::to_string(max_count));
    std::vector<double> out;
    out.reserve(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!a[i].is_number())
            badModel(what + "[" + std::to_string(i) + "] is not a number (found " +
                     a[i].type_name() + ")");
        const double v = a[i].get<double>();
        if (!std::isfinite(v) || std::abs(v) > limit)
            badModel(what + "[" + std::to_string(i) + "] = " + num(v) +
                     " is not a finite number within +-" + num(limit));
        out.push_back(v);
    }
    return out;
}

double finiteIn(const nlohmann::json& v, const char* key, double lo, double hi) {
    if (!v.is_number())
        badModel(std::string("\"") + key + "\" is not a number (found " + v.type_name() + ")");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
        badModel(std::string("\"") + key + "\" = " + num(x) + " is out of range [" + num(lo) +
                 ", " + num(hi) + "]");
    return x;
}

}  // namespace

ShapeModel ShapeModel::fromJson(const std::string& text) {
    // The parser and the json destructor recurse: a deeply nested text is refused unparsed.
    const int depth = jsonNestingDepth(text);
    if (depth > limits::kMaxNestingDepth)
        badModel("the JSON nests " + std::to_string(depth) +
                 " levels deep, more than the limit of " +
                 std::to_string(limits::kMaxNestingDepth));
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e999
        badModel(std::string("not valid JSON (") + e.what() + ")");
    }
    if (!j.is_object()) badModel(std::string("not a JSON object (found ") + j.type_name() + ")");
    auto need = [&](const char* key) -> const nlohmann::json& {
        if (!j.contains(key)) badModel(std::string("missing field \"") + key + "\"");
        return j.at(key);
    };
    auto needString = [&](const char* key) {
        const nlohmann::json& v = need(key);
        if (!v.is_string())
            badModel(std::string("\"") + key + "\" is not a string (found " + v.type_name() + ")");
        return v.get<std::string>();
    };
    auto needInt = [&](const char* key, int lo, int hi) {
        const nlohmann::json& v = need(key);
        if (!v.is_number_integer())
            badModel(std::string("\"") + key + "\" is not an integer (found " + v.type_name() +
                     ")");
        const long long x = v.get<long long>();
        if (x < lo || x > hi)
            badModel(std::string("\"") + key + "\" = " + std::to_string(x) + " is out of range " +
                     std::to_string(lo) + ".." + std::to_string(hi));
        return static_cast<int>(x);
    };
    namespace L = limits;
    ShapeModel m;
    const std::string format = needString("format");
    if (format != "visguide.shape_model")
        badModel("\"format\" is \"" + format + "\", expected \"visguide.shape_model\"");
    m.name_ = needString("name");
    if (m.name_.empty() || m.name_.size() > 64) badModel("\"name\" must be 1 to 64 characters");
    for (const unsigned char c : m.name_)
        if (c < 0x20 || c == 0x7f) badModel("\"name\" holds a control character");
    m.symmetry_order_ = needInt("symmetry_order", 0, L::kMaxSymmetryOrder);
    m.radius_ =
        finiteIn(need("radius_px"), "radius_px", L::kMinModelRadiusPx, L::kMaxModelRadiusPx);
    const double r = m.radius_;
    // The part lies within its radius: at most the disc's area (1% for rounding).
    m.area_ = finiteIn(need("area_px"), "area_px", 1, 1.01 * CV_PI * r * r + 1);
    m.polarity_ = needInt("polarity", -1, 1);
    if (m.polarity_ == 0) badModel("\"polarity\" must be 1 or -1");
    m.edge_contrast_ = finiteIn(need("edge_contrast"), "edge_contrast", 0, 65535);
    // Optional: models written before it was stored refine as they did then.
    if (j.contains("part_contrast"))
        m.part_contrast_ = finiteIn(j.at("part_contrast"), "part_contrast", 0, 1e3);
    const std::vector<double> o =
        finiteNumbers(need("trained_origin"), "\"trained_origin\"", L::kMaxImageSide, 2);
    if (o.size() != 2)
        badModel("\"trained_origin\" has " + std::to_string(o.size()) + " numbers, expected 2");
    m.trained_uv_C_ = {o[0], o[1]};
    m.trained_angle_deg_ = finiteIn(need("trained_angle_deg"), "trained_angle_deg", -360, 360);
    // Optional: models written before it was stored report C.
    if (j.contains("reported_origin")) {
        const std::vector<double> ro =
            finiteNumbers(j.at("reported_origin"), "\"reported_origin\"", r, 2);
        if (ro.size() != 2)
            badModel("\"reported_origin\" has " + std::to_string(ro.size()) +
                     " numbers, expected 2");
        m.reported_origin_ = {ro[0], ro[1]};
    }

    const nlohmann::json& levels = need("levels");
    if (!levels.is_array())
        badModel(std::string("\"levels\" is not an array (found ") + levels.type_name() + ")");
    if (levels.empty()) badModel("no pyramid levels");
    if (levels.size() > static_cast<std::size_t>(L::kMaxModelLevels))
        badModel("\"levels\" has " + std::to_string(levels.size()) +
                 " pyramid levels, more than the limit of " + std::to_string(L::kMaxModelLevels));
    for (std::size_t l = 0; l < levels.size(); ++l) {
        const std::string what = "\"levels\"[" + std::to_string(l) + "]";
        const auto flat =
            finiteNumbers(levels[l], what, 2 * r + 16, 4 * L::kMaxModelPointsPerLevel);
        if (flat.size() % 4 != 0 || flat.size() < 32)
            badModel(what + " has " + std::to_string(flat.size()) +
                     " numbers, expected a multiple of 4 and at least 32");
        // A coarse level's points are averaged over 2^l pixels and may stand out that far.
        const double reach = r + 2.0 * (1 << l) + 1;
        ShapeModelLevel level;
        for (size_t i = 0; i < flat.size(); i += 4) {
            const ModelPoint p{static_cast<float>(flat[i]), static_cast<float>(flat[i + 1]),
                               static_cast<float>(flat[i + 2]), static_cast<float>(flat[i + 3])};
            if (std::hypot(p.x, p.y) > reach)
                badModel(what + " point " + std::to_string(i / 4) + " (" + num(p.x) + ", " +
                         num(p.y) + ") lies outside the model radius " + num(r));
            if (std::abs(std::hypot(p.nx, p.ny) - 1) > 1e-3)
                badModel(what + " point " + std::to_string(i / 4) +
                         ": its gradient direction is not a unit vector");
            level.points.push_back(p);
        }
        m.levels_.push_back(std::move(level));
    }
    for (const char* key : {"interior", "holes"}) {
        const std::string what = std::string("\"") + key + "\"";
        const auto flat = finiteNumbers(need(key), what, 2 * r + 16, 2 * L::kMaxModelSamples);
        if (flat.size() % 2 != 0) badModel(what + " has an odd count of numbers");
        auto& dst = std::string(key) == "interior" ? m.interior_ : m.holes_;
        for (size_t i = 0; i < flat.size(); i += 2) {
            if (std::hypot(flat[i], flat[i + 1]) > r + 1)
                badModel(what + " sample " + std::to_string(i / 2) + " (" + num(flat[i]) + ", " +
                         num(flat[i + 1]) + ") lies outside the model radius " + num(r));
            dst.emplace_back(static_cast<float>(flat[i]), static_cast<float>(flat[i + 1]));
        }
    }
    return m;
}

void ShapeModel::rename(const std::string& name) { name_ = name; }

}  // namespace visguide
