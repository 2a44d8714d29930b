// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Copy and export of a results table as a whole: Copy (TSV, for a spreadsheet) and Export
// CSV in the table's context menu, Ctrl+C copies the selection or the whole table. The text
// is what the table shows (display units, the user's decimal point), header first; hidden
// rows and columns are left out.

#include <QString>

class QTableWidget;

namespace trajecta::ui {

/// The visible cells of `table` with its header row, fields separated by `separator`; a
/// CSV field holding the separator, a quote or a line break is quoted (RFC 4180).
/// `selectedOnly`: only the selected rows (all when none is selected).
QString tableText(const QTableWidget* table, QChar separator, bool selectedOnly = false);

/// Writes tableText(table, ',') to `path` (UTF-8). False with the reason on failure.
bool exportTableCsv(const QTableWidget* table, const QString& path, QString* error);

/// Adds Copy (TSV) and Export CSV to the table's context menu and Ctrl+C.
void installTableActions(QTableWidget* table);

} // namespace trajecta::ui
