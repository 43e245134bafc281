#include "cell/PickingCell.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <stdexcept>

#include "camera/SceneRenderer.h"
#include "cell/Conveyor.h"
#include "cell/FingerCollisionCheck.h"
#include "cell/LocalCellVision.h"
#include "cell/PartArrivalGenerator.h"
#include "cell/PartTracker.h"
#include "cell/PolygonGeometry.h"
#include "grasp/GraspFrames.h"
#include "grasp/SymmetricTurns.h"
#include "robot/JointMotion.h"
#include "robot/ReachError.h"
#include "robot/ScaraKinematics.h"
#include "robot/StraightMotion.h"

namespace visguide {

namespace {

enum class Outcome { Pending, Picked, Collided, GraspFailed, Skipped, Missed };

struct TrackInfo {
    int grip = -1;        // grip index chosen on the latest image wholly in view
    double turn_deg = 0;  // at which of the part's symmetric turns (grasp/GripChoice)
    bool tested = false;  // a clear-grip decision exists
    int true_part = 0;    // arrival id it matched at its latest sighting (0: none)
    Outcome outcome = Outcome::Pending;
};

struct OverBelt {  // the gripper inside the camera's view during a grasp
    double t0, t1;
    std::vector<SceneFinger> fingers;
};

std::vector<SceneFinger> fingersAt(const Location& X_base_tool, const Grip& grip) {
    const Eigen::Vector2d y_n = X_base_tool.rotation().col(1).head<2>().normalized();
    std::vector<SceneFinger> out;
    for (int i = 0; i < 2; ++i) {
        const FingerShape& f = grip.fingers.at(static_cast<size_t>(i));
        const double side = i == 0 ? 1.0 : -1.0;
        SceneFinger sf;
        sf.centre_base = X_base_tool.translation().head<2>() +
                         side * (grip.opening_mm / 2 + f.width_mm / 2) * y_n;
        sf.angle_deg = X_base_tool.headingDeg();
        sf.width_mm = f.width_mm;
        sf.height_mm = f.height_mm;
        sf.bottom_z = X_base_tool.translation().z();
        out.push_back(sf);
    }
    return out;
}

}  // namespace

PickingCell::PickingCell(const SampleCell& cell, PickingCellConfig config)
    : cell_(cell), config_(std::move(config)) {
    if (config_.parts < 1 || config_.parts > 1000000)
        throw std::invalid_argument("parts must be in [1, 1000000], got " +
                                    std::to_string(config_.parts));
    if (!(config_.trigger_mm > 0)) throw std::invalid_argument("trigger spacing must be > 0 mm");
    if (!(config_.calib_error_mm >= 0 && config_.calib_error_mm <= 50))
        throw std::invalid_argument("calibration error must be in [0, 50] mm, got " +
                                    std::to_string(config_.calib_error_mm));
    for (double v : config_.camera_error.pose)
        if (!std::isfinite(v)) throw std::invalid_argument("camera error must be finite");
    if (!(std::abs(config_.camera_error.focal_percent) < 50))
        throw std::invalid_argument("focal length error must be within +-50%");
    const RobotError& re = config_.robot_error;
    if (!std::isfinite(re.a1_mm + re.a2_mm + re.j1_deg + re.j2_deg))
        throw std::invalid_argument("robot error must be finite");
    if (cell_.classes.empty()) throw std::invalid_argument("the cell has no taught classes");
    // The run reads each grip's two fingers (the servo's finger offset, the collision referee).
    for (const auto& c : cell_.classes) {
        if (c.grips.empty()) throw std::invalid_argument("class '" + c.name + "' has no grips");
        for (std::size_t g = 0; g < c.grips.size(); ++g)
            if (c.grips[g].fingers.size() != 2)
                throw std::invalid_argument("class '" + c.name + "' grip " + std::to_string(g + 1) +
                                            " has " + std::to_string(c.grips[g].fingers.size()) +
                                            " fingers, expected 2");
    }
    if (config_.class_mix.empty())
        for (const auto& c : cell_.classes) config_.class_mix[c.name] = 1.0;
    for (const auto& [name, w] : config_.class_mix) (void)cell_.taught(name);
}

RunReport PickingCell::run() {
    LocalCellVision vision;
    return run(vision);
}

RunReport PickingCell::run(CellVision& vision) {
    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    const PickingCellConfig& cfg = config_;
    const BeltDescription& belt = cell_.description.belt;
    const Conveyor conveyor({cfg.belt_speed_mm_s, belt.direction_base, belt.counts_per_mm});
    const Eigen::Vector2d v_belt_base = conveyor.direction() * conveyor.speed();

    // Arrivals.
    std::map<std::string, std::shared_ptr<const PartShape>> shapes;
    for (const auto& c : cell_.classes) shapes[c.name] = c.shape;
    ArrivalConfig arrival_cfg;
    arrival_cfg.class_mix = cfg.class_mix;
    arrival_cfg.rate_per_min = cfg.rate_per_min;
    arrival_cfg.touching_share = cfg.touching_share;
    arrival_cfg.seed = cfg.seed;
    arrival_cfg.lateral_centre_mm = belt.lateral_centre_mm;
    arrival_cfg.belt_width_mm = belt.width_mm;
    arrival_cfg.entry_along_mm = belt.entry_along_mm;
    const PartArrivalGenerator generator(arrival_cfg, conveyor, shapes);
    if (cfg.heartbeat) cfg.heartbeat(RunStage::LayingOut, 0.0);
    const std::vector<PartArrival> arrivals = generator.generate(cfg.parts, [&](int laid_out) {
        if (cfg.heartbeat) cfg.heartbeat(RunStage::LayingOut, double(laid_out) / cfg.parts);
    });
    std::vector<Outcome> part_outcome(arrivals.size() + 1, Outcome::Pending);
    std::vector<double> removed_at(arrivals.size() + 1, std::numeric_limits<double>::infinity());
    std::vector<bool> part_seen(arrivals.size() + 1, false);

    // Run-time models: the calibration the cell believes, vision, the servo.
    const Calibration calib = SampleCell::shiftedCalibration(cell_.calib, cfg.calib_error_mm);
    const Location X_base_vis = calib.X_base_vis();
    const Eigen::Vector2d belt_dir_vis =
        (X_base_vis.rotation().transpose() *
         Eigen::Vector3d(conveyor.direction().x(), conveyor.direction().y(), 0))
            .head<2>();
    PartTracker tracker(belt_dir_vis, 6.0);
    std::map<int, TrackInfo> info;
    std::map<std::string, const TaughtClass*> taught;
    for (const auto& [name, w] : cfg.class_mix) taught[name] = &cell_.taught(name);
    // The world: the camera and the arm as built (the controller believes cell_'s).
    const CameraModel true_camera = trueCamera(cell_.camera, cfg.camera_error);
    SceneRenderer renderer(true_camera, cell_.render);
    // The empty belt, imaged once at the start of the run: the segmenter's reference.
    RenderSettings ref_settings = cell_.render;
    ref_settings.seed = cell_.render.seed + 7777777u;
    renderer.setSettings(ref_settings);
    CellVisionSetup vision_setup;
    vision_setup.calib = &calib;
    for (const auto& [name, tc] : taught) vision_setup.classes.push_back(tc);
    vision_setup.empty_belt = renderer.render(Scene{});
    vision.start(vision_setup);
    const Grip& any_grip = cell_.classes.front().grips.front();
    ServoCell servo_cell{trueArm(cell_.robot, cfg.robot_error),
                         cell_.robot,
                         cell_.X_flange_tool,
                         true_camera,
                         calib,
                         any_grip.opening_mm / 2 + any_grip.fingers.front().width_mm / 2,
                         jointOffset(cfg.robot_error)};
    const LookAndMoveServo servo(cfg.servo, servo_cell, cfg.servo_settings);
    const ScaraModel& robot = cell_.robot;  // the controller's model
    const ArmConfig arm = ArmConfig::Lefty;

    JointVector q = inverseKinematics(robot, Location::trans(330, 150, 60, 0, 180, 0), arm,
                                      cell_.X_flange_tool);
    auto jointTime = [&](const JointVector& from, const Location& to) {
        const JointVector q_to = inverseKinematics(robot, to, arm, cell_.X_flange_tool, &from);
        return JointMotion(robot, from, q_to, cfg.robot_speed_percent).duration();
    };
    // ECL must see the gripper: its grasps stay inside the camera's view (fingers included).
    WorkspaceWindow window = cfg.window;
    const double view_hi = conveyor.along(cell_.camera.X_base_cam.translation().head<2>()) +
                           cell_.camera.height * cell_.camera.mmPerPixelAt(cell_.table_z) / 2;
    if (cfg.servo == ServoStructure::EndpointClosedLoop)
        window.downstream_mm = std::min(window.downstream_mm, view_hi - 20);
    // Checks the window once (planFrom makes a planner per start state).
    (void)InterceptionPlanner(
        window, conveyor.direction(), conveyor.speed(),
        [&](const Location&, const Location& to) { return jointTime(q, to); });
    auto encoderTravel = [&](double t) {
        return conveyor.travelFromCount(conveyor.encoderCountAt(t));
    };
    // How long the tool stays with a part after meeting it (servo down, close, depart): the
    // part must still be inside the window then. Measured: 0.24 s servo + 0.18 s close and
    // depart at 100% speed.
    constexpr double kDwellS = 0.45;
    // The interception of track `id`'s grip from joints q_from at time t_from.
    // Track `id`'s chosen grip and vis.loc for it at `time`, from the tracker's prediction.
    auto chosenGrip = [&](int id) -> const Grip& {
        return taught.at(tracker.find(id)->class_name)
            ->grips.at(static_cast<size_t>(info[id].grip));
    };
    auto objectFrameAt = [&](int id, double time) {
        const Location X_vis_C = tracker.predict(id, encoderTravel(time));
        return instanceObjectFrame(chosenGrip(id).gs, X_vis_C.translation().head<2>(),
                                   X_vis_C.headingDeg() + info[id].turn_deg,
                                   tracker.find(id)->scale);
    };
    auto planFrom = [&](int id, double t_from, const JointVector& q_from) {
        const Location X_obj_tool = gripTrans(chosenGrip(id).gs);
        auto approach = [&](double time) {
            return (X_base_vis * objectFrameAt(id, time) * X_obj_tool)
                .shift(0, 0, cfg.approach_height_mm);
        };
        const InterceptionPlanner from(
            window, conveyor.direction(), conveyor.speed(),
            [&](const Location&, const Location& to) { return jointTime(q_from, to); });
        return from.plan(t_from, forwardKinematics(robot, q_from, cell_.X_flange_tool), approach,
                         kDwellS);
    };
    // Up from the grasp, moving on with the belt for 0.1 s; where that would leave the arm's
    // reach (a fast belt carries the part to its edge), straight up.
    auto departFrom = [&](const JointVector& q_grasp) {
        const Location X_grasp = forwardKinematics(robot, q_grasp, cell_.X_flange_tool);
        try {
            return StraightMotion(
                robot, q_grasp,
                X_grasp.shift(v_belt_base.x() * 0.1, v_belt_base.y() * 0.1, cfg.approach_height_mm),
                arm, cell_.X_flange_tool, cfg.robot_speed_percent);
        } catch (const ReachError&) {
            return StraightMotion(robot, q_grasp, X_grasp.shift(0, 0, cfg.approach_height_mm), arm,
                                  cell_.X_flange_tool, cfg.robot_speed_percent);
        }
    };
    // The class's bin: its place location, in joints reached from q_near.
    auto binJoints = [&](const std::string& class_name, const JointVector& q_near) {
        const int bin = static_cast<int>(std::distance(taught.begin(), taught.find(class_name)));
        const Location X_bin = Location::trans(290, 40 + 90.0 * bin, 40, 0, 180, 0);
        return inverseKinematics(robot, X_bin, arm, cell_.X_flange_tool, &q_near);
    };

    RunReport rep;
    rep.parts = cfg.parts;
    rep.servo = servoStructureName(cfg.servo);
    rep.clear_grip_test = cfg.clear_grip_test;
    rep.calib_error_mm = cfg.calib_error_mm;
    rep.camera_error = cfg.camera_error;
    rep.robot_error = cfg.robot_error;
    rep.belt_speed_mm_s = cfg.belt_speed_mm_s;
    rep.touching_share = cfg.touching_share;
    rep.seed = cfg.seed;
    rep.arrival_per_min = cfg.rate_per_min;
    rep.provenance = cell_.provenance;

    const double half_view_along =
        cell_.camera.height * cell_.camera.mmPerPixelAt(cell_.table_z) / 2;
    const double view_centre_along =
        conveyor.along(cell_.camera.X_base_cam.translation().head<2>());
    // What the true camera sees of the belt, along it (its image corners on the table): the
    // scene rendered for an image (the controller's view above is where it believes it looks).
    const std::pair<double, double> true_view_along = [&] {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const Eigen::Vector2d& uv :
             {Eigen::Vector2d(0, 0), Eigen::Vector2d(true_camera.width, 0),
              Eigen::Vector2d(0, true_camera.height),
              Eigen::Vector2d(true_camera.width, true_camera.height)}) {
            const double s = conveyor.along(true_camera.backProject(uv, cell_.table_z).head<2>());
            lo = std::min(lo, s);
            hi = std::max(hi, s);
        }
        return std::make_pair(lo, hi);
    }();
    std::vector<OverBelt> over_belt;
    double grasp_err_sum = 0;
    int grasps = 0, converged = 0;
    double cycle_sum = 0;
    double vision_ms = 0, find_ms = 0, clear_grip_ms = 0, render_ms = 0;
    auto msSince = [](std::chrono::steady_clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
            .count();
    };
    CellTally tally;

