#include "cell/LookAndMoveServo.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace visguide {

const char* servoStructureName(ServoStructure s) {
    return s == ServoStructure::EndpointOpenLoop ? "eol" : "ecl";
}

LookAndMoveServo::LookAndMoveServo(ServoStructure structure, ServoCell cell, ServoSettings settings)
    : structure_(structure), cell_(std::move(cell)), settings_(settings) {
    if (!(settings_.sample_s > 0) || !(settings_.gain_per_s > 0) ||
        settings_.gain_per_s * settings_.sample_s >= 2)
        throw std::invalid_argument(
            "servo gain K * sample time must be in (0, 2) for a stable "
            "loop, got " +
            std::to_string(settings_.gain_per_s * settings_.sample_s));
    if (!(settings_.max_speed_mm_s > 0)) throw std::invalid_argument("servo speed must be > 0");
    X_base_vis_ = cell_.calib.X_base_vis();
}

Location LookAndMoveServo::trueTool(const JointVector& q) const {
    return forwardKinematics(cell_.robot_true, q + cell_.joint_offset_true, cell_.X_flange_tool);
}

std::optional<Location> LookAndMoveServo::measureToolInVis(const JointVector& q,
                                                           unsigned noise_key) const {
    // The image feature parameters of the end-effector: its two fingertips in pixels.
    const Location X_base_tool = trueTool(q);
    const Eigen::Vector3d y_n = X_base_tool.rotation().col(1);
    std::mt19937 rng(settings_.seed * 7919u + noise_key);
    std::normal_distribution<double> noise(0.0, settings_.pixel_noise_px);
    Eigen::Vector2d p_vis[2];
    for (int i = 0; i < 2; ++i) {
        const double side = i == 0 ? 1.0 : -1.0;
        const Eigen::Vector3d p_base =
            X_base_tool.translation() + side * cell_.fingertip_offset_mm * y_n;
        Eigen::Vector2d uv = cell_.camera.project(p_base);
        if (settings_.pixel_noise_px > 0) uv += Eigen::Vector2d(noise(rng), noise(rng));
        if (!cell_.camera.contains(uv)) return std::nullopt;
        p_vis[i] = cell_.calib.pixelToVis(uv);
    }
    const Eigen::Vector2d mid = (p_vis[0] + p_vis[1]) / 2;
    const Eigen::Vector2d y_vis = (p_vis[0] - p_vis[1]).normalized();
    // A tool pointing down has x = y turned +90 deg seen from above (x cross y = down).
    const double heading = std::atan2(y_vis.x(), -y_vis.y()) * 180.0 / M_PI;
    // Depth is not in the image: the height comes from the controller's kinematics.
    const Location X_base_tool_model = forwardKinematics(cell_.robot_model, q, cell_.X_flange_tool);
    const double z_vis = (X_base_vis_.inverse() * X_base_tool_model).translation().z();
    return Location::trans(mid.x(), mid.y(), z_vis) * Location::rz(heading) * Location::rx(180);
}

TaskError LookAndMoveServo::vke(const JointVector& q, double t, const ObjectTrack& X_vis_obj,
                                const Location& X_obj_tool, bool* blind) const {
    if (blind) *blind = false;
    const Location X_vis_goal = X_vis_obj(t) * X_obj_tool;
    if (structure_ == ServoStructure::EndpointClosedLoop) {
        if (const auto X_vis_tool = measureToolInVis(q, static_cast<unsigned>(t * 1e4))) {
            // x^n_n = x^vis_n^-1 : x^vis_obj : x^obj_n, expressed along base axes for the
            // compensator: only to.cam's rotation is used, never its translation.
            const Eigen::Vector3d e_vis = X_vis_goal.translation() - X_vis_tool->translation();
            const Eigen::Vector3d e_base = X_base_vis_.rotation() * e_vis;
            TaskError e;
            e << e_base.x(), e_base.y(), e_base.z(),
                wrapDeg(X_vis_goal.headingDeg() - X_vis_tool->headingDeg());
            return e;
        }
        if (blind) *blind = true;
    }
    const Location X_base_goal = X_base_vis_ * X_vis_goal;
    const Location X_base_tool = forwardKinematics(cell_.robot_model, q, cell_.X_flange_tool);
    const Eigen::Vector3d e = X_base_goal.translation() - X_base_tool.translation();
    TaskError out;
    out << e.x(), e.y(), e.z(), wrapDeg(X_base_goal.headingDeg() - X_base_tool.headingDeg());
    return out;
}

ServoResult LookAndMoveServo::run(const JointVector& q0, double t0, const ObjectTrack& X_vis_obj,
                                  const Location& X_obj_tool, const Eigen::Vector2d& v_belt_base,
                                  int settle_samples) const {
    ServoResult r;
    r.q = q0;
    double t = t0;
    int settled = 0;
    const int max_samples = static_cast<int>(std::ceil(settings_.max_time_s / settings_.sample_s));
    const double dt = settings_.sample_s;
    for (r.samples = 0; r.samples < max_samples; ++r.samples) {
        bool blind = false;
        const TaskError e = vke(r.q, t, X_vis_obj, X_obj_tool, &blind);
        if (blind) r.blind_samples++;
        r.final_error = e;
        const bool within = std::hypot(e(0), e(1)) < settings_.tol_mm &&
                            std::abs(e(2)) < settings_.tol_mm && std::abs(e(3)) < settings_.tol_deg;
        settled = within ? settled + 1 : 0;
        if (settled >= settle_samples) {
            r.converged = true;
            break;
        }
        // Compensator: the set-point velocity that removes the error (first order, rate
        // limited) while following the belt.
        Eigen::Vector4d xdot = settings_.gain_per_s * e;
        const double lin = xdot.head<3>().norm();
        if (lin > settings_.max_speed_mm_s) xdot.head<3>() *= settings_.max_speed_mm_s / lin;
        xdot(0) += v_belt_base.x();
        xdot(1) += v_belt_base.y();
        // Resolved motion rate control: the controller's own Jacobian (its model).
        const Eigen::Matrix4d J = jacobian(cell_.robot_model, r.q, cell_.X_flange_tool);
        const Eigen::Vector4d qdot = J.fullPivLu().solve(xdot);
        if (!qdot.allFinite())
            throw std::runtime_error("servo: Jacobian singular at q2 = " + std::to_string(r.q(1)) +
                                     " deg");
        r.q += qdot * dt;
        t += dt;
    }
    r.t_end = t;
    return r;
}

}  // namespace visguide
