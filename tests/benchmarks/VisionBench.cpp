// VisionBench: VisGuide's locator against OpenCV's GeneralizedHoughGuil on the same rendered
// scenes (fixed seeds), with the position error broken down by condition.
// Usage: VisionBench [--scenes N] [--baseline-scenes M] [--seed-offset K] [--ablate] [--worst W]
//   --seed-offset K  scenes drawn from other seeds (K added to every scene and noise seed), to
//                    check that a figure is not a property of the default scenes
//   --ablate         also runs the harder set's scenes without motion blur, and without
//                    highlights, to tell which condition costs accuracy
//   --worst W        lists the W worst position errors of each set with their conditions
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "../core/vision/VisionScenes.h"
#include "vision/ObjectFinder.h"
#include "vision/ShapeModel.h"

using namespace visguide;
using namespace visguide::vistest;

namespace {

double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// One found part whose pose is scored (not covered, wholly in view), with its conditions.
struct ErrorRecord {
    int scene = 0;
    std::string name;
    double du = 0, dv = 0, dist = 0, dang = 0;  // detected minus truth (px, deg)
    double along_blur = 0;                      // (du, dv) along the motion-blur direction, px
    double size = 1, scale = 1;                 // shape scale applied; fitted scale
    bool touching = false;                      // within 2 px of another part
    bool on_top = false;                        // lies on another part
    bool near_distractor = false;
    double highlight = 0;  // strongest added highlight light over the part, grey levels
    int clipped = 0;       // pixels at 0 or 255 within 2 px of the part
    double gain = 1;       // the image's exposure
};

struct Stats {
    int truths = 0, hits = 0, detections = 0, false_pos = 0, distractor_reports = 0;
    int covered = 0, covered_hits = 0, partly_out = 0, partly_out_hits = 0;
    // Scenes whose exposure clipped the belt (over 1% of its pixels at 250 or more): there a
    // highlight open to the belt cannot be told from missing material by its saturation, only
    // by how its light fades into the part (README, glare).
    int scenes = 0, belt_clipped_scenes = 0, unclipped_truths = 0, unclipped_hits = 0;
    double se_pos = 0, se_ang = 0;
    int n_err = 0, n_ang = 0;
    std::vector<double> times, cpu;          // wall and thread CPU time per image, ms
    std::map<std::string, double> class_ms;  // summed over images
    std::vector<double> level_ms;            // summed over images (VisGuide only)
    std::vector<ErrorRecord> records;

