#include "TeachStep.h"

#include <QCoreApplication>

namespace visguide::ui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("TeachStep", text); }
}  // namespace

QString teachStepTitle(TeachStep step) {
    switch (step) {
        case TeachStep::PlacePart:
            return tr("1. Place the part (a blob)");
        case TeachStep::JogToGrasp:
            return tr("2. Jog to the grasp, gripper open");
        case TeachStep::CloseGripper:
            return tr("3. CLOSEI / OPENI / CLOSEI");
        case TeachStep::RecordHere:
            return tr("4. HERE pt.rob");
        case TeachStep::MoveAway:
            return tr("5. OPENI, DEPARTS 100, MOVE safe");
        case TeachStep::VisionPoint:
            return tr("6. to.cam[cam] : pt.vis = pt.rob");
        case TeachStep::DecomposePt:
            return tr("7. DECOMPOSE arr.pt[] = pt.vis");
        case TeachStep::Locate:
            return tr("8. VLOCATE the blob (vis.loc)");
        case TeachStep::DecomposeC:
            return tr("9. DECOMPOSE arr.c[] = vis.loc");
        case TeachStep::Offsets:
            return tr("10. x_off, y_off");
        case TeachStep::Height:
            return tr("11. z_off");
        case TeachStep::Rotation:
            return tr("12. grip.par, rot_rz, rz_off");
        case TeachStep::Store:
            return tr("13. Store the grip (Gs_m + FGP_m)");
        case TeachStep::Done:
            return tr("Grip taught");
    }
    return {};
}

QString teachStepHint(TeachStep step) {
    switch (step) {
        case TeachStep::PlacePart:
            return tr(
                "Choose a shape and click \"Place part\" (or Ctrl-click in the camera view) to "
                "put a part on the table.");
        case TeachStep::JogToGrasp:
            return tr(
                "Jog the tool over the part with the gripper open until both fingerprints are "
                "green, then lower it to the grasp height.");
        case TeachStep::CloseGripper:
            return tr(
                "Press CLOSE (Space): CLOSEI, OPENI, CLOSEI, so the part is centred without "
                "being dragged.");
        case TeachStep::RecordHere:
            return tr("Press HERE (H) to record pt.rob, the grasp location.");
        case TeachStep::MoveAway:
        case TeachStep::VisionPoint:
        case TeachStep::DecomposePt:
        case TeachStep::Locate:
        case TeachStep::DecomposeC:
        case TeachStep::Offsets:
        case TeachStep::Height:
        case TeachStep::Rotation:
        case TeachStep::Store:
            return tr(
                "Press \"Teach grip\" (Ctrl+T): OPENI, DEPARTS 100, MOVE safe, VLOCATE the "
                "blob, compute Gs_m and store it (steps 5-13).");
        case TeachStep::Done:
            return tr(
                "The grip is stored. Place another part, or jog to another grasp of this class "
                "and teach another grip.");
    }
    return {};
}

}  // namespace visguide::ui
