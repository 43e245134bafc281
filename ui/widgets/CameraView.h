#pragma once
// CameraView: the camera picture with zoom (wheel, +/-), pan (drag) and toggleable overlays.
// It reports the pixel under the cursor; turning that into robot coordinates is the session's job.
#include <QWidget>

#include "CameraOverlay.h"

namespace visguide::ui {

class CameraView : public QWidget {
    Q_OBJECT
  public:
    enum Layer { Segmentation = 0x1, Blobs = 0x2, Instances = 0x4, Fingerprints = 0x8 };
    Q_DECLARE_FLAGS(Layers, Layer)

    explicit CameraView(QWidget* parent = nullptr);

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

  signals:
    void cursorPixel(QPointF uv, bool inside);
    void pixelClicked(QPointF uv, Qt::KeyboardModifiers modifiers);
    void layersChanged();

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
};

}  // namespace visguide::ui

Q_DECLARE_OPERATORS_FOR_FLAGS(visguide::ui::CameraView::Layers)
