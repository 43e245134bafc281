#include "vision/ShapeModel.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/BlobAnalyzer.h"
#include "vision/EdgeExtractor.h"

namespace visguide {

namespace {

constexpr double kMinPartArea = 100;      // px; smaller blobs are noise, not parts
constexpr double kSymmetryTolerance = 0.03;  // coverage mismatch allowed for a symmetric part
constexpr int kMaxPointsPerLevel = 1200;

template <typename T>
std::vector<T> thin(const std::vector<T>& v, size_t max_n)
{
    if (v.size() <= max_n)
        return v;
    std::vector<T> out;
    const double step = static_cast<double>(v.size()) / static_cast<double>(max_n);
    for (double i = 0; i < static_cast<double>(v.size()) && out.size() < max_n; i += step)
        out.push_back(v[static_cast<size_t>(i)]);
    return out;
}

double mismatchAfterRotation(const cv::Mat& coverage, cv::Point2f c, double deg, double total)
{
    cv::Mat rot;
    cv::warpAffine(coverage, rot, cv::getRotationMatrix2D(c, deg, 1.0), coverage.size(),
                   cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    return cv::norm(coverage, rot, cv::NORM_L1) / std::max(1e-9, total);
}

std::vector<cv::Point2f> samplePoints(const cv::Mat& region, size_t max_n)
{
    std::vector<cv::Point> nz;
    cv::findNonZero(region, nz);
    std::vector<cv::Point2f> pts;
    pts.reserve(nz.size());
    for (const auto& p : nz)
        pts.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    return thin(pts, max_n);
}

}  // namespace

double ShapeModel::angleModulusDeg() const
{
    return symmetry_order_ <= 1 ? 360.0 : 360.0 / symmetry_order_;
}

double ShapeModel::brightOverDark() const
{
    if (!(part_contrast_ > 0))
        return 0;
    // Dark parts: I_part = I_belt (1 - c); bright parts: I_part = I_belt (1 + c).
    if (polarity_ < 0)
        return part_contrast_ < 1 ? 1 / (1 - part_contrast_) : 0;
    return 1 + part_contrast_;
}

ShapeModel ShapeModel::train(const std::string& name, const cv::Mat& image,
                             const Segmenter& segmenter)
{
    if (name.empty())
        throw std::invalid_argument("ShapeModel::train: the part class needs a name");
    const cv::Mat grey = toGrey8(image, "ShapeModel::train");
    const Segmentation seg = segmenter.segment(grey);
    BlobAnalyzer analyzer(kMinPartArea);
    const std::vector<Blob> blobs = analyzer.analyze(seg);
    if (blobs.empty())
        throw std::runtime_error("ShapeModel::train(\"" + name +
                                 "\"): the training image holds no part (no foreground region "
                                 "of at least " + std::to_string(static_cast<int>(kMinPartArea)) +
                                 " px)");
    if (blobs.size() > 1) {
        std::ostringstream os;
        os << "ShapeModel::train(\"" << name << "\"): the training image holds " << blobs.size()
           << " separate parts (areas";
        for (const auto& b : blobs)
            os << " " << static_cast<int>(b.area);
        os << " px); it must hold exactly one";
        throw std::runtime_error(os.str());
    }
    const Blob& blob = blobs.front();
    if (blob.touches_border)
        throw std::runtime_error("ShapeModel::train(\"" + name +
                                 "\"): the part touches the image border; it must be wholly in view");

    ShapeModel m;
    m.name_ = name;
    m.polarity_ = seg.polarity;
    m.area_ = blob.area;
    m.edge_contrast_ = seg.part_contrast * seg.background_level;
    m.part_contrast_ = seg.part_contrast;
    m.trained_uv_C_ = blob.uv_C;
    const cv::Point2f C(static_cast<float>(blob.uv_C.x), static_cast<float>(blob.uv_C.y));

    cv::Mat own = analyzer.labels == blob.label;
    cv::Mat coverage(grey.size(), CV_32F, cv::Scalar(0));
    {
        cv::Mat grown;
        cv::dilate(own, grown, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
        cv::Mat cov = cv::min(cv::max(seg.normalized, 0.0), 1.0);
        cov.copyTo(coverage, grown);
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
            if (skew < 0)
                angle += 180;
        } else if (skewPerp < 0) {
            angle += 180;
        }
    }
    if (angle > 180)
        angle -= 360;
    m.trained_angle_deg_ = angle;
    const double ca = std::cos(angle * CV_PI / 180), sa = std::sin(angle * CV_PI / 180);
    auto toModel = [&](cv::Point2f p) {
        const double dx = p.x - C.x, dy = p.y - C.y;
        return cv::Point2f(static_cast<float>(ca * dx + sa * dy), static_cast<float>(-sa * dx + ca * dy));
    };
    auto dirToModel = [&](cv::Point2f n) {
        return cv::Point2f(static_cast<float>(ca * n.x + sa * n.y), static_cast<float>(-sa * n.x + ca * n.y));
    };

    // Edge points at each pyramid level, enough levels to bring the part down to ~12 px radius.
    double radius = 0;
    {
        std::vector<cv::Point> nz;
        cv::findNonZero(own, nz);
        for (const auto& p : nz)
            radius = std::max(radius, std::hypot(p.x - C.x, p.y - C.y) + 1.0);
    }
    m.radius_ = radius;
    int nLevels = 1;
    while (nLevels < 6 && radius / (1 << nLevels) >= 10.0)
        ++nLevels;
    cv::Mat roi;
    cv::dilate(own, roi, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}));
    cv::Mat img = grey;
    const float minMag = static_cast<float>(std::max(4.0, 0.2 * m.edge_contrast_));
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
                // Re-locate with the run-time edge search so both carry the same bias.
                float t = 0, slope = 0;
                if (!EdgeExtractor::searchAlong(grey, p, e.n, 1.0f, 1.0f, minMag, t, slope))
                    continue;
                p += t * e.n;
            }
            const cv::Point2f p0(p.x * scale + off, p.y * scale + off);
            const cv::Point2f q = toModel(p0), n = dirToModel(e.n);
            level.points.push_back({q.x, q.y, n.x, n.y});
        }
        level.points = thin(level.points, kMaxPointsPerLevel);
        if (level.points.size() < 8)
            break;
        m.levels_.push_back(std::move(level));
    }
    if (m.levels_.empty())
        throw std::runtime_error("ShapeModel::train(\"" + name + "\"): the part shows no edges");

    // Verification samples: part material well inside, holes well inside.
    const cv::Mat k5 = cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5});
    cv::Mat inner;
    cv::erode(own, inner, k5);
    for (const auto& p : samplePoints(inner, 400))
        m.interior_.push_back(toModel(p));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(own.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::Mat filled = cv::Mat::zeros(own.size(), CV_8U);
    cv::drawContours(filled, contours, -1, cv::Scalar(255), cv::FILLED);
    cv::Mat holeRegion = filled & ~own;
    cv::erode(holeRegion, holeRegion, k5);
    for (const auto& p : samplePoints(holeRegion, 200))
        m.holes_.push_back(toModel(p));
    return m;
}

