#pragma once
// ImportClassCommand: a class imported from a JSON file (ClassExchange). The session imports it
// first (so that a bad file is refused before anything is on the stack) and pushes this command
// with the record as stored; undo removes the class, redo writes the same record back. The stack
// and the database stay in step: Ctrl+Z after an import removes the imported class, and only then
// reaches the commands before it (a delete of a class of the same name, say).
#include <QString>
#include <QUndoCommand>

#include "store/PartClassRecord.h"

namespace visguide::ui {

class StudioSession;

class ImportClassCommand : public QUndoCommand {
  public:
    // record: the class as the import stored it.
    ImportClassCommand(StudioSession* session, PartClassRecord record, const QString& file);
    void undo() override;
    void redo() override;

  private:
    StudioSession* session_;
    PartClassRecord record_;
    bool stored_ = true;  // the first redo finds it in the database already
};

}  // namespace visguide::ui