    auto partPose = [&](const PartArrival& a, double t) {
        return conveyor.carry(a.pose_at_zero, conveyor.travelAt(t));
    };
    auto partAlong = [&](const PartArrival& a, double t) {
        const Eigen::Vector2d c =
            polygon::placed({shapes[a.class_name]->centroid()}, partPose(a, t))[0];
        return conveyor.along(c);
    };
    // The arrivals in the order of their along-belt positions at travel 0: the belt carries
    // every part by the same travel, so the parts near an along-belt range at time t are one
    // contiguous run of this order (looked up, not scanned: a long run's images each scanned
    // every part).
    std::vector<std::pair<double, std::size_t>> by_along;
    by_along.reserve(arrivals.size());
    for (std::size_t i = 0; i < arrivals.size(); ++i)
        by_along.push_back({partAlong(arrivals[i], 0) - conveyor.travelAt(0), i});
    std::sort(by_along.begin(), by_along.end());
    // The real scene at time t near the along-belt range [lo, hi].
    auto sceneAt = [&](double t, double lo, double hi) {
        Scene scene;
        scene.table_z = cell_.table_z;
        const double travel = conveyor.travelAt(t);
        auto it = std::lower_bound(by_along.begin(), by_along.end(),
                                   std::make_pair(lo - 40 - travel - 1, std::size_t{0}));
        for (; it != by_along.end() && it->first <= hi + 40 - travel + 1; ++it) {
            const PartArrival& a = arrivals[it->second];
            if (removed_at[a.id] <= t) continue;
            const double s = partAlong(a, t);
            if (s < lo - 40 || s > hi + 40) continue;
            ScenePart p;
            p.id = a.id;
            p.shape = shapes[a.class_name];
            p.pose = partPose(a, t);
            scene.parts.push_back(p);
        }
        return scene;
    };

