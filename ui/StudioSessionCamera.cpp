// StudioSession's real-image half (issue 10): the camera feed, the camera's calibration, the
// region of interest and training from a photograph. Every rule is the core's: images come
// through CameraFeed (the core's ImageSource classes), meet the calibration in CalibratedImages,
// are planned by PickPlanner and trained by ShapeModel::train, as in the command line.
#include <QFileInfo>
#include <QTimer>
#include <QUndoStack>
#include <opencv2/imgproc.hpp>

#include "FingerNumbering.h"
#include "ImageConvert.h"
#include "StudioCell.h"
#include "StudioPicking.h"
#include "StudioSession.h"
#include "calib/CalibratedImages.h"
#include "commands/SetRegionOfInterestCommand.h"
#include "commands/TrainClassCommand.h"
#include "grasp/FingerPrint.h"
#include "grasp/GraspFrames.h"
#include "picking/PickPlanner.h"
#include "store/ModelDatabase.h"
#include "vision/BeltRegion.h"
#include "vision/BlobAnalyzer.h"
#include "vision/Segmenter.h"
#include "vision/ShapeModel.h"

namespace visguide::ui {

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
std::string ss(const QString& s) { return s.toStdString(); }
// The database name of the real camera's calibration, beside the simulated cell's "cam1".
const char* const kCameraCalibration = "camera";
}  // namespace

// --- the feed ----------------------------------------------------------------------------------

bool StudioSession::openFeed(const QString& what, const std::function<void(CameraFeed&)>& open) {
    setLive(false);
    try {
        open(*feed_);
    } catch (const std::exception& e) {
        refuse(tr("Cannot open %1: %2").arg(what, e.what()));
        return false;
    }
    run_.clear();
    showRealFrame();
    emit cameraSourceChanged();  // after the frame: views read its label and problem
    if (!camera_calib_)
        emit message(tr("%1 open. No calibration for real images: File > Load camera "
                        "calibration... (a `visguide calibrate` YAML) to locate and train.")
                         .arg(feedLabel()));
    else
        emit message(tr("%1 open.").arg(feedLabel()));
    return true;
}

bool StudioSession::openImage(const QString& path) {
    return openFeed(tr("image"), [&](CameraFeed& f) { f.openImage(ss(path)); });
}

bool StudioSession::openFolder(const QString& folder) {
    return openFeed(tr("folder"), [&](CameraFeed& f) { f.openFolder(ss(folder)); });
}

bool StudioSession::openVideo(const QString& path) {
    return openFeed(tr("video"), [&](CameraFeed& f) { f.openVideo(ss(path)); });
}

bool StudioSession::openCamera(int index) {
    return openFeed(tr("camera %1").arg(index), [&](CameraFeed& f) { f.openCamera(index); });
}

void StudioSession::useSimulatedCell() {
    setLive(false);
    if (!feed_->isOpen()) return;
    feed_->close();
    real_grey_.release();
    frame_problem_.clear();
    pick_fingers_.clear();
    run_.clear();
    emit cameraSourceChanged();
    refreshImage();
    emit message(tr("The camera view shows the simulated cell."));
}

QString StudioSession::feedLabel() const {
    if (!feed_->isOpen()) return {};
    const QString file = QFileInfo(qs(feed_->label())).fileName();
    const QString label = file.isEmpty() ? qs(feed_->label()) : file;
    switch (feed_->kind()) {
        case FeedKind::Folder:
            return tr("%1 (%2 of %3)").arg(label).arg(feed_->index() + 1).arg(feed_->count());
        case FeedKind::Video:
        case FeedKind::Camera:
            return tr("%1, frame %2").arg(qs(feed_->name())).arg(feed_->index());
        default:
            return label;
    }
}

bool StudioSession::nextFrame() {
    if (!feed_->isOpen()) return false;
    bool moved = false;
    try {
        moved = feed_->next();
    } catch (const std::exception& e) {
        // A folder moves past a bad file; a stream has stopped.
        if (feed_->isStream()) setLive(false);
        refuse(tr("Frame %1: %2").arg(feed_->index()).arg(e.what()));
        emit cameraSourceChanged();
        return false;
    }
    if (!moved) {
        if (isLive()) {
            setLive(false);
            emit message(tr("%1: the last frame.").arg(qs(feed_->name())));
        }
        return false;
    }
    showRealFrame();
    emit cameraSourceChanged();  // after the frame: views read its label and problem
    return true;
}

