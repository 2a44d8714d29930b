// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/diagnostictext.h"

#include "diagnostics/plural.h"

#include "document/unitformat.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace trajecta::ui {

namespace {

/// The template of `d` in the interface language. The catalogue's own pointer:
/// QCoreApplication::translate looks the source text up as lupdate extracted it from
/// TRAJECTA_TRANSLATE_NOOP("Diagnostic", ...); a template with plural forms
/// (TRAJECTA_TRANSLATE_N_NOOP, diagnostics/plural.h) is looked up with its count, which
/// picks the language's form (English's from translations/trajecta_en.ts).
std::string translatedTemplate(const core::Diagnostic& d)
{
    const char* source = nullptr;
    for (const core::DiagnosticTemplate& t : core::diagnosticCatalogue())
        if (d.code == t.code)
            source = t.text;
    if (!source)
        return d.code;
    const core::DiagnosticPlural* plural = core::findDiagnosticPlural(d.code);
    const long long count = plural ? core::diagnosticCount(*plural, d) : -1;
    if (count < 0)
        return QCoreApplication::translate("Diagnostic", source).toStdString();
    const int n = static_cast<int>(std::min<long long>(count, std::numeric_limits<int>::max()));
    return QCoreApplication::translate("Diagnostic", source, nullptr, n).toStdString();
}

} // namespace

QString diagnosticArgument(const core::DiagnosticArg& arg, core::UnitSystem units)
{
    using Kind = core::DiagnosticArg::Kind;
    const auto notFinite = [](double v) {
        return v > 0   ? QCoreApplication::translate("Diagnostic", "infinity")
               : v < 0 ? QCoreApplication::translate("Diagnostic", "-infinity")
                       : QCoreApplication::translate("Diagnostic", "not a number");
    };
    switch (arg.kind) {
    case Kind::Quantity: {
        if (!std::isfinite(arg.value))
            return notFinite(arg.value);
        // An argument may fix its unit ("ms" for a pulse time) and its decimals.
        const std::string unit =
            arg.unit.empty() ? core::displayUnit(arg.dimension, units, arg.style) : arg.unit;
        return arg.decimals >= 0 ? formatInUnit(arg.value, unit, arg.decimals, false)
                                 : formatInUnit(arg.value, unit, 3, true);
    }
    case Kind::Number:
        if (!std::isfinite(arg.value))
            return notFinite(std::nan(""));
        return arg.decimals >= 0 ? formatInUnit(arg.value, "", arg.decimals, false)
                                 : formatShortest(arg.value);
    case Kind::Count:
        return numberLocale().toString(static_cast<qlonglong>(std::llround(arg.value)));
    case Kind::Text:
        // A quantity's label from the core's rule tables (context "Quantity"); any other text
        // (a reason, an exception's message) has no translation and stays as it is.
        return QCoreApplication::translate("Quantity", arg.text.c_str());
    }
    return QString::fromStdString(arg.text);
}

QString diagnosticMessage(const core::Diagnostic& d, core::UnitSystem units)
{
    const std::string templ = translatedTemplate(d);
    return QString::fromStdString(
        core::fillDiagnosticTemplate(templ, d, [units](const core::DiagnosticArg& a) {
            return diagnosticArgument(a, units).toStdString();
        }));
}

QString severityText(core::Severity s)
{
    switch (s) {
    case core::Severity::Note:
        return QCoreApplication::translate("Diagnostic", "Note");
    case core::Severity::Warning:
        return QCoreApplication::translate("Diagnostic", "Warning");
    case core::Severity::Error:
        return QCoreApplication::translate("Diagnostic", "Error");
    }
    return {};
}

QString diagnosticEntry(const core::Diagnostic& d, const char* section)
{
    const std::string prefix = std::string("/pedestrian/") + section + "/";
    if (d.location.compare(0, prefix.size(), prefix) != 0)
        return {};
    const std::string rest = d.location.substr(prefix.size());
    return QString::fromStdString(rest.substr(0, rest.find('/')));
}

bool fitParameterDetermined(const core::FitParameterResult& p)
{
    return p.determined && std::isfinite(p.stdError);
}

QString fitDeterminedText(const core::FitParameterResult& p)
{
    QString text = fitParameterDetermined(p) ? QCoreApplication::translate("FitWords", "yes")
                                             : QCoreApplication::translate("FitWords", "no");
    if (p.atBound)
        text += QCoreApplication::translate("FitWords", ", at a bound");
    return text;
}

} // namespace trajecta::ui
