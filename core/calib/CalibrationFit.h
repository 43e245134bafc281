#pragma once
// CalibrationFit: the least-squares fits behind camera-robot calibration (to.cam[cam]), from
// point pairs (pixel uv <-> robot base mm xy) to the 3x3 map H_base_px, (u, v, 1) -> (x, y, 1).
//
//   similarity  xy = s * Q * uv + t, Q orthogonal with det +1 or -1 (a down-looking camera
//               mirrors the z-up base), closed-form Umeyama for both signs, the better kept
//   affine      xy = A * uv + t, linear least squares
//   homography  normalised DLT (Hartley), refined by Levenberg-Marquardt on the base residual
//
// Degenerate input throws std::invalid_argument naming the problem and by how much.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "calib/Calibration.h"

namespace visguide {

class CalibrationFit {
  public:
    // Below this ratio of the smallest to the largest singular value of the centred point
    // spread, the points are treated as collinear (a line tells nothing across it).
    static constexpr double kMinSpreadRatio = 1e-3;

    static int minimumPairs(CalibrationModel model);

    // Throws std::invalid_argument on too few pairs, non-finite numbers, duplicate pixels or
    // base points, and collinear pixels or base points.
    static void validate(const std::vector<CalibrationPair>& pairs, CalibrationModel model);

    static Eigen::Matrix3d fitSimilarity(const std::vector<CalibrationPair>& pairs);
    static Eigen::Matrix3d fitAffine(const std::vector<CalibrationPair>& pairs);
    static Eigen::Matrix3d fitHomography(const std::vector<CalibrationPair>& pairs);

    // Validates, fits the model and fills a Calibration: H_base_px, rms_mm, residuals_mm,
    // pairs_centre_px. The image size is 0 x 0 (unknown) unless given: pairs alone know none.
    static Calibration fit(const std::vector<CalibrationPair>& pairs, CalibrationModel model,
                           double table_z = 0, int image_width = 0, int image_height = 0,
                           const std::string& camera_name = "cam1");

    // Residual (mm, in base) of each pair under H_base_px, in the order given.
    static std::vector<double> residualsMm(const Eigen::Matrix3d& H_base_px,
                                           const std::vector<CalibrationPair>& pairs);
    static double rms(const std::vector<double>& residuals);
};

const char* calibrationModelName(CalibrationModel model);
// "similarity", "affine" or "homography"; throws std::invalid_argument otherwise.
CalibrationModel calibrationModelFromString(const std::string& name);

}  // namespace visguide
