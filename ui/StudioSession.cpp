#include "StudioSession.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "CalibrationRun.h"
#include "FingerNumbering.h"
#include "ImageConvert.h"
#include "PartStacking.h"
#include "RandomScene.h"
#include "StudioCell.h"
#include "StudioPicking.h"
#include "calib/CalibratedImages.h"
#include "calib/CalibrationFit.h"
#include "cell/PolygonGeometry.h"
#include "cellfile/SampleCellDescription.h"
#include "commands/ChangeGripperCommand.h"
#include "commands/DeleteClassCommand.h"
#include "commands/EditSceneCommand.h"
#include "commands/ExportClassCommand.h"
#include "commands/ImportClassCommand.h"
#include "commands/RenameClassCommand.h"
#include "commands/TeachGripCommand.h"
#include "geometry/Frames.h"
#include "grasp/ClearGripImage.h"
#include "grasp/ClearGripTest.h"
#include "grasp/FingerPrint.h"
#include "grasp/GraspFrames.h"
#include "grasp/GraspTeaching.h"
#include "picking/GripTeacher.h"
#include "robot/ReachError.h"
#include "robot/ScaraKinematics.h"
#include "scene/PartLibrary.h"
#include "store/ClassExchange.h"
#include "store/ModelDatabase.h"
#include "store/StoreError.h"
#include "vision/BlobAnalyzer.h"
#include "vision/ObjectFinder.h"
#include "vision/Segmenter.h"
#include "vision/ShapeModel.h"

namespace visguide::ui {

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
std::string ss(const QString& s) { return s.toStdString(); }

QPolygonF toPolygon(const FingerQuad& q) {
    QPolygonF p;
    for (const auto& c : q.uv) p << QPointF(c.x(), c.y());
    return p;
}

QString tupleText(const LocationTuple& t) {
    return QStringLiteral("%1, %2, %3, %4, %5, %6")
        .arg(t.x, 0, 'f', 2)
        .arg(t.y, 0, 'f', 2)
        .arg(t.z, 0, 'f', 2)
        .arg(t.yaw, 0, 'f', 2)
        .arg(t.pitch, 0, 'f', 2)
        .arg(t.roll, 0, 'f', 2);
}
}  // namespace

StudioSession::StudioSession(const QString& db_path, QObject* parent)
    : StudioSession(db_path, sampleCellDescription(), parent) {}

StudioSession::StudioSession(const QString& db_path, const CellDescription& cell, QObject* parent)
    : QObject(parent),
      db_path_(db_path),
      cell_(std::make_unique<StudioCell>(cell)),
      undo_(new QUndoStack(this)),
      feed_(std::make_unique<CameraFeed>()),
      live_(new QTimer(this)) {
    connect(live_, &QTimer::timeout, this, [this] { nextFrame(); });
    // A class trained, taught, imported, renamed or deleted: the real frame is planned again with
    // the database as it is now (the planner installs the classes once).
    connect(this, &StudioSession::libraryChanged, this, [this] {
        planner_.reset();
        if (showsRealImage()) showRealFrame();
    });
    db_ = std::make_unique<ModelDatabase>(
        ModelDatabase::open(ss(db_path), OpenMode::CreateIfMissing));
    safe_ = cell_->safeLocation();
    // The operator starts from the cell's gripper (its fingers, opening and safety margin).
    const GripperDescription& hand = cell.gripper;
    gripper_.fingers = hand.fingers;
    gripper_.finger_width_mm = hand.finger_width_mm;
    gripper_.finger_height_mm = hand.finger_height_mm;
    gripper_.opening_mm = hand.opening_mm;
    gripper_.safety_margin_mm = hand.safety_margin_mm;
    applyGripper(gripper_);
    // to.cam[cam]: the one stored with the database, else measured now with the robot. One
    // measured on another table plane (a database of a cell described differently, such as the
    // Studio's former table at z = 110 mm) does not fit this cell: measured again.
    bool have = false;
    if (auto yaml = db_->calibrationYaml("cam1")) {
        try {
            calib_ = Calibration::fromYaml(*yaml);
            have = calib_.table_z == cell_->scene->table_z;
            if (!have)
                emit message(tr("Stored calibration is for a table at z = %1 mm, the cell's is at "
                                "%2 mm; recalibrating.")
                                 .arg(calib_.table_z)
                                 .arg(cell_->scene->table_z));
        } catch (const std::exception& e) {
            emit message(tr("Stored calibration unreadable (%1); recalibrating.").arg(e.what()));
        }
    }
    if (!have) {
        std::atomic<bool> cancel{false};
        CalibrationOutcome o = runCalibration(*cell_, 4, 3, cancel, {});
        if (!o.ok) throw std::runtime_error("initial calibration failed: " + ss(o.error));
        calib_ = o.calibration;
        if (!db_->isReadOnly()) db_->saveCalibration("cam1", calib_.toYaml());
    }
    if (auto yaml = db_->calibrationYaml("camera")) {
        try {
            setCameraCalibration(Calibration::fromYaml(*yaml));
        } catch (const std::exception& e) {
            emit message(tr("Stored camera calibration unreadable (%1).").arg(e.what()));
        }
    }
    loadSampleCell();
}

