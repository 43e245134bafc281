#include "grasp/GraspTeaching.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace {
constexpr double kDegPerRad = 57.295779513082320876798;
}

namespace visguide {

GraspTeaching teachGraspStyle(const Location& X_base_vis, const Location& pt_rob,
                              const Eigen::Vector2d& p_vis_C, double teach_model_angle_deg,
                              double teach_model_scale, double max_tilt_deg) {
    if (!p_vis_C.allFinite() || !std::isfinite(teach_model_angle_deg))
        throw std::invalid_argument(
            "teachGraspStyle: the blob centre or model angle is not finite");
    if (!(teach_model_scale > 0 && teach_model_scale <= 10)) {
        std::ostringstream msg;
        msg << "teachGraspStyle: the model's scale on the part must be in (0, 10], got "
            << teach_model_scale;
        throw std::invalid_argument(msg.str());
    }
    GraspTeaching t;
    t.pt_rob = pt_rob;
    t.pt_vis = X_base_vis.inverse() * pt_rob;
    t.arr_pt = t.pt_vis.decompose();

    // The tool must point down onto the vision plane; otherwise Gs_m's one roll angle cannot
    // describe it. The angle between z_tool and -z_vis:
    const double cos_tilt = -t.pt_vis.rotation()(2, 2);
    t.tool_tilt_deg = std::acos(std::max(-1.0, std::min(1.0, cos_tilt))) * kDegPerRad;
    if (t.tool_tilt_deg > max_tilt_deg) {
        std::ostringstream msg;
        msg << "teachGraspStyle: pt.rob's tool axis is tilted " << t.tool_tilt_deg
            << " deg from pointing down onto the vision plane (at most " << max_tilt_deg
            << " deg allowed); pt.vis = " << t.pt_vis.toString();
        throw std::invalid_argument(msg.str());
    }

    t.vis_loc = Location::trans(p_vis_C.x(), p_vis_C.y(), 0, 0, 0, 0);
    t.arr_c = t.vis_loc.decompose();
    t.gs.x_off = t.arr_pt.x - t.arr_c.x;
    t.gs.y_off = t.arr_pt.y - t.arr_c.y;
    t.gs.z_off = t.arr_pt.z;
    t.grip_par = Location::trans(t.gs.x_off, t.gs.y_off, t.gs.z_off, 0, 0, 0);
    t.rot_rz = (X_base_vis * t.vis_loc * t.grip_par).inverse() * pt_rob;
    t.arr_roll = t.rot_rz.decompose();
    t.rot_rz_translation_mm = t.rot_rz.translation().norm();
    // With the tilt checked, rot_rz is Ry(180) Rz(roll) to within max_tilt_deg, and DECOMPOSE
    // gives pitch near 180, yaw near 0 (or exactly, at the singularity). Near but off the
    // singularity V+ splits the rotation about z between yaw and roll; for R = Rz(a) Ry(b) Rz(c)
    // with b near 180, the tool's heading is roll - yaw, which is what rz_off must carry.
    t.gs.rz_off = wrapDeg(t.arr_roll.roll - t.arr_roll.yaw);
    t.gs.teach_model_angle_deg = teach_model_angle_deg;
    // rot_rz above is computed from the offsets as measured; only the stored style is scaled.
    t.gs.x_off /= teach_model_scale;
    t.gs.y_off /= teach_model_scale;
    return t;
}

}  // namespace visguide
