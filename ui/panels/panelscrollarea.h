// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

#include <QString>

class QScrollArea;
class QWidget;

namespace trajecta::ui {

/// `panel` in a vertical scroll area that is always as wide as the panel needs beside its
/// scroll bar, so that nothing is clipped and tabbing never scrolls a row sideways. The
/// width follows the panel's minimum as it changes (polish, language, a message under a
/// field), not the value it had when the area was made. The docks of both workspaces
/// (parameters, EDR vehicles, recorders and settings) hold their editors in one.
QScrollArea* panelScrollArea(QWidget* panel, const QString& objectName);

} // namespace trajecta::ui
