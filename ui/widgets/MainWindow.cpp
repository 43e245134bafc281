#include "widgets/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QShortcut>
#include <QStatusBar>
#include <QUndoStack>

#include "StudioSession.h"
#include "widgets/CalibrationPage.h"
#include "widgets/CameraView.h"
#include "widgets/ConveyorPage.h"
#include "widgets/GripperPanel.h"
#include "widgets/JogKeyGate.h"
#include "widgets/ModelLibraryWidget.h"
#include "widgets/RunPage.h"
#include "widgets/TeachBox.h"
#include "widgets/TeachFlowWidget.h"

namespace visguide::ui {

MainWindow::MainWindow(StudioSession* session, QWidget* parent)
    : QMainWindow(parent), session_(session) {
    setObjectName("mainWindow");
    setWindowTitle(tr("VisGuide Studio"));
    view_ = new CameraView;
    view_->setObjectName("cameraView");
    setCentralWidget(view_);

    teachBox_ = new TeachBox(session_);
    gripper_ = new GripperPanel(session_);
    flow_ = new TeachFlowWidget(session_);
    library_ = new ModelLibraryWidget(session_);
    calibration_ = new CalibrationPage(session_);
    run_ = new RunPage(session_);
    conveyor_ = new ConveyorPage;

    flowDock_ = addDock(tr("Teach flow"), "teachFlowDock", flow_, Qt::LeftDockWidgetArea);
    addDock(tr("Teach box"), "teachBoxDock", teachBox_, Qt::RightDockWidgetArea);
    addDock(tr("Gripper (Fig. 7)"), "gripperDock", gripper_, Qt::RightDockWidgetArea);
    libraryDock_ = addDock(tr("Model library"), "libraryDock", library_, Qt::LeftDockWidgetArea);
    calibrationDock_ =
        addDock(tr("Calibration"), "calibrationDock", calibration_, Qt::LeftDockWidgetArea);
    runDock_ = addDock(tr("Run"), "runDock", run_, Qt::LeftDockWidgetArea);
    tabifyDockWidget(flowDock_, libraryDock_);
    tabifyDockWidget(libraryDock_, calibrationDock_);
    tabifyDockWidget(calibrationDock_, runDock_);
    flowDock_->raise();
    // The live conveyor wants width (its own camera view beside the counters): under the
    // camera view, out of the way of teaching until the operator asks for it.
    conveyorDock_ =
        addDock(tr("Conveyor (live run)"), "conveyorDock", conveyor_, Qt::BottomDockWidgetArea);
    conveyorDock_->hide();
    connect(run_, &RunPage::conveyorRequested, this, [this] { showPage("conveyor"); });
    // The camera view gets the room; docks start at their working width (restoreState may
    // override this with the operator's own layout).
    resizeDocks({flowDock_, findChild<QDockWidget*>("teachBoxDock")}, {380, 360}, Qt::Horizontal);

    // The pendant's keys are live in the teach box and in the camera view (JogKeyGate); so is
    // "Teach grip" (Ctrl+T), which moves the robot to the safe point.
    JogKeyGate* keys = teachBox_->jogKeys();
    keys->addZone(view_);
    auto* teachKey = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_T), this);
    connect(teachKey, &QShortcut::activated, gripper_->teachButton(), &QPushButton::click);
    keys->addShortcut(teachKey, tr("Teach grip (steps 5-12 and store)"));
    jogIndicator_ = new QLabel;
    jogIndicator_->setObjectName("statusJogKeys");
    statusBar()->addPermanentWidget(jogIndicator_);
    auto showKeys = [this](bool live) {
        jogIndicator_->setProperty("live", live);
        jogIndicator_->setText(live ? tr(" JOG KEYS LIVE ") : tr(" jog keys off "));
        jogIndicator_->setStyleSheet(live ? "background: #ffb300; color: black; font-weight: bold;"
                                          : "color: #606060;");
        view_->setKeysLive(live);
    };
    connect(keys, &JogKeyGate::liveChanged, this, showKeys);
    showKeys(keys->isLive());

    cursor_ = new QLabel;
    cursor_->setObjectName("cursorLabel");
    cursor_->setMinimumWidth(360);
    statusBar()->addPermanentWidget(cursor_);

    buildMenus();
    connect(session_, &StudioSession::imageChanged, this, &MainWindow::refreshView);
    connect(session_, &StudioSession::clearGripChanged, this, &MainWindow::refreshView);
    connect(session_, &StudioSession::runFinished, this, &MainWindow::refreshView);
    connect(session_, &StudioSession::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(session_, &StudioSession::refused, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(view_, &CameraView::cursorPixel, this, &MainWindow::showCursor);
    connect(view_, &CameraView::pixelClicked, this, [this](QPointF uv, Qt::KeyboardModifiers mods) {
        // Ctrl-click puts a part of the shape chosen in the teach flow where the operator
        // clicked (the class being taught may be a new name no shape has).
        if (!(mods & Qt::ControlModifier)) return;
        if (auto xy = session_->pixelToBase(uv))
            session_->placePart(flow_->shapeBox()->currentText(), xy->x(), xy->y(), 0);
    });
    refreshView();
    restoreSettings();
    statusBar()->showMessage(
        tr("Sample cell loaded. %1").arg(teachStepHint(session_->teachStep())));
}

QDockWidget* MainWindow::addDock(const QString& title, const QString& name, QWidget* w,
                                 Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    auto* scroll = new QScrollArea;
    scroll->setWidget(w);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    dock->setWidget(scroll);
    addDockWidget(area, dock);
    return dock;
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open database..."), this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open model database"), session_->databasePath(),
                                         tr("VisGuide database (*.db *.sqlite);;All files (*)"));
        QString error;
        if (!path.isEmpty() && !session_->openDatabase(path, &error))
            QMessageBox::warning(this, tr("Open database"),
                                 tr("Cannot open %1:\n%2").arg(path, error));
    });
    open->setShortcut(QKeySequence::Open);
    QAction* save = file->addAction(tr("&Save database as..."), this, [this] {
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Save model database"), session_->databasePath(),
                                         tr("VisGuide database (*.db)"));
        QString error;
        if (!path.isEmpty() && !session_->saveDatabaseAs(path, &error))
            QMessageBox::warning(this, tr("Save database"),
                                 tr("Cannot save %1:\n%2").arg(path, error));
    });
    save->setShortcut(QKeySequence::SaveAs);
    file->addAction(tr("Reload the sample cell"), session_, &StudioSession::loadSampleCell);
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = session_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setObjectName("undoAction");
    QAction* redo = session_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setObjectName("redoAction");
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    const struct {
        const char* text;
        CameraView::Layer layer;
        const char* key;
    } layers[] = {{"Segmentation", CameraView::Segmentation, "overlay/segmentation"},
                  {"Blobs (C and MIA)", CameraView::Blobs, "overlay/blobs"},
                  {"Located instances", CameraView::Instances, "overlay/instances"},
                  {"Fingerprints", CameraView::Fingerprints, "overlay/fingerprints"}};
    QSettings settings;
    for (const auto& l : layers) {
        QAction* a = view->addAction(tr(l.text));
        a->setCheckable(true);
        const bool on = settings.value(l.key, true).toBool();
        a->setChecked(on);
        view_->setLayerVisible(l.layer, on);
        const auto layer = l.layer;
        const QString key = l.key;
        connect(a, &QAction::toggled, this, [this, layer, key](bool v) {
            view_->setLayerVisible(layer, v);
            QSettings().setValue(key, v);
        });
    }
    view->addSeparator();
    view->addAction(tr("Zoom in"), view_, &CameraView::zoomIn, QKeySequence::ZoomIn);
    view->addAction(tr("Zoom out"), view_, &CameraView::zoomOut, QKeySequence::ZoomOut);
    view->addAction(tr("Fit to window"), view_, &CameraView::fitToWindow,
                    QKeySequence(Qt::CTRL | Qt::Key_0));
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
}

