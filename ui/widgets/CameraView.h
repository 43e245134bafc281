#pragma once
// CameraView: the camera picture with zoom (wheel, +/-), pan (drag) and toggleable overlays.
// It reports the pixel under the cursor; turning that into robot coordinates is the session's job.
// The region of interest is drawn over the picture (outside dimmed). A drawing tool turns the
// mouse into a rectangle (drag) or a polygon (click the vertices; double-click or Enter closes
// it, Backspace takes the last vertex back, Escape cancels) and hands it over in pixels, once;
// what it is for (a region of interest, a part to train) is the window's business.
// A grab test (setGrabTest) lets the window take a left press for itself -- a part to drag on the
// simulated table: the drag is then reported (grabMoved, grabReleased) instead of panning; Shift+
// wheel and the [ ] keys ask for a turn (turnRequested).
#include <QPolygonF>
#include <QRect>
#include <QWidget>
#include <functional>

#include "CameraOverlay.h"

namespace visguide::ui {

class CameraView : public QWidget {
    Q_OBJECT
  public:
    enum Layer { Segmentation = 0x1, Blobs = 0x2, Instances = 0x4, Fingerprints = 0x8 };
    Q_DECLARE_FLAGS(Layers, Layer)

    enum class DrawTool { None, Rectangle, Polygon };

    explicit CameraView(QWidget* parent = nullptr);

    // One shape: the tool goes back to None when it is drawn or cancelled.
    void setDrawTool(DrawTool tool);
    DrawTool drawTool() const { return tool_; }
    QPolygonF pendingPolygon() const { return polygon_; }

    void setImage(const QImage& image);
    const QImage& image() const { return image_; }
    void setOverlay(const CameraOverlay& overlay);
    const CameraOverlay& overlay() const { return overlay_; }

    void setLayerVisible(Layer layer, bool on);
    bool isLayerVisible(Layer layer) const { return layers_.testFlag(layer); }

    double zoom() const { return scale_; }
    void setZoom(double scale, QPointF anchor_widget);
    void zoomIn();
    void zoomOut();
    void fitToWindow();

    // Widget position <-> image pixel (pixel centres at integers).
    QPointF widgetToPixel(QPointF w) const;
    QPointF pixelToWidget(QPointF uv) const;

    QSize sizeHint() const override { return {640, 512}; }
    // Whether the pendant's keys act now: the view frames itself in amber when they do and it
    // has focus, so the operator sees where the arrows go.
    void setKeysLive(bool live);
    // Asked at a left press (no drawing tool) with the pixel under it: true takes the press.
    void setGrabTest(std::function<bool(QPointF uv, Qt::KeyboardModifiers mods)> test) {
        grabTest_ = std::move(test);
    }

  signals:
    void cursorPixel(QPointF uv, bool inside);
    void pixelClicked(QPointF uv, Qt::KeyboardModifiers modifiers);
    void layersChanged();
    // Whole pixels: the rectangle of pixels whose centres the drag covered (x, y, width, height).
    void rectangleDrawn(QRect pixels);
    void polygonDrawn(QPolygonF uv);
    // A click (no drag) with the rectangle tool: the pixel, for whoever takes a point instead.
    void rectanglePointClicked(QPointF uv);
    void drawingCancelled();
    // A press the grab test took: the pixel under the cursor as it moves, and where it let go.
    void grabMoved(QPointF uv);
    void grabReleased(QPointF uv);
    // Shift+wheel (steps: notches, + away from the operator) at uv; [ / ] (steps -1 / +1) with
    // uv the last pixel under the cursor.
    void turnRequested(QPointF uv, double steps, bool from_key);

  protected:
    void paintEvent(QPaintEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void resizeEvent(QResizeEvent*) override;
    void keyPressEvent(QKeyEvent*) override;
    void focusInEvent(QFocusEvent*) override;
    void focusOutEvent(QFocusEvent*) override;
    void mouseDoubleClickEvent(QMouseEvent*) override;

  private:
    QImage image_;
    CameraOverlay overlay_;
    Layers layers_ = Layers(Segmentation | Blobs | Instances | Fingerprints);
    double scale_ = 0.5;
    QPointF offset_;      // widget position of the image's top-left corner
    bool fitted_ = true;  // follow the window size until the operator zooms or pans
    bool dragging_ = false;
    bool dragged_ = false;
    QPoint lastMouse_;
    bool keysLive_ = false;
    std::function<bool(QPointF, Qt::KeyboardModifiers)> grabTest_;
    bool grabbing_ = false;
    QPointF lastUv_;  // under the cursor, last seen
    DrawTool tool_ = DrawTool::None;
    bool rubber_ = false;            // a rectangle being dragged
    QPointF rubberFrom_, rubberTo_;  // pixels
    QPolygonF polygon_;              // vertices clicked so far, pixels
    QPointF hover_;                  // pixels, for the polygon's next edge
    void finishPolygon();
    void endDrawing();
};

}  // namespace visguide::ui

Q_DECLARE_OPERATORS_FOR_FLAGS(visguide::ui::CameraView::Layers)
