#include "commands/ImportClassCommand.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "StudioSession.h"
#include "store/ModelDatabase.h"

namespace visguide::ui {

ImportClassCommand::ImportClassCommand(StudioSession* session, PartClassRecord record,
                                       const QString& file)
    : QUndoCommand(QCoreApplication::translate("Undo", "Import class %1 from %2")
                       .arg(QString::fromStdString(record.name), QFileInfo(file).fileName())),
      session_(session),
      record_(std::move(record)) {}

void ImportClassCommand::redo() {
    if (stored_) return;
    try {
        session_->database().writeClass(record_, visguide::IfExists::Fail);
        stored_ = true;
    } catch (const std::exception& e) {
        session_->notify(
            QCoreApplication::translate("Undo", "Redo import failed: %1").arg(e.what()));
    }
    emit session_->libraryChanged();
}

void ImportClassCommand::undo() {
    try {
        session_->database().removeClass(record_.name);
        stored_ = false;
    } catch (const std::exception& e) {
        session_->notify(
            QCoreApplication::translate("Undo", "Undo import failed: %1").arg(e.what()));
    }
    emit session_->libraryChanged();
}

}  // namespace visguide::ui
