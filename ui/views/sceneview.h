// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The scene to scale over the document (render::SceneFigure): rebuilt whenever the document
// is evaluated. Wheel or +/- zoom about the cursor, drag to pan, 0 or "Fit" to fit; the
// cursor's position along and across the road is read out.

#include "views/liveplot.h"

#include <QStringList>

namespace trajecta::render {
class SceneFigure;
}

namespace trajecta::ui {

class SceneView : public LivePlot {
    Q_OBJECT
public:
    explicit SceneView(CaseDocument* doc, QWidget* parent = nullptr);

    /// Number of times the scene was rebuilt (tests, benchmark).
    quint64 rebuildCount() const { return m_refreshes; }
    /// The dimension labels currently drawn ("x_L = 5.00 ft", ...), for tests.
    QStringList dimensionLabels() const;
    const render::SceneFigure* sceneFigure() const { return m_figure; }

public slots:
    void zoomIn();
    void zoomOut();
    void fitToView();

protected:
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    QString readoutText(const QPointF& pos) override;
    void mouseReleaseEvent(QMouseEvent* e) override;

private:
    void refresh() override;
    void zoomBy(double factor, const QPointF& anchor);

    render::SceneFigure* m_figure;
    bool m_dragging = false;
    QPointF m_last;
};

} // namespace trajecta::ui
