// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The common ground of every figure: a style, a unit system, a size to lay out for, and
// paint() onto any QPainter. A figure is given its data as a plain struct of core types
// (never a document or a widget), lays itself out for a size in painter units at the
// painter's resolution (units per point), and keeps that layout so that an interactive view
// can map between data and pixels for readouts and drags.

#include "render/figurestyle.h"
#include "render/referencemark.h"
#include "units/units.h"

#include <QCoreApplication>
#include <QRectF>
#include <QSizeF>

#include <optional>
#include <utility>
#include <vector>

class QPainter;

namespace trajecta::render {

class Figure {
public:
    virtual ~Figure();
    Figure(const Figure&) = delete;
    Figure& operator=(const Figure&) = delete;

    const FigureStyle& style() const { return m_style; }
    void setStyle(const FigureStyle& style);
    core::UnitSystem units() const { return m_units; }

    /// Lays the figure out for `size` painter units at `unitsPerPoint` units per point
    /// (96 dpi screen: 96 / 72). Mappings refer to a figure whose top-left corner is (0, 0).
    void setSize(const QSizeF& size, double unitsPerPoint = 96.0 / 72.0);
    QSizeF size() const { return m_size; }
    double unitsPerPoint() const { return m_upp; }

    /// Paints the whole figure into `target` (in `p`'s coordinates): lays out for the
    /// target's size at the painter's resolution, then draws. The one call a report needs.
    void paint(QPainter* p, const QRectF& target);
    /// Height over width that suits the figure's content (a report's figure box).
    virtual double preferredAspect() const { return 0.62; }

    /// Values marked across the plot (render/referencemark.h), drawn over the figure by
    /// paint() where referenceX() places them; a figure that places none ignores them.
    void setReferenceMarks(std::vector<ReferenceMark> marks) { m_marks = std::move(marks); }
    const std::vector<ReferenceMark>& referenceMarks() const { return m_marks; }

protected:
    explicit Figure(core::UnitSystem units, const FigureStyle& style);
    /// Sets the unit system (callers redo their data afterwards).
    void setUnits(core::UnitSystem units) { m_units = units; }
    /// A painter-unit length of `points`.
    double pt(double points) const { return points * m_upp; }
    /// The size, resolution or style changed: recompute the layout.
    virtual void relayout() = 0;
    /// Draws the figure with its top-left corner at (0, 0) of `p`.
    virtual void draw(QPainter* p) = 0;
    /// Where a reference mark of value `si` (SI, the horizontal axis' quantity) goes: its x
    /// in figure coordinates (off the plot when outside its range) and the plot it spans;
    /// nullopt (the default) for a figure that does not place marks.
    struct ReferencePlace {
        double x;
        QRectF plot;
    };
    virtual std::optional<ReferencePlace> referenceX(double si) const
    {
        (void)si;
        return std::nullopt;
    }
    /// Marks the layout stale (new data); the next paint or layout() redoes it.
    void invalidate() { m_stale = true; }
    /// Redoes the layout if it is stale.
    void ensureLayout();

private:
    core::UnitSystem m_units;
    FigureStyle m_style;
    QSizeF m_size{640, 400};
    double m_upp = 96.0 / 72.0;
    bool m_stale = true;
    std::vector<ReferenceMark> m_marks;
};

} // namespace trajecta::render
