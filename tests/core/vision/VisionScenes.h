#pragma once
// VisionScenes: random rendered scenes with truth, for the vision tests and VisionBench.
// Parts are placed by rejection sampling on a pixel occupancy mask; "touching" parts are slid
// towards a neighbour by bisection until their outlines are within half a pixel.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "camera/CameraModel.h"
#include "camera/SceneRenderer.h"
#include "scene/PartLibrary.h"
#include "scene/Scene.h"

namespace visguide::vistest {

inline CameraModel sceneCamera(int width = 1280, int height = 1024, double mm_per_px = 0.2)
{
    return CameraModel::downLooking(0, 0, 0, 600, mm_per_px, 0, width, height);
}

// A 2-D rigid frame in the image: origin (u, v) and x-axis angle (deg, +u towards +v).
struct Frame2 {
    double u = 0, v = 0, deg = 0;
    Frame2 operator*(const Frame2& b) const
    {
        const double c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
        return {u + c * b.u - s * b.v, v + s * b.u + c * b.v, deg + b.deg};
    }
    Frame2 inverse() const
    {
        const double c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
        return {-(c * u + s * v), -(-s * u + c * v), -deg};
    }
};

// The part frame as the image shows it (mirroring included consistently for every part).
inline Frame2 imageFrame(const PartTruth& t) { return {t.uv_origin.x(), t.uv_origin.y(), t.x_axis_deg}; }

// The model frame (a ShapeModel's C and MIA) held in the part's own frame, in mm. The truth of
// where an instance's model frame lies is then exact at any height and apparent size: a part
// lying on another is nearer the camera and magnified (~0.6% for 3.5 mm at 600 mm), and so is
// the pixel offset from its part frame to its model frame (0.3 px for a COIN, whose C is 57 px
// from its corner hole). Scaling a pixel offset by the shape's size alone misses that.
struct ModelInPart {
    Eigen::Vector2d p_part_M{0, 0};  // mm, part frame
    double deg = 0;                  // model x axis, part frame
};

inline double imagedFaceZ(const Scene& scene, const ScenePart& p)
{
    return scene.table_z + p.base_height_mm + p.shape->thickness_mm;
}

inline Eigen::Vector2d partFromBase(const ScenePart& p, const Eigen::Vector2d& p_base)
{
    const double a = p.pose.theta_deg * M_PI / 180;
    const Eigen::Vector2d d = p_base - Eigen::Vector2d(p.pose.x, p.pose.y);
    const Eigen::Vector2d q(std::cos(a) * d.x() + std::sin(a) * d.y(), -std::sin(a) * d.x() + std::cos(a) * d.y());
    return p.upside_down ? Eigen::Vector2d(q.x(), -q.y()) : q;
}

// From a training image: the model frame found at uv_M, deg_M (pixels) on `part`.
inline ModelInPart modelInPart(const CameraModel& cam, const Scene& scene, const ScenePart& part,
                               double u_M, double v_M, double deg_M)
{
    const double z = imagedFaceZ(scene, part), a = deg_M * M_PI / 180;
    const Eigen::Vector3d b0 = cam.backProject({u_M, v_M}, z);
    const Eigen::Vector3d b1 = cam.backProject({u_M + 20 * std::cos(a), v_M + 20 * std::sin(a)}, z);
    ModelInPart m;
    m.p_part_M = partFromBase(part, b0.head<2>());
    const Eigen::Vector2d d = partFromBase(part, b1.head<2>()) - m.p_part_M;
    m.deg = std::atan2(d.y(), d.x()) * 180 / M_PI;
    return m;
}

// Where the model frame of `part` (its shape scaled by `size` about the part frame) lies in the
// image: both points projected from the part's imaged face.
inline Frame2 modelFrameInImage(const CameraModel& cam, const Scene& scene, const ScenePart& part,
                                const ModelInPart& M, double size)
{
    const double z = imagedFaceZ(scene, part), a = M.deg * M_PI / 180;
    const Eigen::Vector2d p0 = size * M.p_part_M;
    const Eigen::Vector2d p1 = p0 + 5.0 * Eigen::Vector2d(std::cos(a), std::sin(a));
    const Eigen::Vector2d b0 = part.pointInBase(p0), b1 = part.pointInBase(p1);
    const Eigen::Vector2d uv0 = cam.project({b0.x(), b0.y(), z}), uv1 = cam.project({b1.x(), b1.y(), z});
    return {uv0.x(), uv0.y(), std::atan2(uv1.y() - uv0.y(), uv1.x() - uv0.x()) * 180 / M_PI};
}

inline std::shared_ptr<const PartShape> scaledShape(const std::shared_ptr<const PartShape>& s, double k)
{
    if (std::abs(k - 1) < 1e-12)
        return s;
    auto out = std::make_shared<PartShape>(*s);
    for (auto& p : out->outline)
        p *= k;
    for (auto& h : out->holes)
        for (auto& p : h)
            p *= k;
    return out;
}

struct PlacedTruth {
    int id = 0;
    std::string name;      // class name, or a distractor's
    bool is_class = false;
    double size = 1;       // shape scale applied
    bool covered = false;  // partly under another part
    bool partly_out = false;
};

struct SceneSpec {
    int min_parts = 5, max_parts = 15;
    double touching_fraction = 0.25;
    int distractors = 0;
    int covered = 0;        // parts partly covered by a part lying on them
    int partly_out = 0;     // parts partly out of view
    double max_size_change = 0;
    std::vector<std::string> classes = samplePartNames();
};

class SceneMaker {
public:
    explicit SceneMaker(CameraModel cam) : cam_(cam) {}

