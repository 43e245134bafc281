#pragma once
// MainWindow: VisGuide Studio's frame. The camera view in the centre; the teach flow, teach box
// and gripper panel (Fig. 7) docked beside it; the model library, calibration and run pages
// docked below; the conveyor page (a run played live) docked under the camera view, hidden until
// asked for (the run page's button, View menu). File (open / save database), Edit (undo / redo),
// View (overlays, zoom, docks). File > New database makes an empty one (never over a file);
// closing or opening another database asks first when a delete's undo would be lost. The camera
// toolbar above the view opens real images (issue 10). Window layout and overlay choices persist in
// QSettings.
#include <QMainWindow>
#include <QPair>
#include <QString>
#include <QVector>

class QDockWidget;
class QLabel;
class QPlainTextEdit;

namespace visguide::ui {

class CalibrationPage;
class CameraSourceBar;
class CameraView;
class ConveyorPage;
class GripperPanel;
class ModelLibraryWidget;
class RunPage;
class SceneEditor;
class StudioSession;
class TeachBox;
class TeachFlowWidget;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(StudioSession* session, QWidget* parent = nullptr);

    CameraView* cameraView() const { return view_; }
    SceneEditor* sceneEditor() const { return editor_; }
    CameraSourceBar* cameraSourceBar() const { return sourceBar_; }
    TeachBox* teachBox() const { return teachBox_; }
    GripperPanel* gripperPanel() const { return gripper_; }
    TeachFlowWidget* teachFlow() const { return flow_; }
    ModelLibraryWidget* library() const { return library_; }
    CalibrationPage* calibrationPage() const { return calibration_; }
    RunPage* runPage() const { return run_; }
    ConveyorPage* conveyorPage() const { return conveyor_; }
    QLabel* cursorLabel() const { return cursor_; }
    QLabel* jogKeysIndicator() const { return jogIndicator_; }
    QPlainTextEdit* messageLog() const { return log_; }
    // Brings a docked page to the front: "teach", "library", "calibration", "run", "conveyor".
    void showPage(const QString& name);
    // Every keyboard shortcut and what it does (Help > Keyboard shortcuts), from the actions.
    QVector<QPair<QString, QString>> shortcutList() const;
    void showShortcuts();
    void showTeachGuide();
    void showAbout();
    // Asks before the undo of a delete is lost (what: "the window closes"); true to go on.
    bool confirmUndoLoss(const QString& what);

  protected:
    void closeEvent(QCloseEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

  private:
    QDockWidget* addDock(const QString& title, const QString& name, QWidget* w,
                         Qt::DockWidgetArea area);
    void buildMenus();
    void restoreSettings();
    void saveSettings() const;
    void refreshView();
    void updateTitle();
    void showCursor(QPointF uv, bool inside);

    StudioSession* session_;
    CameraView* view_;
    SceneEditor* editor_;
    CameraSourceBar* sourceBar_;
    TeachBox* teachBox_;
    GripperPanel* gripper_;
    TeachFlowWidget* flow_;
    ModelLibraryWidget* library_;
    CalibrationPage* calibration_;
    RunPage* run_;
    ConveyorPage* conveyor_;
    QDockWidget* libraryDock_;
    QDockWidget* calibrationDock_;
    QDockWidget* runDock_;
    QDockWidget* conveyorDock_;
    QDockWidget* flowDock_;
    QDockWidget* teachBoxDock_;
    QLabel* cursor_;
    QLabel* jogIndicator_;
    QPlainTextEdit* log_;
    QDockWidget* logDock_;
    QString lastLogged_;
};

}  // namespace visguide::ui
