#include "widgets/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QResizeEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QShortcut>
#include <QStatusBar>
#include <QTableWidget>
#include <QTime>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <memory>

#include "SceneEditor.h"
#include "StudioSession.h"
#include "TeachStep.h"
#include "cellfile/CellDescription.h"
#include "widgets/CalibrationPage.h"
#include "widgets/CameraSourceBar.h"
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
    // The camera toolbar heads the view's own column, not the window: the docks beside it keep
    // their height, so the window still fits 1024x700.
    sourceBar_ = new CameraSourceBar(session_, view_);
    auto* centre = new QWidget;
    centre->setObjectName("cameraColumn");
    auto* column = new QVBoxLayout(centre);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(0);
    column->addWidget(sourceBar_);
    column->addWidget(view_, 1);
    setCentralWidget(centre);

    teachBox_ = new TeachBox(session_);
    gripper_ = new GripperPanel(session_);
    flow_ = new TeachFlowWidget(session_);
    library_ = new ModelLibraryWidget(session_);
    calibration_ = new CalibrationPage(session_);
    run_ = new RunPage(session_);
    conveyor_ = new ConveyorPage;
    conveyor_->setCell(std::make_shared<const CellDescription>(session_->cellDescription()));

    flowDock_ = addDock(tr("Teach flow"), "teachFlowDock", flow_, Qt::LeftDockWidgetArea);
    teachBoxDock_ = addDock(tr("Teach box"), "teachBoxDock", teachBox_, Qt::RightDockWidgetArea);
    // The gripper panel (Fig. 7) under the teach flow, the teach box alone on the right: both
    // columns then fit the height of a 700 px window with every control in view.
    QDockWidget* gripperDock =
        addDock(tr("Gripper (Fig. 7)"), "gripperDock", gripper_, Qt::LeftDockWidgetArea);
    libraryDock_ = addDock(tr("Library"), "libraryDock", library_, Qt::LeftDockWidgetArea);
    calibrationDock_ =
        addDock(tr("Calibration"), "calibrationDock", calibration_, Qt::LeftDockWidgetArea);
    runDock_ = addDock(tr("Run"), "runDock", run_, Qt::LeftDockWidgetArea);
    tabifyDockWidget(flowDock_, libraryDock_);
    tabifyDockWidget(libraryDock_, calibrationDock_);
    tabifyDockWidget(calibrationDock_, runDock_);
    // Every message and refusal, whole and in order (the status bar shows only the last).
    log_ = new QPlainTextEdit;
    log_->setObjectName("messageLog");
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(2000);
    // Under the teach box, in view while teaching.
    logDock_ = addDock(tr("Log"), "logDock", log_, Qt::RightDockWidgetArea);
    flowDock_->raise();

    // The live conveyor wants width (its own camera view beside the counters): under the
    // camera view, out of the way of teaching until the operator asks for it.
    conveyorDock_ =
        addDock(tr("Conveyor (live run)"), "conveyorDock", conveyor_, Qt::BottomDockWidgetArea);
    conveyorDock_->hide();
    connect(run_, &RunPage::conveyorRequested, this, [this] { showPage("conveyor"); });
    // The camera view gets the room: docks start at the width their pages need (restoreState may
    // override this with the operator's own layout).
    resizeDocks({flowDock_, teachBoxDock_}, {1, 1}, Qt::Horizontal);
    resizeDocks({gripperDock}, {gripper_->sizeHint().height() + 30}, Qt::Vertical);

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
    updateTitle();
    connect(session_, &StudioSession::databaseChanged, this, &MainWindow::updateTitle);
    connect(session_, &StudioSession::imageChanged, this, &MainWindow::refreshView);
    connect(session_, &StudioSession::clearGripChanged, this, &MainWindow::refreshView);
    connect(session_, &StudioSession::runFinished, this, &MainWindow::refreshView);
    auto log = [this](const QString& m) {
        if (m == lastLogged_) return;  // a refusal that is also a message: once
        lastLogged_ = m;
        log_->appendPlainText(QTime::currentTime().toString("HH:mm:ss  ") + m);
    };
    connect(session_, &StudioSession::message, this, log);
    connect(session_, &StudioSession::refused, this, log);
    connect(session_, &StudioSession::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(session_, &StudioSession::refused, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    connect(view_, &CameraView::cursorPixel, this, &MainWindow::showCursor);
    connect(view_, &CameraView::pixelClicked, this, [this](QPointF uv, Qt::KeyboardModifiers mods) {
        if (session_->showsRealImage()) return;  // no simulated table in a photograph
        // Ctrl-click puts a part of the shape chosen in the teach flow where the operator
        // clicked (the class being taught may be a new name no shape has).
        if (!(mods & Qt::ControlModifier)) return;
        if (auto xy = session_->pixelToBase(uv))
            session_->placePart(flow_->shapeBox()->currentText(), xy->x(), xy->y(), 0);
    });
    // Scene editing on the simulated table: drag a part to move it, [ ] or Shift+wheel to turn
    // it (SceneEditor; each an undo step). Ctrl-click still places; a press off the parts pans.
    editor_ = new SceneEditor(session_, this);
    view_->setGrabTest([this](QPointF uv, Qt::KeyboardModifiers mods) {
        if (mods & Qt::ControlModifier || session_->showsRealImage()) return false;
        return editor_->press(uv);
    });
    connect(view_, &CameraView::grabMoved, editor_, &SceneEditor::dragTo);
    connect(view_, &CameraView::grabReleased, editor_, &SceneEditor::release);
    connect(view_, &CameraView::turnRequested, this, [this](QPointF uv, double steps, bool key) {
        if (session_->showsRealImage()) return;
        const double deg = steps * SceneEditor::kTurnStepDeg;
        // A key turns the part selected; the wheel the part under the cursor (else the selected).
        if (key || !editor_->turnAt(uv, deg)) editor_->turnSelected(deg);
    });
    refreshView();
    restoreSettings();
    statusBar()->showMessage(
        tr("Sample cell loaded. %1").arg(teachStepHint(session_->teachStep())));
}

namespace {
// A dock's scroll area that is never narrower than its page: the dock cannot be dragged (or
// squeezed by a small window) below the page's minimum width, so nothing is cut off or scrolled
// sideways; pages taller than the dock scroll vertically.
class DockScrollArea : public QScrollArea {
  public:
    // keep_height: the page is never squeezed vertically either (the gripper panel, the teach
    // box: controls the operator needs in view all the time).
    explicit DockScrollArea(bool keep_height) : keep_height_(keep_height) {}
    QSize minimumSizeHint() const override {
        const QSize page = widget() ? widget()->minimumSizeHint() : QSize();
        int height = 48;
        if (keep_height_ && widget()) {
            // Wrapped labels are tallest at the narrowest width.
            height = page.height();
            if (widget()->hasHeightForWidth())
                height = std::max(height, widget()->heightForWidth(page.width()));
            height += 2 * frameWidth();
        }
        // A page kept whole never scrolls, so it needs no room for the scroll bar.
        const int bar = keep_height_ ? 0 : verticalScrollBar()->sizeHint().width();
        return {page.width() + bar + 2 * frameWidth(), height};
    }
    bool eventFilter(QObject* o, QEvent* e) override {
        // A page whose content changed (a longer message) asks the dock for room again.
        if (o == widget() && e->type() == QEvent::LayoutRequest) updateGeometry();
        return QScrollArea::eventFilter(o, e);
    }
    QSize sizeHint() const override {
        const QSize page = widget() ? widget()->sizeHint() : QSize();
        return {std::max(page.width(), minimumSizeHint().width()), page.height()};
    }

  private:
    bool keep_height_;
};
}  // namespace

QDockWidget* MainWindow::addDock(const QString& title, const QString& name, QWidget* w,
                                 Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    const bool keep = w == gripper_ || w == teachBox_;
    auto* scroll = new DockScrollArea(keep);
    if (keep) scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setObjectName(name + "Scroll");
    scroll->setWidget(w);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    dock->setWidget(scroll);
    addDockWidget(area, dock);
    return dock;
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* create = file->addAction(tr("&New database..."), this, [this] {
        if (!confirmUndoLoss(tr("opening another database"))) return;
        // The session refuses an existing file; the dialog must not offer to overwrite one.
        const QString path = QFileDialog::getSaveFileName(
            this, tr("New model database"), QFileInfo(session_->databasePath()).absolutePath(),
            tr("VisGuide database (*.db)"), nullptr, QFileDialog::DontConfirmOverwrite);
        QString error;
        if (!path.isEmpty() && !session_->newDatabase(path, &error)) {
            session_->refuse(tr("New database refused: %1").arg(error));
            QMessageBox::warning(this, tr("New database"),
                                 tr("Cannot create %1:\n%2").arg(path, error));
        }
    });
    create->setObjectName("newDatabaseAction");
    create->setShortcut(QKeySequence::New);
    QAction* open = file->addAction(tr("&Open database..."), this, [this] {
        if (!confirmUndoLoss(tr("opening another database"))) return;
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open model database"), session_->databasePath(),
                                         tr("VisGuide database (*.db *.sqlite);;All files (*)"));
        QString error;
        if (!path.isEmpty() && !session_->openDatabase(path, &error))
            QMessageBox::warning(this, tr("Open database"),
                                 tr("Cannot open %1:\n%2").arg(path, error));
    });
    open->setObjectName("openDatabaseAction");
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
    file->addActions(sourceBar_->fileActions());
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

    QMenu* camera = menuBar()->addMenu(tr("&Camera"));
    camera->setObjectName("cameraMenu");
    camera->addActions(
        {sourceBar_->previousAction(), sourceBar_->nextAction(), sourceBar_->liveAction()});
    camera->addSeparator();
    camera->addActions({sourceBar_->roiRectangleAction(), sourceBar_->roiPolygonAction(),
                        sourceBar_->clearRoiAction()});
    camera->addSeparator();
    camera->addAction(sourceBar_->trainBoxAction());

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName("viewMenu");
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

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName("helpMenu");
    QAction* keys = help->addAction(tr("&Keyboard shortcuts"), this, &MainWindow::showShortcuts);
    keys->setObjectName("shortcutsAction");
    keys->setShortcut(QKeySequence::HelpContents);
    QAction* guide = help->addAction(tr("&Teach flow guide"), this, &MainWindow::showTeachGuide);
    guide->setObjectName("teachGuideAction");
    QAction* about = help->addAction(tr("&About VisGuide Studio"), this, &MainWindow::showAbout);
    about->setObjectName("aboutAction");
}

