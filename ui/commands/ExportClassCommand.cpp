#include "commands/ExportClassCommand.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include "StudioSession.h"

namespace visguide::ui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("Undo", text); }

bool writeWhole(const QString& file, const QByteArray& bytes) {
    QSaveFile f(file);  // atomic: a reader never sees half a class
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size() && f.commit();
}
}  // namespace

ExportClassCommand::ExportClassCommand(StudioSession* session, const QString& class_name,
                                       const QString& file, QByteArray written,
                                       std::optional<QByteArray> before)
    : QUndoCommand(tr("Export class %1 to %2").arg(class_name, QFileInfo(file).fileName())),
      session_(session),
      file_(file),
      written_(std::move(written)),
      before_(std::move(before)) {}

void ExportClassCommand::redo() {
    if (on_disk_) return;
    if (!writeWhole(file_, written_)) {
        session_->notify(tr("Redo export: cannot write %1").arg(file_));
        return;
    }
    on_disk_ = true;
    session_->notify(tr("Exported again to %1.").arg(file_));
}

void ExportClassCommand::undo() {
    on_disk_ = false;
    QFile f(file_);
    if (!f.exists()) return;  // removed meanwhile: nothing of this export is left
    // Only the file this export wrote: one changed since is someone else's now.
    if (!f.open(QIODevice::ReadOnly) || f.size() != written_.size() || f.readAll() != written_) {
        session_->notify(
            tr("Undo export: %1 has changed since the export, left as it is.").arg(file_));
        return;
    }
    f.close();
    const bool ok = before_ ? writeWhole(file_, *before_) : QFile::remove(file_);
    if (!ok)
        session_->notify(tr("Undo export: cannot restore %1").arg(file_));
    else
        session_->notify(before_ ? tr("Undo export: %1 holds what it held before.").arg(file_)
                                 : tr("Undo export: removed %1.").arg(file_));
}

}  // namespace visguide::ui
