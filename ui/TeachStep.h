#pragma once
// TeachStep: where the operator is in the paper's section 4 teaching procedure (Fig. 4), in the
// paper's order, which is also the order the buttons are used: Place part (1), jog (2), CLOSE (3),
// HERE (4), then "Teach grip" does 5 to 12 and stores the grip (13, section 5). The step named is
// the next one to do; every step before it is done, ticked by the action that did it.
#include <QString>

namespace visguide::ui {

enum class TeachStep {
    PlacePart,     // 1. place the part in the field of view: it is a blob
    JogToGrasp,    // 2. jog with the gripper open to the grasping location
    CloseGripper,  // 3. CLOSEI, OPENI, CLOSEI (eliminates part dragging)
    RecordHere,    // 4. HERE pt.rob
    MoveAway,      // 5. OPENI, DEPARTS 100, MOVE safe       ("Teach grip" from here on)
    VisionPoint,   // 6. to.cam[cam] : pt.vis = pt.rob
    DecomposePt,   // 7. DECOMPOSE arr.pt[] = pt.vis
    Locate,        // 8. VLOCATE the blob: vis.loc, C with null orientation
    DecomposeC,    // 9. DECOMPOSE arr.c[] = vis.loc
    Offsets,       // 10. x_off, y_off
    Height,        // 11. z_off
    Rotation,      // 12. grip.par, rot_rz, rz_off
    Store,         // 13. section 5 step 2: the grip (Gs_m + FGP_m) into the database
    Done,
};

inline int teachStepCount() { return static_cast<int>(TeachStep::Done) + 1; }

QString teachStepTitle(TeachStep step);
// What the operator should do next while in `step`.
QString teachStepHint(TeachStep step);

}  // namespace visguide::ui