void MainWindow::showPage(const QString& name) {
    QDockWidget* d = name == "library"       ? libraryDock_
                     : name == "calibration" ? calibrationDock_
                     : name == "run"         ? runDock_
                     : name == "conveyor"    ? conveyorDock_
                                             : flowDock_;
    if (d == conveyorDock_ && d->isHidden()) {
        // Coming out of hiding: room enough for its camera view and the counter table.
        d->show();
        resizeDocks({d}, {int(height() * 0.55)}, Qt::Vertical);
    }
    d->show();
    d->raise();
}

void MainWindow::refreshView() {
    if (view_->image().cacheKey() != session_->cameraImage().cacheKey())
        view_->setImage(session_->cameraImage());
    view_->setOverlay(session_->overlay());
}

void MainWindow::showCursor(QPointF uv, bool inside) {
    if (!inside) {
        cursor_->clear();
        return;
    }
    QString text = tr("u %1  v %2 px").arg(uv.x(), 0, 'f', 1).arg(uv.y(), 0, 'f', 1);
    if (auto xy = session_->pixelToBase(uv))
        text += tr("   |   x %1  y %2 mm (base)").arg(xy->x(), 0, 'f', 2).arg(xy->y(), 0, 'f', 2);
    cursor_->setText(text);
}

void MainWindow::restoreSettings() {
    QSettings s;
    const QByteArray geometry = s.value("window/geometry", QByteArray()).toByteArray();
    if (geometry.isEmpty())
        resize(1600, 1000);
    else
        restoreGeometry(geometry);
    restoreState(s.value("window/state", QByteArray()).toByteArray());
}

void MainWindow::saveSettings() const {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    s.setValue("lastDatabase", session_->databasePath());
}

void MainWindow::closeEvent(QCloseEvent* e) {
    saveSettings();
    e->accept();
}

}  // namespace visguide::ui
