// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "report/reporttext.h"

#include "document/unitformat.h"
#include "output/diagnostictext.h"
#include "render/displayunits.h"

#include <QLocale>

#include <cmath>

namespace trajecta::ui {

QString ReportText::symbol(const QString& symbol)
{
    return render::symbolText(symbol);
}

QString ReportText::printedUnit(const QString& text)
{
    // The case file's ASCII unit names ("slug*ft^2", "m/s^2") as a printed page writes them.
    QString t = text;
    t.replace(QLatin1String("^2"), QStringLiteral("\u00b2"));
    t.replace(QLatin1String("^3"), QStringLiteral("\u00b3"));
    t.replace(QLatin1Char('*'), QChar(0x00b7));
    return t;
}

QString ReportText::number(double x)
{
    if (!std::isfinite(x))
        return QStringLiteral("–");
    const double a = std::abs(x);
    if (a >= 1e6)
        return QLocale().toString(x, 'g', 4);
    const int decimals = a >= 1000.0 ? 0 : a >= 100.0 ? 1 : a >= 1.0 || a == 0.0 ? 2 : 3;
    // In the interface's number format, as the figures print theirs; never "-0".
    return render::numberText(x, decimals);
}

QString ReportText::quantity(double si, core::Dimension d, core::UnitSystem units,
                             core::SpeedStyle style, int decimals)
{
    if (!std::isfinite(si))
        return QStringLiteral("–");
    if (decimals < 0)
        decimals = displayDecimals(d);
    const std::string unit = core::displayUnit(d, units, style);
    // In the interface's number format (render::numberText, which prints no "-0").
    const QString number = render::numberText(core::fromSI(si, unit), decimals);
    return unit.empty() ? number : printedUnit(number + QLatin1Char(' ') + qs(unit));
}

QString ReportText::value(double si, core::Dimension d, core::UnitSystem units,
                          core::SpeedStyle style)
{
    const std::string unit = core::displayUnit(d, units, style);
    if (unit.empty())
        return number(si);
    const QString n = number(core::fromSI(si, unit));
    return std::isfinite(si) ? n + ' ' + printedUnit(qs(unit)) : n;
}

QString ReportText::diagnostic(const core::Diagnostic& d, core::UnitSystem units)
{
    return qs(core::diagnosticText(d, units));
}

QString ReportText::located(const core::Diagnostic& d, core::UnitSystem units)
{
    const QString text = diagnostic(d, units);
    return d.location.empty() ? text : qs(d.location) + QStringLiteral(": ") + text;
}

QString ReportText::uncertainty(const core::UncertainQuantity& q, core::Dimension d,
                                core::UnitSystem units)
{
    switch (q.distribution) {
    case core::Distribution::None:
        return tr("exact");
    case core::Distribution::PlusMinus:
        return tr("uniform ± %1").arg(quantity(q.pm.si, d, units));
    case core::Distribution::Range:
        return tr("uniform %1 to %2").arg(quantity(q.lo.si, d, units), quantity(q.hi.si, d, units));
    case core::Distribution::Relative:
        return tr("uniform ± %1 %").arg(QString::number(q.rel * 100.0, 'f', 1));
    case core::Distribution::Normal:
        return tr("normal, sd %1").arg(quantity(q.sd.si, d, units));
    }
    return {};
}

} // namespace trajecta::ui
