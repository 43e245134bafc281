#include "calib/RectifiedView.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/Location.h"

namespace visguide {
namespace {

constexpr double kDegPerRad = 57.295779513082320876798;

Eigen::Vector2d applyHomography(const Eigen::Matrix3d& H, const Eigen::Vector2d& p) {
    const Eigen::Vector3d q = H * Eigen::Vector3d(p.x(), p.y(), 1);
    return q.head<2>() / q.z();
}

// The similarity nearest the calibration's local map at the image centre (mm per px, base per
// view pixel), reflected like it: the view keeps the image's scale and axes there.
Eigen::Matrix2d centreSimilarity(const Calibration& calib) {
    const Eigen::Matrix2d J = calib.jacobianBasePx(calib.imageCentre());
    const Eigen::Matrix2d F = calib.reflected()
                                  ? Eigen::Vector2d(1, -1).asDiagonal().toDenseMatrix()
                                  : Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d M = J * F;
    const double phi = std::atan2(M(1, 0) - M(0, 1), M(0, 0) + M(1, 1));
    Eigen::Matrix2d R;
    R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
    return calib.mmPerPixel() * R * F;
}

std::vector<Eigen::Vector2d> sourceCorners(cv::Size size) {
    const double w = size.width - 1, h = size.height - 1;
    return {{0, 0}, {w, 0}, {w, h}, {0, h}};
}

}  // namespace

Eigen::Vector2d RectifiedView::toView(const Eigen::Vector2d& source_px) const {
    return applyHomography(H_view_px, source_px);
}

Eigen::Vector2d RectifiedView::toSource(const Eigen::Vector2d& view_px) const {
    return applyHomography(H_view_px.inverse(), view_px);
}

double RectifiedView::angleToSourceDeg(const Eigen::Vector2d& view_px, double angle_deg) const {
    // Along a short step: the map is smooth over a pixel.
    const Eigen::Vector2d d(cosDeg(angle_deg), sinDeg(angle_deg));
    const Eigen::Vector2d step = toSource(view_px + 0.5 * d) - toSource(view_px - 0.5 * d);
    return wrapDeg(std::atan2(step.y(), step.x()) * kDegPerRad);
}

RegionOfInterest RectifiedView::toView(const RegionOfInterest& source_roi) const {
    std::vector<cv::Point2d> polygon;
    if (source_roi.isWholeImage()) {
        for (const Eigen::Vector2d& c : sourceCorners(source_size)) {
            const Eigen::Vector2d p = toView(c);
            polygon.emplace_back(p.x(), p.y());
        }
    } else {
        for (const cv::Point2d& v : source_roi.polygon()) {
            const Eigen::Vector2d p = toView({v.x, v.y});
            polygon.emplace_back(p.x(), p.y());
        }
    }
    return RegionOfInterest(std::move(polygon));  // a homography keeps a simple polygon simple
}

RectifiedView rectifiedView(const Calibration& calib) {
    if (!calib.imageSizeKnown())
        throw std::invalid_argument(
            "a calibration of unknown image size cannot be rectified (give its image size)");
    const cv::Size source(calib.image_width, calib.image_height);
    const Eigen::Matrix2d S = centreSimilarity(calib);  // base mm per view pixel
    const Eigen::Vector2d xy_c = calib.pixelToBase(calib.imageCentre());

    // base -> view with the image centre at view (0, 0), then shifted so the footprint starts
    // one pixel in.
    auto viewOfBase = [&](const Eigen::Vector2d& offset) {
        Eigen::Matrix3d H_base_view = Eigen::Matrix3d::Identity();
        H_base_view.topLeftCorner<2, 2>() = S;
        H_base_view.topRightCorner<2, 1>() = xy_c - S * offset;
        return H_base_view;
    };
    Eigen::Matrix3d H_view_px = viewOfBase({0, 0}).inverse() * calib.H_base_px;
    Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    for (const Eigen::Vector2d& c : sourceCorners(source)) {
        const Eigen::Vector2d p = applyHomography(H_view_px, c);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const Eigen::Vector2d offset = Eigen::Vector2d(1, 1) - lo;
    const double width = std::ceil(hi.x() - lo.x()) + 3, height = std::ceil(hi.y() - lo.y()) + 3;
    if (!(width * height <= 4.0 * source.area()))
        throw std::invalid_argument(
            "the table plane seen by this calibration's " + std::to_string(source.width) + "x" +
            std::to_string(source.height) + " image would be rectified to " +
            std::to_string(static_cast<long long>(width)) + "x" +
            std::to_string(static_cast<long long>(height)) +
            " pixels, over 4 times as many: the camera looks too obliquely at the table");

    RectifiedView view;
    view.source_size = source;
    const Eigen::Matrix3d H_base_view = viewOfBase(offset);
    view.H_view_px = H_base_view.inverse() * calib.H_base_px;
    view.H_view_px /= view.H_view_px(2, 2);

    Calibration& c = view.calibration;
    c.model = CalibrationModel::Similarity;
    c.H_base_px = H_base_view;
    c.table_z = calib.table_z;
    c.image_width = static_cast<int>(width);
    c.image_height = static_cast<int>(height);
    if (calib.pairs_centre_px) c.pairs_centre_px = view.toView(*calib.pairs_centre_px);
    c.rms_mm = calib.rms_mm;
    c.residuals_mm = calib.residuals_mm;
    c.camera_name = calib.camera_name;
    c.roi = view.toView(calib.roi);
    return view;
}

}  // namespace visguide