bool StudioSession::previousFrame() {
    try {
        if (!feed_->previous()) return false;
    } catch (const std::exception& e) {
        refuse(tr("Image %1: %2").arg(feed_->index() + 1).arg(e.what()));
        emit cameraSourceChanged();
        return false;
    }
    showRealFrame();
    emit cameraSourceChanged();  // after the frame: views read its label and problem
    return true;
}

void StudioSession::setLive(bool on, int interval_ms) {
    on = on && feed_->isStream();
    if (on == isLive()) return;
    if (on)
        live_->start(std::max(1, interval_ms));
    else
        live_->stop();
    emit liveChanged(on);
}

bool StudioSession::isLive() const { return live_ && live_->isActive(); }

// --- the frame ---------------------------------------------------------------------------------

void StudioSession::showRealFrame() {
    const cv::Mat& raw = feed_->frame();
    frame_problem_.clear();
    real_grey_.release();
    if (!camera_calib_) {
        frame_problem_ = tr("no calibration for real images (File > Load camera calibration...)");
    } else {
        try {
            real_grey_ = (*camera_images_)(raw);  // size and region checked, lens undone
        } catch (const std::exception& e) {
            frame_problem_ = qs(e.what());
        }
    }
    image_ = ImageConvert::toQImage(real_grey_.empty() ? raw : real_grey_);
    planRealFrame();
    emit imageChanged();
    refreshClearGrip();
}

cv::Mat StudioSession::roiMaskFor(const Calibration& c, cv::Size size) const {
    return CalibratedImages(c).roiMask(size);
}

void StudioSession::planRealFrame() {
    run_.clear();
    pick_fingers_.clear();
    mask_.release();
    normalized_.release();
    if (real_grey_.empty()) return;
    try {
        const cv::Mat roi = camera_images_->roiMask(real_grey_.size());
        const std::vector<PartClassRecord> classes = db_->loadAll();
        if (classes.empty()) {  // nothing to locate: the segmentation still shows
            // In the region training and locating will use (a table found by itself included).
            const Segmentation seg = Segmenter().segment(real_grey_, beltRegionOr(roi, real_grey_));
            mask_ = seg.mask;
            normalized_ = seg.normalized;
            edge_share_ = seg.edge_share;
            return;
        }
        // Every class is installed, as `visguide locate` does: a class trained from this image
        // is located before it has a grip ("no grip").
        if (!planner_)
            planner_ = std::make_unique<PickPlanner>(camera_images_->calibration(), classes,
                                                     StudioPicking::settings(*cell_->robot));
        const PickPlan plan = planner_->plan(real_grey_, roi);
        mask_ = plan.segmentation.mask;
        normalized_ = plan.segmentation.normalized;
        edge_share_ = plan.segmentation.edge_share;
        for (const InstancePlan& ip : plan.instances) {
            run_.push_back(StudioPicking::toRunInstance(ip));
            if (ip.chosen < 0) continue;
            // The chosen grip's fingerprints where the robot would put them.
            const GripPlan& g = ip.grips[size_t(ip.chosen)];
            for (const PartClassRecord& r : classes) {
                if (r.name != ip.instance.model || size_t(g.number) > r.grips.size()) continue;
                const Grip& grip = r.grips[size_t(g.number) - 1];
                const auto quads = projectFingers(fingerprintsInVis(grip, g.X_vis_obj),
                                                  camera_images_->calibration());
                for (size_t i = 0; i < quads.size(); ++i) {
                    CameraOverlay::Finger f;
                    for (const auto& c : quads[i].uv) f.corners_px << QPointF(c.x(), c.y());
                    f.clear = true;
                    f.visible =
                        i < g.clearance.fingers.size() ? g.clearance.fingers[i].visible : true;
                    f.background = i < g.clearance.fingers.size()
                                       ? g.clearance.fingers[i].background_fraction
                                       : -1;
                    pick_fingers_.push_back(f);
                }
            }
        }
    } catch (const std::exception& e) {
        frame_problem_ = qs(e.what());
        run_.clear();
        pick_fingers_.clear();
    }
}

// --- the camera's calibration -------------------------------------------------------------------

