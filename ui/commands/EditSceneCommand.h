#pragma once
// EditSceneCommand: one edit of the parts on the simulated table -- a part placed, dragged to
// another place or turned -- as one undo step over the whole list of parts before and after
// (a move can lift or drop other parts: PartStacking). Turns of the same part in a row (key
// presses, wheel notches) merge into one step, as a drag is one.
#include <QUndoCommand>
#include <vector>

#include "scene/Scene.h"

namespace visguide::ui {

class StudioSession;

class EditSceneCommand : public QUndoCommand {
  public:
    enum class Kind { Place, Move, Turn };
    EditSceneCommand(StudioSession* session, const QString& text, Kind kind, int part,
                     std::vector<ScenePart> before, std::vector<ScenePart> after);
    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

  private:
    StudioSession* session_;
    Kind kind_;
    int part_;
    std::vector<ScenePart> before_, after_;
};

}  // namespace visguide::ui
