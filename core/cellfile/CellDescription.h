#pragma once
// CellDescription: one simulated (or real) cell as a cell file describes it (samples/cell/
// cell.json, read by CellFile): the robot and its TOOL, the table, the camera, the belt, the
// lighting and the gripper. The command line (`run`, the --tool and --robot defaults), the Studio,
// the benchmarks and CameraRig all take their cell from one of these; the built-in sample cell
// (sampleCellDescription()) is cell.json's own text, compiled in.
//
// Frames as in the README: X_flange_tool is V+'s TOOL, X_base_safe the tool location where the
// robot waits out of the camera's view.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "camera/CameraModel.h"
#include "camera/CameraRig.h"
#include "camera/RenderSettings.h"
#include "camera/SceneFile.h"
#include "geometry/Location.h"
#include "robot/ParallelGripper.h"
#include "robot/ScaraModel.h"

namespace visguide {

struct Scene;

// The belt: where parts come from and how they travel (base frame, mm).
struct BeltDescription {
    double speed_mm_s = 100;                   // the speed `run` uses unless told otherwise
    Eigen::Vector2d direction_base{0.0, 1.0};  // travel direction (unit)
    double counts_per_mm = 20;                 // encoder resolution
    double lateral_centre_mm = 450;            // the belt's centre line, across the travel
    double width_mm = 150;                     // lateral span the parts' centres may use
    double entry_along_mm = -170;              // along-travel coordinate of the entry line
};

// The gripper on the tool: the hardware (fingers, stroke, finger size) and the settings a grip
// is taught with unless the operator changes them (opening, safety margin).
struct GripperDescription {
    int fingers = 2;
    double max_stroke_mm = 50;
    double finger_width_mm = 4;   // along the closing axis
    double finger_height_mm = 8;  // across it
    double opening_mm = 18;
    double safety_margin_mm = 1;

    // The robot's parallel gripper (stroke and finger size).
    ParallelGripper parallelGripper() const;
};

struct CellDescription {
    std::string source;  // the file it was read from (messages, provenance)

    std::string robot_model = "cobra-s800";  // a row of scaraModels()
    Location X_flange_tool;                  // V+ TOOL
    Location X_base_safe;                    // where the robot waits, out of view

    SceneCamera camera;                       // pose, intrinsics, image size; camera.table_z
    std::string polarity = "dark-on-bright";  // the render preset
    RenderSettings render;
    BeltDescription belt;
    GripperDescription gripper;

    double tableZ() const { return camera.table_z; }
    const ScaraModel& robot() const { return scaraModel(robot_model); }
    CameraModel cameraModel() const { return camera.model(); }
    // The cell's camera as the paper's cam index "cam1", simulated over `scene` with the cell's
    // lighting. Throws std::invalid_argument for a null scene.
    CameraRig cameraRig(std::shared_ptr<const Scene> scene) const;
};

}  // namespace visguide
