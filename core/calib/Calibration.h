#pragma once
// Calibration: the camera-robot calibration of one virtual camera, the paper's to.cam[cam].
//
// It holds the fitted 2D map from pixels (u, v) to the robot base (x, y) on the table plane and
// the metric, z-up vision frame "vis" derived from it:
//   origin  the base point seen at pixel (0, 0), on the plane z = table_z
//   x_vis   along +u
//   y_vis   along +v when the map keeps handedness, along -v when it reflects (the usual case
//           for a down-looking camera), so that vis is right-handed with z up like the base.
// X_base_vis() is then a rotation about z plus a translation: to.cam[cam].
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "camera/LensModel.h"
#include "camera/RegionOfInterest.h"
#include "geometry/Location.h"

namespace visguide {

enum class CalibrationModel { Similarity, Affine, Homography };

struct CalibrationPair {
    Eigen::Vector2d uv;  // pixels
    Eigen::Vector2d xy;  // robot base mm
};

class Calibration {
  public:
    CalibrationModel model = CalibrationModel::Similarity;
    Eigen::Matrix3d H_base_px = Eigen::Matrix3d::Identity();  // (u, v, 1) -> (x, y, 1), any model
    double table_z = 0;  // z of the calibrated plane in base (mm)
    // The image size the calibration was made for; 0 x 0 when it is unknown (a fit from point
    // pairs alone knows none), and then images of any size are taken.
    int image_width = 0, image_height = 0;
    // The middle of the bounding box of the pixels the fit was made from (YAML key
    // pairs_centre_px, optional): where scale and handedness are read when the size is unknown.
    std::optional<Eigen::Vector2d> pairs_centre_px;
    double rms_mm = 0;                 // RMS residual of the fit
    std::vector<double> residuals_mm;  // per pair, in the order given
    std::string camera_name = "cam1";
    // The lens the pixels are undistorted by (YAML map `lens`; absent = none): H_base_px maps
    // undistorted pixels, so the pairs were undistorted before the fit and every image read
    // with this calibration is undistorted before use (calib/CalibratedImages.h).
    // With a lens the image size is the lens's.
    std::optional<LensModel> lens;
    // The part of the view that is belt or table (YAML key roi_polygon; absent = whole image),
    // in the pixels of the image as this calibration sees it (undistorted when it has a lens).
    RegionOfInterest roi;
    // Whether images are rectified onto the table plane before use (YAML key rectify, 0 or 1;
    // absent = 0): for a camera that does not look straight down, so that a part looks the same
    // size and shape wherever it lies (calib/RectifiedView.h). Needs the image size.
    bool rectify = false;

    Eigen::Vector2d pixelToBase(const Eigen::Vector2d& uv) const;
    Eigen::Vector2d baseToPixel(const Eigen::Vector2d& xy) const;
    bool imageSizeKnown() const { return image_width > 0 && image_height > 0; }
    double mmPerPixel() const;  // scale of the similarity part at imageCentre()
    bool reflected() const;     // det < 0 of the linear part
    // d(pixelToBase)/d(uv) at uv: the local linear part of the map (mm per pixel).
    Eigen::Matrix2d jacobianBasePx(const Eigen::Vector2d& uv) const;
    // ((width - 1) / 2, (height - 1) / 2) in pixels; where the size is unknown, pairs_centre_px,
    // and for a similarity or affine map without either (its scale is the same everywhere)
    // pixel (0, 0). std::logic_error for a homography with neither.
    Eigen::Vector2d imageCentre() const;
    // True when the map's horizon (the line of pixels a homography sends to infinity) crosses
    // the image, pixel edges included: such pixels have no place on the table, so a calibration
    // like this is refused when fitted or loaded (issue 12). Never for similarity and affine maps,
    // nor where the image size is unknown.
    bool horizonCrossesImage() const;
    // Why H_base_px cannot be a to.cam map of `model` (singular, an affine or similarity map not
    // ending in 0 0 1, a similarity whose axes are not orthogonal and equally scaled); empty when
    // it can. The one rule both sides keep: load() refuses such a file, and CalibrationFit::fit
    // such a result, so that calibrate never writes a file the other commands refuse (issue 12).
    std::string mapProblem() const;

    Location X_base_vis() const;                                  // to.cam[cam]
    Eigen::Vector2d pixelToVis(const Eigen::Vector2d& uv) const;  // mm in vis
    Eigen::Vector2d visToPixel(const Eigen::Vector2d& p_vis) const;
    // A direction in the image (deg from +u towards +v) at pixel uv, as a CCW angle in vis.
    double pixelAngleToVisDeg(const Eigen::Vector2d& uv, double angle_px_deg) const;
    double visAngleToPixelDeg(const Eigen::Vector2d& uv, double angle_vis_deg) const;

    // OpenCV FileStorage YAML; save() writes a temporary file and renames it over `path`, so a
    // failure never leaves half a file. load() throws std::runtime_error naming the file and the
    // problem.
    void save(const std::string& path) const;
    static Calibration load(const std::string& path);
    // The same YAML as text (for the model database).
    std::string toYaml() const;
    static Calibration fromYaml(const std::string& yaml);
};

}  // namespace visguide