std::string ShapeModel::toJson() const
{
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
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& l : levels_) {
        std::vector<float> flat;
        flat.reserve(l.points.size() * 4);
        for (const auto& p : l.points)
            flat.insert(flat.end(), {p.x, p.y, p.nx, p.ny});
        levels.push_back(flat);
    }
    j["levels"] = levels;
    auto pts = [](const std::vector<cv::Point2f>& v) {
        std::vector<float> flat;
        for (const auto& p : v)
            flat.insert(flat.end(), {p.x, p.y});
        return flat;
    };
    j["interior"] = pts(interior_);
    j["holes"] = pts(holes_);
    return j.dump();
}

ShapeModel ShapeModel::fromJson(const std::string& text)
{
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw std::runtime_error(std::string("ShapeModel::fromJson: not valid JSON (") + e.what() +
                                 ")");
    }
    auto need = [&](const char* key) -> const nlohmann::json& {
        if (!j.is_object() || !j.contains(key))
            throw std::runtime_error(std::string("ShapeModel::fromJson: missing field \"") + key +
                                     "\"");
        return j.at(key);
    };
    ShapeModel m;
    try {
        if (need("format").get<std::string>() != "visguide.shape_model")
            throw std::runtime_error("ShapeModel::fromJson: \"format\" is \"" +
                                     j.at("format").get<std::string>() +
                                     "\", expected \"visguide.shape_model\"");
        m.name_ = need("name").get<std::string>();
        m.symmetry_order_ = need("symmetry_order").get<int>();
        m.radius_ = need("radius_px").get<double>();
        m.area_ = need("area_px").get<double>();
        m.polarity_ = need("polarity").get<int>();
        m.edge_contrast_ = need("edge_contrast").get<double>();
        // Optional: models written before it was stored refine as they did then.
        m.part_contrast_ = j.value("part_contrast", 0.0);
        const auto o = need("trained_origin").get<std::vector<double>>();
        if (o.size() != 2)
            throw std::runtime_error("ShapeModel::fromJson: \"trained_origin\" has " +
                                     std::to_string(o.size()) + " numbers, expected 2");
        m.trained_uv_C_ = {o[0], o[1]};
        m.trained_angle_deg_ = need("trained_angle_deg").get<double>();
        for (const auto& l : need("levels")) {
            const auto flat = l.get<std::vector<float>>();
            if (flat.size() % 4 != 0 || flat.size() < 32)
                throw std::runtime_error("ShapeModel::fromJson: a level has " +
                                         std::to_string(flat.size()) +
                                         " numbers, expected a multiple of 4 and at least 32");
            ShapeModelLevel level;
            for (size_t i = 0; i < flat.size(); i += 4)
                level.points.push_back({flat[i], flat[i + 1], flat[i + 2], flat[i + 3]});
            m.levels_.push_back(std::move(level));
        }
        for (const char* key : {"interior", "holes"}) {
            const auto flat = need(key).get<std::vector<float>>();
            if (flat.size() % 2 != 0)
                throw std::runtime_error(std::string("ShapeModel::fromJson: \"") + key +
                                         "\" has an odd count of numbers");
            auto& dst = std::string(key) == "interior" ? m.interior_ : m.holes_;
            for (size_t i = 0; i < flat.size(); i += 2)
                dst.emplace_back(flat[i], flat[i + 1]);
        }
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(std::string("ShapeModel::fromJson: a field has the wrong type (") +
                                 e.what() + ")");
    }
    if (m.name_.empty())
        throw std::runtime_error("ShapeModel::fromJson: empty \"name\"");
    if (m.levels_.empty())
        throw std::runtime_error("ShapeModel::fromJson: no pyramid levels");
    if (m.symmetry_order_ < 0 || m.symmetry_order_ > 64)
        throw std::runtime_error("ShapeModel::fromJson: symmetry_order " +
                                 std::to_string(m.symmetry_order_) + " out of range 0..64");
    if (!(m.radius_ > 0))
        throw std::runtime_error("ShapeModel::fromJson: radius_px must be positive");
    return m;
}

}  // namespace visguide
