#pragma once
// SampleCell: the simulated conveyor cell of issue 6 and its taught part classes.
//
// The cell itself (robot and TOOL, table, camera, lighting, belt, gripper) is a CellDescription:
// by default the built-in sample cell, samples/cell/cell.json (sampleCellDescription()); `run
// --cell FILE` gives another. In the sample cell the belt runs along +y through x = 450 at table
// height 0; the camera, CameraModel::downLooking(450, 0, 0, 800, 0.25), sees y in [-128, 128];
// the robot (Cobra s800, TOOL 150 mm below the flange) picks in a window from y = 0 to y = 450
// (PickingCellConfig::window), which starts in the downstream half of the view so that a grasp
// can also be seen by the camera (ECL keeps to y <= 108).
//
// Without a model database the classes are made here the way an operator would: a recognition
// model trained from one rendered image of the part alone (ShapeModel::train), and each grip
// taught through the paper's Fig. 4 math (teachGraspStyle) from a pt.rob built where the
// operator would put the gripper on that part: across a strip, on a hole, fingers clear of the
// rest of the part, with the cell's gripper (opening, fingers, safety margin). `provenance` says
// so.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "calib/Calibration.h"
#include "camera/CameraModel.h"
#include "camera/RenderSettings.h"
#include "cellfile/CellDescription.h"
#include "geometry/Location.h"
#include "grasp/Grip.h"
#include "robot/ScaraModel.h"
#include "scene/PartShape.h"
#include "vision/ShapeModel.h"

namespace visguide {

struct TaughtClass {
    std::string name;
    std::shared_ptr<const PartShape> shape;
    ShapeModel model;
    MultipleFingerprintModel grips;
    // Ground truth for scoring: where each grip puts the tool relative to the part's own frame
    // (the pose the operator taught), X_part_tool.
    std::vector<Location> X_part_tool;
};

// A class brought from outside (a model database): its recognition model and grips as taught.
struct ClassSpec {
    std::string name;
    ShapeModel model;
    MultipleFingerprintModel grips;
};

struct SampleCell {
    // What the cell is; the members below are made from it (camera, table_z, robot, TOOL,
    // render) so that the run time reads them as it always has.
    CellDescription description;
    CameraModel camera;
    Calibration calib;  // the correct to.cam, fitted from point pairs
    double table_z = 0;
    double calib_plane_z = 0;  // the calibration target's face: the parts' top face
    ScaraModel robot;
    Location X_flange_tool;
    RenderSettings render;
    std::vector<TaughtClass> classes;
    std::string provenance;

    const TaughtClass& taught(const std::string& name) const;

    // Builds the cell and teaches `class_names` (from PartLibrary). Throws
    // std::invalid_argument for an unknown class and std::runtime_error when training fails.
    static SampleCell build(const CellDescription& cell,
                            const std::vector<std::string>& class_names);
    // The same on the built-in sample cell (sampleCellDescription()).
    static SampleCell build(const std::vector<std::string>& class_names);

    // The same cell with classes from a model database. Their part geometry for the simulated
    // belt comes from PartLibrary (std::invalid_argument for a class it does not know); the
    // ground truth X_part_tool of each grip is found by locating the part, laid at a known pose,
    // with its own model and applying the grip through the correct calibration.
    static SampleCell fromClasses(const CellDescription& cell, const std::vector<ClassSpec>& specs,
                                  const std::string& provenance);
    static SampleCell fromClasses(const std::vector<ClassSpec>& specs,
                                  const std::string& provenance);

    // A calibration like `calib` but off by `error_mm` in the base plane (along (1, 1)/sqrt 2),
    // as if the camera had been knocked after calibration and teaching.
    static Calibration shiftedCalibration(const Calibration& calib, double error_mm);
};

}  // namespace visguide
