#include "commands/EditSceneCommand.h"

#include "StudioSession.h"
#include "commands/CommandIds.h"

namespace visguide::ui {

EditSceneCommand::EditSceneCommand(StudioSession* session, const QString& text, Kind kind, int part,
                                   std::vector<ScenePart> before, std::vector<ScenePart> after)
    : QUndoCommand(text),
      session_(session),
      kind_(kind),
      part_(part),
      before_(std::move(before)),
      after_(std::move(after)) {}

void EditSceneCommand::redo() { session_->applyParts(after_); }
void EditSceneCommand::undo() { session_->applyParts(before_); }

int EditSceneCommand::id() const { return kind_ == Kind::Turn ? Cmd_TurnPart : -1; }

bool EditSceneCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const EditSceneCommand*>(other);  // same id: a turn
    if (o->part_ != part_) return false;
    after_ = o->after_;
    return true;
}

}  // namespace visguide::ui
