#include "cell/WorldErrors.h"

#include <Eigen/Geometry>

namespace visguide {

bool CameraError::any() const {
    for (double v : pose)
        if (v != 0) return true;
    return focal_percent != 0;
}

bool RobotError::any() const { return a1_mm != 0 || a2_mm != 0 || j1_deg != 0 || j2_deg != 0; }

CameraModel trueCamera(const CameraModel& believed, const CameraError& error) {
    CameraModel cam = believed;
    const double k = M_PI / 180;
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(error.pose[5] * k, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(error.pose[4] * k, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(error.pose[3] * k, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    Eigen::Isometry3d X = believed.X_base_cam.isometry();
    X.linear() = turn * X.linear();
    X.translation() += Eigen::Vector3d(error.pose[0], error.pose[1], error.pose[2]);
    cam.X_base_cam = Location(X);
    cam.fx *= 1 + error.focal_percent / 100;
    cam.fy *= 1 + error.focal_percent / 100;
    return cam;
}

ScaraModel trueArm(const ScaraModel& model, const RobotError& error) {
    ScaraModel arm = model;
    arm.a1_mm += error.a1_mm;
    arm.a2_mm += error.a2_mm;
    return arm;
}

JointVector jointOffset(const RobotError& error) {
    return JointVector(error.j1_deg, error.j2_deg, 0, 0);
}

}  // namespace visguide
