#include "camera/FileStorageInput.h"

#include <cmath>
#include <stdexcept>

#include "limits/TextInput.h"
#include "limits/YamlSubset.h"

namespace visguide {
namespace {

// rows or cols as a whole number in [1, max]; 0 when it is not one.
int dimension(const cv::FileNode& node, int max) {
    if (!node.isInt() && !node.isReal()) return 0;
    const double v = static_cast<double>(node);
    if (!std::isfinite(v) || v != std::floor(v) || v < 1 || v > max) return 0;
    return static_cast<int>(v);
}

}  // namespace

cv::FileStorage openFileStorageYaml(const std::string& yaml, const std::string& source,
                                    const std::string& kind) {
    if (yaml.find_first_not_of(" \t\r\n") == std::string::npos)
        throw std::runtime_error(source + ": is empty, not a " + kind);
    try {
        requireOpenCvYamlSubset(yaml, source);
    } catch (const InputLimitError& e) {
        throw std::runtime_error(e.what());  // the readers' errors are runtime_errors
    }
    cv::FileStorage fs;
    try {
        fs.open(yaml,
                cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    } catch (const cv::Exception& e) {
        throw std::runtime_error(source + ": is not OpenCV FileStorage YAML (" + oneLine(e.err) +
                                 ")");
    }
    if (!fs.isOpened() || !fs.root().isMap())
        throw std::runtime_error(source + ": is not OpenCV FileStorage YAML (no top-level map)");
    return fs;
}

cv::Mat readFileStorageMatrix(const cv::FileNode& node, const std::string& what, int max_elements) {
    if (node.empty() || node.isNone()) throw std::runtime_error(what + " is missing");
    if (!node.isMap() || !node["data"].isSeq() || !node["dt"].isString())
        throw std::runtime_error(what + " is not an OpenCV matrix (rows, cols, dt, data)");
    const int rows = dimension(node["rows"], max_elements);
    const int cols = dimension(node["cols"], max_elements);
    if (rows == 0 || cols == 0 || rows * cols > max_elements)
        throw std::runtime_error(what + " must have rows and cols with at most " +
                                 std::to_string(max_elements) + " elements in all");
    if (node["data"].size() != static_cast<size_t>(rows) * static_cast<size_t>(cols))
        throw std::runtime_error(what + " holds " + std::to_string(node["data"].size()) +
                                 " numbers, not rows x cols = " + std::to_string(rows * cols));
    cv::Mat m;
    try {
        node >> m;
    } catch (const cv::Exception& e) {
        throw std::runtime_error(what + " is not an OpenCV matrix (" + oneLine(e.err) + ")");
    }
    if (m.empty() || m.channels() != 1)
        throw std::runtime_error(what + " is not a one-channel matrix");
    m.convertTo(m, CV_64F);
    return m;
}

}  // namespace visguide
