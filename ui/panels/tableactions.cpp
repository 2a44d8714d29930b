// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "panels/tableactions.h"

#include "document/filesafety.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QHeaderView>
#include <QMessageBox>
#include <QTableWidget>

namespace trajecta::ui {

namespace {
QString field(QString text, QChar separator)
{
    const bool quote = text.contains(separator) || text.contains(QLatin1Char('"')) ||
                       text.contains(QLatin1Char('\n')) || text.contains(QLatin1Char('\r'));
    if (separator == QLatin1Char('\t')) {
        // A spreadsheet pastes a tab or a line break inside a cell as a new cell: a space.
        text.replace(QLatin1Char('\t'), QLatin1Char(' '));
        text.replace(QLatin1Char('\n'), QLatin1Char(' '));
        return text;
    }
    if (!quote)
        return text;
    text.replace(QLatin1String("\""), QLatin1String("\"\""));
    return QLatin1Char('"') + text + QLatin1Char('"');
}

/// The translation context of this file's messages: lupdate files TableActions::tr() under
/// "TableActions", the context the program looks up (a free tr() would be filed under the
/// namespace).
struct TableActions {
    Q_DECLARE_TR_FUNCTIONS(TableActions)
};
} // namespace

QString tableText(const QTableWidget* table, QChar separator, bool selectedOnly)
{
    QList<int> columns;
    for (int c = 0; c < table->columnCount(); ++c)
        if (!table->isColumnHidden(c))
            columns << c;
    bool anySelected = false;
    if (selectedOnly)
        for (int r = 0; r < table->rowCount() && !anySelected; ++r)
            for (int c : columns)
                if (const QTableWidgetItem* it = table->item(r, c); it && it->isSelected())
                    anySelected = true;
    QStringList lines;
    QStringList header;
    for (int c : columns) {
        const QTableWidgetItem* h = table->horizontalHeaderItem(c);
        header << field(h ? h->text() : QString(), separator);
    }
    lines << header.join(separator);
    for (int r = 0; r < table->rowCount(); ++r) {
        if (table->isRowHidden(r))
            continue;
        QStringList cells;
        bool selected = false;
        for (int c : columns) {
            const QTableWidgetItem* it = table->item(r, c);
            selected = selected || (it && it->isSelected());
            cells << field(it ? it->text() : QString(), separator);
        }
        if (anySelected && !selected)
            continue;
        lines << cells.join(separator);
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

bool exportTableCsv(const QTableWidget* table, const QString& path, QString* error)
{
    // Atomic, and checked byte for byte (document/filesafety.h): a full disk leaves the
    // previous file as it was.
    return writeFileAtomically(path, tableText(table, QLatin1Char(',')).toUtf8(), error);
}

void installTableActions(QTableWidget* table)
{
    table->setContextMenuPolicy(Qt::ActionsContextMenu);
    auto* copy = new QAction(TableActions::tr("&Copy (TSV)"), table);
    copy->setShortcut(QKeySequence::Copy);
    copy->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    QObject::connect(copy, &QAction::triggered, table, [table] {
        QApplication::clipboard()->setText(tableText(table, QLatin1Char('\t'), true));
    });
    auto* csv = new QAction(TableActions::tr("&Export CSV\u2026"), table);
    QObject::connect(csv, &QAction::triggered, table, [table] {
        QString path = QFileDialog::getSaveFileName(
            table, TableActions::tr("Export CSV"), table->accessibleName() + QStringLiteral(".csv"),
            TableActions::tr("CSV files (*.csv)"));
        if (path.isEmpty())
            return;
        if (!path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive))
            path += QStringLiteral(".csv");
        QString error;
        if (!exportTableCsv(table, path, &error))
            QMessageBox::warning(table, TableActions::tr("Export CSV"), error);
    });
    table->addAction(copy);
    table->addAction(csv);
}

} // namespace trajecta::ui
