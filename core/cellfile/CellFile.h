#pragma once
// CellFile: the one reader of cell files (samples/cell/cell.json is the sample cell's).
//
//   {
//     "robot": {
//       "model": "cobra-s800",                       a row of scaraModels()
//       "tool": {"x", "y", "z", "yaw", "pitch", "roll"},   V+ TOOL, X_flange_tool (mm, deg)
//       "safe": {"x", "y", "z", "yaw", "pitch", "roll"}    X_base_safe: where the robot waits
//     },                                                   (reachable with that tool)
//     "camera": {"x", "y", "table_z", "height_mm", "mm_per_px", "yaw", "width", "height"},
//                                  CameraModel::downLooking as in SceneFile.h; table_z is the
//                                  table's (and belt's) plane, the one place the cell states it
//     "belt": {"speed_mm_s", "direction_x", "direction_y", "counts_per_mm",
//              "lateral_centre_mm", "width_mm", "entry_along_mm"},
//     "gripper": {"fingers": 2, "max_stroke_mm", "finger_width_mm", "finger_height_mm",
//                 "opening_mm", "safety_margin_mm"},
//     "render": {...}              RenderSettings as in SceneFile.h (keys optional: the preset's)
//   }
//
// Every section, and every key of robot, camera, belt and gripper, must be there; unknown keys,
// numbers that are not finite or out of range, and an unknown robot are errors. Each error is a
// CellFileError whose one-line message names the file and the field ("cell.json: belt.width_mm
// is missing"). The file is read through limits/TextInput (bounded size and nesting).
//
// Scene files name a cell file ("cell": "cell.json") for its camera and render sections.
#include <stdexcept>
#include <string>

#include "cellfile/CellDescription.h"

namespace visguide {

struct CellFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class CellFile {
  public:
    static CellDescription load(const std::string& path);
    // The same from text in memory; `source` names it in messages and in the description.
    static CellDescription fromText(const std::string& text, const std::string& source);
    static CellDescription fromJson(const nlohmann::json& doc, const std::string& source);
};

}  // namespace visguide
