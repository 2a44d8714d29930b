// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/displayunits.h"

#include <QLocale>

#include <cmath>
#include <utility>

namespace trajecta::render {

QString unitLabel(core::Dimension d, core::UnitSystem units, core::SpeedStyle style)
{
    return QString::fromStdString(core::displayUnit(d, units, style));
}

double toDisplay(double si, core::Dimension d, core::UnitSystem units, core::SpeedStyle style)
{
    return core::fromSI(si, core::displayUnit(d, units, style));
}

double fromDisplay(double value, core::Dimension d, core::UnitSystem units, core::SpeedStyle style)
{
    return core::toSI(value, core::displayUnit(d, units, style));
}

QString formatDisplay(double si, core::Dimension d, core::UnitSystem units, int decimals,
                      core::SpeedStyle style)
{
    if (!std::isfinite(si))
        return QStringLiteral("–");
    const std::string unit = core::displayUnit(d, units, style);
    const QString number = numberText(core::fromSI(si, unit), decimals);
    return unit.empty() ? number : number + QLatin1Char(' ') + QString::fromStdString(unit);
}

QString numberText(double value, int decimals)
{
    if (std::abs(value) < 0.5 * std::pow(10.0, -decimals))
        value = 0.0; // no "-0.00"
    QLocale locale;
    locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
    return locale.toString(value, 'f', decimals);
}

QString symbolText(const QString& symbol)
{
    QString s = symbol;
    static const std::pair<const char*, const char*> greek[] = {
        {"theta", "\u03b8"}, {"alpha", "\u03b1"}, {"tau", "\u03c4"},
        {"mu", "\u03bc"},    {"phi", "\u03c6"},
    };
    for (const auto& [name, letter] : greek)
        s.replace(QLatin1String(name), QString::fromUtf8(letter));
    return s;
}

double niceStep(double rough)
{
    if (!(rough > 0.0) || !std::isfinite(rough))
        return 1.0;
    const double mag = std::pow(10.0, std::floor(std::log10(rough)));
    for (double m : {1.0, 2.0, 5.0})
        if (rough <= m * mag * 1.000001)
            return m * mag;
    return 10.0 * mag;
}

QString tickText(double value, double step)
{
    const int decimals =
        step >= 1.0 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    // A tick that rounds to zero reads 0, not -0.
    if (std::abs(value) < 0.5 * step)
        value = 0.0;
    return numberText(value, decimals);
}

} // namespace trajecta::render
