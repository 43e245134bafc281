// `visguide operator-here --scene SCENE.json --part I --calib CAL.yml --gs X_OFF,Y_OFF,RZ_OFF,Z_OFF
//      [--opening MM --finger-width MM --finger-height MM] [--tool ...] [--search theta|rz|grip]`
// The simulated operator of the paper's teaching (Fig. 4, steps 1-4): where a person with a
// teach pendant would have put the gripper on part I (0-based, in the scene's order) so that
// teaching gives back the grasping style --gs. It works from the scene's TRUE geometry, not from
// vision:
//   C           the part's projected centre of mass (SceneRenderer truth), mapped to vis by
//               the calibration, as VLOCATE would see it;
//   G           C + (x_off, y_off) in vis;
//   X_vis_obj   TRANS(G, 0, 0, 0, -rz_off), so that teaching returns rz_off (GraspFrames.h);
//   pt.rob      to.cam : X_vis_obj : TRANS(0, 0, z_off, 0, 180, 0).
// It then jogs a SimulatedController there with MOVE (righty, else lefty) and prints HERE,
// "pt.rob X,Y,Z,YAW,PITCH,ROLL", ready for `teach-grasp --here`. Exit 2 when the robot cannot
// reach it.
//
// With the finger options it also reports, from the scene's geometry, whether the fingers would
// come down on belt: each finger's clearance to every part (negative when it lands on one), the
// part's width along the closing direction through G, and how deep G lies in the material.
//
// --search theta (or rz) is the operator's trial and error made systematic: it turns part I
// (or the tool's rz_off) over a full turn and reports the angle where the grip holds best;
// --search grip scans G over the part (x_off, y_off within 40 mm of C, 1 mm steps, optionally
// --away-from X_OFF,Y_OFF,MM another grip) and rz_off over half a turn. Best means
// the largest margin m = min(G's depth in the material, each finger's clearance, half the spare
// opening) with m >= 0.75 mm (3 px: blur and segmentation never touch it). The sample cell's
// training scenes were posed with it (samples/cell/README.md).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "camera/SceneFile.h"
#include "camera/SceneRenderer.h"
#include "cli/CliSupport.h"
#include "cli/CommandLine.h"
#include "grasp/FingerPrint.h"
#include "grasp/GraspFrames.h"
#include "robot/ReachError.h"
#include "robot/ScaraModel.h"
#include "robot/SimulatedController.h"