StudioSession::~StudioSession() = default;

const CellDescription& StudioSession::cellDescription() const { return cell_->description; }

ModelDatabase& StudioSession::database() { return *db_; }
const Scene& StudioSession::scene() const { return *cell_->scene; }

QStringList StudioSession::partClassNames() const {
    QStringList out;
    for (const auto& n : samplePartNames()) out << qs(n);
    return out;
}

// --- the cell ------------------------------------------------------------------------------

int StudioSession::placePart(const QString& shape_name, double x_mm, double y_mm,
                             double theta_deg) {
    const std::vector<ScenePart> before = cell_->scene->parts;
    Scene after = *cell_->scene;
    int id = 0;
    try {
        id = after.addPart(samplePart(ss(shape_name)), PlanarPose{x_mm, y_mm, theta_deg});
    } catch (const std::exception& e) {
        emit refused(tr("Cannot place \"%1\": %2").arg(shape_name, e.what()));
        return 0;
    }
    PartStacking::settle(after.parts, id);  // laid on a part, it rests on top
    undo_->push(new EditSceneCommand(this, tr("Place %1").arg(shape_name),
                                     EditSceneCommand::Kind::Place, id, before, after.parts));
    return id;
}

int StudioSession::partAt(QPointF uv) const {
    if (showsRealImage()) return 0;
    const std::optional<QPointF> xy = pixelToBase(uv);
    if (!xy) return 0;
    const Eigen::Vector2d p(xy->x(), xy->y());
    const ScenePart* top = nullptr;
    for (const ScenePart& part : cell_->scene->parts)
        if (polygon::contains(part.outlineInBase(), p) &&
            (!top || part.base_height_mm >= top->base_height_mm))
            top = &part;
    return top ? top->id : 0;
}

void StudioSession::applyParts(const std::vector<ScenePart>& parts) {
    cell_->scene->parts = parts;
    run_.clear();
    pt_rob_.reset();
    emit sceneChanged();
    refreshImage();
    setStep(parts.empty() ? TeachStep::PlacePart : TeachStep::JogToGrasp);
}

int StudioSession::placePartInView(const QString& shape_name, double theta_deg) {
    // A part's own frame is not its centre; put its centre of mass under the camera centre.
    auto shape = samplePart(ss(shape_name));
    const Eigen::Vector2d c = shape->centroid();
    const Eigen::Vector2d p_base_centre = calib_.pixelToBase(calib_.imageCentre());
    const double a = theta_deg * M_PI / 180.0;
    const Eigen::Vector2d rc(std::cos(a) * c.x() - std::sin(a) * c.y(),
                             std::sin(a) * c.x() + std::cos(a) * c.y());
    return placePart(shape_name, p_base_centre.x() - rc.x(), p_base_centre.y() - rc.y(), theta_deg);
}

void StudioSession::clearParts() {
    if (cell_->scene->parts.empty()) return;
    undo_->push(new EditSceneCommand(this, tr("Clear the table"), EditSceneCommand::Kind::Place, 0,
                                     cell_->scene->parts, {}));
}

void StudioSession::loadSampleCell() {
    // A LIG strip in the middle to teach on, a COIN beside it close enough to collide with a
    // badly placed finger, and a TE further off.
    Scene sample = *cell_->scene;
    sample.parts.clear();
    const Eigen::Vector2d centre = calib_.pixelToBase(calib_.imageCentre());
    sample.addPart(samplePart("LIG"), PlanarPose{centre.x(), centre.y(), 30});
    sample.addPart(samplePart("COIN"), PlanarPose{centre.x() - 20, centre.y() + 28, 0});
    sample.addPart(samplePart("TE"), PlanarPose{centre.x() + 75, centre.y() - 60, 120});
    // Reloaded from the menu, the table's change is one undo step like any other scene edit (so
    // that an undo after it never brings back a scene from before it); at the start it is the
    // table as the Studio opens.
    if (sample_loaded_)
        undo_->push(new EditSceneCommand(this, tr("Reload the sample cell"),
                                         EditSceneCommand::Kind::Place, 0, cell_->scene->parts,
                                         sample.parts));
    else
        cell_->scene->parts = sample.parts;
    sample_loaded_ = true;
    try {
        // The tool starts in view, above the strip, so the fingerprints are there from the start.
        cell_->robot->openi();
        cell_->robot->move(startLocation());
    } catch (const std::exception& e) {
        emit refused(e.what());
    }
    closed_ = false;
    pt_rob_.reset();
    run_.clear();
    class_ = QStringLiteral("LIG");
    emit sceneChanged();
    refreshImage();
    emit robotMoved();
    emit currentClassChanged(class_);
    setStep(TeachStep::JogToGrasp);
}

