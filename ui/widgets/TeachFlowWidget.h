#pragma once
// TeachFlowWidget: the guided teach flow. Lists the paper's section 4 steps, marks the ones
// done, and always says what to do next; after a teaching it shows the V+ step trace (pt.rob,
// pt.vis, vis.loc, grip.par, rot_rz) so the operator can hold it against Fig. 4.
#include <QWidget>

class QLabel;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QComboBox;

namespace visguide::ui {

class StudioSession;

class TeachFlowWidget : public QWidget {
    Q_OBJECT
  public:
    explicit TeachFlowWidget(StudioSession* session, QWidget* parent = nullptr);
    QLabel* nextLabel() const { return next_; }
    QListWidget* stepList() const { return steps_; }
    QPushButton* placeButton() const { return place_; }
    QComboBox* shapeBox() const { return shape_; }

  private:
    void refresh();

    StudioSession* session_;
    QComboBox* shape_;
    QPushButton* place_;
    QPushButton* clear_;
    QListWidget* steps_;
    QLabel* next_;
    QPlainTextEdit* trace_;
};

}  // namespace visguide::ui
