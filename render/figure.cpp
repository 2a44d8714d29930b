// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/figure.h"

#include <QPainter>

#include <cmath>
#include <utility>

namespace trajecta::render {

Figure::Figure(core::UnitSystem units, const FigureStyle& style) : m_units(units), m_style(style) {}

Figure::~Figure() = default;

void Figure::setStyle(const FigureStyle& style)
{
    m_style = style;
    m_stale = true;
}

void Figure::setSize(const QSizeF& size, double unitsPerPoint)
{
    const QSizeF s(std::max(1.0, size.width()), std::max(1.0, size.height()));
    if (s != m_size || std::abs(unitsPerPoint - m_upp) > 1e-9 * unitsPerPoint) {
        m_size = s;
        m_upp = unitsPerPoint > 0.0 ? unitsPerPoint : 96.0 / 72.0;
        m_stale = true;
    }
    ensureLayout();
}

void Figure::ensureLayout()
{
    if (!m_stale)
        return;
    m_stale = false;
    relayout();
}

void Figure::paint(QPainter* p, const QRectF& target)
{
    if (!p || target.isEmpty())
        return;
    setSize(target.size(), render::unitsPerPoint(p));
    p->save();
    p->translate(target.topLeft());
    p->setClipRect(QRectF(QPointF(0, 0), m_size), Qt::IntersectClip);
    p->setRenderHint(QPainter::Antialiasing);
    p->setRenderHint(QPainter::TextAntialiasing);
    draw(p);
    if (!m_marks.empty() && referenceX(0.0)) {
        const QRectF plot = referenceX(0.0)->plot;
        drawReferenceMarks(p, m_style, m_upp, plot,
                           [this](double si) { return referenceX(si)->x; }, m_marks);
    }
    p->restore();
}

} // namespace trajecta::render
