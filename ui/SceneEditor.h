#pragma once
// SceneEditor: editing the simulated table from the camera view, the use case without the widget.
// A press on a part grabs it (and selects it); dragging moves it with the cursor, on the table
// plane through to.cam; the release is one undo step for the whole drag (a click without a move is
// none). A turn -- of the part under the cursor or of the one selected -- turns it about its centre
// of mass, one undo step merged with the turns before it. Where a part comes to rest follows
// PartStacking (on top of a part it overlaps, never through it). Nothing is edited on a real image.
#include <QObject>
#include <QPointF>
#include <optional>
#include <vector>

#include "scene/Scene.h"

namespace visguide::ui {

class StudioSession;

class SceneEditor : public QObject {
    Q_OBJECT
  public:
    static constexpr double kTurnStepDeg = 5;  // one key press or wheel notch

    explicit SceneEditor(StudioSession* session, QObject* parent = nullptr);

    // A press at pixel uv: true when it grabbed a part (the view then reports the drag here
    // instead of panning).
    bool press(QPointF uv);
    void dragTo(QPointF uv);   // the grabbed part follows, live, no undo step yet
    void release(QPointF uv);  // the drag's one undo step
    bool grabbing() const { return grab_.has_value(); }

    // Turns the part by deg (counter-clockwise seen from above, as theta); false when no part.
    bool turnSelected(double deg);
    bool turnAt(QPointF uv, double deg);  // selects the part under uv first

    int selected() const { return selected_; }  // 0 when none

  signals:
    void selectionChanged(int part_id);

  private:
    struct Grab {
        int part = 0;
        QPointF from_xy;  // base mm under the press
        std::vector<ScenePart> before;
        bool moved = false;
    };
    // The parts with part `id` moved or turned to `pose` and everything settled.
    std::vector<ScenePart> withPose(const std::vector<ScenePart>& parts, int id,
                                    PlanarPose pose) const;
    void select(int id);

    StudioSession* session_;
    std::optional<Grab> grab_;
    int selected_ = 0;
};

}  // namespace visguide::ui
