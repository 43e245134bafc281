#pragma once
// The clear-grip test (paper, section 5): a grip is clear when every finger's window WROI, of
// the exact shape, size, position and orientation of its fingerprint, covers only background.
//
// Per finger, with the image prepared once (ClearGripImage):
//   - visible:   the whole window lies inside the image;
//   - it passes when it covers no solid foreground pixel (a pixel of any connected foreground
//     blob of 2 or more pixels), at most tolerance.max_noise_pixels isolated foreground pixels
//     (image noise), and its clearance_mm >= the grip's safety_margin_mm.
// A finger that is not visible follows the grip's fingers_viewing rule: OutsideIsNotClear
// (the default) fails it; OutsideIsClear judges only the part of the window inside the image
// and trusts the rest to be empty.
// The grasped part is not excluded: the fingers close on it from outside, so with the taught
// opening their windows lie beside it; a window over the grasped part means the grip (opening,
// offsets) is wrong for this part, and that grip is not clear either. A real gripper needs the
// opening larger than the part by twice the safety margin.
// CF, the collision-free grasp, is the first clear grip in the order taught.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/Location.h"
#include "grasp/ClearGripImage.h"
#include "grasp/FingerClearance.h"
#include "grasp/FingerPrint.h"
#include "grasp/FingerQuad.h"
#include "grasp/Grip.h"

namespace visguide {

class Calibration;

struct GripClearance {
    std::vector<FingerClearance> fingers;
    std::vector<FingerQuad> quads;  // the windows tested, in pixels (for display)
    Location X_vis_obj;             // vis.loc of the instance for this grip
    bool clear = false;
    std::string reason;  // why not clear, for the first failing finger; empty if clear
};

// The decision for one grip from its finger windows in pixels.
GripClearance clearGripTest(const ClearGripImage& image, const Grip& grip,
                            const std::vector<FingerQuad>& quads);

// The whole chain for one located instance and one grip: vis.loc from the instance's model
// frame (origin p_vis_C_inst, angle theta_inst_deg CCW in vis, scale scale_inst: see
// instanceObjectFrame), the fingerprints, their windows through the calibration, then the test.
GripClearance clearGripTest(const ClearGripImage& image, const Calibration& calib, const Grip& grip,
                            const Eigen::Vector2d& p_vis_C_inst, double theta_inst_deg,
                            double scale_inst = 1);

// All grips of MFGP_m for one instance, in the order taught.
std::vector<GripClearance> clearGripTests(const ClearGripImage& image, const Calibration& calib,
                                          const MultipleFingerprintModel& mfgp,
                                          const Eigen::Vector2d& p_vis_C_inst,
                                          double theta_inst_deg, double scale_inst = 1);

// CF: the index of the first clear grip, or -1 when none is clear.
int firstClearGrip(const std::vector<GripClearance>& results);

}  // namespace visguide
