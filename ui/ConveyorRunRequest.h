#pragma once
// ConveyorRunRequest: the Conveyor page's settings for one live run of the picking cell
// (PickingCell, issue 6), as the operator typed them, plus how fast to play it. `problem()`
// refuses a bad setting on the GUI thread with the same limits the engine enforces, so the
// operator gets the message at once instead of after the cell has been built.
#include <QString>
#include <memory>

#include "cell/PickingCell.h"
#include "cellfile/CellDescription.h"

namespace visguide::ui {

struct ConveyorRunRequest {
    int parts = 40;
    unsigned seed = 1;
    double belt_speed_mm_s = 100;
    double touching_share = 0.2;  // 0..1
    bool clear_grip_test = true;
    ServoStructure servo = ServoStructure::EndpointOpenLoop;
    double calib_error_mm = 0;
    // Playback: 1 plays the run at the belt's own pace (real time), k > 1 k times faster,
    // 0 as fast as the simulation goes.
    double pace = 0;
    // The cell to run: the Studio's own (StudioSession::cellDescription); null runs the built-in
    // sample cell (samples/cell/cell.json).
    std::shared_ptr<const CellDescription> cell;

    // Why the run cannot start, empty when it can.
    QString problem() const;
    // The engine's configuration; callbacks are left for the job to fill in.
    PickingCellConfig cellConfig() const;
};

}  // namespace visguide::ui