    // Rasterises the part's outline (holes ignored) as a full-size mask.
    cv::Mat footprint(const Scene& scene, const ScenePart& p) const
    {
        const Eigen::Matrix3d H = cam_.planeToImage(scene.table_z + p.base_height_mm + p.shape->thickness_mm);
        const Polygon2d poly = projectPolygon(H, p.outlineInBase());
        std::vector<cv::Point> pts;
        for (const auto& q : poly)
            pts.emplace_back(static_cast<int>(std::lround(q.x() * 4)), static_cast<int>(std::lround(q.y() * 4)));
        cv::Mat m = cv::Mat::zeros(cam_.height, cam_.width, CV_8U);
        cv::fillPoly(m, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255), cv::LINE_8, 2);
        return m;
    }

    Eigen::Vector2d pixelToTable(double u, double v) const
    {
        const Eigen::Vector3d p = cam_.backProject({u, v}, 0);
        return {p.x(), p.y()};
    }

    Scene make(std::mt19937& rng, const SceneSpec& spec, std::vector<PlacedTruth>& placed) const
    {
        Scene scene;
        placed.clear();
        cv::Mat occupied = cv::Mat::zeros(cam_.height, cam_.width, CV_8U);
        std::uniform_real_distribution<double> U(0, 1);
        const int n = spec.min_parts + static_cast<int>(U(rng) * (spec.max_parts - spec.min_parts + 1));
        const int total = std::min(n, spec.max_parts) + spec.distractors;
        const auto distractors = distractorNames();
        const double mmpp = cam_.mmPerPixelAt(0);
        const cv::Mat k9 = cv::getStructuringElement(cv::MORPH_ELLIPSE, {9, 9});
        for (int i = 0; i < total; ++i) {
            const bool isClass = i < total - spec.distractors;
            const std::string name = isClass
                ? spec.classes[static_cast<size_t>(U(rng) * spec.classes.size()) % spec.classes.size()]
                : distractors[static_cast<size_t>(U(rng) * distractors.size()) % distractors.size()];
            const double k = isClass ? 1 + spec.max_size_change * (2 * U(rng) - 1) : 1.0;
            auto shape = scaledShape(samplePart(name), k);
            const bool touch = isClass && !scene.parts.empty() && U(rng) < spec.touching_fraction;
            const bool out = isClass && i < spec.partly_out;
            for (int attempt = 0; attempt < 200; ++attempt) {
                PlanarPose pose;
                pose.theta_deg = 360 * U(rng);
                double u = 0, v = 0;
                const double margin = out ? -20 : 170;
                if (out) {
                    // Centre near a border so that part of it leaves the view.
                    const int side = static_cast<int>(U(rng) * 4) % 4;
                    u = side == 0 ? 30 : side == 1 ? cam_.width - 30 : 200 + U(rng) * (cam_.width - 400);
                    v = side == 2 ? 30 : side == 3 ? cam_.height - 30 : 200 + U(rng) * (cam_.height - 400);
                } else {
                    u = margin + U(rng) * (cam_.width - 2 * margin);
                    v = margin + U(rng) * (cam_.height - 2 * margin);
                }
                Eigen::Vector2d xy = pixelToTable(u, v);
                pose.x = xy.x();
                pose.y = xy.y();
                ScenePart cand;
                cand.shape = shape;
                cand.pose = pose;
                if (touch) {
                    // Slide towards a random neighbour until just not overlapping.
                    const ScenePart& a = scene.parts[static_cast<size_t>(U(rng) * scene.parts.size()) % scene.parts.size()];
                    const double dir = 2 * M_PI * U(rng);
                    double lo = 0, hi = 80;  // mm
                    auto at = [&](double d) {
                        ScenePart c = cand;
                        c.pose.x = a.pose.x + d * std::cos(dir);
                        c.pose.y = a.pose.y + d * std::sin(dir);
                        return c;
                    };
                    cv::Mat fa = footprint(scene, a);
                    if (cv::countNonZero(footprint(scene, at(hi)) & fa) > 0)
                        continue;
                    while (hi - lo > 0.25 * mmpp) {
                        const double mid = 0.5 * (lo + hi);
                        (cv::countNonZero(footprint(scene, at(mid)) & fa) > 0 ? lo : hi) = mid;
                    }
                    cand = at(hi);
                }
                cv::Mat fp = footprint(scene, cand);
                const int area = cv::countNonZero(fp);
                if (!out) {
                    const cv::Rect inner(3, 3, cam_.width - 6, cam_.height - 6);
                    if (cv::countNonZero(fp(inner)) < area)
                        continue;  // must be wholly in view
                } else {
                    // About a quarter at most out of view (the centre 30 px from a border puts
                    // some of it out).
                    if (area < 0.85 * shape->area() / (mmpp * mmpp))
                        continue;
                }
                cv::Mat grown;
                cv::dilate(occupied, grown, touch ? cv::Mat() : k9);
                if (touch)
                    cv::erode(occupied, grown, cv::Mat());  // sub-pixel contact allowed
                if (cv::countNonZero(fp & (touch ? occupied : grown)) > (touch ? 40 : 0))
                    continue;
                const int id = scene.addPart(shape, cand.pose);
                occupied |= fp;
                placed.push_back({id, name, isClass, k, false, out});
                break;
            }
        }
        // Covering: a part laid over a quarter or less of another's outline.
        for (int c = 0; c < spec.covered && !placed.empty(); ++c) {
            for (int attempt = 0; attempt < 300; ++attempt) {
                const size_t li = static_cast<size_t>(U(rng) * placed.size()) % placed.size();
                if (!placed[li].is_class || placed[li].covered || placed[li].partly_out)
                    continue;
                const ScenePart& lower = *scene.find(placed[li].id);
                const std::string name = spec.classes[static_cast<size_t>(U(rng) * spec.classes.size()) % spec.classes.size()];
                ScenePart top;
                top.shape = samplePart(name);
                top.base_height_mm = lower.shape->thickness_mm;
                top.pose.theta_deg = 360 * U(rng);
                const double dir = 2 * M_PI * U(rng), d = 15 + 30 * U(rng);
                top.pose.x = lower.pose.x + d * std::cos(dir);
                top.pose.y = lower.pose.y + d * std::sin(dir);
                cv::Mat fl = footprint(scene, lower), ft = footprint(scene, top);
                cv::Mat edge;
                cv::morphologyEx(fl, edge, cv::MORPH_GRADIENT, cv::Mat());
                const double hidden = cv::countNonZero(edge & ft) / std::max(1.0, double(cv::countNonZero(edge)));
                if (hidden < 0.08 || hidden > 0.22)
                    continue;
                const cv::Rect inner(3, 3, cam_.width - 6, cam_.height - 6);
                if (cv::countNonZero(ft(inner)) < cv::countNonZero(ft))
                    continue;
                // The top part must not touch anything but the one it lies on.
                cv::Mat others = cv::Mat::zeros(fl.size(), CV_8U);
                for (const auto& sp : scene.parts)
                    if (sp.id != lower.id)
                        others |= footprint(scene, sp);
                cv::dilate(others, others, k9);
                if (cv::countNonZero(others & ft) > 0)
                    continue;
                const int id = scene.addPart(top.shape, top.pose, top.base_height_mm);
                placed[li].covered = true;
                placed.push_back({id, name, true, 1.0, false, false});
                break;
            }
        }
        return scene;
    }

    // A scene holding one part at the image centre, turned by `deg`.
    Scene single(const std::string& name, double deg, double du = 0, double dv = 0) const
    {
        Scene scene;
        const Eigen::Vector2d xy = pixelToTable(cam_.width / 2.0 + du, cam_.height / 2.0 + dv);
        scene.addPart(samplePart(name), {xy.x(), xy.y(), deg});
        return scene;
    }

private:
    CameraModel cam_;
};

}  // namespace visguide::vistest
