#pragma once
// ConveyorFrame and ConveyorGrasp: what a live conveyor run sends to the GUI thread, as Qt
// values that own their data (the camera image is deep-copied out of the run's cv::Mat, which the
// run reuses), so they can travel through queued signals.
#include <QImage>
#include <QMetaType>
#include <QString>

#include "CameraOverlay.h"
#include "cell/CellEvent.h"

namespace visguide::ui {

struct ConveyorFrame {
    QImage image;
    CameraOverlay overlay;  // the instances found, the chosen grip's fingerprints, "no clear grip"
    double t_s = 0;         // belt time of the image
    int instances = 0;
    int with_grip = 0;      // a clear grip chosen on this image
    int no_clear_grip = 0;  // tested on this image, none clear
    CellTally tally;        // running counts at this image
};

struct ConveyorGrasp {
    double t_s = 0;
    int part_id = 0;
    QString class_name;
    int grip_number = 0;  // from 1, as the operator numbers grips
    QString outcome;      // "picked", "collision", "grasp_failed", "false_track", "repeat"
    double grasp_error_mm = 0;
    CellTally tally;
};

}  // namespace visguide::ui

Q_DECLARE_METATYPE(visguide::ui::ConveyorFrame)
Q_DECLARE_METATYPE(visguide::ui::ConveyorGrasp)
Q_DECLARE_METATYPE(visguide::CellTally)