void StudioSession::randomScene(int count, unsigned seed, int touching_pairs) {
    Scene drawn = *cell_->scene;
    try {
        RandomScene::fill(drawn, drawableClassNames(), calib_, count, seed, touching_pairs);
    } catch (const std::invalid_argument& e) {
        emit refused(tr("Cannot draw a random scene: %1").arg(e.what()));
        return;
    }
    undo_->push(new EditSceneCommand(this, tr("Random scene"), EditSceneCommand::Kind::Place, 0,
                                     cell_->scene->parts, drawn.parts));
}

std::vector<std::string> StudioSession::drawableClassNames() const {
    std::vector<std::string> names;
    for (const auto& c : db_->classNames()) {
        try {
            samplePart(c);
            names.push_back(c);
        } catch (const std::exception&) {
            // a class trained on a part the sample library does not draw
        }
    }
    if (names.empty()) names = samplePartNames();
    return names;
}

// --- the camera ---------------------------------------------------------------------------

void StudioSession::refreshImage() {
    if (showsRealImage()) {  // the simulated cell changes behind a real image, unseen
        showRealFrame();
        return;
    }
    const cv::Mat img = cell_->grab();
    image_ = ImageConvert::toQImage(img);
    try {
        const Segmentation seg = Segmenter().segment(img, roiMaskFor(calib_, img.size()));
        mask_ = seg.mask;
        normalized_ = seg.normalized;
        edge_share_ = seg.edge_share;
    } catch (const std::exception& e) {
        mask_ = cv::Mat::zeros(img.size(), CV_8UC1);
        normalized_ = cv::Mat::zeros(img.size(), CV_32FC1);
        edge_share_ = 1;
        emit message(tr("Segmentation failed: %1").arg(e.what()));
    }
    emit imageChanged();
    refreshClearGrip();
}

CameraOverlay StudioSession::overlay() const {
    CameraOverlay o;
    if (!mask_.empty())
        o.segmentation = ImageConvert::maskToOverlay(mask_, QColor(40, 110, 255, 90));
    if (!mask_.empty()) {
        Segmentation seg;
        seg.mask = mask_;
        seg.normalized = normalized_;
        BlobAnalyzer ba;
        for (const Blob& b : ba.analyze(seg))
            o.blobs.push_back({QPointF(b.uv_C.x, b.uv_C.y), b.mia_deg, std::sqrt(b.area) * 0.8});
    }
    for (const RunInstance& r : run_)
        o.instances.push_back(
            {r.uv, r.angle_px_deg,
             QStringLiteral("%1 %2%3")
                 .arg(r.model)
                 .arg(r.score, 0, 'f', 2)
                 .arg(r.grip ? QStringLiteral(" grip %1").arg(r.grip) : QStringLiteral(" no grip")),
             r.grip > 0});
    for (const FingerCheck& f : clear_.fingers)
        o.fingers.push_back({f.corners_px, f.clear, f.visible, f.background});
    o.fingers += pick_fingers_;
    const RegionOfInterest roi = regionOfInterest();  // a copy: its polygon outlives the loop
    for (const cv::Point2d& p : roi.polygon()) o.roi << QPointF(p.x, p.y);
    return o;
}

std::optional<QPointF> StudioSession::pixelToBase(QPointF uv) const {
    const std::optional<Calibration> c = imageCalibration();
    if (!c) return std::nullopt;
    const Eigen::Vector2d xy = c->pixelToBase({uv.x(), uv.y()});
    if (!std::isfinite(xy.x()) || !std::isfinite(xy.y())) return std::nullopt;
    return QPointF(xy.x(), xy.y());
}

QPointF StudioSession::baseToPixel(QPointF xy) const {
    const Eigen::Vector2d uv = imageCalibration().value_or(calib_).baseToPixel({xy.x(), xy.y()});
    return {uv.x(), uv.y()};
}

// --- the robot -----------------------------------------------------------------------------

Location StudioSession::here() const { return cell_->robot->here(); }

Location StudioSession::startLocation() const {
    const Eigen::Vector2d centre = calib_.pixelToBase(calib_.imageCentre());
    // 40 mm above the table: in view, clear of the parts, low enough to jog down to a grasp.
    return Location::trans(centre.x(), centre.y(), cell_->scene->table_z + 40, 0, 180, 180);
}

void StudioSession::robotMovedByOperator() {
    // pt.rob is where the gripper closed on the part: a motion after HERE makes it stale.
    if (step_ == TeachStep::MoveAway) {
        pt_rob_.reset();
        setStep(TeachStep::RecordHere);
        emit message(tr("The tool moved after HERE: press HERE again at the grasp (step 4)."));
    } else if (step_ == TeachStep::Done && !closed_) {
        setStep(TeachStep::JogToGrasp);
    }
}