    double posRms() const { return std::sqrt(se_pos / std::max(1, n_err)); }
    static double median(std::vector<double> v) {
        if (v.empty()) return 0;
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    }
    static double p95(std::vector<double> v) {
        if (v.empty()) return 0;
        std::sort(v.begin(), v.end());
        return v[std::min(v.size() - 1, static_cast<size_t>(0.95 * v.size()))];
    }
    void print(const char* title) const {
        std::printf(
            "%-28s recall %6.2f%%  precision %6.2f%%  pos RMS %.4f px  angle RMS %.4f deg  "
            "median %.1f ms  p95 %.1f ms  (truths %d, detections %d, FP %d, distractors reported "
            "%d",
            title, 100.0 * hits / std::max(1, truths),
            100.0 * (detections - false_pos) / std::max(1, detections), posRms(),
            std::sqrt(se_ang / std::max(1, n_ang)), median(times), p95(times), truths, detections,
            false_pos, distractor_reports);
        if (covered) std::printf(", covered found %d/%d", covered_hits, covered);
        if (partly_out) std::printf(", partly out found %d/%d", partly_out_hits, partly_out);
        std::printf(")\n");
        if (belt_clipped_scenes > 0)
            std::printf("%-28s recall %6.2f%% in the %d of %d scenes whose belt is not clipped\n",
                        "", 100.0 * unclipped_hits / std::max(1, unclipped_truths),
                        scenes - belt_clipped_scenes, scenes);
        if (!cpu.empty())
            std::printf("%-28s CPU time per image (one thread): median %.1f ms  p95 %.1f ms\n", "",
                        median(cpu), p95(cpu));
        const double n = std::max<size_t>(1, times.size());
        std::printf("%-28s time per class:", "");
        for (const auto& [c, ms] : class_ms) std::printf(" %s %.2f ms", c.c_str(), ms / n);
        std::printf("\n%-28s time per pyramid level:", "");
        if (level_ms.empty()) std::printf(" n/a (one resolution, no pyramid)");
        for (size_t l = 0; l < level_ms.size(); ++l)
            std::printf(" L%zu %.2f ms", l, level_ms[l] / n);
        std::printf("\n");
    }
};

// RMS and mean of the position error over the records a predicate keeps.
void printGroup(const std::vector<ErrorRecord>& recs, const char* label,
                const std::function<bool(const ErrorRecord&)>& keep) {
    int n = 0;
    double se = 0, su = 0, sv = 0, sa = 0, saa = 0, sb = 0;
    for (const auto& r : recs)
        if (keep(r)) {
            ++n;
            se += r.dist * r.dist;
            su += r.du;
            sv += r.dv;
            sa += r.dang * r.dang;
            sb += r.along_blur;
            saa += std::abs(r.scale - r.size);
        }
    if (!n) return;
    std::printf(
        "    %-26s n %4d  pos RMS %.4f px  mean (%+.4f, %+.4f) px  along blur %+.4f px  "
        "angle RMS %.4f deg  |scale err| %.4f\n",
        label, n, std::sqrt(se / n), su / n, sv / n, sb / n, std::sqrt(sa / n), saa / n);
}

void printBreakdown(const std::vector<ErrorRecord>& recs, int worst) {
    std::printf("  position error by condition (found parts, not covered, wholly in view):\n");
    printGroup(recs, "all", [](const ErrorRecord&) { return true; });
    for (const auto& c : samplePartNames())
        printGroup(recs, ("class " + c).c_str(), [&](const ErrorRecord& r) { return r.name == c; });
    printGroup(recs, "size 1", [](const ErrorRecord& r) { return std::abs(r.size - 1) < 1e-9; });
    printGroup(recs, "size != 1",
               [](const ErrorRecord& r) { return std::abs(r.size - 1) >= 1e-9; });
    printGroup(recs, "touching a part", [](const ErrorRecord& r) { return r.touching; });
    printGroup(recs, "free", [](const ErrorRecord& r) { return !r.touching && !r.on_top; });
    printGroup(recs, "lying on another", [](const ErrorRecord& r) { return r.on_top; });
    printGroup(recs, "near a distractor", [](const ErrorRecord& r) { return r.near_distractor; });
    printGroup(recs, "highlight > 10 grey", [](const ErrorRecord& r) { return r.highlight > 10; });
    printGroup(recs, "highlight <= 10 grey",
               [](const ErrorRecord& r) { return r.highlight <= 10; });
    printGroup(recs, "clipped grey near it", [](const ErrorRecord& r) { return r.clipped > 0; });
    printGroup(recs, "no clipped grey", [](const ErrorRecord& r) { return r.clipped == 0; });
    if (worst <= 0) return;
    std::vector<ErrorRecord> w = recs;
    std::sort(w.begin(), w.end(),
              [](const ErrorRecord& a, const ErrorRecord& b) { return a.dist > b.dist; });
    std::printf("  worst %d:\n", worst);
    for (int i = 0; i < worst && i < static_cast<int>(w.size()); ++i) {
        const ErrorRecord& r = w[static_cast<size_t>(i)];
        std::printf(
            "    scene %2d %-4s err %.3f px (%+.3f, %+.3f) angle %+.4f deg  size %.4f fitted "
            "%.4f%s%s%s"
            " highlight %.0f clipped %d gain %.2f\n",
            r.scene, r.name.c_str(), r.dist, r.du, r.dv, r.dang, r.size, r.scale,
            r.touching ? " touching" : "", r.on_top ? " on-top" : "",
            r.near_distractor ? " near-distractor" : "", r.highlight, r.clipped, r.gain);
    }
}

struct Detection {
    std::string model;
    double u, v, deg, scale;
};

double angleDiff(double a, double b, double modulus) {
    double d = std::fmod(a - b, modulus);
    if (d > modulus / 2) d -= modulus;
    if (d < -modulus / 2) d += modulus;
    return d;
}

struct BenchSet {
    std::string title;
    int seed_base = 0;    // scene geometry seeds: seed_base + scene
    bool harder = false;  // distractors, covered parts, size changes
    bool motion_blur = false;
    bool highlights = false;
    // Specular glare: saturated spots on metal parts (on the part only), on up to a quarter of
    // a part's area, on about half the parts (issue 10).
    bool glare = false;
    double max_size_change = -1;  // overrides the set's size change when >= 0
};

// Glare spots for the class parts of `scene`: centred on a random point of the part, their
// saturated core (grey >= 255 at unit gain) covering up to a quarter of the part's area.
std::vector<RenderSettings::Highlight> glareSpots(const SceneMaker& maker, const Scene& scene,
                                                  const std::vector<PlacedTruth>& placed,
                                                  std::mt19937& rng) {
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<RenderSettings::Highlight> spots;
    for (const PlacedTruth& p : placed) {
        if (!p.is_class || U(rng) < 0.5) continue;
        const cv::Mat fp = maker.footprint(scene, *scene.find(p.id));
        std::vector<cv::Point> pts;
        cv::findNonZero(fp, pts);
        if (pts.empty()) continue;
        const cv::Point c = pts[static_cast<size_t>(U(rng) * pts.size()) % pts.size()];
        // 60 + A exp(-r^2 / 2 sigma^2) >= 255 inside r^2 <= 2 sigma^2 ln(A / 195): with A = 400
        // the saturated disc is 4.5 sigma^2.
        RenderSettings::Highlight h;
        h.u = c.x;
        h.v = c.y;
        h.amplitude_grey = 400;
        h.sigma_px = std::sqrt(0.25 * static_cast<double>(pts.size()) / 4.5) * (0.4 + 0.6 * U(rng));
        h.on_parts_only = true;
        spots.push_back(h);
    }
    return spots;
}

}  // namespace

