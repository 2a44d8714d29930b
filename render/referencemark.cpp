// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/referencemark.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>

namespace trajecta::render {

namespace {
/// The measured truth's colour: the green of the figures' "true value" marks.
const QColor kTruth(0x1e, 0x84, 0x49);
} // namespace

void drawReferenceMarks(QPainter* p, const FigureStyle& style, double unitsPerPoint,
                        const QRectF& plot, const std::function<double(double)>& xAt,
                        const std::vector<ReferenceMark>& marks)
{
    if (marks.empty() || plot.isEmpty())
        return;
    const auto pt = [unitsPerPoint](double points) { return points * unitsPerPoint; };
    p->save();
    p->setRenderHint(QPainter::Antialiasing, true);
    p->setFont(style.font(style.smallPt, unitsPerPoint, true));
    const QFontMetricsF fm(p->font());
    for (std::size_t i = 0; i < marks.size(); ++i) {
        const ReferenceMark& m = marks[i];
        const double x = xAt(m.si);
        if (!std::isfinite(x))
            continue;
        const bool truth = m.kind == ReferenceMark::Kind::Truth;
        const QColor colour = truth ? style.ink(kTruth) : style.foreground();
        const QPen pen = style.dataPen(
            QPen(colour, pt(style.boldPt), truth ? Qt::DashLine : Qt::SolidLine), unitsPerPoint);
        // Each label on a row of its own from the top, so that two close marks stay legible.
        const double labelY = plot.top() + pt(2) + static_cast<double>(i) * fm.height();
        const double w = fm.horizontalAdvance(m.label);
        double tx = 0.0;
        p->setPen(pen);
        p->setBrush(colour);
        if (x < plot.left() || x > plot.right()) {
            // Off the plot: an arrow at the edge it lies beyond.
            const bool right = x > plot.right();
            const double ex = right ? plot.right() - pt(1) : plot.left() + pt(1);
            const double ay = labelY + fm.height() / 2, s = pt(4), dir = right ? 1.0 : -1.0;
            p->setPen(QPen(colour, pt(style.thinPt)));
            p->drawPolygon(QPolygonF{QPointF(ex, ay), QPointF(ex - dir * s, ay - s * 0.7),
                                     QPointF(ex - dir * s, ay + s * 0.7)});
            tx = right ? ex - s - pt(2) - w : ex + s + pt(2);
        } else {
            p->drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
            // Right of the line, or left of it near the right edge.
            tx = x + pt(3) + w <= plot.right() ? x + pt(3) : x - pt(3) - w;
        }
        tx = std::clamp(tx, plot.left() + pt(1), std::max(plot.left() + pt(1), plot.right() - w));
        const QRectF box(tx - pt(1), labelY, w + pt(2), fm.height());
        p->setPen(Qt::NoPen);
        p->setBrush(style.legendFill());
        p->drawRect(box);
        p->setPen(colour);
        p->drawText(box, Qt::AlignCenter, m.label);
    }
    p->restore();
}

} // namespace trajecta::render