    auto processImage = [&](int k, double t) {
        Scene scene = sceneAt(t, true_view_along.first, true_view_along.second);
        for (const OverBelt& ob : over_belt)
            if (t >= ob.t0 && t <= ob.t1)
                scene.fingers.insert(scene.fingers.end(), ob.fingers.begin(), ob.fingers.end());
        rep.images++;
        if (scene.parts.empty() && scene.fingers.empty()) return;  // an empty belt: nothing to do
        RenderSettings rs = cell_.render;
        rs.seed = cell_.render.seed + static_cast<std::uint64_t>(k);
        renderer.setSettings(rs);
        const auto r0 = std::chrono::steady_clock::now();
        const RenderResult frame = renderer.renderWithTruth(scene);
        render_ms += msSince(r0);
        rep.images_processed++;
        const auto v0 = std::chrono::steady_clock::now();
        const std::vector<Instance> found = vision.locate(frame.image);
        find_ms += msSince(v0);
        const double travel = encoderTravel(t);
        bool doubt_counted = false;  // an image whose belt model is doubted counts once
        std::vector<int> decided;    // per instance, for the live view
        for (std::size_t i = 0; i < found.size(); ++i) {
            const Instance& inst = found[i];
            decided.push_back(-2);
            const TaughtClass& tc = *taught.at(inst.model);
            const Eigen::Vector2d uv(inst.u, inst.v);
            const double margin = tc.model.radius() + 3;
            const bool whole = cell_.camera.contains(uv, margin);
            const Eigen::Vector2d p_vis_C = calib.pixelToVis(uv);
            const double theta = calib.pixelAngleToVisDeg(uv, inst.angle_deg);
            Sighting s{inst.model, Location::trans(p_vis_C.x(), p_vis_C.y(), 0, theta),
                       travel,     k,
                       whole,      inst.scale};
            const int id = tracker.update(s);
            TrackInfo& ti = info[id];
            const Track* tr = tracker.find(id);
            if (tr->travel_mm == travel) {  // this sighting is the track's fix: decide on it
                if (cfg.clear_grip_test) {
                    const auto c0 = std::chrono::steady_clock::now();
                    // Reach is judged later, at the interception point: the part moves on.
                    const CellGripDecision d = vision.decide(i);
                    if (d.belt_doubtful && !doubt_counted) rep.doubtful_belt_images++;
                    doubt_counted = true;
                    ti.grip = d.grip;
                    ti.turn_deg = d.grip < 0 ? 0 : d.turn_deg;
                    clear_grip_ms += msSince(c0);
                } else {
                    ti.grip = 0;  // the first taught grip, unchecked
                }
                ti.tested = true;
                decided.back() = ti.grip;
            }
            // Scoring only: which real part is this? (the renderer's truth, nearest centroid)
            double best = 8.0;
            for (const PartTruth& pt : frame.parts) {
                const double d = (pt.uv_C - uv).norm();
                if (d < best) {
                    best = d;
                    ti.true_part = pt.id;
                }
            }
            if (ti.true_part) part_seen[ti.true_part] = true;
        }
        vision_ms +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - v0)
                .count();
        if (cfg.on_event) {
            CellEvent ev;
            ev.kind = CellEvent::Kind::Image;
            ev.t_s = t;
            tally.images = rep.images;
            ev.tally = tally;
            ev.image = frame.image;
            ev.instances = found;
            ev.grips = std::move(decided);
            cfg.on_event(ev);
        }
    };

    // Ideal tool pose for a grip on the real part, over the part's symmetric placements.
    auto graspError = [&](const PartArrival& a, int grip, const Location& X_base_tool_true,
                          double t) {
        const TaughtClass& tc = *taught.at(a.class_name);
        const PlanarPose P = partPose(a, t);
        const Location X_base_part = Location::trans(P.x, P.y, cell_.table_z, P.theta_deg);
        const Eigen::Vector2d c = tc.shape->centroid();
        double best = std::numeric_limits<double>::infinity();
        for (const double turn_deg : symmetricTurnsDeg(tc.model.symmetryOrder())) {
            const Location sym = Location::trans(c.x(), c.y(), 0) * Location::rz(turn_deg) *
                                 Location::trans(-c.x(), -c.y(), 0);
            const Location ideal = X_base_part * sym * tc.X_part_tool.at(static_cast<size_t>(grip));
            best = std::min(
                best,
                (ideal.translation().head<2>() - X_base_tool_true.translation().head<2>()).norm());
        }
        return best;
    };

    // Events in time order: images on encoder triggers, the robot whenever it is free.
    const double t_end_all = [&] {
        double s_last = 0;
        for (const PartArrival& a : arrivals) s_last = std::max(s_last, a.arrival_travel_mm);
        return conveyor.timeAtTravel(s_last +
                                     (cfg.window.downstream_mm - arrival_cfg.entry_along_mm) + 60);
    }();
    int k_img = static_cast<int>(std::ceil(conveyor.travelAt(0) / cfg.trigger_mm));
    double t_robot = 0;
    double last_progress = -1;
    while (true) {
        const double t_img = conveyor.timeAtTravel(k_img * cfg.trigger_mm);
        if (t_img > t_end_all && t_robot > t_end_all) break;
        if (cfg.heartbeat)
            cfg.heartbeat(RunStage::Running, std::min(1.0, std::min(t_img, t_robot) / t_end_all));
        if (t_img <= t_robot) {
            processImage(k_img, t_img);
            ++k_img;
            if (cfg.progress) {
                const double f = std::min(1.0, t_img / t_end_all);
                if (f - last_progress >= 0.01) {
                    cfg.progress(f);
                    last_progress = f;
                }
            }
            continue;
        }
        // The robot is free at t_robot: earliest deadline first -- the most downstream pending
        // track leaves the window first -- skipping (as missed, at no cost) a track that can
        // no longer be met in time, in favour of the next one that can. (A one-step lookahead,
        // picking among the first four reachable tracks the one whose pick leaves the most of
        // the others reachable, gained at most 1 pick in 300 at 100 and 150 mm/s: the misses
        // come from bursts of arrivals beyond the robot's rate, not from the order.)
        const double t = t_robot;
        const double travel_now = encoderTravel(t);
        std::vector<std::pair<double, int>> order;
        for (const Track& tr : tracker.tracks()) {
            const TrackInfo& ti = info[tr.id];
            if (ti.outcome != Outcome::Pending || !ti.tested) continue;
            const Location X = X_base_vis * tracker.predict(tr.id, travel_now);
            order.push_back({-conveyor.along(X.translation().head<2>()), tr.id});
        }
        std::sort(order.begin(), order.end());
        bool acted = false;
        for (const auto& [neg_along, id] : order) {
            TrackInfo& ti = info[id];
            const double along = -neg_along;
            if (along > window.downstream_mm) {
                ti.outcome = ti.grip < 0 ? Outcome::Skipped : Outcome::Missed;
                continue;
            }
            if (ti.grip < 0) {
                // No clear grip in the latest image: final once no new image can show it.
                if (along - taught.at(tracker.find(id)->class_name)->model.radius() * 0.25 >
                    view_centre_along + half_view_along)
                    ti.outcome = Outcome::Skipped;
                continue;
            }
            const Interception icpt = planFrom(id, t, q);
            if (!icpt.feasible) {
                ti.outcome = Outcome::Missed;
                continue;
            }
            const Track& tr = *tracker.find(id);
            const TaughtClass& tc = *taught.at(tr.class_name);
            const Grip& grip = tc.grips.at(static_cast<size_t>(ti.grip));
            const Location X_obj_tool = gripTrans(grip.gs);
            auto X_vis_obj = [&, id = id](double time) { return objectFrameAt(id, time); };
            // Execute: move to the approach point, servo down with the belt, close.
            JointVector q_app;
            try {
                q_app = inverseKinematics(robot, icpt.X_base_tool, arm, cell_.X_flange_tool, &q);
            } catch (const std::exception&) {
                ti.outcome = Outcome::Missed;
                continue;
            }
            const ServoResult sr =
                servo.run(q_app, icpt.t_meet, X_vis_obj, X_obj_tool, v_belt_base);
            // On a fast belt the servo can follow a part out of the arm's joint range before it
            // closes: the controller stops there, and the part is missed, not grasped.
            try {
                checkJointLimits(robot, sr.q);
            } catch (const ReachError&) {
                ti.outcome = Outcome::Missed;
                continue;
            }
            if (sr.converged) converged++;
            const Location X_tool_true = servo.trueTool(sr.q);
            const double t_grasp = sr.t_end;
            const std::vector<SceneFinger> fingers = fingersAt(X_tool_true, grip);
            const int part = ti.true_part;
            grasps++;
            if (part == 0) {
                rep.false_tracks++;
                ti.outcome = Outcome::GraspFailed;
                if (cfg.on_event) {
                    CellEvent ev;
                    ev.kind = CellEvent::Kind::Grasp;
                    ev.t_s = t_grasp;
                    ev.class_name = tr.class_name;
                    ev.grip = ti.grip;
                    ev.X_base_tool = X_tool_true;
                    ev.outcome = "false_track";
                    tally.grasps = grasps;
                    tally.images = rep.images;
                    ev.tally = tally;
                    cfg.on_event(ev);
                }
            } else {
                const PartArrival& a = arrivals[static_cast<size_t>(part - 1)];
                const double along_t = partAlong(a, t_grasp);
                const Scene scene = sceneAt(t_grasp, along_t - 60, along_t + 60);
                const CollisionReport cr = FingerCollisionCheck::check(scene, part, fingers);
                const double err = a.class_name == tr.class_name
                                       ? graspError(a, ti.grip, X_tool_true, t_grasp)
                                       : std::numeric_limits<double>::infinity();
                if (std::isfinite(err)) {
                    grasp_err_sum += err;
                    rep.grasp_error_max_mm = std::max(rep.grasp_error_max_mm, err);
                }
                const bool first_grasp = part_outcome[part] == Outcome::Pending;
                if (first_grasp) {
                    if (cr.collided()) {
                        rep.collisions++;
                        part_outcome[part] = Outcome::Collided;
                    } else if (!(err <= cfg.grasp_tolerance_mm)) {
                        part_outcome[part] = Outcome::GraspFailed;
                    } else {
                        part_outcome[part] = Outcome::Picked;
                        removed_at[part] = t_grasp + cfg.close_time_s;
                    }
                }
                ti.outcome = part_outcome[part];
                if (cfg.on_event) {
                    CellEvent ev;
                    ev.kind = CellEvent::Kind::Grasp;
                    ev.t_s = t_grasp;
                    ev.part_id = part;
                    ev.class_name = tr.class_name;
                    ev.grip = ti.grip;
                    ev.X_base_tool = X_tool_true;
                    ev.grasp_error_mm = std::isfinite(err) ? err : -1;
                    tally.grasps = grasps;
                    tally.collisions = rep.collisions;
                    if (!first_grasp) {
                        ev.outcome = "repeat";  // the part had been dealt with by another track
                    } else if (part_outcome[part] == Outcome::Collided) {
                        ev.outcome = "collision";
                    } else if (part_outcome[part] == Outcome::GraspFailed) {
                        ev.outcome = "grasp_failed";
                        tally.grasp_failed++;
                    } else {
                        ev.outcome = "picked";
                        tally.picked++;
                    }
                    tally.images = rep.images;
                    ev.tally = tally;
                    cfg.on_event(ev);
                }
            }
            // Depart straight up, then to the class's bin and open.
            const double t_close = t_grasp + cfg.close_time_s;
            const StraightMotion depart = departFrom(sr.q);
            const JointVector q_bin = binJoints(tr.class_name, depart.to());
            const double to_bin =
                JointMotion(robot, depart.to(), q_bin, cfg.robot_speed_percent).duration();
            over_belt.push_back({icpt.t_meet, t_close + depart.duration(), fingers});
            if (over_belt.size() > 8) over_belt.erase(over_belt.begin());
            const double t_done = t_close + depart.duration() + to_bin + cfg.open_time_s;
            cycle_sum += t_done - (icpt.t_meet - icpt.motion_time_s);
            t_robot = t_done;
            q = q_bin;
            acted = true;
            break;
        }
        if (!acted) t_robot = std::max(t_robot, t_img) + 1e-6;  // idle until the next image
    }

    // Every part ends in exactly one bin of the tally.
    for (const Track& tr : tracker.tracks()) {
        const TrackInfo& ti = info[tr.id];
        if (ti.true_part == 0) {
            if (ti.outcome == Outcome::Pending || ti.outcome == Outcome::Missed)
                rep.false_tracks += 0;
            continue;
        }
        Outcome& po = part_outcome[ti.true_part];
        if (po == Outcome::Pending && ti.outcome == Outcome::Skipped) po = Outcome::Skipped;
        if (po == Outcome::Pending && ti.grip < 0 && cfg.clear_grip_test) po = Outcome::Skipped;
    }
    for (size_t id = 1; id < part_outcome.size(); ++id) {
        if (part_seen[id]) rep.parts_seen++;
        switch (part_outcome[id]) {
            case Outcome::Picked:
                rep.picked++;
                break;
            case Outcome::Collided:
                break;  // counted in collisions
            case Outcome::GraspFailed:
                rep.grasp_failed++;
                break;
            case Outcome::Skipped:
                rep.skipped_no_clear_grip++;
                break;
            case Outcome::Missed:
            case Outcome::Pending:
                if (part_seen[id])
                    rep.missed++;
                else
                    rep.not_seen++;
                break;
        }
    }
    rep.sim_time_s = t_robot;
    rep.grasp_error_mean_mm = grasps ? grasp_err_sum / grasps : 0;
    rep.cycle_time_s = grasps ? cycle_sum / grasps : 0;
    rep.robot_limit_picks_per_min = rep.cycle_time_s > 0 ? 60.0 / rep.cycle_time_s : 0;
    // The arrival stream's belt time: parts x the mean gap between arrivals (touching parts
    // arrive with no gap of their own, so the stream is denser than the configured rate).
    double first_arrival = std::numeric_limits<double>::infinity(), last_arrival = -first_arrival;
    for (const PartArrival& a : arrivals) {
        first_arrival = std::min(first_arrival, conveyor.timeAtTravel(a.arrival_travel_mm));
        last_arrival = std::max(last_arrival, conveyor.timeAtTravel(a.arrival_travel_mm));
    }
    const double stream_s = arrivals.size() > 1 ? (last_arrival - first_arrival) * arrivals.size() /
                                                      (arrivals.size() - 1.0)
                                                : 60.0 / cfg.rate_per_min;
    rep.offered_per_min = arrivals.size() * 60.0 / std::max(1e-9, stream_s);
    rep.picks_per_min = rep.picked * 60.0 / std::max(1e-9, stream_s);
    rep.servo_converged_share = grasps ? double(converged) / grasps : 0;
    rep.picks_per_min_ceiling = rep.robot_limit_picks_per_min > 0
                                    ? std::min(rep.offered_per_min, rep.robot_limit_picks_per_min)
                                    : rep.offered_per_min;
    rep.vision_ms_per_image = rep.images ? vision_ms / rep.images : 0;
    rep.find_ms_per_image = rep.images ? find_ms / rep.images : 0;
    rep.clear_grip_ms_per_image = rep.images ? clear_grip_ms / rep.images : 0;
    rep.render_ms_per_image = rep.images ? render_ms / rep.images : 0;
    rep.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    rep.sim_speedup = rep.wall_time_s > 0 ? rep.sim_time_s / rep.wall_time_s : 0;
    rep.cpu_time_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    rep.sim_speedup_cpu = rep.cpu_time_s > 0 ? rep.sim_time_s / rep.cpu_time_s : 0;
    if (cfg.progress) cfg.progress(1.0);
    return rep;
}

}  // namespace visguide
