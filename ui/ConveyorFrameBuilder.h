#pragma once
// ConveyorFrameBuilder: turns the cell's image event into what the camera view draws: the frame
// as a QImage (a deep copy), every located instance with its class and score, and per instance
// the grip the clear-grip test chose on this image, its fingerprints projected into the image
// the way the cell saw them (through the calibration the cell believes, with its error if one
// was set), or a "no clear grip" cross. Runs on the worker thread, so the GUI only paints.
#include "ConveyorFrame.h"
#include "calib/Calibration.h"

namespace visguide {
struct SampleCell;
}

namespace visguide::ui {

class ConveyorFrameBuilder {
  public:
    // `cell` must outlive the builder. `calib_believed` is the run's to.cam (SampleCell::
    // shiftedCalibration by the run's calibration error). Without the clear-grip test the cell
    // takes grip 1 unchecked, and the labels say so.
    ConveyorFrameBuilder(const SampleCell& cell, Calibration calib_believed, bool clear_grip_test);

    // `ev` must be an image event.
    ConveyorFrame build(const CellEvent& ev) const;

  private:
    const SampleCell& cell_;
    Calibration calib_;
    bool clear_grip_test_;
};

}  // namespace visguide::ui
