// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/textfit.h"

#include <cstdlib>

namespace trajecta::render {

QString fittedTitle(const QString& text, const QFontMetricsF& fm, double room)
{
    if (fm.horizontalAdvance(text) <= room)
        return text.toHtmlEscaped();
    // Break at the space nearest the middle, so that both lines are about as wide.
    const qsizetype middle = text.size() / 2;
    qsizetype best = -1;
    for (qsizetype i = text.indexOf(' '); i >= 0; i = text.indexOf(' ', i + 1))
        if (best < 0 || std::abs(i - middle) < std::abs(best - middle))
            best = i;
    if (best <= 0)
        return text.toHtmlEscaped();
    return text.left(best).toHtmlEscaped() + QStringLiteral("<br>") +
           text.mid(best + 1).toHtmlEscaped();
}

std::vector<QPointF> flowRows(const std::vector<double>& widths, double room, double spacing)
{
    std::vector<QPointF> out;
    out.reserve(widths.size());
    double x = 0.0;
    int row = 0;
    for (const double w : widths) {
        if (x > 0.0 && x + w > room) { // a new row when this one is full
            x = 0.0;
            ++row;
        }
        out.emplace_back(x, row);
        x += w + spacing;
    }
    return out;
}

} // namespace trajecta::render
