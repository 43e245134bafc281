#pragma once
// StudioCell: the simulated cell behind the Studio, as engine objects made from a cell
// description (by default the built-in sample cell, samples/cell/cell.json, the same one `visguide
// run` uses; visguide-studio --cell FILE gives another): its robot with the parallel gripper and
// TOOL, the table scene at the cell's table z, and camera "cam1" looking down on it. The session
// owns one; a worker thread (calibration) works on a copy, never on the session's.
#include <memory>

#include "camera/CameraModel.h"
#include "camera/RenderSettings.h"
#include "camera/SceneRenderer.h"
#include "cellfile/CellDescription.h"
#include "robot/SimulatedController.h"
#include "scene/Scene.h"

namespace visguide::ui {

struct StudioCell {
    explicit StudioCell(const CellDescription& description);
    StudioCell(const StudioCell& other);

    CellDescription description;
    CameraModel camera;
    RenderSettings render;
    std::shared_ptr<Scene> scene;
    std::unique_ptr<SimulatedController> robot;

    // The picture the camera takes of the table as it is now (fingers out of the way).
    cv::Mat grab() const;
    // Where the robot waits: outside the field of view, tool up (the description's robot.safe).
    Location safeLocation() const { return description.X_base_safe; }
};

}  // namespace visguide::ui
