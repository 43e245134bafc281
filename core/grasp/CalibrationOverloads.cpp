// The thin overloads that take to.cam from a Calibration.
#include "calib/Calibration.h"
#include "grasp/GraspTeaching.h"

namespace visguide {

GraspTeaching teachGraspStyle(const Calibration& calib, const Location& pt_rob,
                              const Eigen::Vector2d& p_vis_C, double teach_model_angle_deg,
                              double teach_model_scale, double max_tilt_deg) {
    return teachGraspStyle(calib.X_base_vis(), pt_rob, p_vis_C, teach_model_angle_deg,
                           teach_model_scale, max_tilt_deg);
}

}  // namespace visguide