QVector<QPair<QString, QString>> MainWindow::shortcutList() const {
    // Generated from the actions and the pendant's shortcuts themselves, so it cannot drift.
    QVector<QPair<QString, QString>> rows;
    for (QAction* menu : menuBar()->actions()) {
        if (!menu->menu()) continue;
        for (QAction* a : menu->menu()->actions())
            for (const QKeySequence& k : a->shortcuts())
                rows.push_back({k.toString(QKeySequence::NativeText), a->text().remove('&')});
    }
    for (const JogKeyGate::Entry& e : teachBox_->jogKeys()->shortcuts())
        if (e.shortcut)
            rows.push_back({e.shortcut->key().toString(QKeySequence::NativeText),
                            e.what + tr(" (teach box or camera view focused)")});
    for (QPushButton* b : findChildren<QPushButton*>())
        if (!b->shortcut().isEmpty())
            rows.push_back(
                {b->shortcut().toString(QKeySequence::NativeText), b->text().remove('&')});
    rows.push_back({tr("Ctrl+click"), tr("Place the teach flow's shape in the camera view")});
    rows.push_back({tr("Drag a part"), tr("Move it on the simulated table (camera view)")});
    rows.push_back({tr("[ / ]  or  Shift+wheel"),
                    tr("Turn the part selected / under the cursor by %1 deg (camera view)")
                        .arg(SceneEditor::kTurnStepDeg)});
    rows.push_back(
        {tr("Wheel / + / - / 0"), tr("Zoom the camera view in, out, fit (view focused)")});
    return rows;
}

