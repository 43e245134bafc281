#pragma once
// ExportClassCommand: a class exported to a JSON file (ClassExchange), one undo step. The session
// writes the file first (so that a refused export leaves nothing on the stack) and pushes this
// command with the bytes it wrote and what the file held before, if anything. Undo acts only on
// the file this export wrote: when the file still holds exactly those bytes it is removed (or
// given back its old contents when the export overwrote one); a file changed since is left alone
// and said so. Redo writes the same bytes again.
#include <QByteArray>
#include <QString>
#include <QUndoCommand>
#include <optional>

namespace visguide::ui {

class StudioSession;

class ExportClassCommand : public QUndoCommand {
  public:
    // before: the file's contents before the export, nullopt when there was no file.
    ExportClassCommand(StudioSession* session, const QString& class_name, const QString& file,
                       QByteArray written, std::optional<QByteArray> before);
    void undo() override;
    void redo() override;

    QString file() const { return file_; }

  private:
    StudioSession* session_;
    QString file_;
    QByteArray written_;
    std::optional<QByteArray> before_;
    bool on_disk_ = true;  // the first redo finds the file written already
};

}  // namespace visguide::ui
