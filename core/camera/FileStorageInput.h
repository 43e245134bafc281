#pragma once
// Reading a FileStorage YAML text that came from a user (a calibration or lens file): opening it
// only when it is inside the subset limits/YamlSubset.h defines, and reading an OpenCV matrix
// (!!opencv-matrix: rows, cols, dt, data) out of it. OpenCV's own reader allocates rows x cols
// first and checks the data after, so a hand-edited "rows: 4000000000" made it ask for 48 GB (issue
// 12, fuzz_calibration_yaml): here the shape is checked against what the caller can use before
// OpenCV sees the node.
#include <opencv2/core.hpp>
#include <string>

namespace visguide {

// `yaml` opened for reading; its top level is a map. `source` names the file in messages
// ("calibration file 'a.yml'"), `kind` says what it should be ("calibration YAML"). Throws
// std::runtime_error, one line, when the text is empty, outside the subset OpenCV reads safely,
// or not FileStorage YAML.
cv::FileStorage openFileStorageYaml(const std::string& yaml, const std::string& source,
                                    const std::string& kind);

// The matrix at `node` as CV_64F, one channel. `what` names it in messages ("calibration file
// 'a.yml': key 'H_base_px'"). Throws std::runtime_error, one line, when the node is missing, is
// not an OpenCV matrix, has more than `max_elements` elements (rows x cols), or data that does
// not fill it.
cv::Mat readFileStorageMatrix(const cv::FileNode& node, const std::string& what, int max_elements);

}  // namespace visguide