std::array<double, 4> StudioSession::joints() const {
    const JointVector q = cell_->robot->joints();
    return {q(0), q(1), q(2), q(3)};
}

QString StudioSession::jointLimitsText(int joint) const {
    const JointRange& r = cell_->robot->model().range(joint);
    return QStringLiteral("[%1, %2]").arg(r.min, 0, 'f', 1).arg(r.max, 0, 'f', 1);
}

bool StudioSession::jog(JogMode mode, int axis, double step) {
    try {
        cell_->robot->jog(mode, axis, step);
    } catch (const std::exception& e) {
        emit refused(tr("Jog refused: %1").arg(e.what()));
        emit message(tr("Jog refused: %1").arg(e.what()));
        return false;
    }
    robotMovedByOperator();
    emit robotMoved();
    refreshClearGrip();
    return true;
}

bool StudioSession::moveTo(const Location& X_base_tool) {
    try {
        cell_->robot->move(X_base_tool);
    } catch (const std::exception& e) {
        emit refused(tr("Move refused: %1").arg(e.what()));
        emit message(tr("Move refused: %1").arg(e.what()));
        return false;
    }
    robotMovedByOperator();
    emit robotMoved();
    refreshClearGrip();
    return true;
}

bool StudioSession::moveToSafe() { return moveTo(safe_); }

void StudioSession::setSafeHere() {
    safe_ = here();
    emit message(tr("Safe point set to %1").arg(qs(safe_.toString(2))));
}

void StudioSession::setSpeed(int percent) {
    try {
        cell_->robot->setSpeed(percent);
        speed_ = percent;
    } catch (const std::exception& e) {
        emit refused(e.what());
    }
}

void StudioSession::toggleGripper() {
    try {
        if (closed_) {
            cell_->robot->openi();
            closed_ = false;
            emit message(tr("OPENI"));
            // HERE wants the gripper closed on the part: back to step 3.
            if (step_ == TeachStep::RecordHere || step_ == TeachStep::MoveAway) {
                pt_rob_.reset();
                setStep(TeachStep::CloseGripper);
            }
        } else {
            // The paper's step 3: close, open and close again so that the part centres between
            // the fingers instead of being dragged.
            cell_->robot->closei();
            cell_->robot->openi();
            cell_->robot->closei();
            closed_ = true;
            emit message(tr("CLOSEI, OPENI, CLOSEI"));
            if (step_ == TeachStep::JogToGrasp || step_ == TeachStep::CloseGripper ||
                step_ == TeachStep::Done)
                setStep(TeachStep::RecordHere);
        }
    } catch (const std::exception& e) {
        emit refused(e.what());
        return;
    }
    emit gripperStateChanged(closed_);
}

Location StudioSession::recordHere() {
    pt_rob_ = here();
    if (!closed_) {
        // V+ records it all the same; the teach flow waits for the gripper (step 3).
        emit message(
            tr("HERE pt.rob = %1, with the gripper open: CLOSE it first (step 3), then HERE.")
                .arg(qs(pt_rob_->toString(2))));
        return *pt_rob_;
    }
    emit message(tr("HERE pt.rob = %1").arg(qs(pt_rob_->toString(2))));
    if (step_ == TeachStep::RecordHere) setStep(TeachStep::MoveAway);
    return *pt_rob_;
}

QString StudioSession::teachBlocker() const {
    if (showsRealImage())
        return tr(
            "The camera shows a real image: grips are taught on the simulated cell (File > "
            "Simulated cell), or with `visguide teach-grasp` at a real cell.");
    if (class_.trimmed().isEmpty()) return tr("Name the class before teaching a grip.");
    if (step_ == TeachStep::PlacePart) return tr("Place a part first (step 1).");
    if (!closed_) return tr("Close the gripper on the part first (step 3: CLOSE).");
    if (!pt_rob_ || step_ != TeachStep::MoveAway)
        return tr("Press HERE at the grasp first (step 4).");
    if (!clear_.clear || !clear_.gs)
        return tr("The clear-grip test is not ok here: %1")
            .arg(clear_.reason.isEmpty() ? tr("no part under the tool") : clear_.reason);
    return {};
}

// --- the gripper -----------------------------------------------------------------------------

QVector<int> StudioSession::supportedFingerCounts() {
    // The clear-grip test (fingerprintsInVis) and the robot's ParallelGripper model a parallel
    // two-finger gripper only.
    return {2};
}

void StudioSession::changeGripper(const GripperSettings& s) {
    if (s == gripper_) return;
    if (!supportedFingerCounts().contains(s.fingers)) {
        emit refused(tr("A %1-finger gripper is not supported: the clear-grip test and the robot "
                        "model know a parallel two-finger gripper.")
                         .arg(s.fingers));
        emit gripperSettingsChanged();  // the panel shows the settings in use again
        return;
    }
    undo_->push(new ChangeGripperCommand(this, gripper_, s));
}

