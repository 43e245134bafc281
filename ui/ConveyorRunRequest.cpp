#include "ConveyorRunRequest.h"

#include <QCoreApplication>
#include <cmath>

namespace visguide::ui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("ConveyorRunRequest", text); }
}  // namespace

QString ConveyorRunRequest::problem() const {
    // The limits of PickingCell, Conveyor and PartArrivalGenerator (they check again).
    if (parts < 1 || parts > 1000000)
        return tr("Parts must be between 1 and 1000000, got %1.").arg(parts);
    if (!(belt_speed_mm_s > 0 && belt_speed_mm_s <= 2000))
        return tr("Belt speed must be above 0 and at most 2000 mm/s, got %1 mm/s.")
            .arg(belt_speed_mm_s);
    if (!(touching_share >= 0 && touching_share <= 1))
        return tr("Touching share must be between 0 and 1, got %1.").arg(touching_share);
    if (!(calib_error_mm >= 0 && calib_error_mm <= 50))
        return tr("Calibration error must be between 0 and 50 mm, got %1 mm.").arg(calib_error_mm);
    if (!(pace >= 0) || !std::isfinite(pace))
        return tr("Playback pace must be 0 (fast) or positive, got %1.").arg(pace);
    return {};
}

PickingCellConfig ConveyorRunRequest::cellConfig() const {
    PickingCellConfig cfg;
    cfg.parts = parts;
    cfg.seed = seed;
    cfg.belt_speed_mm_s = belt_speed_mm_s;
    cfg.touching_share = touching_share;
    cfg.clear_grip_test = clear_grip_test;
    cfg.servo = servo;
    cfg.calib_error_mm = calib_error_mm;
    return cfg;
}

}  // namespace visguide::ui
