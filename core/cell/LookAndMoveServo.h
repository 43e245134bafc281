#pragma once
// LookAndMoveServo: position-based dynamic look-and-move (paper, sections 2-3). At each sampling
// instant the virtual kinematic error VKE is evaluated from the latest estimates and a
// compensator sends the end-effector set-point to the joint-level controller by resolved motion
// rate control with the SCARA Jacobian: qdot = J(q)^-1 (v_belt + K e).
//
//   EOL (endpoint open-loop):   e from  x^n_n = inverse(x^0_n^) : x^0_vis^ : x^vis_obj^ : x^obj_n,
//                               the tool estimated by the controller's direct kinematics and the
//                               target through to.cam: both models' errors stay in the grasp.
//   ECL (endpoint closed-loop): e from  x^n_n = x^vis_n^-1 : x^vis_obj^ : x^obj_n, the tool seen
//                               in the same image as the part (its two fingertips projected to
//                               pixels through the real camera, then to vis through the same
//                               calibration as the part): to.cam and the kinematics drop out.
//                               The camera sees no depth, so z still comes from the kinematics.
//
// "True" below is the simulated physical cell; "estimated" is what the controller believes.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "calib/Calibration.h"
#include "camera/CameraModel.h"
#include "geometry/Location.h"
#include "robot/ScaraKinematics.h"
#include "robot/ScaraModel.h"

namespace visguide {

enum class ServoStructure { EndpointOpenLoop, EndpointClosedLoop };
const char* servoStructureName(ServoStructure s);  // "eol" / "ecl"

struct ServoCell {
    ScaraModel robot_true;   // the arm as built
    ScaraModel robot_model;  // the arm as the controller models it (kinematic error)
    Location X_flange_tool;  // TOOL (same in both)
    CameraModel camera;      // the physical camera (the image formation)
    Calibration calib;       // the estimated camera-robot calibration, to.cam = X_base_vis()
    double fingertip_offset_mm = 0;  // fingertips seen at +/- this along the tool's y axis
    // The true arm's joints read this more than commanded (zero offsets; J1, J2 in degrees).
    JointVector joint_offset_true = JointVector::Zero();
};

struct ServoSettings {
    double sample_s = 0.01;       // sampling instant of the look-and-move loop
    double gain_per_s = 25;       // K: the error decays as exp(-K t) in the absence of limits
    double max_speed_mm_s = 600;  // on the set-point increments
    double tol_mm = 0.05;         // converged when |e_xy| and |e_z| below this ...
    double tol_deg = 0.05;        // ... and |e_rz| below this
    double max_time_s = 1.5;
    double pixel_noise_px = 0.0;  // on each fingertip measurement (ECL), seeded
    unsigned seed = 1;
};

// (x, y, z, rz) error of the tool, base-frame axes (mm, deg).
using TaskError = Eigen::Vector4d;

struct ServoResult {
    JointVector q;     // joints at the end
    double t_end = 0;  // time at the end
    int samples = 0;
    bool converged = false;
    TaskError final_error = TaskError::Zero();  // as the servo estimated it
    int blind_samples = 0;  // ECL samples where a fingertip was out of view (EOL used)
};

class LookAndMoveServo {
  public:
    // X_vis_obj(t): the tracked part's estimated pose in vis, at time t (vis.loc predicted).
    using ObjectTrack = std::function<Location(double t)>;

    LookAndMoveServo(ServoStructure structure, ServoCell cell, ServoSettings settings = {});

    // The VKE at joints q and time t for the grasp X_obj_tool (grip.trans), as the servo sees it.
    // `blind` is set when ECL could not see the tool and fell back to EOL.
    TaskError vke(const JointVector& q, double t, const ObjectTrack& X_vis_obj,
                  const Location& X_obj_tool, bool* blind = nullptr) const;

    // Drives the VKE to zero from q0 at t0, the part moving at v_belt_base (mm/s, base, the
    // feed-forward), until converged (and held for `settle_samples`) or max_time_s.
    ServoResult run(const JointVector& q0, double t0, const ObjectTrack& X_vis_obj,
                    const Location& X_obj_tool, const Eigen::Vector2d& v_belt_base,
                    int settle_samples = 3) const;

    // Where the tool really is (the physical arm).
    Location trueTool(const JointVector& q) const;
    // ECL's measurement of the tool in vis from its fingertips in the image; nullopt when a
    // fingertip is outside the image.
    std::optional<Location> measureToolInVis(const JointVector& q, unsigned noise_key = 0) const;

    ServoStructure structure() const { return structure_; }
    const ServoCell& cell() const { return cell_; }
    const ServoSettings& settings() const { return settings_; }

  private:
    ServoStructure structure_;
    ServoCell cell_;
    ServoSettings settings_;
    Location X_base_vis_;  // to.cam, cached
};

}  // namespace visguide