void StudioSession::applyGripper(const GripperSettings& s) {
    gripper_ = s;
    try {
        cell_->robot->setGripperOpening(
            std::min(s.opening_mm, cell_->robot->gripper().maxStroke()));
    } catch (const std::exception& e) {
        emit refused(e.what());
    }
    emit gripperSettingsChanged();
    refreshClearGrip();
}

// The grip the panel describes, with the given grasping style.
static Grip gripFrom(const GripperSettings& s, const GraspStyle& gs) {
    Grip g;
    g.gs = gs;
    g.opening_mm = s.opening_mm;
    g.fingers.assign(size_t(std::max(0, s.fingers)),
                     FingerShape{s.finger_width_mm, s.finger_height_mm});
    g.safety_margin_mm = s.safety_margin_mm;
    return g;
}

void StudioSession::refreshClearGrip() {
    ClearGripState st;
    if (showsRealImage()) {
        // The simulated tool is not in a real picture: its fingerprints mean nothing there.
        st.reason = tr("The camera shows a real image: the teach box drives the simulated cell.");
        clear_ = st;
        emit clearGripChanged();
        return;
    }
    if (mask_.empty()) {
        clear_ = st;
        emit clearGripChanged();
        return;
    }
    const Location pt_rob = here();
    const Eigen::Vector3d p_base_T = pt_rob.translation();
    const Eigen::Vector2d uv_G = calib_.baseToPixel({p_base_T.x(), p_base_T.y()});
    // The blob under the tool, by the rule teaching uses (picking/GripTeacher).
    Segmentation seg;
    seg.mask = mask_;
    seg.normalized = normalized_;
    BlobAnalyzer ba;
    const std::optional<Blob> under = blobUnderTool(ba.analyze(seg), uv_G);
    try {
        const Eigen::Vector2d p_vis_C =
            under ? calib_.pixelToVis({under->uv_C.x, under->uv_C.y}) : calib_.pixelToVis(uv_G);
        const GraspTeaching teach = teachGraspStyle(calib_, pt_rob, p_vis_C);
        const Grip grip = gripFrom(gripper_, teach.gs);
        const Location X_vis_obj = teachObjectFrame(teach.gs, p_vis_C);
        const auto quads = projectFingers(fingerprintsInVis(grip, X_vis_obj), calib_);
        const ClearGripImage cgi(mask_, roiMaskFor(calib_, mask_.size()), calib_.mmPerPixel(),
                                 edge_share_, normalized_);
        const GripClearance gc = clearGripTest(cgi, grip, quads);
        for (size_t i = 0; i < gc.fingers.size(); ++i) {
            FingerCheck f;
            f.corners_px = toPolygon(quads[i]);
            f.background = gc.fingers[i].background_fraction;
            f.clearance_mm = gc.fingers[i].clearance_mm;
            f.visible = gc.fingers[i].visible;
            f.clear = gc.fingers[i].clear;
            st.fingers.push_back(f);
        }
        st.clear = gc.clear;
        st.reason = FingerNumbering::reason(gc);
        if (gc.clear && under) {
            st.gs = teach.gs;
        } else if (gc.clear) {
            st.reason = tr("No part under the tool: jog over the part to see Gs_m.");
        }
    } catch (const std::exception& e) {
        st.clear = false;
        st.reason = qs(e.what());
    }
    clear_ = st;
    emit clearGripChanged();
}

// --- teaching ------------------------------------------------------------------------------

void StudioSession::setStep(TeachStep s) {
    if (s == step_) return;
    step_ = s;
    emit teachStepChanged(s);
}

void StudioSession::setCurrentClass(const QString& name) {
    if (name == class_) return;
    class_ = name;
    emit currentClassChanged(name);
}

