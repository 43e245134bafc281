#include "calib/Calibration.h"

#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <sstream>
#include <stdexcept>

#include "calib/CalibrationFit.h"
#include "camera/FileStorageInput.h"
#include "limits/InputLimits.h"
#include "limits/TextInput.h"
#include "limits/YamlSubset.h"

namespace visguide {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

Eigen::Vector2d applyH(const Eigen::Matrix3d& H, const Eigen::Vector2d& p, const char* what) {
    const Eigen::Vector3d q = H * p.homogeneous();
    // w = 0 is the horizon of a homography: the point has no image on the other side.
    if (!(std::abs(q.z()) > 1e-300) || !q.allFinite())
        throw std::domain_error(std::string(what) + " (" + std::to_string(p.x()) + ", " +
                                std::to_string(p.y()) + ") maps to infinity");
    return q.hnormalized();
}

// d(H p)/dp of the projective map, the local linear part at p.
Eigen::Matrix2d jacobianOf(const Eigen::Matrix3d& H, const Eigen::Vector2d& p) {
    const Eigen::Vector3d q = H * p.homogeneous();
    const Eigen::Vector2d image = q.head<2>() / q.z();
    return (H.topLeftCorner<2, 2>() - image * H.block<1, 2>(2, 0)) / q.z();
}

double readNumber(const cv::FileStorage& fs, const std::string& key, const std::string& source) {
    const cv::FileNode node = fs[key];
    if (node.empty() || node.isNone())
        throw std::runtime_error(source + ": missing key '" + key + "'");
    if (!node.isReal() && !node.isInt())
        throw std::runtime_error(source + ": key '" + key + "' is not a number");
    const double v = static_cast<double>(node);
    if (!std::isfinite(v)) throw std::runtime_error(source + ": key '" + key + "' is not finite");
    return v;
}

// An image size in pixels, or 0 for unknown.
int readInt(const cv::FileStorage& fs, const std::string& key, const std::string& source) {
    const double v = readNumber(fs, key, source);
    if (v != std::floor(v) || v < 0 || v > limits::kMaxImageSide)
        throw std::runtime_error(source + ": key '" + key + "' = " + std::to_string(v) +
                                 " is not a positive image size in pixels (at most " +
                                 std::to_string(limits::kMaxImageSide) + ", or 0 for unknown)");
    return static_cast<int>(v);
}

std::string readString(const cv::FileStorage& fs, const std::string& key,
                       const std::string& source) {
    const cv::FileNode node = fs[key];
    if (node.empty() || node.isNone())
        throw std::runtime_error(source + ": missing key '" + key + "'");
    if (!node.isString()) throw std::runtime_error(source + ": key '" + key + "' is not a string");
    return static_cast<std::string>(node);
}

Calibration parse(const std::string& yaml, const std::string& source) {
    const cv::FileStorage fs = openFileStorageYaml(yaml, source, "calibration YAML");

    Calibration cal;
    try {
        cal.model = calibrationModelFromString(readString(fs, "model", source));
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(source + ": key 'model': " + e.what());
    }
    cal.camera_name = readString(fs, "camera_name", source);
    cal.table_z = readNumber(fs, "table_z", source);
    cal.image_width = readInt(fs, "image_width", source);
    cal.image_height = readInt(fs, "image_height", source);
    if (double(cal.image_width) * cal.image_height > limits::kMaxImageMegapixels * 1e6)
        throw std::runtime_error(source + ": image size " + std::to_string(cal.image_width) + "x" +
                                 std::to_string(cal.image_height) + " is over the limit of " +
                                 std::to_string(int(limits::kMaxImageMegapixels)) +
                                 " megapixels for an image");
    if ((cal.image_width == 0) != (cal.image_height == 0))
        throw std::runtime_error(source + ": image_width " + std::to_string(cal.image_width) +
                                 " and image_height " + std::to_string(cal.image_height) +
                                 " must both be known or both 0 (unknown)");
    cal.rms_mm = readNumber(fs, "rms_mm", source);

    const cv::FileNode hnode = fs["H_base_px"];
    if (hnode.empty() || hnode.isNone())
        throw std::runtime_error(source + ": missing key 'H_base_px'");
    const cv::Mat H = readFileStorageMatrix(hnode, source + ": key 'H_base_px'", 9);
    if (H.rows != 3 || H.cols != 3)
        throw std::runtime_error(source + ": key 'H_base_px' must be a 3x3 matrix, got " +
                                 std::to_string(H.rows) + "x" + std::to_string(H.cols));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const double v = H.at<double>(r, c);
            if (!std::isfinite(v))
                throw std::runtime_error(source + ": H_base_px(" + std::to_string(r) + "," +
                                         std::to_string(c) + ") is not finite");
            cal.H_base_px(r, c) = v;
        }

