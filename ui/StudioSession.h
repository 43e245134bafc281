#pragma once
// StudioSession: the widget-free controller of VisGuide Studio (QGroundControl's "controller"
// layer). It owns the simulated cell -- the scene on the table, the simulated SCARA and its
// gripper, the simulated camera, the camera-robot calibration to.cam[cam] and the model
// database -- and turns every change into a signal, so views only listen and call.
// Tests drive it with QSignalSpy without any window.
//
// Pose names follow geometry/Location.h: X_base_tool is the tool's location (HERE), X_base_vis
// is to.cam[cam], X_vis_obj a located instance (vis.loc).
#include <QObject>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <QVector>
#include <array>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "CameraFeed.h"
#include "CameraOverlay.h"
#include "GripperSettings.h"
#include "TeachStep.h"
#include "calib/Calibration.h"
#include "geometry/Location.h"
#include "grasp/Grip.h"
#include "robot/RobotController.h"
#include "scene/Scene.h"
#include "store/PartClassRecord.h"

class QTimer;
class QUndoStack;

namespace visguide {
class CalibratedImages;
struct CellDescription;
class ModelDatabase;
class PickPlanner;
struct TrainingSelection;
}  // namespace visguide

namespace visguide::ui {

struct StudioCell;

// One finger's clear-grip result at the tool's current location.
struct FingerCheck {
    QPolygonF corners_px;
    double background = 0;    // fraction of background pixels under the finger, 0..1
    double clearance_mm = 0;  // distance to the nearest foreground pixel, negative when over it
    bool visible = true;      // inside the field of view
    bool clear = false;
};

// The live clear-grip test of the teach flow plus the Gs_m it implies (paper, Fig. 7: "if,
// after placing the gripper in a desired position the clear grip test is ok, the Gs_m
// parameters are automatically computed and displayed").
struct ClearGripState {
    bool clear = false;
    QVector<FingerCheck> fingers;
    std::optional<GraspStyle> gs;  // set only when clear and a blob lies under the tool
    QString reason;                // why not clear / why no Gs_m
};

// One grip the planner tried on an instance (grip number, symmetric turn), as PickPlanner
// reports it.
struct RunGripTry {
    int number = 0;  // 1-based, in the order taught
    int turn = 0;    // 0 = as located
    bool clear = false;
    bool reachable = false;
    QString reason;  // why it cannot be used (fingers numbered from 1); empty when usable
};

// One located instance on the run page and the grip chosen for it (CF).
struct RunInstance {
    QString model;
    double score = 0;
    QPointF uv;
    double angle_px_deg = 0;
    Location X_base_obj;
    int grip = 0;  // 1-based number of the chosen grip, 0 when none
    int turn = 0;
    std::optional<Location> pick;  // x_n^0 of the chosen grip
    QString why;  // when none: the first grip's reason (which finger covers what, or unreachable)
    QVector<RunGripTry> tried;
};

struct ClassSummary {
    QString name;
    QVector<Grip> grips;
};

class StudioSession : public QObject {
    Q_OBJECT
  public:
    // Opens (creating if needed) the model database at db_path and builds the simulated cell
    // from `cell` (by default the built-in sample cell, samples/cell/cell.json).
    explicit StudioSession(const QString& db_path, QObject* parent = nullptr);
    StudioSession(const QString& db_path, const CellDescription& cell, QObject* parent = nullptr);
    ~StudioSession() override;

    QUndoStack* undoStack() const { return undo_; }

    // --- the cell -------------------------------------------------------------------------
    const Scene& scene() const;
    QStringList partClassNames() const;  // what "Place part" can put down
    // Puts a part of the sample library at a planar pose (base mm, deg), one undoable step
    // (EditSceneCommand); on a part it overlaps it rests on top (PartStacking). Returns its id.
    int placePart(const QString& shape_name, double x_mm, double y_mm, double theta_deg);
    // The topmost part whose outline holds pixel uv of the simulated camera, 0 when none (or a
    // real image is shown).
    int partAt(QPointF uv) const;
    // The parts as given (what EditSceneCommand and a drag in progress call; no undo step). The
    // teach flow goes back to jogging to the grasp: a HERE on the old scene is stale.
    void applyParts(const std::vector<ScenePart>& parts);
    // Places it under the camera centre, where the operator would put it first.
    int placePartInView(const QString& shape_name, double theta_deg = 0);
    void clearParts();      // undoable
    void loadSampleCell();  // the starting cell: a few parts, the tool in view (a reload: undoable)
    // A random scene of `count` parts of the classes, some touching, for the run page (undoable).
    void randomScene(int count, unsigned seed, int touching_pairs = 1);
    // The database's classes the sample library can draw, else all the library's parts.
    std::vector<std::string> drawableClassNames() const;

    // --- the camera -----------------------------------------------------------------------
    QImage cameraImage() const { return image_; }
    CameraOverlay overlay() const;
    std::optional<QPointF> pixelToBase(QPointF uv) const;  // on the table plane, via to.cam
    QPointF baseToPixel(QPointF xy) const;

