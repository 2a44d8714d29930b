// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/evidencescenefigure.h"

#include "pedestrian/model.h"
#include "render/displayunits.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace trajecta::render {

namespace {

const QColor kVehicle(0x95, 0xa5, 0xa6);
const QColor kMeasured(0x27, 0xae, 0x60);
const QColor kPedestrian(0xe6, 0x7e, 0x22);

constexpr double kCarLength = 4.5; ///< m, the drawn vehicle
constexpr double kPersonHeight = 1.75;

QString measuredText(const PedestrianFigureData& data, const char* name, core::UnitSystem units)
{
    const core::PedestrianOutputInfo* info = core::findPedestrianOutput(name);
    const double si = *data.measuredSI(name);
    return QStringLiteral("%1 = %2").arg(symbolText(QString::fromLatin1(info->symbol)),
                                         formatDisplay(si, info->dimension, units, 1));
}

} // namespace

EvidenceSceneFigure::EvidenceSceneFigure(const FigureStyle& style)
    : Figure(core::UnitSystem::Imperial, style)
{
}

void EvidenceSceneFigure::setData(const PedestrianFigureData& data, core::UnitSystem units)
{
    setUnits(units);
    m_vehicle = data.type != core::ImpactType::RiderVault;
    const auto sp = data.measuredSI("sp"), sc = data.measuredSI("sc");
    m_hasSp = sp.has_value();
    m_sp = sp.value_or(0.0);
    m_hasSc = sc.has_value() && m_vehicle;
    m_sc = sc.value_or(0.0);
    m_spLabel = m_hasSp ? measuredText(data, "sp", units) : QString();
    m_scLabel = m_hasSc ? measuredText(data, "sc", units) : QString();
    m_others.clear();
    for (const auto& [name, value] : data.measured)
        if (name != "sp" && (name != "sc" || !m_vehicle) && core::findPedestrianOutput(name))
            m_others << measuredText(data, name.c_str(), units);
    invalidate();
}

QStringList EvidenceSceneFigure::texts() const
{
    QStringList t;
    for (const QString& s : {m_spLabel, m_scLabel})
        if (!s.isEmpty())
            t << s;
    return t + m_others;
}

void EvidenceSceneFigure::relayout() {}

void EvidenceSceneFigure::draw(QPainter* p)
{
    const FigureStyle& st = style();
    const QSizeF sz = size();
    p->fillRect(QRectF(QPointF(0, 0), sz), st.background());
    p->setRenderHint(QPainter::Antialiasing);
    // Metres to pixels: first contact at the left, the furthest rest at the right.
    const double xMin = -kCarLength - 0.5;
    const double xMax = std::max({m_hasSp ? m_sp : 0.0, m_hasSc ? m_sc : 0.0, 8.0}) + 2.0;
    const double scale = (sz.width() - pt(8)) / (xMax - xMin);
    const double road = sz.height() * 0.62;
    const auto px = [&](double x, double y) {
        return QPointF(pt(4) + (x - xMin) * scale, road - y * scale);
    };
    p->fillRect(QRectF(QPointF(0, road), QPointF(sz.width(), sz.height())), st.subtle());
    p->setPen(QPen(st.muted(), pt(1.2)));
    p->drawLine(QPointF(0, road), QPointF(sz.width(), road));

    const auto car = [&](double front, const QColor& c, Qt::PenStyle pen) {
        QPainterPath path(px(front, 0.3));
        for (auto [x, y] : {std::pair{0.0, 0.75},
                            {-0.9, 0.95},
                            {-1.7, 1.0},
                            {-2.4, 1.42},
                            {-3.7, 1.42},
                            {-4.3, 1.0},
                            {-kCarLength, 0.95},
                            {-kCarLength, 0.3}})
            path.lineTo(px(front + x, y));
        path.closeSubpath();
        p->setPen(st.dataPen(QPen(st.ink(c), pt(1.2), pen), unitsPerPoint()));
        p->setBrush(Qt::NoBrush);
        p->drawPath(path);
    };
    if (m_vehicle)
        car(0.0, kVehicle, Qt::SolidLine);
    // The pedestrian standing at contact, a figure of the usual height (not the case's).
    p->setPen(QPen(st.ink(kPedestrian), pt(1.5)));
    p->drawLine(px(0.25, 0.0), px(0.25, kPersonHeight * 0.85));
    p->drawEllipse(px(0.25, kPersonHeight * 0.93), 0.1 * scale + pt(1), 0.1 * scale + pt(1));

    const QFont font = st.font(st.smallPt, unitsPerPoint());
    p->setFont(font);
    const QFontMetricsF fm(font);
    const auto dimension = [&](double x, double row, const QString& label) {
        const double y = road + row * (fm.height() + pt(4)) + pt(6);
        p->setPen(QPen(st.ink(kMeasured), pt(0.75)));
        p->drawLine(QPointF(px(0, 0).x(), y), QPointF(px(x, 0).x(), y));
        p->drawLine(QPointF(px(x, 0).x(), y - pt(3)), QPointF(px(x, 0).x(), y + pt(3)));
        p->drawText(QRectF(px(0, 0).x() + pt(2), y + pt(1), sz.width(), fm.height()),
                    Qt::AlignLeft | Qt::AlignTop, label);
    };
    if (m_hasSc) {
        car(m_sc, kMeasured, Qt::DashLine);
        dimension(m_sc, 1, m_scLabel);
    }
    if (m_hasSp) {
        p->setPen(QPen(st.ink(kMeasured), pt(1.5)));
        const QPointF at = px(m_sp, 0.15);
        p->drawLine(at + QPointF(-pt(4), -pt(4)), at + QPointF(pt(4), pt(4)));
        p->drawLine(at + QPointF(-pt(4), pt(4)), at + QPointF(pt(4), -pt(4)));
        dimension(m_sp, 0, m_spLabel);
    }
    p->setPen(st.foreground());
    for (int i = 0; i < m_others.size(); ++i)
        p->drawText(QRectF(pt(4), pt(3) + i * fm.height(), sz.width(), fm.height()),
                    Qt::AlignLeft | Qt::AlignTop, m_others[i]);
}

} // namespace trajecta::render
