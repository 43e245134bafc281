#pragma once
// Learning a grasping style Gs_m exactly as the paper's Fig. 4 does it in V+ (steps 4-12), with
// every intermediate value kept so that a GUI can show the operator each step.
#include <Eigen/Core>

#include "geometry/Location.h"
#include "grasp/GraspStyle.h"

namespace visguide {

class Calibration;

// The step-by-step trace of one teaching. Names are the paper's.
struct GraspTeaching {
    Location pt_rob;         // step 4:  HERE pt.rob = X_base_tool
    Location pt_vis;         // step 6:  to.cam[cam] : pt.vis = pt.rob, so pt.vis = X_vis_tool
    LocationTuple arr_pt;    // step 7:  DECOMPOSE arr.pt[] = pt.vis
    Location vis_loc;        // step 8:  VLOCATE: the blob's centre of mass C, null orientation
    LocationTuple arr_c;     // step 9:  DECOMPOSE arr.c[] = vis.loc
    Location grip_par;       // step 12: TRANS(x_off, y_off, z_off, 0, 0, 0)
    Location rot_rz;         // step 12: to.cam : vis.loc : grip.par : rot_rz = pt.rob
    LocationTuple arr_roll;  // step 12: DECOMPOSE arr.roll[] = rot_rz
    GraspStyle gs;           // steps 10-12: x_off, y_off, z_off, rz_off = arr.roll[5]
    // How far rot_rz is from a pure "tool points down" rotation Ry(180) Rz(rz_off): its
    // translation (mm, zero by construction up to rounding) and the tilt of the tool's z axis
    // from -z_vis (deg). A tilted pt.rob (not a SCARA pose, or a camera not looking down) shows
    // here instead of silently corrupting rz_off.
    double rot_rz_translation_mm = 0;
    double tool_tilt_deg = 0;
};

// X_base_vis is to.cam[cam]; p_vis_C the blob's centre of mass in vis (mm);
// teach_model_angle_deg the recognition-model frame's angle on the part as it lies now (CCW in
// vis), stored in Gs_m so that run time can turn the offsets with each instance;
// teach_model_scale the scale at which the model measures the part now: x_off and y_off are
// stored at the trained part's size ((G - C) / teach_model_scale), so that run time can scale
// them by each instance's scale (GraspFrames.h). At scale 1 they are the paper's G - C.
// Throws std::invalid_argument when pt.rob's tool z axis is tilted more than max_tilt_deg from
// pointing straight down onto the vision plane (the four-parameter model cannot hold it).
GraspTeaching teachGraspStyle(const Location& X_base_vis, const Location& pt_rob,
                              const Eigen::Vector2d& p_vis_C, double teach_model_angle_deg = 0,
                              double teach_model_scale = 1, double max_tilt_deg = 0.5);

// The same with to.cam taken from a calibration (X_base_vis()).
GraspTeaching teachGraspStyle(const Calibration& calib, const Location& pt_rob,
                              const Eigen::Vector2d& p_vis_C, double teach_model_angle_deg = 0,
                              double teach_model_scale = 1, double max_tilt_deg = 0.5);

}  // namespace visguide