bool StudioSession::teachGrip() {
    const QString cls = class_.trimmed();
    if (const QString why = teachBlocker(); !why.isEmpty()) {
        emit refused(why);
        emit message(why);
        return false;
    }
    QStringList trace;
    SimulatedController& robot = *cell_->robot;
    try {
        // 4. HERE pt.rob, recorded by the operator's HERE.
        const Location pt_rob = *pt_rob_;
        trace << tr("4.  HERE pt.rob = %1").arg(qs(pt_rob.toString(2)));
        // 5. OPENI, DEPARTS 100, MOVE safe -- the camera must see the part alone.
        setStep(TeachStep::MoveAway);
        robot.openi();
        closed_ = false;
        const double room = robot.model().z_mm.max - robot.joints()(2);
        robot.departs(std::min(100.0, std::max(0.0, room - 0.5)));
        robot.move(safe_);
        trace << tr("5.  OPENI; DEPARTS %1; MOVE safe")
                     .arg(std::min(100.0, std::max(0.0, room - 0.5)), 0, 'f', 1);
        emit gripperStateChanged(false);
        emit robotMoved();
        // 6-7 need only pt.rob and to.cam[cam]; 8 is the picture.
        setStep(TeachStep::VisionPoint);
        setStep(TeachStep::DecomposePt);
        // 8. VPICTURE; VLOCATE: the blob's C, null orientation.
        setStep(TeachStep::Locate);
        const cv::Mat img = cell_->grab();
        const Segmentation seg = Segmenter().segment(img, roiMaskFor(calib_, img.size()));
        BlobAnalyzer ba;
        const std::vector<Blob> blobs = ba.analyze(seg);
        const Eigen::Vector2d uv_G = calib_.baseToPixel(pt_rob.translation().head<2>());
        // The one rule of every route that teaches (picking/GripTeacher).
        const std::optional<Blob> blob = blobUnderTool(blobs, uv_G);
        if (!blob) throw std::runtime_error("VLOCATE found no part under the tool");
        // vis.loc at the blob's C, moved as the model reports its instances (a near-round part at
        // its outline's centre, ShapeModel::reportedOrigin), as picking/GripTeacher teaches.
        cv::Point2d reported = blob->uv_C;

        // The recognition model: trained from this blob when the class is new (the image region
        // around it, other blobs blanked to the belt), else the stored one locating this part.
        std::string model_json;
        double model_angle_vis = 0;
        double model_scale = 1;  // the stored model's measure of this part (1: trained on it)
        const auto existing = db_->loadClass(ss(cls));
        if (existing) {
            ShapeModel model = ShapeModel::fromJson(existing->model_json);
            ObjectFinder finder;
            finder.addModel(model);
            const FindResult found = finder.find(img);
            const std::optional<Instance> inst =
                instanceOnBlob(found.instances, *blob, model.radius());
            if (!inst)
                throw std::runtime_error(
                    "the part under the gripper is not an instance of the stored class \"" +
                    ss(cls) + "\"; choose its class or a new name");
            model_angle_vis = calib_.pixelAngleToVisDeg({inst->u, inst->v}, inst->angle_deg);
            model_scale = inst->scale;
            reported = model.reportedAt(blob->uv_C.x, blob->uv_C.y, inst->angle_deg * CV_PI / 180,
                                        inst->scale);
            trace << tr("    located as %1 (score %2) at u %3, v %4, angle %5 px-deg")
                         .arg(cls)
                         .arg(inst->score, 0, 'f', 2)
                         .arg(inst->u, 0, 'f', 1)
                         .arg(inst->v, 0, 'f', 1)
                         .arg(inst->angle_deg, 0, 'f', 1);
        } else {
            cv::Mat single = img.clone();
            const int belt = int(cv::mean(img, seg.mask == 0)[0]);
            for (int r = 0; r < single.rows; ++r)
                for (int c = 0; c < single.cols; ++c) {
                    const int l = ba.labels.at<int>(r, c);
                    if (l != 0 && l != blob->label) single.at<uchar>(r, c) = uchar(belt);
                }
            // Pixels around other parts' edges that the mask left out: blank a dilated mask too.
            cv::Mat others = (ba.labels != 0) & (ba.labels != blob->label);
            cv::dilate(others, others, cv::Mat(), cv::Point(-1, -1), 3);
            single.setTo(belt, others);
            const ShapeModel model = ShapeModel::train(ss(cls), single);
            model_json = model.toJson();
            const cv::Point2d o = model.trainedOrigin();
            model_angle_vis = calib_.pixelAngleToVisDeg({o.x, o.y}, model.trainedAngleDeg());
            reported = o;
            trace << tr("    new class %1: model trained from this blob (symmetry %2)")
                         .arg(cls)
                         .arg(model.symmetryOrder());
        }
        const Eigen::Vector2d uv_C(reported.x, reported.y);
        const Eigen::Vector2d p_vis_C = calib_.pixelToVis(uv_C);
        // 6-7, 9-12: pt.vis, arr.pt, vis.loc, arr.c, grip.par, rot_rz, Gs_m.
        for (TeachStep st :
             {TeachStep::DecomposeC, TeachStep::Offsets, TeachStep::Height, TeachStep::Rotation})
            setStep(st);
        const GraspTeaching t =
            teachGraspStyle(calib_, pt_rob, p_vis_C, model_angle_vis, model_scale);
        trace
            << tr("6.  to.cam[cam] : pt.vis = pt.rob;  pt.vis = %1").arg(qs(t.pt_vis.toString(2)));
        trace << tr("7.  DECOMPOSE arr.pt[] = %1").arg(tupleText(t.arr_pt));
        trace << tr("8.  VLOCATE vis.loc = %1  (C at u %2, v %3)")
                     .arg(qs(t.vis_loc.toString(2)))
                     .arg(uv_C.x(), 0, 'f', 2)
                     .arg(uv_C.y(), 0, 'f', 2);
        trace << tr("9.  DECOMPOSE arr.c[] = %1").arg(tupleText(t.arr_c));
        trace << tr("10. x_off = %1, y_off = %2")
                     .arg(t.gs.x_off, 0, 'f', 2)
                     .arg(t.gs.y_off, 0, 'f', 2);
        trace << tr("11. z_off = %1").arg(t.gs.z_off, 0, 'f', 2);
        trace << tr("12. grip.par = %1; rot_rz = %2; rz_off = %3")
                     .arg(qs(t.grip_par.toString(2)), qs(t.rot_rz.toString(2)))
                     .arg(t.gs.rz_off, 0, 'f', 2);
        // Store: Gs_m with FGP_m, the next grip of the class.
        setStep(TeachStep::Store);
        Grip grip = gripFrom(gripper_, t.gs);
        grip.pt_rob = pt_rob;
        auto* cmd = new TeachGripCommand(this, cls, grip, model_json);
        undo_->push(cmd);
        trace << tr("    stored as grip %1 of %2 in %3").arg(cmd->gripNumber()).arg(cls, db_path_);
        trace_ = trace;
        emit gripTaught(cls, cmd->gripNumber());
        emit message(tr("Taught grip %1 of %2: x_off %3, y_off %4, rz_off %5, z_off %6")
                         .arg(cmd->gripNumber())
                         .arg(cls)
                         .arg(t.gs.x_off, 0, 'f', 2)
                         .arg(t.gs.y_off, 0, 'f', 2)
                         .arg(t.gs.rz_off, 0, 'f', 2)
                         .arg(t.gs.z_off, 0, 'f', 2));
        setStep(TeachStep::Done);
    } catch (const std::exception& e) {
        trace << tr("FAILED: %1").arg(e.what());
        trace_ = trace;
        emit refused(tr("Teaching failed: %1").arg(e.what()));
        emit message(tr("Teaching failed: %1").arg(e.what()));
        emit robotMoved();
        pt_rob_.reset();
        setStep(TeachStep::JogToGrasp);
        emit teachStepChanged(step_);
        return false;
    }
    refreshClearGrip();
    return true;
}

