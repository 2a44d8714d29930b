// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The common ground of the interactive views: a plain widget that paints one render/ figure
// over its whole area, styled from the widget's palette and font (a dark desktop theme gives
// a dark figure), and reports the value under the cursor. The figure does the drawing and
// the data <-> pixel mapping; a view only feeds it data and turns mouse events into
// readouts, zooms and drags.

#include "render/figure.h"

#include <QWidget>

#include <memory>
#include <vector>

namespace trajecta::ui {

class FigureView : public QWidget {
    Q_OBJECT
public:
    ~FigureView() override;

    /// The widget the figure is painted on (this view); kept from the days of the graphics
    /// views, so that tests and the benchmark can watch its paint events.
    QWidget* viewport() { return this; }
    const render::Figure* figure() const { return m_figure.get(); }
    /// The figure the view paints now: figure(), unless a view shows another in its place
    /// (the scene's measured evidence in student mode). exportFigure() writes this one.
    const render::Figure* shownFigure() const;
    QSize sizeHint() const override { return QSize(640, 400); }
    /// Writes the figure on screen (shownFigure()) as a PNG, SVG or PDF file (by the suffix
    /// of `path`), drawn by the figure layer in its print style (paper colours whatever the
    /// desktop theme) at this view's size and zoom. False, with the reason, when the file
    /// cannot be written.
    bool exportFigure(const QString& path, QString* error = nullptr);
    /// Asks for a file name and exports (the view's context menu).
    void exportFigureInteractively();
    /// Marks values across the figure's plot (a revealed exercise task's expected answer
    /// and truth, render/referencemark.h); an empty list removes them.
    void setReferenceMarks(std::vector<render::ReferenceMark> marks);

signals:
    /// The values under the cursor, in the display units.
    void readout(const QString& text);

protected:
    FigureView(std::unique_ptr<render::Figure> figure, QWidget* parent);
    void paintEvent(QPaintEvent* e) override;
    void changeEvent(QEvent* e) override;
    void contextMenuEvent(QContextMenuEvent* e) override;
    /// Lays the figure out for the widget's current size (before a mapping is used).
    void layoutFigure();
    render::Figure* mutableFigure() { return m_figure.get(); }
    /// The figure painted in place of figure() now, or nullptr for figure() itself (a view
    /// that paints another figure overrides this, so that an export writes what is seen).
    virtual render::Figure* replacementFigure() const { return nullptr; }

private:
    std::unique_ptr<render::Figure> m_figure;
};

} // namespace trajecta::ui
