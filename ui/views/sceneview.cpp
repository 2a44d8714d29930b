// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "views/sceneview.h"

#include "document/casedocument.h"
#include "document/unitformat.h"
#include "render/evidencescenefigure.h"
#include "render/scenefigure.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>

namespace trajecta::ui {

SceneView::SceneView(CaseDocument* doc, QWidget* parent)
    : LivePlot(doc, std::make_unique<render::SceneFigure>(), parent),
      m_evidence(std::make_unique<render::EvidenceSceneFigure>())
{
    setObjectName(QStringLiteral("SceneView"));
    setAccessibleName(tr("Scene diagram"));
    setFocusPolicy(Qt::StrongFocus);
    setCursor(Qt::OpenHandCursor);
    setToolTip(tr("Wheel or +/- to zoom, drag to pan, 0 to fit"));
    m_figure = static_cast<render::SceneFigure*>(mutableFigure());
    m_evidence->setStyle(render::FigureStyle::screen(palette(), font()));
    followDocument();
}

SceneView::~SceneView() = default;

QStringList SceneView::dimensionLabels() const
{
    return m_figure->dimensionLabels();
}

void SceneView::refresh()
{
    ++m_refreshes;
    const render::PedestrianFigureData data = pedestrianFigureData(*m_doc);
    m_figure->setData(data, m_doc->unitSystem());
    m_showEvidence = !data.valid && m_doc->isStudentMode() && m_doc->caseData().pedestrian;
    if (m_showEvidence) {
        // Only what the evidence figure reads: the impact type and the measurements.
        render::PedestrianFigureData evidence;
        evidence.type = m_doc->caseData().pedestrian->impact;
        evidence.measured = m_doc->caseData().pedestrian->measured;
        m_evidence->setData(evidence, m_doc->unitSystem());
    }
    update();
}

void SceneView::fitToView()
{
    layoutFigure();
    m_figure->fitToView();
    update();
}

void SceneView::zoomBy(double factor, const QPointF& anchor)
{
    layoutFigure();
    m_figure->zoomBy(factor, anchor);
    update();
}

void SceneView::zoomIn()
{
    zoomBy(1.25, rect().center());
}

void SceneView::zoomOut()
{
    zoomBy(0.8, rect().center());
}

void SceneView::wheelEvent(QWheelEvent* e)
{
    const double steps = e->angleDelta().y() / 120.0;
    if (steps != 0.0)
        zoomBy(std::pow(1.15, steps), e->position());
    e->accept();
}

void SceneView::keyPressEvent(QKeyEvent* e)
{
    switch (e->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomIn();
        return;
    case Qt::Key_Minus:
        zoomOut();
        return;
    case Qt::Key_0:
        fitToView();
        return;
    default:
        FigureView::keyPressEvent(e);
    }
}

void SceneView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() == Qt::LeftButton) {
        // A pan keeps the view where the user put it, through later edits too.
        m_dragging = true;
        m_last = e->position();
        setCursor(Qt::ClosedHandCursor);
    }
    FigureView::mousePressEvent(e);
}

void SceneView::mouseReleaseEvent(QMouseEvent* e)
{
    if (e->button() == Qt::LeftButton) {
        m_dragging = false;
        setCursor(Qt::OpenHandCursor);
    }
    FigureView::mouseReleaseEvent(e);
}

void SceneView::mouseMoveEvent(QMouseEvent* e)
{
    FigureView::mouseMoveEvent(e);
    layoutFigure();
    if (m_dragging) {
        m_figure->panBy(e->position() - m_last);
        m_last = e->position();
        update();
    }
    showReadout(e->position());
}

void SceneView::paintEvent(QPaintEvent* e)
{
    if (!m_showEvidence) {
        LivePlot::paintEvent(e);
        return;
    }
    QPainter p(this);
    m_evidence->paint(&p, rect());
}

render::Figure* SceneView::replacementFigure() const
{
    return m_showEvidence ? m_evidence.get() : nullptr;
}

void SceneView::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::PaletteChange || e->type() == QEvent::FontChange ||
        e->type() == QEvent::StyleChange)
        m_evidence->setStyle(render::FigureStyle::screen(palette(), font()));
    LivePlot::changeEvent(e);
}

QString SceneView::readoutText(const QPointF& pos)
{
    if (!m_doc->isValid() || m_showEvidence)
        return QString();
    const QPointF road = m_figure->toRoad(pos);
    const core::UnitSystem units = m_doc->unitSystem();
    return tr("%1 along the road from first contact, %2 above it")
        .arg(formatDisplay(road.x(), core::Dimension::Length, units, 2),
             formatDisplay(road.y(), core::Dimension::Length, units, 2));
}

} // namespace trajecta::ui