namespace visguide::cli {
namespace {

using V = Eigen::Vector2d;

double cross(const V& a, const V& b) { return a.x() * b.y() - a.y() * b.x(); }

double pointSegmentDistance(const V& p, const V& a, const V& b) {
    const V ab = b - a;
    const double L2 = ab.squaredNorm();
    const double t = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

bool segmentsCross(const V& a, const V& b, const V& c, const V& d) {
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool inside(const Polygon2d& poly, const V& p) {
    bool in = false;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const V& a = poly[i];
        const V& b = poly[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            in = !in;
    }
    return in;
}

double distanceToBoundary(const Polygon2d& poly, const V& p) {
    double d = std::numeric_limits<double>::infinity();
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
        d = std::min(d, pointSegmentDistance(p, poly[j], poly[i]));
    return d;
}

// Signed distance (px) between two polygons' areas: > 0 apart, < 0 overlapping (then minus
// the deepest vertex of one inside the other, a lower bound of the penetration).
double signedGap(const Polygon2d& a, const Polygon2d& b) {
    double depth = 0;
    bool overlap = false;
    for (const V& p : a)
        if (inside(b, p)) overlap = true, depth = std::max(depth, distanceToBoundary(b, p));
    for (const V& p : b)
        if (inside(a, p)) overlap = true, depth = std::max(depth, distanceToBoundary(a, p));
    double gap = std::numeric_limits<double>::infinity();
    for (size_t i = 0, j = a.size() - 1; i < a.size(); j = i++)
        for (size_t k = 0, l = b.size() - 1; k < b.size(); l = k++) {
            if (segmentsCross(a[j], a[i], b[l], b[k])) overlap = true;
            gap = std::min({gap, pointSegmentDistance(a[j], b[l], b[k]),
                            pointSegmentDistance(b[l], a[j], a[i])});
        }
    return overlap ? -std::max(depth, 1e-9) : gap;
}

struct PartPx {
    Polygon2d outline;
    std::vector<Polygon2d> holes;
};

struct OperatorPose {
    V p_vis_C, p_vis_G;
    Location X_vis_obj, pt_rob;
};

struct FingerCheck {
    std::vector<double> clearance_mm;  // per finger, to the nearest part
    std::vector<bool> in_view;
    std::vector<V> centre_base;  // per finger, mm
    double width_mm = 0;         // the grasped part's extent along the closing line through G
    double g_depth_mm = 0;       // G's distance into the material (< 0 off it)
    bool on_belt = false;
    double margin_mm = 0;  // the search's score
};

struct Setup {
    SceneFile file;
    Calibration calib;
    int part = 0;
    GraspStyle gs;
    bool has_fingers = false;
    Grip grip;
};

OperatorPose poseFor(const Setup& s, const Scene& scene, const SceneRenderer& renderer) {
    const std::vector<PartTruth> truth = renderer.truth(scene);
    OperatorPose o;
    o.p_vis_C = s.calib.pixelToVis(truth[static_cast<size_t>(s.part)].uv_C);
    o.X_vis_obj = teachObjectFrame(s.gs, o.p_vis_C);
    o.p_vis_G = o.X_vis_obj.translation().head<2>();
    o.pt_rob = graspToolInBase(s.calib.X_base_vis(), o.X_vis_obj, s.gs);
    return o;
}

FingerCheck checkFingers(const Setup& s, const Scene& scene, const SceneRenderer& renderer,
                         const OperatorPose& o) {
    std::vector<PartPx> parts;
    for (const ScenePart& p : scene.parts) {
        PartPx px;
        renderer.projectPart(scene, p, px.outline, px.holes);
        parts.push_back(std::move(px));
    }
    const double mm = s.calib.mmPerPixel();
    Grip grip = s.grip;
    grip.gs = s.gs;
    const std::vector<FingerPrint> prints = fingerprintsInVis(grip, o.X_vis_obj);
    const std::vector<FingerQuad> quads = projectFingers(prints, s.calib);
    FingerCheck c;
    for (const FingerPrint& f : prints)
        c.centre_base.push_back(
            (s.calib.X_base_vis() * Eigen::Vector3d(f.p_vis_centre.x(), f.p_vis_centre.y(), 0))
                .head<2>());
    const cv::Size size = renderer.camera().size();
    for (const FingerQuad& q : quads) {
        Polygon2d quad;
        bool in_view = true;
        for (const Eigen::Vector2d& p : q.uv) {
            quad.push_back(p);
            in_view = in_view && p.x() >= 0 && p.y() >= 0 && p.x() <= size.width - 1 &&
                      p.y() <= size.height - 1;
        }
        double clearance = std::numeric_limits<double>::infinity();
        for (const PartPx& p : parts) clearance = std::min(clearance, signedGap(quad, p.outline));
        c.clearance_mm.push_back(clearance * mm);
        c.in_view.push_back(in_view);
    }
    // G and the closing line through it, on the grasped part.
    const PartPx& target = parts[static_cast<size_t>(s.part)];
    const V uv_G = s.calib.visToPixel(o.p_vis_G);
    bool in_hole = false;
    double depth = distanceToBoundary(target.outline, uv_G);
    for (const Polygon2d& h : target.holes) {
        in_hole = in_hole || inside(h, uv_G);
        depth = std::min(depth, distanceToBoundary(h, uv_G));
    }
    const bool on_material = inside(target.outline, uv_G) && !in_hole;
    c.g_depth_mm = (on_material ? depth : -depth) * mm;
    const V y_n = toolYAxisInVis(toolInVis(o.X_vis_obj, s.gs));
    const V uv_dir = (s.calib.visToPixel(o.p_vis_G + y_n) - uv_G).normalized();
    double t_lo = 0, t_hi = 0;  // nearest outline crossings either side of G
    bool lo = false, hi = false;
    for (size_t i = 0, j = target.outline.size() - 1; i < target.outline.size(); j = i++) {
        const V a = target.outline[j], b = target.outline[i];
        const double den = cross(uv_dir, b - a);
        if (std::abs(den) < 1e-12) continue;
        const double t = cross(a - uv_G, b - a) / den;
        const double u = cross(a - uv_G, uv_dir) / den;
        if (u < 0 || u > 1) continue;
        if (t >= 0 && (!hi || t < t_hi)) t_hi = t, hi = true;
        if (t < 0 && (!lo || t > t_lo)) t_lo = t, lo = true;
    }
    c.width_mm = (lo && hi) ? (t_hi - t_lo) * mm : std::numeric_limits<double>::infinity();
    c.on_belt = on_material && c.width_mm < grip.opening_mm;
    c.margin_mm = std::min(c.g_depth_mm, (grip.opening_mm - c.width_mm) / 2);
    for (size_t f = 0; f < c.clearance_mm.size(); ++f) {
        c.on_belt = c.on_belt && c.in_view[f] && c.clearance_mm[f] > 0;
        c.margin_mm = std::min(c.margin_mm, c.in_view[f] ? c.clearance_mm[f] : -1.0);
    }
    return c;
}

std::string tuple(const Location& X, int decimals) {
    const LocationTuple t = X.decompose();
    std::ostringstream s;
    s << std::fixed << std::setprecision(decimals) << t.x << "," << t.y << "," << t.z << ","
      << t.yaw << "," << t.pitch << "," << t.roll;
    return s.str();
}

int search(Setup& s, const std::string& what, double step, const SceneRenderer& renderer,
           const std::vector<double>& away) {
    constexpr double kMinMargin = 0.75;
    Scene scene = s.file.scene();
    double best = -std::numeric_limits<double>::infinity(), best_angle = 0;
    GraspStyle best_gs = s.gs;
    FingerCheck best_check;
    const GraspStyle gs0 = s.gs;
    const auto consider = [&](double angle) {
        const OperatorPose o = poseFor(s, scene, renderer);
        const FingerCheck c = checkFingers(s, scene, renderer, o);
        if (c.on_belt && c.margin_mm > best)
            best = c.margin_mm, best_angle = angle, best_check = c, best_gs = s.gs;
    };
    if (what == "grip") {
        // G anywhere within 40 mm of C, the closing direction over half a turn (a parallel
        // gripper turned by 180 deg puts its fingers in the same places).
        for (double x = -40; x <= 40; x += 1)
            for (double y = -40; y <= 40; y += 1) {
                if (!away.empty() && std::hypot(x - away[0], y - away[1]) < away[2]) continue;
                for (double rz = -90; rz < 90; rz += step) {
                    s.gs.x_off = x, s.gs.y_off = y, s.gs.rz_off = rz;
                    consider(rz);
                }
            }
    } else {
        for (double a = 0; a < 360 - 1e-9; a += step) {
            if (what == "theta")
                scene.parts[static_cast<size_t>(s.part)].pose.theta_deg = a;
            else
                s.gs.rz_off = a > 180 ? a - 360 : a;
            consider(a);
        }
    }
    s.gs = gs0;
    if (!(best >= kMinMargin)) {
        std::ostringstream m;
        m << "search " << what << ": no " << (what == "grip" ? "grip" : "angle")
          << " puts G on part " << s.part << "'s material with both fingers on belt by "
          << kMinMargin << " mm"
          << (std::isfinite(best) ? " (best margin " + std::to_string(best) + " mm)" : "");
        throw UsageError(m.str());
    }
    if (what == "rz" && best_angle > 180) best_angle -= 360;
    std::cout << std::fixed << std::setprecision(3);
    if (what == "grip")
        std::cout << "best gs " << best_gs.x_off << "," << best_gs.y_off << "," << best_gs.rz_off
                  << "," << best_gs.z_off;
    else
        std::cout << "best " << what << " " << best_angle;
    std::cout << " margin_mm " << best << " width_mm " << best_check.width_mm << " g_depth_mm "
              << best_check.g_depth_mm << " clearance_mm " << best_check.clearance_mm[0] << ","
              << best_check.clearance_mm[1] << "\n";
    return 0;
}

int runOperator(const CommandLine& args) {
    args.allowOnly({"--scene", "--part", "--calib", "--gs", "--opening", "--finger-width",
                    "--finger-height", "--tool", "--robot", "--search", "--step", "--away-from"});
    Setup s;
    try {
        s.file = SceneFile::load(args.value("--scene"));
    } catch (const SceneFileError& e) {
        throw UsageError(e.what());
    }
    const double part = args.number("--part", 0, 1e6);
    if (part != std::floor(part) || part >= static_cast<double>(s.file.parts.size()))
        throw UsageError("--part " + args.value("--part") + " is not a part index of " +
                         args.value("--scene") + " (0 to " +
                         std::to_string(static_cast<int>(s.file.parts.size()) - 1) + ")");
    s.part = static_cast<int>(part);
    const std::vector<double> gs = args.numbers("--gs", 4);
    s.gs.x_off = gs[0];
    s.gs.y_off = gs[1];
    s.gs.rz_off = gs[2];
    s.gs.z_off = gs[3];
    s.has_fingers =
        args.has("--opening") || args.has("--finger-width") || args.has("--finger-height");
    if (s.has_fingers) {
        s.grip.opening_mm = args.number("--opening", 0.0, 500.0);
        const double w = args.number("--finger-width", 1e-3, 200.0);
        const double h = args.number("--finger-height", 1e-3, 200.0);
        s.grip.fingers = {{w, h}, {w, h}};
    }
    const Location X_flange_tool = toolOption(args);
    const ScaraModel* robot = nullptr;
    try {
        robot = &scaraModel(robotOption(args));
    } catch (const std::exception& e) {
        throw UsageError(e.what());
    }
    s.calib = readCalibration(args.value("--calib"));
    const SceneRenderer renderer(s.file.camera.model(), s.file.renderSettings(s.file.scene()));

    if (args.has("--search")) {
        const std::string what = args.value("--search");
        if (what != "theta" && what != "rz" && what != "grip")
            throw UsageError("--search must be theta, rz or grip, got '" + what + "'");
        if (!s.has_fingers)
            throw UsageError("--search needs --opening, --finger-width and --finger-height");
        const double step = args.numberOr("--step", what == "grip" ? 5.0 : 0.5, 0.01, 90);
        const std::vector<double> away =
            args.has("--away-from") ? args.numbers("--away-from", 3) : std::vector<double>{};
        return search(s, what, step, renderer, away);
    }

    const Scene scene = s.file.scene();
    const OperatorPose o = poseFor(s, scene, renderer);

    // Steps 1-4: the operator jogs the robot there and reads HERE back.
    SimulatedController robot_ctl(*robot);
    robot_ctl.setTool(X_flange_tool);
    std::string why;
    bool reached = false;
    for (const ArmConfig config : {ArmConfig::Righty, ArmConfig::Lefty}) {
        try {
            robot_ctl.setConfig(config);
            robot_ctl.move(o.pt_rob);
            reached = true;
            break;
        } catch (const ReachError& e) {
            if (why.empty()) why = e.what();
        }
    }
    if (!reached)
        throw UsageError("the " + robot->name + " cannot reach the grasp of part " +
                         std::to_string(s.part) + " at " + tuple(o.pt_rob, 3) + ": " + why);
    const Location here = robot_ctl.here();

    std::cout << "pt.rob " << tuple(here, 6) << "\n";
    std::cout << std::fixed << std::setprecision(4) << "C_vis " << o.p_vis_C.x() << ","
              << o.p_vis_C.y() << "  G_vis " << o.p_vis_G.x() << "," << o.p_vis_G.y() << "  arm "
              << (robot_ctl.config() == ArmConfig::Righty ? "righty" : "lefty") << "\n";
    if (s.has_fingers) {
        const FingerCheck c = checkFingers(s, scene, renderer, o);
        for (size_t f = 0; f < c.clearance_mm.size(); ++f)
            std::cout << "finger " << f + 1 << " clearance_mm " << c.clearance_mm[f]
                      << " centre_base " << c.centre_base[f].x() << "," << c.centre_base[f].y()
                      << (c.in_view[f] ? "" : " (outside the image)") << "\n";
        std::cout << "width_mm " << c.width_mm << " g_depth_mm " << c.g_depth_mm << " on_belt "
                  << (c.on_belt ? "yes" : "no") << "\n";
    }
    return 0;
}

const RegisterCommand reg{
    {"operator-here",
     "operator-here --scene SCENE.json --part I --calib CAL.yml --gs X_OFF,Y_OFF,RZ_OFF,Z_OFF "
     "[--opening MM --finger-width MM --finger-height MM] [--tool ...] [--search theta|rz|grip]   "
     "where the operator would hold part I (pt.rob for teach-grasp --here)",
     {},
     runOperator}};

}  // namespace
}  // namespace visguide::cli
