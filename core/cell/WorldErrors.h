#pragma once
// WorldErrors: how the simulated physical cell departs from what its controller believes (issue
// 11, section 3's experiments). The controller keeps the calibration and the nominal arm; the
// world images with the true camera and moves the true arm, so that every error reaches the
// grasp the way a real one would, and EOL and ECL are compared on the same footing.
#include <array>

#include "camera/CameraModel.h"
#include "robot/ScaraKinematics.h"
#include "robot/ScaraModel.h"

namespace visguide {

struct CameraError {
    // The true camera's centre moved by (x, y, z) mm along the base axes, and the camera turned
    // about its own centre by (rx, ry, rz) degrees about the base axes (x first, then y, z).
    std::array<double, 6> pose{};
    double focal_percent = 0;  // the true focal length longer than believed by this (%)
    bool any() const;
};

struct RobotError {
    double a1_mm = 0, a2_mm = 0;    // the true links longer than the model's by this
    double j1_deg = 0, j2_deg = 0;  // the true joints' zero off by this (J1, J2)
    bool any() const;
};

// The camera as built, from the one the calibration describes.
CameraModel trueCamera(const CameraModel& believed, const CameraError& error);
// The arm as built: the model's links with the error's lengths.
ScaraModel trueArm(const ScaraModel& model, const RobotError& error);
// What the true arm's joints read more than commanded (its zero offsets), to add to q.
JointVector jointOffset(const RobotError& error);

}  // namespace visguide
