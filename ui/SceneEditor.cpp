#include "SceneEditor.h"

#include <QCoreApplication>
#include <QUndoStack>
#include <cmath>

#include "PartStacking.h"
#include "StudioSession.h"
#include "commands/EditSceneCommand.h"

namespace visguide::ui {

namespace {
const ScenePart* findPart(const std::vector<ScenePart>& parts, int id) {
    for (const ScenePart& p : parts)
        if (p.id == id) return &p;
    return nullptr;
}
QString partName(const ScenePart& p) {
    return QStringLiteral("%1 #%2").arg(QString::fromStdString(p.shape->name)).arg(p.id);
}
}  // namespace

SceneEditor::SceneEditor(StudioSession* session, QObject* parent)
    : QObject(parent), session_(session) {
    // Parts replaced (a random scene, an undo): a selected part that is gone is not selected.
    connect(session_, &StudioSession::sceneChanged, this, [this] {
        if (selected_ && !session_->scene().find(selected_)) select(0);
    });
}

void SceneEditor::select(int id) {
    if (id == selected_) return;
    selected_ = id;
    emit selectionChanged(id);
}

bool SceneEditor::press(QPointF uv) {
    grab_.reset();
    const int id = session_->partAt(uv);
    const std::optional<QPointF> xy = session_->pixelToBase(uv);
    if (!id || !xy) return false;
    select(id);
    grab_ = Grab{id, *xy, session_->scene().parts, false};
    const ScenePart* p = session_->scene().find(id);
    session_->notify(
        tr("%1 grabbed: drag to move it; [ and ] or Shift+wheel turn it.").arg(partName(*p)));
    return true;
}

std::vector<ScenePart> SceneEditor::withPose(const std::vector<ScenePart>& parts, int id,
                                             PlanarPose pose) const {
    std::vector<ScenePart> out = parts;
    for (ScenePart& p : out)
        if (p.id == id) p.pose = pose;
    PartStacking::settle(out, id);
    return out;
}

void SceneEditor::dragTo(QPointF uv) {
    if (!grab_) return;
    const std::optional<QPointF> xy = session_->pixelToBase(uv);
    const ScenePart* start = findPart(grab_->before, grab_->part);
    if (!xy || !start) return;
    const QPointF d = *xy - grab_->from_xy;
    PlanarPose pose = start->pose;
    pose.x += d.x();
    pose.y += d.y();
    grab_->moved = grab_->moved || d.manhattanLength() > 1e-9;
    session_->applyParts(withPose(grab_->before, grab_->part, pose));
}

void SceneEditor::release(QPointF uv) {
    if (!grab_) return;
    dragTo(uv);
    Grab g = std::move(*grab_);
    grab_.reset();
    if (!g.moved) return;  // a click: selected, nothing moved
    const std::vector<ScenePart> after = session_->scene().parts;
    const ScenePart* p = findPart(after, g.part);
    // redo() applies `after` again, which the drag shows already.
    session_->undoStack()->push(new EditSceneCommand(session_, tr("Move %1").arg(partName(*p)),
                                                     EditSceneCommand::Kind::Move, g.part,
                                                     std::move(g.before), after));
    session_->notify(
        tr("%1 moved to x %2, y %3 mm%4.")
            .arg(partName(*p))
            .arg(p->pose.x, 0, 'f', 1)
            .arg(p->pose.y, 0, 'f', 1)
            .arg(p->base_height_mm > 0
                     ? tr(", resting on a part (%1 mm up)").arg(p->base_height_mm, 0, 'f', 1)
                     : QString()));
}

bool SceneEditor::turnSelected(double deg) {
    if (grab_ || session_->showsRealImage()) return false;
    const std::vector<ScenePart> before = session_->scene().parts;
    const ScenePart* p = findPart(before, selected_);
    if (!p) return false;
    // About the centre of mass, which stays where it is.
    const Eigen::Vector2d c = p->pointInBase(p->shape->centroid());
    ScenePart turned = *p;
    turned.pose.theta_deg = std::remainder(p->pose.theta_deg + deg, 360.0);
    const Eigen::Vector2d c2 = turned.pointInBase(p->shape->centroid());
    turned.pose.x += c.x() - c2.x();
    turned.pose.y += c.y() - c2.y();
    const std::vector<ScenePart> after = withPose(before, p->id, turned.pose);
    session_->undoStack()->push(new EditSceneCommand(session_, tr("Turn %1").arg(partName(*p)),
                                                     EditSceneCommand::Kind::Turn, p->id, before,
                                                     after));
    const ScenePart* now = findPart(session_->scene().parts, selected_);
    session_->notify(
        tr("%1 turned to %2 deg.").arg(partName(*now)).arg(now->pose.theta_deg, 0, 'f', 1));
    return true;
}

bool SceneEditor::turnAt(QPointF uv, double deg) {
    const int id = session_->partAt(uv);
    if (!id) return false;
    select(id);
    return turnSelected(deg);
}

}  // namespace visguide::ui
