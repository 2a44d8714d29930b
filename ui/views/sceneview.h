// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The scene to scale over the document (render::SceneFigure): rebuilt whenever the document
// is evaluated. Wheel or +/- zoom about the cursor, drag to pan, 0 or "Fit" to fit; the
// cursor's position along and across the road is read out. In student mode, while the
// hidden inputs leave the model unevaluated, it shows the case's measured evidence instead
// (render::EvidenceSceneFigure), which draws no model input nor result.

#include "views/liveplot.h"

#include <QStringList>

#include <memory>

namespace trajecta::render {
class EvidenceSceneFigure;
class SceneFigure;
} // namespace trajecta::render

namespace trajecta::ui {

class SceneView : public LivePlot {
    Q_OBJECT
public:
    explicit SceneView(CaseDocument* doc, QWidget* parent = nullptr);
    ~SceneView() override;

    /// Number of times the scene was rebuilt (tests, benchmark).
    quint64 rebuildCount() const { return m_refreshes; }
    /// The dimension labels currently drawn ("x_L = 5.00 ft", ...), for tests.
    QStringList dimensionLabels() const;
    const render::SceneFigure* sceneFigure() const { return m_figure; }
    /// True while the view shows the measured evidence instead of the scene (student mode,
    /// the model not evaluable without the hidden inputs).
    bool showsEvidence() const { return m_showEvidence; }
    const render::EvidenceSceneFigure* evidenceFigure() const { return m_evidence.get(); }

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
    void paintEvent(QPaintEvent* e) override;
    void changeEvent(QEvent* e) override;
    /// The measured evidence while it is shown.
    render::Figure* replacementFigure() const override;

private:
    void refresh() override;
    void zoomBy(double factor, const QPointF& anchor);

    render::SceneFigure* m_figure;
    std::unique_ptr<render::EvidenceSceneFigure> m_evidence;
    bool m_showEvidence = false;
    bool m_dragging = false;
    QPointF m_last;
};

} // namespace trajecta::ui
