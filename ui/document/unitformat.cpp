// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/unitformat.h"

#include <QHash>
#include <QLocale>

#include <cmath>

namespace trajecta::ui {

QString unitLabel(core::Dimension d, core::UnitSystem system)
{
    return QString::fromStdString(core::displayUnit(d, system));
}

double toDisplay(double si, core::Dimension d, core::UnitSystem system)
{
    return core::fromSI(si, core::displayUnit(d, system));
}

double fromDisplay(double value, core::Dimension d, core::UnitSystem system)
{
    return core::toSI(value, core::displayUnit(d, system));
}

QString formatDisplay(double si, core::Dimension d, core::UnitSystem system, int decimals)
{
    // The user's decimal point (files keep '.': they are written by the core).
    return formatInUnit(si, core::displayUnit(d, system), decimals, false);
}

QString formatTrimmed(double si, core::Dimension d, core::UnitSystem system, core::SpeedStyle style,
                      int decimals)
{
    return formatInUnit(si, core::displayUnit(d, system, style), decimals, true);
}

QLocale numberLocale()
{
    QLocale locale;
    locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
    return locale;
}

QString formatInUnit(double si, const std::string& unit, int decimals, bool trim)
{
    const double exact = core::fromSI(si, unit);
    double v = exact;
    if (std::abs(v) < 0.5 * std::pow(10.0, -decimals))
        v = 0.0; // no "-0"
    const QLocale locale = numberLocale();
    // Trimmed, a value that would read as 0 but is not keeps three significant digits, so
    // that a message never says "found 0" of a value that is not 0 (as the command line).
    if (trim && v == 0.0 && exact != 0.0) {
        const QString number = locale.toString(exact, 'g', 3);
        return unit.empty() ? number : number + QLatin1Char(' ') + QString::fromStdString(unit);
    }
    QString number = locale.toString(v, 'f', decimals);
    const QString point = locale.decimalPoint();
    if (trim && number.contains(point)) {
        const QString zero = locale.zeroDigit();
        while (number.endsWith(zero))
            number.chop(zero.size());
        if (number.endsWith(point))
            number.chop(point.size());
    }
    return unit.empty() ? number : number + QLatin1Char(' ') + QString::fromStdString(unit);
}

QString formatShortest(double value)
{
    if (value == 0.0)
        return numberLocale().toString(0); // also folds -0
    return numberLocale().toString(value, 'g', QLocale::FloatingPointShortest);
}

int displayDecimals(core::Dimension d)
{
    switch (d) {
    case core::Dimension::None:
        return 3;
    case core::Dimension::Angle:
        return 2;
    case core::Dimension::Mass:
        return 2;
    default:
        return 3;
    }
}

QString richSymbol(const QString& symbol)
{
    static const QHash<QString, QString> greek{{QStringLiteral("theta"), QStringLiteral("&theta;")},
                                               {QStringLiteral("alpha"), QStringLiteral("&alpha;")},
                                               {QStringLiteral("mu"), QStringLiteral("&mu;")},
                                               {QStringLiteral("phi"), QStringLiteral("&phi;")},
                                               {QStringLiteral("tau"), QStringLiteral("&tau;")}};
    QString base = symbol;
    QString sub;
    const qsizetype us = symbol.indexOf(QLatin1Char('_'));
    if (us > 0) {
        base = symbol.left(us);
        sub = symbol.mid(us + 1);
    } else if (symbol.size() == 2 && symbol.at(1).isDigit()) {
        base = symbol.left(1);
        sub = symbol.mid(1);
    } else if (symbol.startsWith(QLatin1String("tau")) && symbol.size() > 3) {
        base = QStringLiteral("tau");
        sub = symbol.mid(3);
    }
    base = greek.value(base, base.toHtmlEscaped());
    if (sub.isEmpty())
        return QStringLiteral("<i>%1</i>").arg(base);
    return QStringLiteral("<i>%1</i><sub>%2</sub>").arg(base, sub.toHtmlEscaped());
}

} // namespace trajecta::ui