// --- the library ---------------------------------------------------------------------------

QVector<ClassSummary> StudioSession::classes() const {
    QVector<ClassSummary> out;
    for (const PartClassRecord& r : db_->loadAll()) {
        ClassSummary c;
        c.name = qs(r.name);
        for (const Grip& g : r.grips) c.grips.push_back(g);
        out.push_back(c);
    }
    return out;
}

bool StudioSession::hasClass(const QString& name) const {
    return db_->loadClass(ss(name)).has_value();
}

void StudioSession::renameClass(const QString& from, const QString& to) {
    undo_->push(new RenameClassCommand(this, from, to));
}

void StudioSession::deleteClass(const QString& name) {
    auto record = db_->loadClass(ss(name));
    if (!record) {
        emit refused(tr("No class named \"%1\".").arg(name));
        return;
    }
    undo_->push(new DeleteClassCommand(this, *record));
}

bool StudioSession::exportClass(const QString& name, const QString& file, QString* error) {
    if (const QString why = outputProblem(file); !why.isEmpty()) {
        if (error) *error = why;
        return false;
    }
    std::optional<QByteArray> before;
    {
        QFile old(file);
        if (old.exists()) {
            if (!old.open(QIODevice::ReadOnly)) {
                if (error) *error = tr("cannot read %1 to keep it for undo").arg(file);
                return false;
            }
            before = old.readAll();
        }
    }
    try {
        ClassExchange::exportClass(*db_, ss(name), ss(file));
    } catch (const std::exception& e) {
        if (error) *error = qs(e.what());
        return false;
    }
    QFile written(file);
    if (!written.open(QIODevice::ReadOnly)) {
        if (error) *error = tr("cannot read back %1").arg(file);
        return false;
    }
    undo_->push(new ExportClassCommand(this, name, file, written.readAll(), std::move(before)));
    return true;
}

bool StudioSession::importClass(const QString& file, QString* error) {
    try {
        // The model must be one the finder can search with, as the command line's import asks.
        const std::string name = ClassExchange::importClass(
            *db_, ss(file), ImportPolicy::FailIfExists, std::nullopt,
            [](const std::string& model_json) { (void)ShapeModel::fromJson(model_json); });
        auto record = db_->loadClass(name);
        if (!record)
            throw std::runtime_error("the imported class \"" + name + "\" is not in the database");
        // On the stack as it was stored, so that undo and redo act on the database in step.
        undo_->push(new ImportClassCommand(this, std::move(*record), file));
        emit message(tr("Imported class \"%1\".").arg(qs(name)));
    } catch (const std::exception& e) {
        if (error) *error = qs(e.what());
        return false;
    }
    emit libraryChanged();
    return true;
}

