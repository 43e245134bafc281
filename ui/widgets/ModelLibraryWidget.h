#pragma once
// ModelLibraryWidget: the classes in the database and their grips; rename (in place), delete
// (undoable), export one class to JSON and import one back, with a clear message on a bad file.
#include <QWidget>

class QLabel;
class QPushButton;
class QTreeView;

namespace visguide::ui {

class ClassTreeModel;
class StudioSession;

class ModelLibraryWidget : public QWidget {
    Q_OBJECT
  public:
    explicit ModelLibraryWidget(StudioSession* session, QWidget* parent = nullptr);

    QTreeView* view() const { return view_; }
    ClassTreeModel* model() const { return model_; }
    QLabel* messageLabel() const { return message_; }
    QPushButton* renameButton() const { return rename_; }
    QPushButton* deleteButton() const { return delete_; }

    // What the Export / Import buttons do after their file dialog.
    bool exportSelected(const QString& file);
    bool importFile(const QString& file);
    void selectClass(const QString& name);
    QString selectedClass() const;

  private:
    void showMessage(const QString& text, bool error);

    StudioSession* session_;
    ClassTreeModel* model_;
    QTreeView* view_;
    QPushButton* rename_;
    QPushButton* delete_;
    QPushButton* export_;
    QPushButton* import_;
    QLabel* message_;
};

}  // namespace visguide::ui
