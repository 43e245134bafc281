#include "widgets/CameraView.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <QtMath>
#include <algorithm>
#include <cmath>

namespace visguide::ui {

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
    setMouseTracking(true);
    setFocusPolicy(Qt::ClickFocus);
    setMinimumSize(320, 256);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void CameraView::setImage(const QImage& image) {
    const bool resized = image.size() != image_.size();
    image_ = image;
    if (resized) fitToWindow();
    update();
}

void CameraView::setDrawTool(DrawTool tool) {
    tool_ = tool;
    rubber_ = false;
    polygon_.clear();
    setCursor(tool == DrawTool::None ? Qt::ArrowCursor : Qt::CrossCursor);
    update();
}

void CameraView::endDrawing() {
    tool_ = DrawTool::None;
    rubber_ = false;
    polygon_.clear();
    setCursor(Qt::ArrowCursor);
    update();
}

void CameraView::finishPolygon() {
    if (polygon_.size() < 3) return;
    const QPolygonF done = polygon_;
    endDrawing();
    emit polygonDrawn(done);
}

void CameraView::setOverlay(const CameraOverlay& overlay) {
    overlay_ = overlay;
    update();
}

void CameraView::setLayerVisible(Layer layer, bool on) {
    if (layers_.testFlag(layer) == on) return;
    layers_.setFlag(layer, on);
    update();
    emit layersChanged();
}

void CameraView::setZoom(double scale, QPointF anchor) {
    scale = std::clamp(scale, 0.05, 32.0);
    const QPointF uv = widgetToPixel(anchor);
    scale_ = scale;
    fitted_ = false;
    // Keep the pixel under the anchor where it was.
    offset_ = anchor - (uv + QPointF(0.5, 0.5)) * scale_;
    update();
}

void CameraView::zoomIn() { setZoom(scale_ * 1.25, rect().center()); }
void CameraView::zoomOut() { setZoom(scale_ / 1.25, rect().center()); }

void CameraView::fitToWindow() {
    if (image_.isNull() || width() <= 0 || height() <= 0) return;
    scale_ = std::min(double(width()) / image_.width(), double(height()) / image_.height());
    offset_ =
        QPointF((width() - image_.width() * scale_) / 2, (height() - image_.height() * scale_) / 2);
    fitted_ = true;
    update();
}

QPointF CameraView::widgetToPixel(QPointF w) const {
    return (w - offset_) / scale_ - QPointF(0.5, 0.5);
}

QPointF CameraView::pixelToWidget(QPointF uv) const {
    return offset_ + (uv + QPointF(0.5, 0.5)) * scale_;
}

void CameraView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(40, 40, 44));
    if (image_.isNull()) {
        p.setPen(Qt::lightGray);
        p.drawText(rect(), Qt::AlignCenter, tr("No camera image"));
        return;
    }
    p.save();
    p.translate(offset_);
    p.scale(scale_, scale_);
    p.setRenderHint(QPainter::SmoothPixmapTransform, scale_ < 1.0);
    p.drawImage(QPointF(0, 0), image_);
    if (layers_.testFlag(Segmentation) && !overlay_.segmentation.isNull())
        p.drawImage(QPointF(0, 0), overlay_.segmentation);
    p.restore();

    // Overlays are drawn in widget space so that line widths and text stay readable at any zoom,
    // and only over the picture: nothing lands in the letterbox around it.
    const QRectF picture(offset_, QSizeF(image_.width() * scale_, image_.height() * scale_));
    p.setClipRect(picture.intersected(QRectF(rect())));
    p.setRenderHint(QPainter::Antialiasing);
    if (!overlay_.roi.isEmpty()) {
        // The region of interest: everything outside it dimmed, its outline drawn.
        QPolygonF roiW;
        for (const QPointF& uv : overlay_.roi) roiW << pixelToWidget(uv);
        QPainterPath outside;
        outside.addRect(picture);
        QPainterPath inside;
        inside.addPolygon(roiW);
        inside.closeSubpath();
        p.fillPath(outside.subtracted(inside), QColor(0, 0, 0, 130));
        p.setPen(QPen(QColor(0, 210, 255), 1.5, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawPolygon(roiW);
    }
    auto axis = [&](QPointF uv, double angle_deg, double len_px) {
        const double a = qDegreesToRadians(angle_deg);
        return pixelToWidget(uv + QPointF(std::cos(a), std::sin(a)) * len_px);
    };
    if (layers_.testFlag(Blobs)) {
        p.setPen(QPen(QColor(255, 200, 0), 1.5));
        for (const auto& b : overlay_.blobs) {
            const QPointF c = pixelToWidget(b.uv_C);
            p.drawLine(c + QPointF(-5, 0), c + QPointF(5, 0));
            p.drawLine(c + QPointF(0, -5), c + QPointF(0, 5));
            p.setPen(QPen(QColor(255, 200, 0), 1.0, Qt::DashLine));
            p.drawLine(axis(b.uv_C, b.mia_deg + 180, b.length_px),
                       axis(b.uv_C, b.mia_deg, b.length_px));
            p.setPen(QPen(QColor(255, 200, 0), 1.5));
            p.drawText(c + QPointF(6, -6), QStringLiteral("C"));
        }
    }
    if (layers_.testFlag(Instances)) {
        for (const auto& inst : overlay_.instances) {
            const QPointF o = pixelToWidget(inst.uv_obj);
            const QColor col = inst.picked ? QColor(0, 220, 120) : QColor(80, 160, 255);
            p.setPen(QPen(Qt::red, 2));
            p.drawLine(o, axis(inst.uv_obj, inst.angle_deg, 30));
            p.setPen(QPen(Qt::green, 2));
            p.drawLine(o, axis(inst.uv_obj, inst.angle_deg + 90, 30));
            if (inst.blocked) {  // "no clear grip": a red cross over the part's origin
                p.setPen(QPen(QColor(230, 30, 30), 3));
                p.drawLine(o + QPointF(-12, -12), o + QPointF(12, 12));
                p.drawLine(o + QPointF(-12, 12), o + QPointF(12, -12));
            }
            p.setPen(inst.blocked ? QColor(255, 90, 90) : col);
            p.drawText(o + QPointF(8, 16), inst.label);
        }
    }
    if (layers_.testFlag(Fingerprints)) {
        // The tool centre: the midpoint of the fingers. Each finger's number (from 1, as the
        // gripper panel counts) and background share go on its far side from there, clear of the
        // part's C mark between the fingers.
        QPointF centre;
        for (const auto& f : overlay_.fingers) centre += f.corners_px.boundingRect().center();
        if (!overlay_.fingers.isEmpty()) centre /= overlay_.fingers.size();
        const QPointF centreW = pixelToWidget(centre);
        for (int i = 0; i < overlay_.fingers.size(); ++i) {
            const auto& f = overlay_.fingers[i];
            QPolygonF poly;
            for (const QPointF& uv : f.corners_px) poly << pixelToWidget(uv);
            const QColor col = !f.visible ? QColor(160, 160, 160)
                               : f.clear  ? QColor(0, 200, 0)
                                          : QColor(230, 30, 30);
            QColor fill = col;
            fill.setAlpha(70);
            p.setPen(QPen(col, 2));
            p.setBrush(fill);
            p.drawPolygon(poly);
            p.setBrush(Qt::NoBrush);
            const QPointF mid = poly.boundingRect().center();
            QPointF out = mid - centreW;
            const double len = std::hypot(out.x(), out.y());
            out = len > 1e-6 ? out / len : QPointF(0, -1);
            const double reach =
                0.5 * std::hypot(poly.boundingRect().width(), poly.boundingRect().height());
            const QPointF at = mid + out * (reach + 10);
            QString text = QString::number(i + 1);
            if (f.background >= 0)
                text += QStringLiteral("  %1%").arg(f.background * 100.0, 0, 'f', 1);
            const QRectF box = p.fontMetrics().boundingRect(text).adjusted(-3, -1, 3, 1);
            const QRectF where(at - QPointF(box.width() / 2, box.height() / 2), box.size());
            p.fillRect(where, QColor(0, 0, 0, 140));
            p.setPen(col.lighter(130));
            p.drawText(where, Qt::AlignCenter, text);
        }
    }
    // The shape being drawn.
    p.setPen(QPen(QColor(255, 230, 0), 2, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    if (rubber_)
        p.drawRect(QRectF(pixelToWidget(rubberFrom_), pixelToWidget(rubberTo_)).normalized());
    if (!polygon_.isEmpty()) {
        QPolygonF w;
        for (const QPointF& uv : polygon_) w << pixelToWidget(uv);
        p.drawPolyline(w);
        p.setPen(QPen(QColor(255, 230, 0), 1, Qt::DotLine));
        p.drawLine(w.last(), pixelToWidget(hover_));
        p.setBrush(QColor(255, 230, 0));
        for (const QPointF& v : w) p.drawEllipse(v, 3, 3);
    }
    p.setClipping(false);
    if (hasFocus() && keysLive_) {  // the jog keys act here
        p.setPen(QPen(QColor(255, 179, 0), 3));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(rect()).adjusted(1.5, 1.5, -1.5, -1.5));
    }
}

void CameraView::wheelEvent(QWheelEvent* e) {
    if (e->modifiers() & Qt::ShiftModifier) {
        // Some platforms turn a Shift+wheel into a horizontal one.
        const QPoint d = e->angleDelta();
        emit turnRequested(widgetToPixel(e->position()), (d.y() ? d.y() : d.x()) / 120.0, false);
        e->accept();
        return;
    }
    const double steps = e->angleDelta().y() / 120.0;
    setZoom(scale_ * std::pow(1.25, steps), e->position());
    e->accept();
}

void CameraView::mousePressEvent(QMouseEvent* e) {
    if (tool_ == DrawTool::Rectangle && e->button() == Qt::LeftButton && !image_.isNull()) {
        rubber_ = true;
        rubberFrom_ = rubberTo_ = widgetToPixel(e->localPos());
        update();
        return;
    }
    if (tool_ == DrawTool::Polygon && e->button() == Qt::LeftButton) return;  // on release
    if (e->button() == Qt::LeftButton && grabTest_ && !image_.isNull() &&
        grabTest_(widgetToPixel(e->localPos()), e->modifiers())) {
        grabbing_ = true;
        return;
    }
    if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton) {
        dragging_ = true;
        dragged_ = false;
        lastMouse_ = e->pos();
    }
}

void CameraView::mouseMoveEvent(QMouseEvent* e) {
    if (rubber_) {
        rubberTo_ = widgetToPixel(e->localPos());
        update();
    }
    if (tool_ == DrawTool::Polygon) {
        hover_ = widgetToPixel(e->localPos());
        if (!polygon_.isEmpty()) update();
    }
    if (grabbing_) emit grabMoved(widgetToPixel(e->localPos()));
    if (dragging_) {
        const QPoint d = e->pos() - lastMouse_;
        if (d.manhattanLength() > 2 || dragged_) {
            dragged_ = true;
            fitted_ = false;
            offset_ += d;
            lastMouse_ = e->pos();
            update();
        }
    }
    const QPointF uv = widgetToPixel(e->localPos());
    lastUv_ = uv;
    const bool inside = !image_.isNull() && uv.x() >= -0.5 && uv.y() >= -0.5 &&
                        uv.x() < image_.width() - 0.5 && uv.y() < image_.height() - 0.5;
    emit cursorPixel(uv, inside);
}

void CameraView::mouseReleaseEvent(QMouseEvent* e) {
    if (rubber_ && e->button() == Qt::LeftButton) {
        rubberTo_ = widgetToPixel(e->localPos());
        // The pixels whose centres lie inside the dragged rectangle, within the image.
        const QRectF r = QRectF(rubberFrom_, rubberTo_).normalized();
        const int x0 = std::max(0, int(std::ceil(r.left())));
        const int y0 = std::max(0, int(std::ceil(r.top())));
        const int x1 = std::min(image_.width() - 1, int(std::floor(r.right())));
        const int y1 = std::min(image_.height() - 1, int(std::floor(r.bottom())));
        const QPointF at = rubberTo_;
        endDrawing();
        if (x1 - x0 >= 1 && y1 - y0 >= 1)
            emit rectangleDrawn(QRect(x0, y0, x1 - x0 + 1, y1 - y0 + 1));
        else
            emit rectanglePointClicked(at);  // a click, not a rectangle
        return;
    }
    if (tool_ == DrawTool::Polygon && e->button() == Qt::LeftButton) {
        const QPointF uv = widgetToPixel(e->localPos());
        const QPointF clamped(std::clamp(uv.x(), 0.0, image_.width() - 1.0),
                              std::clamp(uv.y(), 0.0, image_.height() - 1.0));
        if (polygon_.isEmpty() || QLineF(polygon_.last(), clamped).length() > 0.5)
            polygon_ << clamped;
        hover_ = clamped;
        update();
        return;
    }
    if (grabbing_ && e->button() == Qt::LeftButton) {
        grabbing_ = false;
        emit grabReleased(widgetToPixel(e->localPos()));
        return;
    }
    if (dragging_ && !dragged_ && e->button() == Qt::LeftButton)
        emit pixelClicked(widgetToPixel(e->localPos()), e->modifiers());
    dragging_ = false;
}

void CameraView::setKeysLive(bool live) {
    keysLive_ = live;
    update();
}

void CameraView::focusInEvent(QFocusEvent* e) {
    QWidget::focusInEvent(e);
    update();
}

void CameraView::focusOutEvent(QFocusEvent* e) {
    QWidget::focusOutEvent(e);
    update();
}

void CameraView::resizeEvent(QResizeEvent*) {
    if (fitted_) fitToWindow();
}

void CameraView::mouseDoubleClickEvent(QMouseEvent* e) {
    if (tool_ == DrawTool::Polygon && e->button() == Qt::LeftButton) {
        finishPolygon();  // the double-click's first click added the last vertex
        return;
    }
    QWidget::mouseDoubleClickEvent(e);
}

void CameraView::keyPressEvent(QKeyEvent* e) {
    if (tool_ != DrawTool::None) {
        switch (e->key()) {
            case Qt::Key_Escape:
                endDrawing();
                emit drawingCancelled();
                return;
            case Qt::Key_Return:
            case Qt::Key_Enter:
                if (tool_ == DrawTool::Polygon) finishPolygon();
                return;
            case Qt::Key_Backspace:
                if (!polygon_.isEmpty()) polygon_.removeLast();
                update();
                return;
            default:
                break;
        }
    }
    switch (e->key()) {
        case Qt::Key_Plus:
        case Qt::Key_Equal:
            zoomIn();
            break;
        case Qt::Key_Minus:
            zoomOut();
            break;
        case Qt::Key_0:
            fitToWindow();
            break;
        case Qt::Key_BracketLeft:
        case Qt::Key_BracketRight:
            emit turnRequested(lastUv_, e->key() == Qt::Key_BracketRight ? 1 : -1, true);
            break;
        default:
            QWidget::keyPressEvent(e);
    }
}

}  // namespace visguide::ui