bool StudioSession::openDatabase(const QString& path, QString* error) {
    try {
        auto db = std::make_unique<ModelDatabase>(
            ModelDatabase::open(ss(path), OpenMode::CreateIfMissing));
        db_ = std::move(db);
        db_path_ = path;
    } catch (const std::exception& e) {
        if (error) *error = qs(e.what());
        return false;
    }
    undo_->clear();
    try {
        std::optional<Calibration> camera;
        if (auto yaml = db_->calibrationYaml("camera")) camera = Calibration::fromYaml(*yaml);
        setCameraCalibration(camera);
    } catch (const std::exception& e) {
        setCameraCalibration(std::nullopt);
        emit message(tr("The database's camera calibration is unreadable: %1").arg(e.what()));
    }
    if (auto yaml = db_->calibrationYaml("cam1")) {
        try {
            setCalibration(Calibration::fromYaml(*yaml));
        } catch (const std::exception& e) {
            emit message(tr("The database's calibration is unreadable: %1").arg(e.what()));
        }
    } else if (!db_->isReadOnly()) {
        db_->saveCalibration("cam1", calib_.toYaml());
    }
    emit libraryChanged();
    emit databaseChanged(db_path_);
    emit message(tr("Opened %1").arg(path));
    return true;
}

bool StudioSession::saveDatabaseAs(const QString& path, QString* error) {
    // SQLite has committed every edit already; "save as" copies the file whole.
    if (QFileInfo(path).absoluteFilePath() == QFileInfo(db_path_).absoluteFilePath()) return true;
    const QString tmp = path + QStringLiteral(".part");
    QFile::remove(tmp);
    if (!QFile::copy(db_path_, tmp)) {
        if (error) *error = tr("cannot write %1").arg(tmp);
        return false;
    }
    QFile::remove(path);
    if (!QFile::rename(tmp, path)) {
        if (error) *error = tr("cannot rename %1 to %2").arg(tmp, path);
        return false;
    }
    return openDatabase(path, error);
}

QString StudioSession::outputProblem(const QString& path) const {
    const QFileInfo out(path);
    if (out.absoluteFilePath() == QFileInfo(db_path_).absoluteFilePath() ||
        (out.exists() && QFileInfo(db_path_).exists() &&
         out.canonicalFilePath() == QFileInfo(db_path_).canonicalFilePath()))
        return tr("%1 is the open database.").arg(path);
    return {};
}

bool StudioSession::newDatabase(const QString& path, QString* error) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (path.trimmed().isEmpty()) return fail(tr("no file name given"));
    if (const QString why = outputProblem(path); !why.isEmpty()) return fail(why);
    if (QFileInfo::exists(path))
        return fail(tr("%1 exists already: New database never overwrites a file (File > Open "
                       "opens it).")
                        .arg(path));
    if (!QFileInfo(QFileInfo(path).absolutePath()).isDir())
        return fail(tr("the folder %1 does not exist").arg(QFileInfo(path).absolutePath()));
    return openDatabase(path, error);
}

QStringList StudioSession::deletesLostWithUndo() const {
    QStringList names;
    for (int i = 0; i < undo_->index(); ++i)
        if (const auto* d = dynamic_cast<const DeleteClassCommand*>(undo_->command(i)))
            names << d->className();
    return names;
}

// --- calibration ---------------------------------------------------------------------------

void StudioSession::setCalibration(const Calibration& c) {
    const bool roi_changed = c.roi != calib_.roi;
    calib_ = c;
    if (!db_->isReadOnly()) db_->saveCalibration("cam1", calib_.toYaml());
    emit calibrationChanged();
    if (roi_changed && !showsRealImage())
        refreshImage();  // segmented again inside the new region
    else
        refreshClearGrip();
}

// --- the run page ----------------------------------------------------------------------------

QVector<RunInstance> StudioSession::locateAll() {
    if (showsRealImage()) {  // the frame shown, as every frame is planned
        showRealFrame();
        if (!frame_problem_.isEmpty())
            emit message(tr("Not located: %1").arg(frame_problem_));
        else
            emit message(tr("Located %1 instance(s) in %2.").arg(run_.size()).arg(feedLabel()));
        emit runFinished();
        return run_;
    }
    run_.clear();
    const std::vector<PartClassRecord> classes = StudioPicking::pickable(db_->loadAll());
    if (classes.empty()) {
        emit message(tr("No class with a grip in the database: teach one first."));
        emit runFinished();
        return run_;
    }
    try {
        const PickPlanner planner(calib_, classes, StudioPicking::settings(*cell_->robot));
        const cv::Mat img = cell_->grab();
        const PickPlan plan = planner.plan(img, roiMaskFor(calib_, img.size()));
        for (const InstancePlan& ip : plan.instances)
            run_.push_back(StudioPicking::toRunInstance(ip));
        emit message(
            tr("Located %1 instance(s) in %2 ms.").arg(run_.size()).arg(plan.total_ms, 0, 'f', 0));
    } catch (const std::exception& e) {
        emit message(tr("Run failed: %1").arg(e.what()));
    }
    emit runFinished();
    emit imageChanged();
    return run_;
}

}  // namespace visguide::ui
