// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// How a figure looks on a given target: line widths and font sizes in points, and colours
// from a QPalette, so that a dark desktop palette gives light text on a dark background and
// paper gets black on white. The data colours (curves, phases, vehicles) are the figures'
// own; ink() keeps them readable on whichever background the palette gives.

#include <QColor>
#include <QFont>
#include <QPalette>
#include <QPen>
#include <QString>

class QPainter;

namespace trajecta::render {

struct FigureStyle {
    /// Base: the figure's background; Text: its text and axes.
    QPalette palette;
    /// Font family; empty for the application's.
    QString fontFamily;
    double titlePt = 10.0; ///< chart titles
    double fontPt = 9.0;   ///< axis titles, labels
    double smallPt = 8.0;  ///< ticks, legends, marks
    double linePt = 1.2;   ///< data curves
    double boldPt = 1.9;   ///< the main curve of a chart
    double thinPt = 0.75;  ///< axes, ticks, frames, dimension lines
    /// Paper: no data line thinner than this, and dash patterns in points that survive
    /// printing (Qt's, in pen widths, shrink to specks on a thin printed line). 0 on screen,
    /// which keeps its own weights and Qt's patterns.
    double minDataPt = 0.0;

    /// For a widget: its palette and font (the font's point size sets the text sizes).
    static FigureStyle screen(const QPalette& palette, const QFont& font = QFont());
    /// For paper: black on white, DejaVu Sans, slightly smaller text; data lines of at
    /// least 0.75 pt with print dash patterns (dashes 4.5 pt long, dots 1.2 pt).
    static FigureStyle print();

    /// `pen` (a data line, its width in painter units) as this target draws it: on paper at
    /// least minDataPt wide, a dashed or dotted style given a pattern measured in points.
    QPen dataPen(QPen pen, double unitsPerPoint) const;

    QColor background() const { return palette.color(QPalette::Base); }
    QColor foreground() const { return palette.color(QPalette::Text); }
    /// Grid lines: a faint mix of text into background.
    QColor grid() const { return mix(0.14); }
    /// Frames, ground, secondary text: a stronger mix.
    QColor muted() const { return mix(0.45); }
    /// A fill a little off the background (ground under the road, empty map cells).
    QColor subtle() const { return mix(0.07); }
    /// The box behind a legend: the background, slightly see-through.
    QColor legendFill() const;
    /// True when the background is darker than the text.
    bool isDark() const;
    /// `c` made readable on the background: on a dark one, too dark a colour is lightened.
    QColor ink(const QColor& c) const;
    /// A font of `points` for a target with `unitsPerPoint` painter units per point (pixel
    /// sized, so that it lays out the same on every device).
    QFont font(double points, double unitsPerPoint, bool bold = false) const;

private:
    QColor mix(double amount) const;
};

/// Painter units per typographic point on `p`'s device, taking its world scale into account
/// (a 96 dpi widget: 1.33; a 300 dpi PDF page painted in device pixels: 4.17).
double unitsPerPoint(const QPainter* p);
/// WCAG relative luminance of an sRGB colour (0 black .. 1 white).
double relativeLuminance(const QColor& c);
/// WCAG contrast ratio of two colours (1 .. 21); 4.5 is the minimum for body text.
double contrastRatio(const QColor& a, const QColor& b);

} // namespace trajecta::render