void StudioSession::setCameraCalibration(const std::optional<Calibration>& c) {
    std::unique_ptr<CalibratedImages> images;
    if (c)
        images =
            std::make_unique<CalibratedImages>(*c);  // throws for a lens that does not validate
    camera_calib_ = c;
    camera_images_ = std::move(images);
    planner_.reset();
}

bool StudioSession::loadCameraCalibration(const QString& path) {
    try {
        const Calibration c = Calibration::load(ss(path));
        setCameraCalibration(c);
        if (!db_->isReadOnly()) db_->saveCalibration(kCameraCalibration, c.toYaml());
    } catch (const std::exception& e) {
        refuse(tr("Cannot load the camera calibration %1: %2").arg(path, e.what()));
        return false;
    }
    if (showsRealImage()) showRealFrame();  // before the views ask what the frame's problem is
    emit calibrationChanged();
    QString scale;
    try {
        scale = tr("%1 mm/px").arg(camera_calib_->mmPerPixel(), 0, 'f', 4);
    } catch (const std::exception&) {  // a homography with no image size or pairs to read it at
        scale = tr("scale read per pixel");
    }
    emit message(tr("Camera calibration %1 loaded (%2%3).")
                     .arg(QFileInfo(path).fileName(), scale)
                     .arg(camera_calib_->lens ? tr(", with its lens") : QString()));
    return true;
}

std::optional<Calibration> StudioSession::viewCalibration() const {
    if (showsRealImage()) return camera_calib_;
    return calib_;
}

std::optional<Calibration> StudioSession::imageCalibration() const {
    if (showsRealImage() && camera_images_) return camera_images_->calibration();
    return viewCalibration();
}

bool StudioSession::saveViewCalibration(const QString& path, QString* error) {
    const std::optional<Calibration> c = viewCalibration();
    if (!c) {
        if (error) *error = tr("no calibration for real images is loaded");
        return false;
    }
    try {
        c->save(ss(path));
    } catch (const std::exception& e) {
        if (error) *error = qs(e.what());
        return false;
    }
    emit message(tr("Calibration saved to %1").arg(path));
    return true;
}

// --- the region of interest ---------------------------------------------------------------------

RegionOfInterest StudioSession::regionOfInterest() const {
    const std::optional<Calibration> c = viewCalibration();
    if (!c) return RegionOfInterest();
    // The camera's region is stored in its source pixels and drawn on the calibrated image,
    // whose calibration holds it mapped (a whole image stays whole here: the view's footprint
    // is not the operator's region).
    if (showsRealImage() && camera_images_ && !c->roi.isWholeImage())
        return camera_images_->calibration().roi;
    return c->roi;
}

bool StudioSession::setRegionOfInterest(const RegionOfInterest& roi) {
    const std::optional<Calibration> c = viewCalibration();
    if (!c) {
        refuse(
            tr("Load the camera's calibration first: the region of interest is stored with "
               "it."));
        return false;
    }
    const RegionOfInterest before = regionOfInterest();
    if (roi == before) return true;
    const QImage& shown = image_;
    try {
        if (!roi.isWholeImage()) roi.requireInside(shown.width(), shown.height());
        // Drawn on a rectified view, it is stored in the camera image's pixels: it must lie in
        // what the camera saw.
        if (showsRealImage() && camera_images_ && camera_images_->rectifies() &&
            !roi.isWholeImage()) {
            const Calibration& source = camera_images_->sourceCalibration();
            camera_images_->toSource(roi).requireInside(source.image_width, source.image_height);
        }
        // The segmenter needs belt inside to fit on: the engine says when it is too small.
        if (!roi.isWholeImage()) {
            const cv::Mat grey = showsRealImage() ? real_grey_ : cell_->grab();
            if (!grey.empty()) (void)Segmenter().segment(grey, roi.mask(grey.cols, grey.rows));
        }
    } catch (const std::exception& e) {
        refuse(tr("Region of interest refused: %1").arg(e.what()));
        return false;
    }
    undo_->push(new SetRegionOfInterestCommand(this, showsRealImage(), before, roi));
    return true;
}

