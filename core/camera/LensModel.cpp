#include "camera/LensModel.h"

#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

#include "camera/FileStorageInput.h"
#include "limits/TextInput.h"

namespace visguide {
namespace {

cv::Mat distortionMat(const std::vector<double>& d) {
    return cv::Mat(1, static_cast<int>(d.size()), CV_64F, const_cast<double*>(d.data())).clone();
}

// At most 14 elements: the longest distortion model OpenCV has (a 3x3 camera matrix is 9).
cv::Mat readMatrix(const cv::FileNode& map, const std::string& key, const std::string& source) {
    if (map[key].empty() || map[key].isNone())
        throw std::runtime_error(source + ": missing key '" + key + "'");
    return readFileStorageMatrix(map[key], source + ": key '" + key + "'", 14);
}

int readSize(const cv::FileNode& map, const std::string& key, const std::string& source) {
    const cv::FileNode node = map[key];
    if (node.empty() || node.isNone())
        throw std::runtime_error(source + ": missing key '" + key + "'");
    if (!node.isInt() && !node.isReal())
        throw std::runtime_error(source + ": key '" + key + "' is not a number");
    const double v = static_cast<double>(node);
    if (!std::isfinite(v) || v != std::floor(v) || v < 1 || v > 1e6)
        throw std::runtime_error(source + ": key '" + key +
                                 "' is not a positive image size in pixels");
    return static_cast<int>(v);
}

}  // namespace

void LensModel::validate() const {
    const cv::Matx33d& K = camera_matrix;
    for (int i = 0; i < 9; ++i)
        if (!std::isfinite(K.val[i]))
            throw std::invalid_argument("lens: the camera matrix holds a non-finite number");
    if (!(K(0, 0) > 0) || !(K(1, 1) > 0))
        throw std::invalid_argument("lens: the focal lengths fx = " + std::to_string(K(0, 0)) +
                                    ", fy = " + std::to_string(K(1, 1)) + " must be positive");
    if (K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) != 1)
        throw std::invalid_argument("lens: the camera matrix must be [fx s cx; 0 fy cy; 0 0 1]");
    const size_t n = distortion.size();
    if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
        throw std::invalid_argument("lens: " + std::to_string(n) +
                                    " distortion coefficients; OpenCV's models have 4, 5, 8, 12 "
                                    "or 14");
    for (const double d : distortion)
        if (!std::isfinite(d))
            throw std::invalid_argument("lens: a distortion coefficient is not finite");
    if (image_width < 1 || image_height < 1)
        throw std::invalid_argument("lens: the image size " + std::to_string(image_width) + "x" +
                                    std::to_string(image_height) + " is not positive");
    if (!std::isfinite(rms_px) || rms_px < 0)
        throw std::invalid_argument("lens: rms_px is not a non-negative number");
}

std::vector<cv::Point2d> LensModel::undistortPoints(const std::vector<cv::Point2d>& raw_px) const {
    if (raw_px.empty()) return {};
    std::vector<cv::Point2d> out;
    const cv::Mat K(camera_matrix);
    // OpenCV's fixed-point iteration, run until the undistorted point distorts back to within
    // 1e-9 px of the raw one (its default of 5 iterations leaves tenths of a pixel at the
    // corners of a strongly distorted image).
    cv::undistortPoints(
        raw_px, out, K, distortionMat(distortion), cv::noArray(), K,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 1000, 1e-9));
    return out;
}

Eigen::Vector2d LensModel::undistortPoint(const Eigen::Vector2d& raw_px) const {
    const cv::Point2d p = undistortPoints({cv::Point2d(raw_px.x(), raw_px.y())}).front();
    return {p.x, p.y};
}

std::vector<cv::Point2d> LensModel::distortPoints(
    const std::vector<cv::Point2d>& undistorted_px) const {
    if (undistorted_px.empty()) return {};
    const cv::Matx33d Kinv = camera_matrix.inv();
    std::vector<cv::Point3d> rays;
    rays.reserve(undistorted_px.size());
    for (const cv::Point2d& p : undistorted_px) {
        const cv::Vec3d r = Kinv * cv::Vec3d(p.x, p.y, 1);
        rays.emplace_back(r[0] / r[2], r[1] / r[2], 1);
    }
    std::vector<cv::Point2d> out;
    cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(camera_matrix),
                      distortionMat(distortion), out);
    return out;
}

void LensModel::write(cv::FileStorage& fs) const {
    fs << "image_width" << image_width;
    fs << "image_height" << image_height;
    fs << "camera_matrix" << cv::Mat(camera_matrix);
    fs << "distortion_coefficients" << distortionMat(distortion);
    fs << "rms_px" << rms_px;
}

LensModel LensModel::read(const cv::FileNode& map, const std::string& source) {
    if (!map.isMap()) throw std::runtime_error(source + ": the lens is not a map of keys");
    LensModel lens;
    lens.image_width = readSize(map, "image_width", source);
    lens.image_height = readSize(map, "image_height", source);
    const cv::Mat K = readMatrix(map, "camera_matrix", source);
    if (K.rows != 3 || K.cols != 3)
        throw std::runtime_error(source + ": key 'camera_matrix' must be 3x3, got " +
                                 std::to_string(K.rows) + "x" + std::to_string(K.cols));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) lens.camera_matrix(r, c) = K.at<double>(r, c);
    const cv::Mat D = readMatrix(map, "distortion_coefficients", source);
    if (D.rows != 1 && D.cols != 1)
        throw std::runtime_error(source +
                                 ": key 'distortion_coefficients' must be a row or a "
                                 "column");
    lens.distortion.assign(D.begin<double>(), D.end<double>());
    // OpenCV's sample writes avg_reprojection_error; ours rms_px. Neither is required.
    for (const char* key : {"rms_px", "avg_reprojection_error"}) {
        const cv::FileNode node = map[key];
        if (!node.empty() && !node.isNone() && (node.isReal() || node.isInt())) {
            lens.rms_px = static_cast<double>(node);
            break;
        }
    }
    try {
        lens.validate();
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(source + ": " + e.what());
    }
    return lens;
}

std::string LensModel::toYaml() const {
    cv::FileStorage fs(
        ".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    fs.writeComment(
        "VisGuide lens model (OpenCV calib3d): camera_matrix K, "
        "distortion_coefficients k1 k2 p1 p2 [k3 ...], the image size it holds for");
    write(fs);
    return fs.releaseAndGetString();
}

LensModel LensModel::fromYaml(const std::string& yaml, const std::string& source) {
    const cv::FileStorage fs = openFileStorageYaml(yaml, source, "lens YAML");
    return read(fs.root(), source);
}

void LensModel::save(const std::string& path) const {
    validate();
    writeTextFileAtomically(path, toYaml(), "lens file");
}

LensModel LensModel::load(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw std::runtime_error("lens file '" + path + "': no such file");
    if (fs::is_directory(path, ec))
        throw std::runtime_error("lens file '" + path + "': is a directory");
    const std::string what = "lens file '" + path + "'";
    std::string text;
    try {
        text = readTextFileBounded(path, what);  // /dev/zero is refused, not read forever
    } catch (const InputLimitError& e) {
        throw std::runtime_error(e.what());
    }
    return fromYaml(text, what);
}

bool LensModel::operator==(const LensModel& o) const {
    for (int i = 0; i < 9; ++i)
        if (camera_matrix.val[i] != o.camera_matrix.val[i]) return false;
    return distortion == o.distortion && image_width == o.image_width &&
           image_height == o.image_height && rms_px == o.rms_px;
}

}  // namespace visguide
