// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Text measured against the room a figure gives it: a title broken onto two lines rather
// than cut with an ellipsis (Qt Charts cuts a chart or axis title wider than its room), and
// legend entries flowed into rows. The chart figures share these so that a German title and
// a German legend fit the same way in every chart.

#include <QFontMetricsF>
#include <QPointF>
#include <QString>

#include <vector>

namespace trajecta::render {

/// `text` as rich text (escaped) for a chart or axis title: on one line when it fits `room`
/// in `fm`, else broken at the space nearest its middle onto two lines, so that both are
/// about as wide. A text without a space stays on one line.
QString fittedTitle(const QString& text, const QFontMetricsF& fm, double room);

/// Items of `widths` flowed left to right into rows of `room`, `spacing` apart: each item's
/// (x, row). An item wider than the room gets a row of its own.
std::vector<QPointF> flowRows(const std::vector<double>& widths, double room, double spacing);

} // namespace trajecta::render
