// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The figures' bridge to core/units: the unit a dimension is shown in and the value in it.
// Figures never hold a conversion factor of their own; they convert SI at the last moment,
// for an axis label or a tick.

#include "units/units.h"

#include <QString>

namespace trajecta::render {

/// Display unit of `d` ("ft", "m/s", "deg", "" for plain numbers).
QString unitLabel(core::Dimension d, core::UnitSystem units,
                  core::SpeedStyle style = core::SpeedStyle::Kinematic);
/// SI -> display unit of `d`.
double toDisplay(double si, core::Dimension d, core::UnitSystem units,
                 core::SpeedStyle style = core::SpeedStyle::Kinematic);
/// Display unit of `d` -> SI.
double fromDisplay(double value, core::Dimension d, core::UnitSystem units,
                   core::SpeedStyle style = core::SpeedStyle::Kinematic);
/// `value` with `decimals` digits in the interface's number format (QLocale(): "12,50" in
/// German), without group separators; never "-0".
QString numberText(double value, int decimals);
/// "49.87 ft/s": an SI value in the display unit with `decimals` digits (numberText).
QString formatDisplay(double si, core::Dimension d, core::UnitSystem units, int decimals = 2,
                      core::SpeedStyle style = core::SpeedStyle::Kinematic);
/// The papers' symbols in plain Unicode ("tau_c" -> "τ_c", "theta" -> "θ").
QString symbolText(const QString& symbol);
/// A tick value with no more decimals than the step needs ("12.5", "40", "0.25"; numberText).
QString tickText(double value, double step);
/// A round step (1, 2 or 5 times a power of ten) near `rough`.
double niceStep(double rough);

} // namespace trajecta::render