int main(int argc, char** argv) {
    int nScenes = 50, nBaseline = 5, seedOffset = 0, worst = 0, onlySet = -1;
    double tiltDeg = 0;  // the camera turned about its x axis: perspective across the view
    bool ablate = false;
    for (int i = 1; i < argc; ++i) {
        const bool hasValue = i + 1 < argc;
        if (!std::strcmp(argv[i], "--scenes") && hasValue)
            nScenes = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--baseline-scenes") && hasValue)
            nBaseline = std::max(0, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--seed-offset") && hasValue)
            seedOffset = std::max(0, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--worst") && hasValue)
            worst = std::max(0, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--ablate"))
            ablate = true;
        else if (!std::strcmp(argv[i], "--set") && hasValue)
            onlySet = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--tilt") && hasValue)
            tiltDeg = std::clamp(std::atof(argv[++i]), -45.0, 45.0);
        else {
            std::fprintf(stderr,
                         "usage: VisionBench [--scenes N] [--baseline-scenes M] [--seed-offset K] "
                         "[--ablate] [--worst W] [--set K] [--tilt DEG]\n");
            return 2;
        }
    }
    cv::setNumThreads(1);
    // --tilt: the camera turned about its own x axis (parts train and lie under its perspective:
    // at 600 mm a 10-degree tilt scales the view's far edge about 3% against its near edge).
    CameraModel cam = sceneCamera();
    {
        Eigen::Isometry3d X = cam.X_base_cam.isometry();
        X.linear() = Eigen::AngleAxisd(tiltDeg * M_PI / 180, Eigen::Vector3d::UnitX()) * X.linear();
        cam.X_base_cam = Location(X);
    }
    SceneMaker maker(cam);
    RenderSettings base;
    base.noise_sigma = 2.0;
    base.gradient = 0.3;
    base.blur_sigma_px = 0.6;

    // Train each class from its own image and keep where its model frame lies on the part
    // (mm, part frame) from that image's truth.
    ObjectFinder finder;
    std::map<std::string, ModelInPart> modelOnPart;
    std::map<std::string, double> modulus, radius, trainedAngle;
    std::map<std::string, cv::Mat> templ;
    std::map<std::string, cv::Point2d> templOffset;
    for (const auto& name : samplePartNames()) {
        SceneRenderer r(cam, base);
        const Scene training = maker.single(name, 23.0);
        const RenderResult rr = r.renderWithTruth(training);
        const ShapeModel m = ShapeModel::train(name, rr.image);
        finder.addModel(m);
        modelOnPart[name] = modelInPart(cam, training, training.parts[0], m.trainedOrigin().x,
                                        m.trainedOrigin().y, m.trainedAngleDeg());
        modulus[name] = m.angleModulusDeg();
        radius[name] = m.radius();
        trainedAngle[name] = m.trainedAngleDeg();
        const int R = static_cast<int>(m.radius()) + 6;
        const cv::Point c(static_cast<int>(std::lround(m.trainedOrigin().x)),
                          static_cast<int>(std::lround(m.trainedOrigin().y)));
        templ[name] = rr.image(cv::Rect(c.x - R, c.y - R, 2 * R + 1, 2 * R + 1)).clone();
        templOffset[name] = {m.trainedOrigin().x - c.x, m.trainedOrigin().y - c.y};
        std::printf("model %-5s radius %.0f px, symmetry order %d, levels %d\n", name.c_str(),
                    m.radius(), m.symmetryOrder(), m.levels());
    }
    const bool verbose = std::getenv("VISGUIDE_BENCH_VERBOSE") != nullptr;

    // Per scene: each part's conditions, then matching of detections to truth.
    struct PartContext {
        bool touching = false, on_top = false, near_distractor = false;
        double highlight = 0;
        int clipped = 0;
    };
    auto contexts = [&](const Scene& scene, const std::vector<PlacedTruth>& placed,
                        const cv::Mat& highlightLight, const cv::Mat& image) {
        const cv::Mat saturated = (image == 255) | (image == 0);
        std::vector<cv::Mat> fps;
        for (const auto& p : scene.parts) fps.push_back(maker.footprint(scene, p));
        const cv::Mat k5 = cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5});
        std::map<int, PartContext> out;
        for (size_t i = 0; i < scene.parts.size(); ++i) {
            PartContext c;
            c.on_top = scene.parts[i].base_height_mm > 0;
            cv::Mat grown;
            cv::dilate(fps[i], grown, k5);
            for (size_t j = 0; j < scene.parts.size(); ++j) {
                if (i == j || cv::countNonZero(grown & fps[j]) == 0) continue;
                const bool otherIsClass = j < placed.size() && placed[j].is_class;
                if (otherIsClass)
                    c.touching = true;
                else
                    c.near_distractor = true;
            }
            c.clipped = cv::countNonZero(saturated & grown);
            if (!highlightLight.empty()) {
                double mx = 0;
                cv::minMaxLoc(highlightLight, nullptr, &mx, nullptr, nullptr, grown);
                c.highlight = mx;
            }
            out[scene.parts[i].id] = c;
        }
        return out;
    };

    // Of the belt's pixels (more than 3 px from every part), the share at 250 or more.
    auto beltClippedShare = [&](const Scene& scene, const cv::Mat& image) {
        cv::Mat parts = cv::Mat::zeros(image.size(), CV_8U);
        for (const auto& p : scene.parts) parts |= maker.footprint(scene, p);
        cv::dilate(parts, parts, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
        const cv::Mat belt = parts == 0;
        return cv::countNonZero(belt & (image >= 250)) /
               std::max(1.0, double(cv::countNonZero(belt)));
    };

    auto evaluate = [&](int sceneIndex, const Scene& scene, const std::vector<PartTruth>& truth,
                        const std::vector<PlacedTruth>& placed,
                        const std::map<int, PartContext>& ctx, const std::vector<Detection>& dets,
                        double blurDeg, double gain, Stats& st) {
        std::vector<bool> used(dets.size(), false);
        for (size_t i = 0; i < placed.size(); ++i) {
            const PartTruth* t = nullptr;
            for (const auto& pt : truth)
                if (pt.id == placed[i].id) t = &pt;
            if (!t || !t->in_view) continue;
            if (!placed[i].is_class) continue;
            const Frame2 E = modelFrameInImage(cam, scene, *scene.find(placed[i].id),
                                               modelOnPart[placed[i].name], placed[i].size);
            ++st.truths;
            if (placed[i].covered) ++st.covered;
            if (placed[i].partly_out) ++st.partly_out;
            int best = -1;
            double bestD = 1e9;
            for (size_t d = 0; d < dets.size(); ++d) {
                if (used[d] || dets[d].model != placed[i].name) continue;
                const double dist = std::hypot(dets[d].u - E.u, dets[d].v - E.v);
                if (dist < bestD) {
                    bestD = dist;
                    best = static_cast<int>(d);
                }
            }
            if (best < 0 || bestD > 0.2 * radius[placed[i].name]) {
                if (verbose) {
                    const auto c = ctx.find(placed[i].id);
                    const bool touching = c != ctx.end() && c->second.touching,
                               onTop = c != ctx.end() && c->second.on_top;
                    std::printf(
                        "  miss scene %d %s at (%.1f, %.1f) %.1f deg, C (%.1f, %.1f) origin (%.1f, "
                        "%.1f)%s%s%s%s\n",
                        sceneIndex, placed[i].name.c_str(), E.u, E.v, E.deg, t->uv_C.x(),
                        t->uv_C.y(), t->uv_origin.x(), t->uv_origin.y(),
                        placed[i].covered ? " covered" : "",
                        placed[i].partly_out ? " partly out" : "", touching ? " touching" : "",
                        onTop ? " lying on another" : "");
                }
                continue;
            }
            used[static_cast<size_t>(best)] = true;
            ++st.hits;
            if (placed[i].covered) ++st.covered_hits;
            if (placed[i].partly_out) ++st.partly_out_hits;
            if (!placed[i].covered && !placed[i].partly_out) {
                const Detection& d = dets[static_cast<size_t>(best)];
                st.se_pos += bestD * bestD;
                ++st.n_err;
                const double da = angleDiff(d.deg, E.deg, modulus[placed[i].name]);
                st.se_ang += da * da;
                ++st.n_ang;
                ErrorRecord r;
                r.scene = sceneIndex;
                r.gain = gain;
                r.name = placed[i].name;
                r.du = d.u - E.u;
                r.dv = d.v - E.v;
                r.dist = bestD;
                r.dang = da;
                r.along_blur =
                    r.du * std::cos(blurDeg * M_PI / 180) + r.dv * std::sin(blurDeg * M_PI / 180);
                r.size = placed[i].size;
                r.scale = d.scale;
                const auto c = ctx.find(placed[i].id);
                if (c != ctx.end()) {
                    r.touching = c->second.touching;
                    r.on_top = c->second.on_top;
                    r.near_distractor = c->second.near_distractor;
                    r.highlight = c->second.highlight;
                    r.clipped = c->second.clipped;
                }
                st.records.push_back(r);
            }
        }
        st.detections += static_cast<int>(dets.size());
        for (size_t d = 0; d < dets.size(); ++d)
            if (!used[d]) {
                ++st.false_pos;
                if (verbose)
                    std::printf("  false %s at (%.1f, %.1f) %.1f deg\n", dets[d].model.c_str(),
                                dets[d].u, dets[d].v, dets[d].deg);
                for (const auto& p : placed)
                    for (const auto& pt : truth)
                        if (pt.id == p.id && !p.is_class &&
                            std::hypot(pt.uv_C.x() - dets[d].u, pt.uv_C.y() - dets[d].v) < 60)
                            ++st.distractor_reports;
            }
    };

    std::vector<BenchSet> sets = {
        {"touching parts, gradient +/-30%, gain 0.5-1.5, noise", 0, false, false, false},
        {"plus distractors, motion blur 3 px, highlights, size +/-5%, covered", 1000, true, true,
         true}};
    sets.push_back({"saturated glare spots on half the parts (up to 1/4 of a part)", 2000, false,
                    false, false, true});
    sets.push_back({"size changes +/-10%", 3000, false, false, false, false, 0.10});
    if (ablate) {
        sets.push_back({"harder set's scenes without motion blur", 1000, true, false, true});
        sets.push_back({"harder set's scenes without highlights", 1000, true, true, false});
    }
    constexpr double kBlurDeg = 30;
    for (size_t setIndex = 0; setIndex < sets.size(); ++setIndex) {
        const BenchSet& set = sets[setIndex];
        if (onlySet >= 0 && static_cast<int>(setIndex) != onlySet) continue;
        SceneSpec spec;
        RenderSettings rs = base;
        if (set.harder) {
            spec.distractors = 3;
            spec.covered = 1;
            spec.max_size_change = 0.05;
        }
        if (set.max_size_change >= 0) spec.max_size_change = set.max_size_change;
        Stats vis, guil;
        for (int s = 0; s < nScenes; ++s) {
            std::mt19937 rng(set.seed_base + s + seedOffset);
            std::vector<PlacedTruth> placed;
            const Scene scene = maker.make(rng, spec, placed);
            rs.seed = 77 + s + seedOffset;
            rs.gain = 0.5 + std::uniform_real_distribution<double>(0, 1)(rng);
            rs.gradient_deg = 360.0 * std::uniform_real_distribution<double>(0, 1)(rng);
            rs.motion_blur_px = set.motion_blur ? 3 : 0;
            rs.motion_blur_deg = kBlurDeg;
            rs.random_highlights = set.highlights ? 3 : 0;
            rs.highlights = set.glare ? glareSpots(maker, scene, placed, rng)
                                      : std::vector<RenderSettings::Highlight>{};
            SceneRenderer renderer(cam, rs);
            const RenderResult rr = renderer.renderWithTruth(scene);
            // The highlights' own light (the same scene rendered without them, subtracted: the
            // rest of the image formation is linear and the noise has the same seed).
            cv::Mat highlightLight;
            if (set.highlights || set.glare) {
                RenderSettings dark = rs;
                dark.random_highlights = 0;
                dark.highlights.clear();
                highlightLight =
                    renderer.renderFloat(scene) - SceneRenderer(cam, dark).renderFloat(scene);
            }
            const auto ctx = contexts(scene, placed, highlightLight, rr.image);
            if (std::getenv("VISGUIDE_BENCH_DUMP"))
                cv::imwrite(
                    "/tmp/vb_" + std::to_string(set.seed_base) + "_" + std::to_string(s) + ".png",
                    rr.image);
            const double c0 = threadCpuMs();
            const FindResult fr = finder.find(rr.image);
            const double c1 = threadCpuMs();
            vis.cpu.push_back(c1 - c0);
            if (verbose) {
                std::printf(" scene %d gain %.2f:", s, rs.gain);
                for (const auto& c : fr.per_class)
                    std::printf(" %s cand %d inst %d;", c.model.c_str(), c.candidates, c.instances);
                std::printf("\n");
            }
            std::vector<Detection> dets;
            for (const auto& in : fr.instances)
                dets.push_back({in.model, in.u, in.v, in.angle_deg, in.scale});
            const int truths_before = vis.truths, hits_before = vis.hits;
            evaluate(s, scene, rr.parts, placed, ctx, dets, rs.motion_blur_px > 0 ? kBlurDeg : 0,
                     rs.gain, vis);
            ++vis.scenes;
            if (beltClippedShare(scene, rr.image) > 0.01) {
                ++vis.belt_clipped_scenes;
            } else {
                vis.unclipped_truths += vis.truths - truths_before;
                vis.unclipped_hits += vis.hits - hits_before;
            }
            vis.times.push_back(fr.total_ms);
            for (const auto& c : fr.per_class) vis.class_ms[c.model] += c.coarse_ms + c.track_ms;
            vis.level_ms.resize(std::max(vis.level_ms.size(), fr.per_level_ms.size()), 0.0);
            for (size_t l = 0; l < fr.per_level_ms.size(); ++l)
                vis.level_ms[l] += fr.per_level_ms[l];

            if (s < nBaseline) {
                const auto t0 = std::chrono::steady_clock::now();
                const double g0 = threadCpuMs();
                std::vector<Detection> gd;
                for (const auto& [name, tpl] : templ) {
                    const auto tc = std::chrono::steady_clock::now();
                    auto g = cv::createGeneralizedHoughGuil();
                    g->setMinAngle(0);
                    g->setMaxAngle(360);
                    g->setAngleStep(1);
                    g->setMinScale(0.92);
                    g->setMaxScale(1.08);
                    g->setScaleStep(0.04);
                    g->setLevels(360);
                    g->setCannyLowThresh(30);
                    g->setCannyHighThresh(90);
                    g->setMinDist(40);
                    g->setPosThresh(60);
                    g->setAngleThresh(3000);
                    g->setScaleThresh(500);
                    g->setTemplate(tpl);
                    std::vector<cv::Vec4f> pos;
                    g->detect(rr.image, pos);
                    for (const auto& p : pos) {
                        const double a = p[3];
                        const double ca = std::cos(a * M_PI / 180), sa = std::sin(a * M_PI / 180);
                        const cv::Point2d o = templOffset[name] * p[2];
                        gd.push_back({name, p[0] + ca * o.x - sa * o.y, p[1] + sa * o.x + ca * o.y,
                                      a + trainedAngle[name], p[2]});
                    }
                    guil.class_ms[name] += std::chrono::duration<double, std::milli>(
                                               std::chrono::steady_clock::now() - tc)
                                               .count();
                }
                guil.cpu.push_back(threadCpuMs() - g0);
                guil.times.push_back(
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                        .count());
                evaluate(s, scene, rr.parts, placed, ctx, gd, rs.motion_blur_px > 0 ? kBlurDeg : 0,
                         rs.gain, guil);
            }
        }
        std::printf(
            "\n=== %s (%d scenes from seed %d, 1280x1024, 4 classes, 5-15 parts, 1/4 touching) "
            "===\n",
            set.title.c_str(), nScenes, set.seed_base + seedOffset);
        vis.print("VisGuide ObjectFinder");
        if (nBaseline > 0) guil.print("OpenCV GeneralizedHoughGuil");
        printBreakdown(vis.records, worst);
    }
    return 0;
}