void StudioSession::applyRegionOfInterest(bool camera, const RegionOfInterest& roi) {
    try {
        if (camera) {
            if (!camera_calib_) return;
            Calibration c = *camera_calib_;
            c.roi = camera_images_ ? camera_images_->toSource(roi) : roi;
            setCameraCalibration(c);
            if (!db_->isReadOnly()) db_->saveCalibration(kCameraCalibration, c.toYaml());
        } else {
            calib_.roi = roi;
            if (!db_->isReadOnly()) db_->saveCalibration("cam1", calib_.toYaml());
        }
    } catch (const std::exception& e) {
        refuse(tr("Cannot store the region of interest: %1").arg(e.what()));
        return;
    }
    if (camera == showsRealImage()) refreshImage();  // located again inside the new region
    emit calibrationChanged();
    emit message(roi.isWholeImage()
                     ? tr("Region of interest cleared: the whole image is looked at.")
                     : tr("Region of interest %1 (%2 px^2), saved with the calibration.")
                           .arg(qs(roi.toString()))
                           .arg(roi.area(), 0, 'f', 0));
}

// --- training from the image ---------------------------------------------------------------------

bool StudioSession::trainClassFromBox(const QString& name, const QRect& box) {
    TrainingSelection selection;  // `visguide train --roi X,Y,W,H`
    selection.has_rect = true;
    selection.rect = cv::Rect(box.x(), box.y(), box.width(), box.height());
    return trainClass(name, selection, tr("the box"));
}

bool StudioSession::trainClassAt(const QString& name, QPointF uv) {
    TrainingSelection selection;  // `visguide train --at U,V`
    selection.has_at = true;
    selection.at = cv::Point2d(uv.x(), uv.y());
    return trainClass(name, selection,
                      tr("the part at (%1, %2)").arg(uv.x(), 0, 'f', 0).arg(uv.y(), 0, 'f', 0));
}

bool StudioSession::trainClass(const QString& name_in, const TrainingSelection& selection_in,
                               const QString& what) {
    const QString name = name_in.trimmed();
    if (name.isEmpty() || name.size() > 64) {
        refuse(tr("Name the class (1 to 64 characters) before training it."));
        return false;
    }
    if (!showsRealImage()) {
        refuse(
            tr("Training from the camera works on a real image: open one (File > Open "
               "image...)."));
        return false;
    }
    if (real_grey_.empty()) {
        refuse(tr("Cannot train from this image: %1").arg(frame_problem_));
        return false;
    }
    PartClassRecord after;
    std::optional<PartClassRecord> before;
    try {
        TrainingSelection selection = selection_in;
        selection.roi = camera_images_->roiMask(real_grey_.size());  // never a part outside it
        const ShapeModel model = ShapeModel::train(ss(name), real_grey_, Segmenter(), selection);
        before = db_->loadClass(ss(name));
        if (before) after = *before;
        after.name = ss(name);
        after.model_json = model.toJson();
        QString area = tr("%1 px^2").arg(model.area(), 0, 'f', 0);
        try {
            const double mm = camera_images_->calibration().mmPerPixel();
            area = tr("%1 mm^2").arg(model.area() * mm * mm, 0, 'f', 1);
        } catch (const std::exception&) {  // a homography read per pixel: no one scale
        }
        emit message(
            tr("Trained \"%1\" from %2 of %3: area %4, C at (%5, %6) px, symmetry %7%8")
                .arg(name, what, feedLabel(), area)
                .arg(model.trainedOrigin().x, 0, 'f', 1)
                .arg(model.trainedOrigin().y, 0, 'f', 1)
                .arg(model.isRound() ? tr("round") : QString::number(model.symmetryOrder()))
                .arg(before && !before->grips.empty()
                         ? tr("; its %1 grip(s) kept").arg(before->grips.size())
                         : QString()));
    } catch (const std::exception& e) {
        refuse(tr("Cannot train \"%1\" from %2: %3").arg(name, what, e.what()));
        return false;
    }
    undo_->push(new TrainClassCommand(this, before, after));
    return true;
}

void StudioSession::applyClassRecord(const QString& name,
                                     const std::optional<PartClassRecord>& record) {
    try {
        if (record)
            db_->saveClass(*record);  // a new model; the grips as they were
        else
            db_->removeClass(ss(name));
    } catch (const std::exception& e) {
        refuse(tr("Cannot store class \"%1\": %2").arg(name, e.what()));
    }
    emit libraryChanged();
}

}  // namespace visguide::ui
