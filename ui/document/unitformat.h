// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The GUI's bridge to core/units.h: which unit a dimension is shown in and the value in it.
// Widgets call these (never a conversion factor of their own), so a display unit change
// goes through the one unit module.

#include "units/units.h"

#include <QLocale>
#include <QString>

#include <string>

namespace trajecta::ui {

/// Display unit of `d` in `system` ("ft", "m/s", "deg", "" for plain numbers).
QString unitLabel(core::Dimension d, core::UnitSystem system);
/// SI -> display unit of `d` in `system`.
double toDisplay(double si, core::Dimension d, core::UnitSystem system);
/// Display unit of `d` in `system` -> SI.
double fromDisplay(double value, core::Dimension d, core::UnitSystem system);
/// "49.87 ft/s": SI value formatted in the display unit with `decimals` digits, in the
/// default QLocale without group separators ("49,87 ft/s" in German).
QString formatDisplay(double si, core::Dimension d, core::UnitSystem system, int decimals = 2);
/// SI value in the display unit of `d` (road speeds in mph / km/h with SpeedStyle::Road)
/// with at most `decimals` decimals and no trailing zeros, in the default QLocale: "17.996
/// ft/s", "12.3 ft", "0.548". The words of diagnostics (document/diagnostictext.h).
QString formatTrimmed(double si, core::Dimension d, core::UnitSystem system,
                      core::SpeedStyle style = core::SpeedStyle::Kinematic, int decimals = 3);
/// The default QLocale without group separators: the digits of a figure are those the
/// command line prints, with the user's decimal point ("1234.5" or "1234,5").
QLocale numberLocale();
/// SI value in `unit` ("" for a plain number) with `decimals` decimals in the default
/// QLocale, trailing zeros dropped when `trim`: "2.99 ft", "100 ms".
QString formatInUnit(double si, const std::string& unit, int decimals, bool trim);
/// A plain number with the shortest digits that read back to it, in the default QLocale.
QString formatShortest(double value);
/// Decimals a spin box shows for `d`.
int displayDecimals(core::Dimension d);
/// The model symbol as rich text: "v_c0" -> "v<sub>c0</sub>", "theta" -> "&theta;".
QString richSymbol(const QString& symbol);

} // namespace trajecta::ui
