// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/figurestyle.h"

#include <QPaintDevice>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace trajecta::render {

FigureStyle FigureStyle::screen(const QPalette& palette, const QFont& font)
{
    FigureStyle s;
    s.palette = palette;
    s.fontFamily = font.family();
    const double pt = font.pointSizeF() > 0 ? font.pointSizeF() : 9.0;
    s.fontPt = pt;
    s.smallPt = pt * 0.9;
    s.titlePt = pt * 1.1;
    return s;
}

FigureStyle FigureStyle::print()
{
    FigureStyle s;
    QPalette p;
    for (auto group : {QPalette::Active, QPalette::Inactive, QPalette::Disabled}) {
        p.setColor(group, QPalette::Base, Qt::white);
        p.setColor(group, QPalette::Window, Qt::white);
        p.setColor(group, QPalette::Text, Qt::black);
        p.setColor(group, QPalette::WindowText, Qt::black);
    }
    s.palette = p;
    s.fontFamily = QStringLiteral("DejaVu Sans");
    s.titlePt = 9.0;
    s.fontPt = 8.0;
    s.smallPt = 7.0;
    s.linePt = 1.0;
    s.boldPt = 1.6;
    s.thinPt = 0.6;
    s.minDataPt = 0.75;
    return s;
}

QPen FigureStyle::dataPen(QPen pen, double unitsPerPoint) const
{
    if (minDataPt <= 0.0 || pen.style() == Qt::NoPen)
        return pen;
    const double width = std::max(pen.widthF(), minDataPt * unitsPerPoint);
    pen.setWidthF(width);
    // Qt's patterns are in pen widths (a dot is one width long): on paper the pattern is
    // set in points so that a 0.75 pt dotted bound still prints as dots.
    const double dash = 4.5, dot = 1.2, gap = 2.2;
    QList<qreal> pattern;
    switch (pen.style()) {
    case Qt::DashLine:
        pattern = {dash, gap};
        break;
    case Qt::DotLine:
        pattern = {dot, gap};
        break;
    case Qt::DashDotLine:
        pattern = {dash, gap, dot, gap};
        break;
    case Qt::DashDotDotLine:
        pattern = {dash, gap, dot, gap, dot, gap};
        break;
    default:
        return pen;
    }
    const double perWidth = unitsPerPoint / width;
    for (qreal& v : pattern)
        v *= perWidth;
    // Flat ends: the dash lengths are the pattern's, not lengthened by round caps.
    pen.setCapStyle(Qt::FlatCap);
    pen.setDashPattern(pattern);
    return pen;
}

QColor FigureStyle::mix(double amount) const
{
    const QColor a = background(), b = foreground();
    return QColor::fromRgbF(a.redF() + amount * (b.redF() - a.redF()),
                            a.greenF() + amount * (b.greenF() - a.greenF()),
                            a.blueF() + amount * (b.blueF() - a.blueF()));
}

QColor FigureStyle::legendFill() const
{
    QColor c = background();
    c.setAlpha(225);
    return c;
}

bool FigureStyle::isDark() const
{
    return relativeLuminance(background()) < relativeLuminance(foreground());
}

QColor FigureStyle::ink(const QColor& c) const
{
    if (!isDark() || contrastRatio(c, background()) >= 3.0)
        return c;
    // Raise the lightness until the colour stands out against the dark background, keeping
    // its hue, so that the legend still matches.
    float h, s, l, a;
    c.getHslF(&h, &s, &l, &a);
    QColor out = c;
    for (float light = std::max(l, 0.45f); light <= 0.95f; light += 0.05f) {
        out = QColor::fromHslF(h, s, light, a);
        if (contrastRatio(out, background()) >= 3.0)
            break;
    }
    return out;
}

QFont FigureStyle::font(double points, double unitsPerPoint, bool bold) const
{
    QFont f(fontFamily.isEmpty() ? QFont().family() : fontFamily);
    f.setPixelSize(std::max(1, static_cast<int>(std::lround(points * unitsPerPoint))));
    f.setBold(bold);
    return f;
}

double unitsPerPoint(const QPainter* p)
{
    const QPaintDevice* d = p ? p->device() : nullptr;
    const double dpi = d && d->logicalDpiY() > 0 ? d->logicalDpiY() : 96.0;
    // A scaled painter (a picture replayed larger, a report page in points) draws each unit
    // larger: fewer units make a point.
    const QTransform t = p ? p->combinedTransform() : QTransform();
    const double scale = std::sqrt(std::abs(t.determinant()));
    return dpi / 72.0 / (scale > 0.0 ? scale : 1.0);
}

double relativeLuminance(const QColor& c)
{
    auto channel = [](double v) {
        return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * channel(c.redF()) + 0.7152 * channel(c.greenF()) + 0.0722 * channel(c.blueF());
}

double contrastRatio(const QColor& a, const QColor& b)
{
    const double la = relativeLuminance(a), lb = relativeLuminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

} // namespace trajecta::render
