#pragma once
// DeleteClassCommand: removes a part class and its grips from the model database, keeping the
// whole record so that undo writes it back as it was.
#include <QString>
#include <QUndoCommand>

#include "store/PartClassRecord.h"

namespace visguide::ui {

class StudioSession;

class DeleteClassCommand : public QUndoCommand {
  public:
    DeleteClassCommand(StudioSession* session, PartClassRecord record);
    void undo() override;
    void redo() override;
    QString className() const { return QString::fromStdString(record_.name); }

  private:
    StudioSession* session_;
    PartClassRecord record_;
};

}  // namespace visguide::ui