    // --- real images (issue 10) -------------------------------------------------------------
    // The camera view shows the simulated cell, or a real source read by the core's image
    // sources (CameraFeed): a photograph, a folder of them, a video file or a camera. Each frame
    // goes through the camera's calibration (calib/CalibratedImages: size and region checked,
    // lens undone), then PickPlanner -- the planning `visguide locate` does -- draws the located
    // instances and their chosen grips over it. Each open* returns false with a one-line refusal
    // and leaves the view as it was when the source cannot be had.
    bool openImage(const QString& path);
    bool openFolder(const QString& folder);
    bool openVideo(const QString& path);
    bool openCamera(int index);
    void useSimulatedCell();  // back to the simulated camera; a stream stops
    bool showsRealImage() const { return feed_->isOpen(); }
    FeedKind feedKind() const { return feed_->kind(); }
    QString feedLabel() const;  // what the frame shown came from, "" for the simulated cell
    int frameIndex() const { return feed_->index(); }  // 0-based
    int frameCount() const { return feed_->count(); }  // -1 when not known (video, camera)
    // A folder's next / previous image, a stream's next frame; false at the end.
    bool nextFrame();
    bool previousFrame();
    // Camera and video: frames grabbed by a timer every interval_ms until stopped or the video
    // ends.
    void setLive(bool on, int interval_ms = 100);
    bool isLive() const;
    // Why the frame shown is not located (no calibration for real images, an image the
    // calibration does not take); empty when it is.
    QString frameProblem() const { return frame_problem_; }
    // The real camera's calibration: a `visguide calibrate` YAML (its lens and region of
    // interest with it), kept in the database as "camera" beside the simulated cell's "cam1".
    bool loadCameraCalibration(const QString& path);
    std::optional<Calibration> cameraCalibration() const { return camera_calib_; }
    // The calibration the view's pixels are read through: the camera's on a real image, else the
    // simulated cell's. nullopt for a real image without a camera calibration.
    std::optional<Calibration> viewCalibration() const;
    // The calibration of the image shown: viewCalibration(), or for a camera calibration that
    // rectifies, its rectified view's (the pixels the view, clicks and overlays use).
    std::optional<Calibration> imageCalibration() const;
    // Writes viewCalibration() (with its region of interest) as a YAML `visguide locate --calib`
    // takes.
    bool saveViewCalibration(const QString& path, QString* error);
    // The region of interest of viewCalibration(), drawn in the view. set* goes through
    // SetRegionOfInterestCommand (undoable) and is saved with the calibration in the database;
    // a region outside the image or a bad polygon is refused in one line.
    RegionOfInterest regionOfInterest() const;
    bool setRegionOfInterest(const RegionOfInterest& roi);
    void applyRegionOfInterest(bool camera, const RegionOfInterest& roi);  // what the command calls
    // Trains class `name` from the real image shown, from the one part inside box (pixels of the
    // calibrated image), by the path `visguide train --roi` takes (ShapeModel::train with a
    // TrainingSelection), through TrainClassCommand (undoable; an existing class keeps its grips).
    bool trainClassFromBox(const QString& name, const QRect& box_px);
    // The same from the part under pixel uv (`visguide train --at U,V`).
    bool trainClassAt(const QString& name, QPointF uv);
    void applyClassRecord(const QString& name, const std::optional<PartClassRecord>& record);

    // --- the robot (teach box) -----------------------------------------------------------
    Location here() const;  // X_base_tool
    std::array<double, 4> joints() const;
    QString jointLimitsText(int joint) const;
    // Refuses (returns false, emits refused with the reach error) what the arm cannot reach.
    bool jog(JogMode mode, int axis, double step);
    bool moveTo(const Location& X_base_tool);
    bool moveToSafe();
    void setSafeHere();
    Location safePoint() const { return safe_; }
    void setSpeed(int percent);
    int speed() const { return speed_; }
    // The paper's CLOSEI / OPENI / CLOSEI as one action when open, OPENI when closed.
    void toggleGripper();
    bool gripperClosed() const { return closed_; }
    // HERE pt.rob; it ticks step 4 when the gripper is closed on the part (step 3 done).
    Location recordHere();
    // Where the tool starts: in view, above the sample strip.
    Location startLocation() const;
    std::optional<Location> ptRob() const { return pt_rob_; }

    // --- the gripper panel ----------------------------------------------------------------
    GripperSettings gripper() const { return gripper_; }
    // Through ChangeGripperCommand so that it can be undone; a finger count the engine does not
    // support is refused in one line.
    void changeGripper(const GripperSettings& s);
    static QVector<int> supportedFingerCounts();
    void applyGripper(const GripperSettings& s);  // what the command calls
    ClearGripState clearGrip() const { return clear_; }

    // --- teaching -------------------------------------------------------------------------
    TeachStep teachStep() const { return step_; }
    QString currentClass() const { return class_; }
    void setCurrentClass(const QString& name);
    // Steps 5-12 and the store: move away, locate, compute, then TeachGripCommand, from the
    // operator's HERE with the gripper closed. Returns false with a one-line message when a step
    // before it is not done, the clear-grip test or a step fails.
    bool teachGrip();
    // Why "Teach grip" cannot run now (one line), empty when it can.
    QString teachBlocker() const;
    QStringList lastTeachTrace() const { return trace_; }