    const cv::FileNode rnode = fs["residuals_mm"];
    if (rnode.empty() || rnode.isNone())
        throw std::runtime_error(source + ": missing key 'residuals_mm'");
    if (!rnode.isSeq()) throw std::runtime_error(source + ": key 'residuals_mm' is not a sequence");
    for (const cv::FileNode& item : rnode) {
        if (!item.isReal() && !item.isInt())
            throw std::runtime_error(source + ": key 'residuals_mm' holds a non-number");
        const double v = static_cast<double>(item);
        if (!std::isfinite(v))
            throw std::runtime_error(source + ": key 'residuals_mm' holds a non-finite value");
        cal.residuals_mm.push_back(v);
    }

    const cv::FileNode lnode = fs["lens"];
    if (!lnode.empty() && !lnode.isNone()) {
        cal.lens = LensModel::read(lnode, source + ", key 'lens'");
        if (cal.lens->image_width != cal.image_width || cal.lens->image_height != cal.image_height)
            throw std::runtime_error(
                source + ": the lens is for " + std::to_string(cal.lens->image_width) + "x" +
                std::to_string(cal.lens->image_height) +
                " images but image_width x image_height is " + std::to_string(cal.image_width) +
                "x" + std::to_string(cal.image_height));
    }

    const cv::FileNode cnode = fs["pairs_centre_px"];
    if (!cnode.empty() && !cnode.isNone()) {
        std::vector<double> c;
        if (cnode.isSeq())
            for (const cv::FileNode& item : cnode)
                if (item.isReal() || item.isInt()) c.push_back(static_cast<double>(item));
        if (!cnode.isSeq() || cnode.size() != 2 || c.size() != 2 || !std::isfinite(c[0]) ||
            !std::isfinite(c[1]))
            throw std::runtime_error(source +
                                     ": key 'pairs_centre_px' must be [u, v], two finite numbers");
        cal.pairs_centre_px = Eigen::Vector2d(c[0], c[1]);
    }
    if (cal.model == CalibrationModel::Homography && !cal.imageSizeKnown() && !cal.pairs_centre_px)
        throw std::runtime_error(source +
                                 ": a homography of unknown image size needs the key "
                                 "'pairs_centre_px' (where its scale is read)");

    const cv::FileNode roinode = fs["roi_polygon"];
    if (!roinode.empty() && !roinode.isNone()) {
        if (!roinode.isSeq())
            throw std::runtime_error(source + ": key 'roi_polygon' is not a sequence");
        std::vector<double> v;
        for (const cv::FileNode& item : roinode) {
            if (!item.isReal() && !item.isInt())
                throw std::runtime_error(source + ": key 'roi_polygon' holds a non-number");
            v.push_back(static_cast<double>(item));
        }
        if (v.size() % 2 != 0)
            throw std::runtime_error(source + ": key 'roi_polygon' holds " +
                                     std::to_string(v.size()) + " numbers, not U,V pairs");
        std::vector<cv::Point2d> polygon;
        for (size_t i = 0; i + 1 < v.size(); i += 2) polygon.emplace_back(v[i], v[i + 1]);
        try {
            cal.roi = RegionOfInterest(polygon);
            if (cal.imageSizeKnown()) cal.roi.requireInside(cal.image_width, cal.image_height);
        } catch (const std::invalid_argument& e) {
            throw std::runtime_error(source + ": key 'roi_polygon': " + e.what());
        }
    }

    const cv::FileNode rectnode = fs["rectify"];
    if (!rectnode.empty() && !rectnode.isNone()) {
        if (!rectnode.isInt() ||
            (static_cast<int>(rectnode) != 0 && static_cast<int>(rectnode) != 1))
            throw std::runtime_error(source + ": key 'rectify' must be 0 or 1");
        cal.rectify = static_cast<int>(rectnode) == 1;
        if (cal.rectify && !cal.imageSizeKnown())
            throw std::runtime_error(source +
                                     ": key 'rectify' needs the image size (image_width, "
                                     "image_height), which is unknown");
    }

    const std::string problem = cal.mapProblem();
    if (!problem.empty()) throw std::runtime_error(source + ": " + problem);
    if (cal.horizonCrossesImage())
        throw std::runtime_error(
            source + ": H_base_px's horizon crosses the " + std::to_string(cal.image_width) + "x" +
            std::to_string(cal.image_height) + " image (pixels there map to infinity)");
    return cal;
}

}  // namespace

