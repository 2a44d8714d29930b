// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Viridis, the perceptually uniform colour map of S. van der Walt and N. Smith (2015,
// released to the public domain under CC0), from its published 256-entry table: ordered in
// lightness, readable in grey and by the common colour-vision deficiencies.

#include <QColor>

namespace trajecta::render {

/// Number of entries of the published table.
inline constexpr int kViridisSize = 256;
/// Entry `index` (0..255) of the table.
QColor viridisEntry(int index);
/// The colour of `t` in [0, 1] (clamped): entry floor(t * 256), the top value taking the last.
QColor viridis(double t);
/// The same as a packed 0xffRRGGBB value, for filling images without a QColor per pixel.
unsigned int viridisRgb(double t);

} // namespace trajecta::render