    // --- the model library (what the undo commands call) ---------------------------------
    QVector<ClassSummary> classes() const;
    bool hasClass(const QString& name) const;
    void renameClass(const QString& from, const QString& to);  // via RenameClassCommand
    void deleteClass(const QString& name);                     // via DeleteClassCommand
    // Through ExportClassCommand (undo removes the file it wrote, or gives an overwritten one its
    // old contents); refused when the file is the open database.
    bool exportClass(const QString& name, const QString& file, QString* error);
    bool importClass(const QString& file, QString* error);  // via ImportClassCommand
    ModelDatabase& database();
    QString databasePath() const { return db_path_; }
    bool openDatabase(const QString& path, QString* error);
    bool saveDatabaseAs(const QString& path, QString* error);
    // File > New database: an empty database at path, then open. Refused (false, one line in
    // error, nothing written) when the file exists -- the open database or any other: New never
    // overwrites; Open opens an existing one.
    bool newDatabase(const QString& path, QString* error);
    // Why a file the Studio is about to write cannot be path (it is the open database), empty
    // when it can. One rule for every output: New database, Export.
    QString outputProblem(const QString& path) const;
    // The classes whose delete is on the undo stack (done, not undone): their undo is lost when
    // the window closes or another database is opened (the stack is cleared), so the window asks.
    QStringList deletesLostWithUndo() const;

    // --- calibration ---------------------------------------------------------------------
    const Calibration& calibration() const { return calib_; }
    void setCalibration(const Calibration& c);  // accept
    StudioCell& cell() const { return *cell_; }
    // What the simulated cell is (the Conveyor page runs the same cell).
    const CellDescription& cellDescription() const;

    // --- the run page --------------------------------------------------------------------
    // The engine's PickPlanner on the current image, with the database's classes that have grips.
    QVector<RunInstance> locateAll();
    QVector<RunInstance> lastRun() const { return run_; }

    void notify(const QString& text) { emit message(text); }
    // A refusal the views found (a location that does not parse): to the status bar and log.
    void refuse(const QString& why) {
        emit refused(why);
        emit message(why);
    }

  signals:
    void sceneChanged();
    void imageChanged();
    void robotMoved();
    void gripperStateChanged(bool closed);
    void gripperSettingsChanged();
    void clearGripChanged();
    void teachStepChanged(TeachStep step);
    void currentClassChanged(const QString& name);
    void libraryChanged();
    void databaseChanged(const QString& path);  // another database file is open
    void gripTaught(const QString& class_name, int grip_index);
    void calibrationChanged();
    void runFinished();
    void cameraSourceChanged();  // another source, or another frame of it
    void liveChanged(bool running);
    void refused(const QString& why);
    void message(const QString& text);

  private:
    void refreshImage();
    void refreshClearGrip();
    void setStep(TeachStep s);
    void robotMovedByOperator();
    // StudioSessionCamera.cpp: the real-image half.
    bool openFeed(const QString& what, const std::function<void(CameraFeed&)>& open);
    void showRealFrame();
    void planRealFrame();
    void setCameraCalibration(const std::optional<Calibration>& c);
    cv::Mat roiMaskFor(const Calibration& c, cv::Size size) const;
    bool trainClass(const QString& name, const TrainingSelection& selection, const QString& what);

    QString db_path_;
    std::unique_ptr<StudioCell> cell_;
    std::unique_ptr<ModelDatabase> db_;
    QUndoStack* undo_;
    Calibration calib_;
    QImage image_;
    cv::Mat mask_;           // segmentation of the current image, 255 = part
    cv::Mat normalized_;     // its flattened image (0 belt, ~1 part), for coverage-weighted blobs
    double edge_share_ = 1;  // of a part a pixel of mask_'s belt may hold (maskEdgeShare)
    GripperSettings gripper_;
    ClearGripState clear_;
    TeachStep step_ = TeachStep::PlacePart;
    QString class_;
    Location safe_;
    std::optional<Location> pt_rob_;
    bool closed_ = false;
    bool sample_loaded_ = false;  // the start's sample cell is not an undo step; a reload is
    int speed_ = 20;
    QStringList trace_;
    QVector<RunInstance> run_;
    // Real images: the feed, the camera's calibration and what was made of the frame shown.
    std::unique_ptr<CameraFeed> feed_;
    std::optional<Calibration> camera_calib_;
    std::unique_ptr<CalibratedImages> camera_images_;  // its lens maps, made once
    std::unique_ptr<PickPlanner> planner_;             // the database's classes, installed once
    cv::Mat real_grey_;  // the calibrated frame (empty when it could not be calibrated)
    QString frame_problem_;
    QVector<CameraOverlay::Finger> pick_fingers_;  // the chosen grips' fingerprints
    QTimer* live_ = nullptr;
};

}  // namespace visguide::ui