std::string Calibration::mapProblem() const {
    const Eigen::Matrix3d& M = H_base_px;
    const double scale = M.norm();
    if (!(std::abs(M.determinant()) > 1e-12 * scale * scale * scale))
        return "H_base_px is singular (det " + std::to_string(M.determinant()) + ")";
    if (model != CalibrationModel::Homography) {
        const Eigen::RowVector3d bottom = M.row(2);
        if ((bottom - Eigen::RowVector3d(0, 0, 1)).norm() > 1e-12)
            return "H_base_px of an " + std::string(calibrationModelName(model)) +
                   " map must end in the row 0 0 1";
        const Eigen::Matrix2d A = M.topLeftCorner<2, 2>();
        if (std::abs(A.determinant()) <= 1e-12 * A.squaredNorm())
            return "H_base_px is singular (linear part det " + std::to_string(A.determinant()) +
                   ")";
        if (model == CalibrationModel::Similarity) {
            const Eigen::Matrix2d AtA = A.transpose() * A;
            const double s2 = 0.5 * AtA.trace();
            if ((AtA - s2 * Eigen::Matrix2d::Identity()).norm() > 1e-9 * s2)
                return "H_base_px is not a similarity (axes not orthogonal or scaled unequally)";
        }
    }
    return {};
}

Eigen::Vector2d Calibration::pixelToBase(const Eigen::Vector2d& uv) const {
    return applyH(H_base_px, uv, "pixel");
}

Eigen::Vector2d Calibration::baseToPixel(const Eigen::Vector2d& xy) const {
    return applyH(H_base_px.inverse(), xy, "base point");
}

Eigen::Matrix2d Calibration::jacobianBasePx(const Eigen::Vector2d& uv) const {
    return jacobianOf(H_base_px, uv);
}

Eigen::Vector2d Calibration::imageCentre() const {
    if (imageSizeKnown()) return {0.5 * (image_width - 1), 0.5 * (image_height - 1)};
    if (pairs_centre_px) return *pairs_centre_px;
    if (model != CalibrationModel::Homography) return Eigen::Vector2d::Zero();
    throw std::logic_error(
        "a homography calibration of unknown image size without "
        "pairs_centre_px has no centre to read its scale at");
}

bool Calibration::horizonCrossesImage() const {
    if (!imageSizeKnown()) return false;
    const double u1 = image_width - 0.5, v1 = image_height - 0.5;
    double lo = 0, hi = 0;
    bool first = true;
    for (const Eigen::Vector2d& uv : {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(u1, -0.5),
                                      Eigen::Vector2d(-0.5, v1), Eigen::Vector2d(u1, v1)}) {
        const double w = H_base_px.row(2).dot(uv.homogeneous());
        lo = first ? w : std::min(lo, w);
        hi = first ? w : std::max(hi, w);
        first = false;
    }
    // w is affine in (u, v): its sign over the image rectangle is decided at the corners.
    const double scale = H_base_px.row(2).cwiseAbs().maxCoeff();
    return !(lo * hi > 0) || std::min(std::abs(lo), std::abs(hi)) <= 1e-12 * scale;
}

double Calibration::mmPerPixel() const {
    return std::sqrt(std::abs(jacobianBasePx(imageCentre()).determinant()));
}

bool Calibration::reflected() const { return jacobianBasePx(imageCentre()).determinant() < 0; }

Location Calibration::X_base_vis() const {
    const Eigen::Vector2d origin = pixelToBase(Eigen::Vector2d::Zero());
    // The image row v = 0 maps to a straight line in base under all three models, so its
    // tangent at the origin is the direction of x_vis for the homography as well.
    const Eigen::Vector2d x_dir = jacobianBasePx(Eigen::Vector2d::Zero()).col(0);
    const double heading_deg = std::atan2(x_dir.y(), x_dir.x()) * kDegPerRad;
    return Location::trans(origin.x(), origin.y(), table_z, heading_deg);
}

Eigen::Vector2d Calibration::pixelToVis(const Eigen::Vector2d& uv) const {
    const Eigen::Vector2d xy = pixelToBase(uv);
    const Eigen::Vector3d p_vis = X_base_vis().inverse() * Eigen::Vector3d(xy.x(), xy.y(), table_z);
    return p_vis.head<2>();
}