void MainWindow::showShortcuts() {
    auto* dialog = findChild<QDialog*>("shortcutDialog");
    if (!dialog) {
        dialog = new QDialog(this);
        dialog->setObjectName("shortcutDialog");
        dialog->setWindowTitle(tr("Keyboard shortcuts"));
        auto* layout = new QVBoxLayout(dialog);
        auto* table = new QTableWidget(0, 2);
        table->setObjectName("shortcutTable");
        table->setHorizontalHeaderLabels({tr("Key"), tr("Action")});
        table->horizontalHeader()->setStretchLastSection(true);
        table->verticalHeader()->hide();
        table->setEditTriggers(QAbstractItemView::NoEditTriggers);
        layout->addWidget(table);
        dialog->resize(560, 520);
    }
    auto* table = dialog->findChild<QTableWidget*>("shortcutTable");
    const auto rows = shortcutList();
    table->setRowCount(rows.size());
    for (int r = 0; r < rows.size(); ++r) {
        table->setItem(r, 0, new QTableWidgetItem(rows[r].first));
        table->setItem(r, 1, new QTableWidgetItem(rows[r].second));
    }
    table->resizeColumnToContents(0);
    dialog->show();
    dialog->raise();
}

void MainWindow::showTeachGuide() {
    QString html =
        tr("<p>Teaching a grip follows section 4 of the paper; each step is ticked by "
           "the action that does it.</p><ol>");
    for (int i = 0; i < teachStepCount() - 1; ++i) {
        const auto step = static_cast<TeachStep>(i);
        QString title = teachStepTitle(step);
        title.remove(QRegularExpression(QStringLiteral("^\\d+\\.\\s*")));
        html += QStringLiteral("<li><b>%1</b>").arg(title.toHtmlEscaped());
        if (i == 0 || teachStepHint(step) != teachStepHint(static_cast<TeachStep>(i - 1)))
            html += QStringLiteral("<br>%1").arg(teachStepHint(step).toHtmlEscaped());
        html += QStringLiteral("</li>");
    }
    html += QStringLiteral("</ol>");
    auto* box =
        new QMessageBox(QMessageBox::Information, tr("Teach flow"), html, QMessageBox::Close, this);
    box->setObjectName("teachGuide");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void MainWindow::showAbout() {
    auto* box = new QMessageBox(
        QMessageBox::NoIcon, tr("About VisGuide Studio"),
        tr("<h3>VisGuide Studio</h3><p>Teach vision-guided grasps on a simulated SCARA cell: the "
           "camera view, the teach box, the gripper panel with the clear-grip test and Gs_m "
           "(Fig. 7), the model library, calibration and the conveyor run.</p><p>Database: %1</p>"
           "<p>Qt %2</p>")
            .arg(session_->databasePath().toHtmlEscaped(), QString::fromLatin1(qVersion())),
        QMessageBox::Close, this);
    box->setObjectName("aboutBox");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void MainWindow::updateTitle() {
    // The open database in the title: its file name first, the folder after it.
    const QFileInfo db(session_->databasePath());
    setWindowTitle(tr("%1 (%2) - VisGuide Studio")
                       .arg(db.fileName(), QDir::toNativeSeparators(db.absolutePath())));
}

void MainWindow::showPage(const QString& name) {
    QDockWidget* d = name == "library"       ? libraryDock_
                     : name == "calibration" ? calibrationDock_
                     : name == "run"         ? runDock_
                     : name == "conveyor"    ? conveyorDock_
                     : name == "log"         ? logDock_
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
    // Version 2: the gripper panel under the teach flow (issue 13); older layouts are ignored.
    restoreState(s.value("window/state", QByteArray()).toByteArray(), 2);
}

void MainWindow::saveSettings() const {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState(2));
    s.setValue("lastDatabase", session_->databasePath());
}

void MainWindow::resizeEvent(QResizeEvent* e) {
    QMainWindow::resizeEvent(e);
    // A smaller window takes its width from the docks first (down to what their pages need),
    // so that the camera view keeps its share instead of shrinking alone.
    if (e->oldSize().isValid() && e->size().width() < e->oldSize().width() &&
        view_->width() < width() / 2)
        resizeDocks({flowDock_, teachBoxDock_}, {1, 1}, Qt::Horizontal);
}

bool MainWindow::confirmUndoLoss(const QString& what) {
    // Deletes ask nothing while Edit > Undo can bring the class back; only when that undo is
    // about to go (the stack is not kept past the window or the database) does the window ask.
    const QStringList lost = session_->deletesLostWithUndo();
    if (lost.isEmpty()) return true;
    QMessageBox box(QMessageBox::Warning, tr("Deleted classes"),
                    tr("%n deleted class(es) (%1) can be brought back with Edit > Undo only until "
                       "%2.",
                       nullptr, lost.size())
                        .arg(lost.join(", "), what),
                    QMessageBox::NoButton, this);
    box.setObjectName("undoLossBox");
    box.setInformativeText(tr("Go on and lose their undo?"));
    QPushButton* go = box.addButton(tr("Go on"), QMessageBox::DestructiveRole);
    go->setObjectName("undoLossGoOn");
    QPushButton* back = box.addButton(QMessageBox::Cancel);
    back->setObjectName("undoLossCancel");
    box.setDefaultButton(back);
    box.exec();
    return box.clickedButton() == go;
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!confirmUndoLoss(tr("the window closes"))) {
        e->ignore();
        return;
    }
    saveSettings();
    e->accept();
}

}  // namespace visguide::ui
