// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Searching text for the secrets of an exercise (its hidden input values and truths) in
// every form they could be printed in, for the tests of the command line and of student mode.
#pragma once

#include "exercise/exercise.h"
#include "units/units.h"

#include <QByteArray>
#include <QList>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace trajecta::testing {

namespace core = trajecta::core;

/// Every way a value could be printed: in each unit of its dimension (every symbol the
/// parser knows), the shortest exact number and 1 to 3 decimals (whole numbers also bare),
/// standing alone and followed by its unit, as text ("12.1 m/s") or as a {value, unit} pair
/// ("12.07, \"unit\": \"m/s\""). A plain number (a drag factor) has no unit to follow
/// it, so it is searched alone with at least two decimals, which a coincidence rarely has.
inline QList<QRegularExpression> printedForms(double si, core::Dimension d)
{
    std::vector<std::pair<double, std::string>> values;
    if (d == core::Dimension::None)
        values.emplace_back(si, "");
    for (const core::UnitInfo& u : core::knownUnits())
        if (u.dimension == d && u.toSI > 0.0 && !u.symbol.empty())
            values.emplace_back(si / u.toSI, u.symbol);
    QList<QRegularExpression> forms;
    for (const auto& [v, unit] : values) {
        const double a = std::abs(v);
        QStringList texts{QString::fromStdString(core::formatNumber(a))};
        for (int decimals = unit.empty() ? 2 : 1; decimals <= 3; ++decimals)
            texts << QString::number(a, 'f', decimals);
        if (!unit.empty() && std::abs(a - std::round(a)) < 1e-9)
            texts << QString::number(std::llround(a));
        texts.removeDuplicates();
        const QString after = unit.empty()
                                  ? QString()
                                  : QStringLiteral("(\\s*|,\\s*\"unit\"\\s*:\\s*\")") +
                                        QRegularExpression::escape(QString::fromStdString(unit)) +
                                        QStringLiteral("(?![A-Za-z/^*])");
        for (const QString& t : texts)
            forms << QRegularExpression(QStringLiteral("(?<![0-9.])") +
                                        QRegularExpression::escape(t) +
                                        QStringLiteral("(?![0-9]|\\.[0-9])") + after);
    }
    return forms;
}

/// The first form of (si, d) found in `bytes`, or "".
inline QString foundForm(const QByteArray& bytes, double si, core::Dimension d)
{
    const QString text = QString::fromUtf8(bytes);
    for (const QRegularExpression& re : printedForms(si, d))
        if (const auto m = re.match(text); m.hasMatch())
            return m.captured(0);
    return {};
}

/// The secrets of an exercise: its hidden input values and its truths.
struct Secret {
    std::string what;
    double si;
    core::Dimension dimension;
};

inline std::vector<Secret> secretsOf(const core::Exercise& e)
{
    std::vector<Secret> s;
    for (const auto& name : e.spec.hidden)
        s.push_back({"hidden " + name, e.c.pedestrian->inputs.at(name).si(),
                     core::findPedestrianInput(name)->dimension});
    for (const auto& t : e.spec.tasks)
        if (t.truth)
            s.push_back({"truth of " + t.id, t.truth->value.si, t.ask.dimension});
    return s;
}

} // namespace trajecta::testing
