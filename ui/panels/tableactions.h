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

/// A row of `table` whose first item carries this role (true) is a caption: its text spans
/// the row and names the row under it. tableText leaves it out.
constexpr int kCaptionRowRole = 0x0100 + 40; // Qt::UserRole + 40
/// A hidden column whose header item carries this role (true) is still copied and exported
/// (a caption row shows its text instead).
constexpr int kExportedColumnRole = 0x0100 + 41;

/// Keeps the columns of `table` as wide as the table allows and no wider: each column gets
/// its contents' width while they all fit; in a narrower table the cells and headers break
/// between words (never inside one) and the columns share the room by what they lose; only
/// when even single words do not fit does the table scroll sideways. Follows resizes and
/// content changes.
void fitColumnsToWidth(QTableWidget* table);
/// Refits now (tests; a change of contents refits by itself at the next event loop turn).
void refitColumns(QTableWidget* table);

} // namespace trajecta::ui
