#pragma once
// PickingCell: the conveyor run time of issue 6 on the simulated cell. Parts arrive on the belt
// (PartArrivalGenerator), the camera takes an image on every encoder trigger, vision locates
// the instances and tests their grips on the foreground mask (clear-grip test; CellVision, in
// this process or through the vision server),
// the tracker keeps one track per part with its pose carried by the belt, and the robot picks
// on the fly: interception planned inside the workspace window, a joint move to the approach
// point, look-and-move servoing (EOL or ECL) down to the grasp, close, depart, place in the
// class's bin. At every grasp the scene referee (FingerCollisionCheck) says whether a finger
// came down on another part, and the grasp error is measured against the part's true pose.
#include <functional>
#include <map>
#include <string>

#include "cell/CellEvent.h"
#include "cell/CellVision.h"
#include "cell/InterceptionPlanner.h"
#include "cell/LookAndMoveServo.h"
#include "cell/RunReport.h"
#include "cell/SampleCell.h"
#include "cell/WorldErrors.h"

namespace visguide {

// Where a run is, for PickingCellConfig::heartbeat.
enum class RunStage {
    LayingOut,  // the set-up: the parts laid out on the belt (share of cfg.parts)
    Running,    // the run: the share of the belt time until the last part has gone past
};

struct PickingCellConfig {
    int parts = 100;
    unsigned seed = 1;
    double belt_speed_mm_s = 100;
    double touching_share = 0.2;
    bool clear_grip_test = true;
    ServoStructure servo = ServoStructure::EndpointOpenLoop;
    double calib_error_mm = 0;  // to.cam off by this at run time
    // The world as built departs from the controller's calibration and arm model by these: the
    // images come from the true camera, the tool goes where the true arm puts it.
    CameraError camera_error;
    RobotError robot_error;
    double rate_per_min = 50;                 // offered arrivals
    std::map<std::string, double> class_mix;  // empty: all taught classes, equal weights
    // Along the belt (base y). Downstream to 450 mm (at most 690 mm from the base, of the
    // s800's 800 mm reach): at 100 mm/s and touching 0.25 (65 parts/min offered against ~70
    // the motion allows) a 330 mm window missed 29 of 300 parts in bursts of arrivals, 450 mm
    // 17 (550 mm: 13, near full stretch). ECL keeps its grasps inside the camera's view anyway.
    WorkspaceWindow window{0, 450};
    // An image every 180 mm of travel (0.7 of the 256 mm view along the belt): every part up to
    // 76 mm across is wholly in view in at least one image, with fewer images than at FOV/2.
    double trigger_mm = 180;
    double approach_height_mm = 25;
    double grasp_tolerance_mm = 2.0;  // farther off than this the fingers miss the part
    double close_time_s = 0.08, open_time_s = 0.05;
    double robot_speed_percent = 100;
    ServoSettings servo_settings;
    // Called now and then with the share of parts that have gone past the robot (0..1).
    std::function<void(double)> progress;
    // Called on every image and every grasp, on the thread that runs the cell (a live view).
    std::function<void(const CellEvent&)> on_event;
    // Called at every step, on the thread that runs the cell: each part laid out on the belt
    // during the set-up, each image and each decision of the robot during the run -- so that a
    // caller sees progress from the start and can stop a run of any size within milliseconds,
    // set-up included, by throwing from it (the cell has no cancel of its own). Cheap steps:
    // a caller that posts anything should throttle itself.
    std::function<void(RunStage stage, double share)> heartbeat;
};

class PickingCell {
  public:
    // Throws std::invalid_argument naming a bad setting.
    PickingCell(const SampleCell& cell, PickingCellConfig config);
    // With the run's own vision (LocalCellVision).
    RunReport run();
    // With `vision` reporting the instances of every image (e.g. the vision server's client).
    RunReport run(CellVision& vision);

  private:
    const SampleCell& cell_;
    PickingCellConfig config_;
};

}  // namespace visguide