Eigen::Vector2d Calibration::visToPixel(const Eigen::Vector2d& p_vis) const {
    const Eigen::Vector3d p_base = X_base_vis() * Eigen::Vector3d(p_vis.x(), p_vis.y(), 0);
    return baseToPixel(p_base.head<2>());
}

double Calibration::pixelAngleToVisDeg(const Eigen::Vector2d& uv, double angle_px_deg) const {
    const Eigen::Vector2d d_px(cosDeg(angle_px_deg), sinDeg(angle_px_deg));
    const Eigen::Matrix2d R_base_vis = X_base_vis().rotation().topLeftCorner<2, 2>();
    const Eigen::Vector2d d_vis = R_base_vis.transpose() * (jacobianBasePx(uv) * d_px);
    return wrapDeg(std::atan2(d_vis.y(), d_vis.x()) * kDegPerRad);
}

double Calibration::visAngleToPixelDeg(const Eigen::Vector2d& uv, double angle_vis_deg) const {
    const Eigen::Vector2d d_vis(cosDeg(angle_vis_deg), sinDeg(angle_vis_deg));
    const Eigen::Matrix2d R_base_vis = X_base_vis().rotation().topLeftCorner<2, 2>();
    const Eigen::Vector2d d_px = jacobianBasePx(uv).inverse() * (R_base_vis * d_vis);
    return wrapDeg(std::atan2(d_px.y(), d_px.x()) * kDegPerRad);
}

std::string Calibration::toYaml() const {
    cv::FileStorage fs(
        ".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    fs.writeComment(
        "VisGuide camera-robot calibration, the paper's to.cam[cam]. H_base_px maps "
        "pixels (u, v, 1) to base mm (x, y, 1).");
    fs << "camera_name" << camera_name;
    fs << "model" << calibrationModelName(model);
    fs << "image_width" << image_width;
    fs << "image_height" << image_height;
    fs << "table_z" << table_z;
    cv::Mat H(3, 3, CV_64F);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) H.at<double>(r, c) = H_base_px(r, c);
    fs << "H_base_px" << H;
    fs << "rms_mm" << rms_mm;
    fs << "residuals_mm" << residuals_mm;
    if (pairs_centre_px)
        fs << "pairs_centre_px" << std::vector<double>{pairs_centre_px->x(), pairs_centre_px->y()};
    if (lens) {
        fs.writeComment("The lens H_base_px's pixels are undistorted by (OpenCV calib3d model)");
        fs << "lens"
           << "{";
        lens->write(fs);
        fs << "}";
    }
    if (!roi.isWholeImage()) {
        fs.writeComment("Region of interest: polygon vertices u1, v1, u2, v2, ... in pixels");
        std::vector<double> flat;
        for (const cv::Point2d& p : roi.polygon()) flat.insert(flat.end(), {p.x, p.y});
        fs << "roi_polygon" << flat;
    }
    if (rectify) {
        fs.writeComment("Images are rectified onto the table plane before use");
        fs << "rectify" << 1;
    }
    // Derived, for a reader of the file; load() recomputes them from H_base_px.
    fs.writeComment(
        "Derived from H_base_px (not read back): X_base_vis as V+ x, y, z, yaw, "
        "pitch, roll");
    const LocationTuple t = X_base_vis().decompose();
    fs << "X_base_vis" << std::vector<double>{t.x, t.y, t.z, t.yaw, t.pitch, t.roll};
    fs << "mm_per_px" << mmPerPixel();
    fs << "reflected" << (reflected() ? 1 : 0);
    const std::string yaml = fs.releaseAndGetString();
    // What is written must read back: a camera name OpenCV writes as broken YAML ("[a]") is
    // refused here, not when the file is next loaded.
    requireOpenCvYamlSubset(yaml, "calibration YAML of camera '" + camera_name + "'");
    return yaml;
}

Calibration Calibration::fromYaml(const std::string& yaml) {
    return parse(yaml, "calibration YAML text");
}

void Calibration::save(const std::string& path) const {
    writeTextFileAtomically(path, toYaml(), "calibration file");
}

Calibration Calibration::load(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw std::runtime_error("calibration file '" + path + "': no such file");
    if (fs::is_directory(path, ec))
        throw std::runtime_error("calibration file '" + path + "': is a directory");
    const std::string what = "calibration file '" + path + "'";
    std::string text;
    try {
        text = readTextFileBounded(path, what);
    } catch (const InputLimitError& e) {
        throw std::runtime_error(e.what());
    }
    return parse(text, what);
}

}  // namespace visguide
