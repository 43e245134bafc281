#include "ConveyorFrameBuilder.h"

#include <QCoreApplication>

#include "ImageConvert.h"
#include "cell/SampleCell.h"
#include "grasp/FingerPrint.h"
#include "grasp/GraspFrames.h"

namespace visguide::ui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("ConveyorFrameBuilder", text); }
}  // namespace

ConveyorFrameBuilder::ConveyorFrameBuilder(const SampleCell& cell, Calibration calib_believed,
                                           bool clear_grip_test)
    : cell_(cell), calib_(std::move(calib_believed)), clear_grip_test_(clear_grip_test) {}

ConveyorFrame ConveyorFrameBuilder::build(const CellEvent& ev) const {
    ConveyorFrame f;
    f.t_s = ev.t_s;
    f.tally = ev.tally;
    if (!ev.image.empty()) f.image = ImageConvert::toQImage(ev.image);
    f.instances = int(ev.instances.size());
    for (size_t i = 0; i < ev.instances.size(); ++i) {
        const Instance& inst = ev.instances[i];
        const int grip = i < ev.grips.size() ? ev.grips[i] : -2;
        CameraOverlay::Instance o;
        o.uv_obj = QPointF(inst.u, inst.v);
        o.angle_deg = inst.angle_deg;
        o.picked = grip >= 0;
        o.blocked = grip == -1;
        const QString head = QStringLiteral("%1 %2")
                                 .arg(QString::fromStdString(inst.model))
                                 .arg(inst.score, 0, 'f', 2);
        if (grip >= 0)
            o.label =
                head + (clear_grip_test_ ? tr(" grip %1") : tr(" grip %1 unchecked")).arg(grip + 1);
        else if (grip == -1)
            o.label = head + tr(" no clear grip");
        else
            o.label = head + tr(" tracked");  // decided on an earlier image
        f.overlay.instances.push_back(o);
        if (grip == -1) ++f.no_clear_grip;
        if (grip < 0) continue;
        ++f.with_grip;
        // The chosen grip's fingerprints where the cell will put them, seen as the cell sees.
        try {
            const TaughtClass& tc = cell_.taught(inst.model);
            const Grip& g = tc.grips.at(size_t(grip));
            const Eigen::Vector2d uv(inst.u, inst.v);
            const Location X_vis_obj =
                instanceObjectFrame(g.gs, calib_.pixelToVis(uv),
                                    calib_.pixelAngleToVisDeg(uv, inst.angle_deg), inst.scale);
            for (const FingerQuad& q : projectFingers(fingerprintsInVis(g, X_vis_obj), calib_)) {
                CameraOverlay::Finger fo;
                for (const auto& c : q.uv) fo.corners_px << QPointF(c.x(), c.y());
                // Unchecked (no clear-grip test) fingers are drawn grey: nobody looked.
                fo.clear = clear_grip_test_;
                fo.visible = clear_grip_test_;
                fo.background = -1;  // the cell tests on a window; its fractions are not kept
                f.overlay.fingers.push_back(fo);
            }
        } catch (const std::exception&) {
            // A class or grip the cell does not know: the label still says which grip.
        }
    }
    return f;
}

}  // namespace visguide::ui
