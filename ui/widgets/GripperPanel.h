#pragma once
// GripperPanel: the paper's Fig. 7. Gripper parameters (fingers, finger width and height,
// opening), the live clear-grip indicator at the tool's current location, the Gs_m it implies
// (x_off, y_off, rz_off, z_off, shown as soon as the test is ok) and "Teach grip".
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace visguide::ui {

class StudioSession;

class GripperPanel : public QWidget {
    Q_OBJECT
  public:
    explicit GripperPanel(StudioSession* session, QWidget* parent = nullptr);

    QLabel* clearIndicator() const { return indicator_; }
    QLabel* gsLabel(int i) const { return gs_[i]; }  // 0 x_off, 1 y_off, 2 rz_off, 3 z_off
    QPushButton* teachButton() const { return teach_; }
    QComboBox* classBox() const { return class_; }
    QDoubleSpinBox* openingBox() const { return opening_; }
    QComboBox* fingersBox() const { return fingers_; }
    QLabel* teachHint() const { return teachHint_; }

  private:
    void pushSettings();
    void pullSettings();
    void refreshClearGrip();
    void refreshTeachButton();

    StudioSession* session_;
    QComboBox* class_;
    QComboBox* fingers_;
    QDoubleSpinBox* width_;
    QDoubleSpinBox* height_;
    QDoubleSpinBox* opening_;
    QDoubleSpinBox* margin_;
    QLabel* indicator_;
    QLabel* fingersText_;
    QLabel* gs_[4];
    QPushButton* teach_;
    QLabel* teachHint_;
    bool pulling_ = false;
};

}  // namespace visguide::ui
