#pragma once
// Run-time use of a grasping style Gs_m: the user object frame vis.loc attached to a located
// instance, the grasp transformation grip.trans, and the tool location x_n^0 (paper, sections
// 2-4). Everything here is in the vision frame "vis" (mm, deg, z up) of core/calib.
//
// Why X_vis_obj = TRANS(G, 0, 0, 0, -rz_off) at teaching time reproduces pt.rob exactly:
//   pt.vis = inverse(to.cam) : pt.rob = T(p_G + z_off z) Ry(180) Rz(rz_off)       (teaching)
//   Ry(180) Rz(a) = Rz(-a) Ry(180)        (conjugating by the flip reverses the z axis)
//   so pt.vis = T(p_G) Rz(-rz_off) T(0, 0, z_off) Ry(180) = X_vis_obj : grip.trans.
// For a located instance turned by d = theta_inst - theta_teach about its model origin C_inst,
// G turns with it: p_G = C_inst + R(d) (x_off, y_off), and the frame's heading is d - rz_off.
// A grip is a point on the part: on an instance measured at scale s (its apparent size relative
// to the trained part) the offset scales with it, p_G = C_inst + s R(d) (x_off, y_off): the pick
// is the instance's similarity transform applied to the taught grasp. The fingers, the opening
// and z_off do not scale (they are the gripper's, not the part's).
#include <Eigen/Core>

#include "geometry/Location.h"
#include "grasp/GraspStyle.h"

namespace visguide {

// grip.trans = X_obj_tool = TRANS(0, 0, z_off, 0, 180, 0).
Location gripTrans(const GraspStyle& gs);

// X_vis_obj for the part as it lay at teaching time: TRANS(xC + x_off, yC + y_off, 0, 0, 0,
// -rz_off), p_vis_C the blob's centre of mass C.
Location teachObjectFrame(const GraspStyle& gs, const Eigen::Vector2d& p_vis_C);

// X_vis_obj for a located instance: its recognition-model frame has origin p_vis_C_inst,
// angle theta_inst_deg (CCW in vis) and scale scale_inst; d = theta_inst -
// gs.teach_model_angle_deg. Throws std::invalid_argument for a non-finite input or a scale
// outside (0, 10].
Location instanceObjectFrame(const GraspStyle& gs, const Eigen::Vector2d& p_vis_C_inst,
                             double theta_inst_deg, double scale_inst = 1);

// X_vis_tool = X_vis_obj : grip.trans: where the tool is, seen in vis.
Location toolInVis(const Location& X_vis_obj, const GraspStyle& gs);

// part.loc = x_n^0 = to.cam : vis.loc : grip.trans.
Location graspToolInBase(const Location& X_base_vis, const Location& X_vis_obj,
                         const GraspStyle& gs);

// The tool's axes projected on the vision plane, unit vectors in vis, read from the actual
// rotation of X_vis_tool (so no sign is guessed): x_n is -x_obj and y_n is y_obj.
Eigen::Vector2d toolXAxisInVis(const Location& X_vis_tool);
Eigen::Vector2d toolYAxisInVis(const Location& X_vis_tool);

// R(deg) p in the plane.
Eigen::Vector2d rotate2d(double deg, const Eigen::Vector2d& p);

}  // namespace visguide
