#include "grasp/GraspFrames.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/Frames.h"

namespace visguide {
namespace {

void requireFinite(const GraspStyle& gs, const char* where) {
    if (!std::isfinite(gs.x_off) || !std::isfinite(gs.y_off) || !std::isfinite(gs.rz_off) ||
        !std::isfinite(gs.z_off) || !std::isfinite(gs.teach_model_angle_deg)) {
        std::ostringstream msg;
        msg << where << ": the grasping style has a non-finite value (x_off " << gs.x_off
            << ", y_off " << gs.y_off << ", rz_off " << gs.rz_off << ", z_off " << gs.z_off
            << ", teach_model_angle_deg " << gs.teach_model_angle_deg << ")";
        throw std::invalid_argument(msg.str());
    }
}

}  // namespace

Eigen::Vector2d rotate2d(double deg, const Eigen::Vector2d& p) {
    const double c = cosDeg(deg), s = sinDeg(deg);
    return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

Location gripTrans(const GraspStyle& gs) {
    requireFinite(gs, "gripTrans");
    return Location::trans(0, 0, gs.z_off, 0, 180, 0);
}

Location teachObjectFrame(const GraspStyle& gs, const Eigen::Vector2d& p_vis_C) {
    requireFinite(gs, "teachObjectFrame");
    return Location::trans(p_vis_C.x() + gs.x_off, p_vis_C.y() + gs.y_off, 0, 0, 0, -gs.rz_off);
}

Location instanceObjectFrame(const GraspStyle& gs, const Eigen::Vector2d& p_vis_C_inst,
                             double theta_inst_deg, double scale_inst) {
    requireFinite(gs, "instanceObjectFrame");
    if (!p_vis_C_inst.allFinite() || !std::isfinite(theta_inst_deg))
        throw std::invalid_argument("instanceObjectFrame: the instance location is not finite");
    if (!(scale_inst > 0 && scale_inst <= 10)) {
        std::ostringstream msg;
        msg << "instanceObjectFrame: the instance scale must be in (0, 10], got " << scale_inst;
        throw std::invalid_argument(msg.str());
    }
    const double d = theta_inst_deg - gs.teach_model_angle_deg;
    const Eigen::Vector2d p_vis_G = p_vis_C_inst + scale_inst * rotate2d(d, {gs.x_off, gs.y_off});
    return Location::trans(p_vis_G.x(), p_vis_G.y(), 0, 0, 0, wrapDeg(d - gs.rz_off));
}

Location toolInVis(const Location& X_vis_obj, const GraspStyle& gs) {
    return X_vis_obj * gripTrans(gs);
}

Location graspToolInBase(const Location& X_base_vis, const Location& X_vis_obj,
                         const GraspStyle& gs) {
    return toolInBase(X_base_vis, X_vis_obj, gripTrans(gs));
}

Eigen::Vector2d toolXAxisInVis(const Location& X_vis_tool) {
    return X_vis_tool.rotation().col(0).head<2>().normalized();
}

Eigen::Vector2d toolYAxisInVis(const Location& X_vis_tool) {
    return X_vis_tool.rotation().col(1).head<2>().normalized();
}

}  // namespace visguide
