// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The common ground of the views over the case document (scene, throw plot, time plot): they
// follow the document, rebuild their figure's data from its current inputs and outputs on
// every evaluation and unit change, count their refreshes and repaint.

#include "render/pedestrianfiguredata.h"
#include "views/figureview.h"

#include <optional>

namespace trajecta::ui {

class CaseDocument;

/// The pedestrian figures' data from the document's current case and model evaluation.
render::PedestrianFigureData pedestrianFigureData(const CaseDocument& doc);

class LivePlot : public FigureView {
    Q_OBJECT
public:
    /// How often the plot has been redrawn from the document (tests, benchmarks).
    quint64 refreshCount() const { return m_refreshes; }

protected:
    LivePlot(CaseDocument* doc, std::unique_ptr<render::Figure> figure, QWidget* parent);
    /// Redraws on every evaluation and unit-system change of the document, and now; the
    /// last call of a derived constructor (a base constructor cannot call refresh()).
    void followDocument();
    /// Rebuilds the figure from the document; increments m_refreshes and schedules a paint.
    virtual void refresh() = 0;
    /// The readout at `pos` (widget coordinates) from the current figure, "" for none.
    virtual QString readoutText(const QPointF& pos) = 0;
    /// Emits the readout at the cursor: the plots call it from mouseMoveEvent.
    void showReadout(const QPointF& pos);
    void leaveEvent(QEvent* e) override;

    CaseDocument* m_doc;
    quint64 m_refreshes = 0;

private:
    /// Refresh, then the readout again: after an undo or a unit switch it is of the case
    /// as it is now, in the current units (or cleared when the cursor is elsewhere).
    void refreshWithReadout();

    std::optional<QPointF> m_cursor;
    bool m_readoutShown = false;
};

} // namespace trajecta::ui
