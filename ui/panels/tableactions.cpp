// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "panels/tableactions.h"

#include "document/filesafety.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QEvent>
#include <QFileDialog>
#include <QHeaderView>
#include <QMessageBox>
#include <QPointer>
#include <QRegularExpression>
#include <QScrollBar>
#include <QStyle>
#include <QTableWidget>
#include <QTimer>

#include <algorithm>
#include <cmath>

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
    for (int c = 0; c < table->columnCount(); ++c) {
        const QTableWidgetItem* h = table->horizontalHeaderItem(c);
        if (!table->isColumnHidden(c) || (h && h->data(kExportedColumnRole).toBool()))
            columns << c;
    }
    auto caption = [table](int r) {
        const QTableWidgetItem* it = table->item(r, 0);
        return it && it->data(kCaptionRowRole).toBool();
    };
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
        // The header as set, not as broken onto lines to fit a narrow column.
        const QString text = h ? (h->data(Qt::UserRole).isValid() ? h->data(Qt::UserRole).toString()
                                                                   : h->text())
                               : QString();
        header << field(QString(text).remove(QChar(0x00AD)), separator);
    }
    lines << header.join(separator);
    for (int r = 0; r < table->rowCount(); ++r) {
        if (table->isRowHidden(r) || caption(r))
            continue;
        QStringList cells;
        // A selected caption selects the row it names.
        bool selected = r > 0 && caption(r - 1) && table->item(r - 1, 0)->isSelected();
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

namespace {
/// The pieces a line may break between: at spaces, and after a hyphen or a slash
/// ("Std.-|fehler", "Rutsch-/|Rollstrecke"), as Qt's line breaking does.
QStringList words(const QString& text)
{
    static const QRegularExpression breaks(QStringLiteral("(?<=[-/\\x{2013}\\x{00AD}])|\\s+"));
    QStringList out;
    for (const QString& line : text.split(QLatin1Char('\n')))
        for (const QString& w : line.split(breaks, Qt::SkipEmptyParts))
            out << w;
    return out;
}

double widest(const QFontMetrics& fm, const QStringList& pieces)
{
    double w = 0.0;
    for (const QString& p : pieces)
        w = std::max<double>(w, fm.horizontalAdvance(p));
    return w;
}

/// `text` broken greedily between words into lines of at most `room` pixels.
QString wrapped(const QFontMetrics& fm, const QString& text, int room)
{
    static const QRegularExpression pieces(
        QStringLiteral("[^\\s]+?(?:[-/\\x{2013}\\x{00AD}]|(?=\\s)|$)\\s*"));
    QStringList lines;
    QString line;
    for (auto it = pieces.globalMatch(text); it.hasNext();) {
        const QString piece = it.next().captured(0);
        if (!line.isEmpty() && fm.horizontalAdvance((line + piece).trimmed()) > room) {
            lines << line.trimmed();
            line.clear();
        }
        line += piece;
    }
    if (!line.trimmed().isEmpty())
        lines << line.trimmed();
    // A line broken at a soft hyphen shows the hyphen ("Profil-" / "bereich").
    for (QString& l : lines)
        if (l.endsWith(QChar(0x00AD)))
            l.back() = QLatin1Char('-');
    return lines.join(QLatin1Char('\n'));
}

class ColumnFitter : public QObject {
public:
    explicit ColumnFitter(QTableWidget* table) : QObject(table), m_table(table)
    {
        setObjectName(name());
        table->setWordWrap(true);
        table->setTextElideMode(Qt::ElideNone);
        table->horizontalHeader()->setStretchLastSection(false);
        table->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
        table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
        table->viewport()->installEventFilter(this);
        QAbstractItemModel* model = table->model();
        for (auto signal : {&QAbstractItemModel::rowsInserted, &QAbstractItemModel::rowsRemoved,
                            &QAbstractItemModel::columnsInserted})
            connect(model, signal, this, &ColumnFitter::schedule);
        connect(model, &QAbstractItemModel::dataChanged, this, &ColumnFitter::schedule);
        connect(model, &QAbstractItemModel::modelReset, this, &ColumnFitter::schedule);
        connect(model, &QAbstractItemModel::headerDataChanged, this, [this] {
            if (!m_fitting)
                schedule();
        });
        schedule();
    }

    void fit()
    {
        if (m_fitting)
            return;
        m_fitting = true;
        m_scheduled = false;
        QTableWidget* t = m_table;
        const QFontMetrics fm(t->font());
        const QFontMetrics hfm(t->horizontalHeader()->font());
        const int margin = t->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, t) + 1;
        // Qt's own text margins in a cell and a header section, and a pixel to spare.
        const double pad = 2 * margin + 1;
        const double hpad = 2 * t->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, t) + 2;
        QList<int> columns;
        for (int c = 0; c < t->columnCount(); ++c)
            if (!t->isColumnHidden(c))
                columns << c;
        std::vector<double> full, word;
        std::vector<QString> header;
        for (int c : columns) {
            QTableWidgetItem* h = t->horizontalHeaderItem(c);
            QString text;
            if (h) {
                if (!h->data(Qt::UserRole).isValid())
                    h->setData(Qt::UserRole, h->text());
                text = h->data(Qt::UserRole).toString();
            }
            header.push_back(text);
            double f = hfm.horizontalAdvance(text) + hpad;
            double w = widest(hfm, words(text)) + hpad;
            for (int r = 0; r < t->rowCount(); ++r) {
                const QTableWidgetItem* it = t->item(r, c);
                if (!it || t->isRowHidden(r) || t->columnSpan(r, c) > 1)
                    continue;
                double line = 0.0;
                for (const QString& l : it->text().split(QLatin1Char('\n')))
                    line = std::max<double>(line, fm.horizontalAdvance(l));
                f = std::max(f, line + pad);
                w = std::max(w, widest(fm, words(it->text())) + pad);
            }
            full.push_back(std::ceil(f));
            word.push_back(std::ceil(w));
        }
        // The row labels of a visible vertical header share the room as a column would.
        QHeaderView* vh = t->verticalHeader();
        const bool rowLabels = vh->isVisible() && t->rowCount() > 0 && t->verticalHeaderItem(0);
        std::vector<QString> labels;
        if (rowLabels) {
            double f = 0.0, w = 0.0;
            const QFontMetrics vfm(vh->font());
            for (int r = 0; r < t->rowCount(); ++r) {
                QTableWidgetItem* h = t->verticalHeaderItem(r);
                QString text;
                if (h) {
                    if (!h->data(Qt::UserRole).isValid())
                        h->setData(Qt::UserRole, h->text());
                    text = h->data(Qt::UserRole).toString();
                }
                labels.push_back(text);
                f = std::max<double>(f, vfm.horizontalAdvance(text) + hpad);
                w = std::max<double>(w, widest(vfm, words(text)) + hpad);
            }
            full.push_back(std::ceil(f));
            word.push_back(std::ceil(w));
        }
        const double room = t->viewport()->width() + (rowLabels ? vh->width() : 0);
        // Each column its full width while all fit; else its word width plus a share of
        // what is left, by what it would lose; else (words too wide) its word width.
        auto share = [](const std::vector<double>& f, const std::vector<double>& w,
                        double space) {
            double sumFull = 0.0, sumWord = 0.0;
            for (size_t k = 0; k < f.size(); ++k) {
                sumFull += f[k];
                sumWord += w[k];
            }
            std::vector<int> out(f.size());
            for (size_t k = 0; k < f.size(); ++k) {
                double x = f[k];
                if (sumFull > space && sumWord < space && sumFull > sumWord)
                    x = w[k] + (f[k] - w[k]) * (space - sumWord) / (sumFull - sumWord);
                else if (sumFull > space)
                    x = w[k];
                out[k] = static_cast<int>(std::floor(x));
            }
            // What is left over is shared by width, so that the table ends at its edge.
            if (sumFull < space && !out.empty()) {
                int left = static_cast<int>(space - sumFull);
                for (size_t k = 0; k < out.size(); ++k) {
                    const int extra = k + 1 == out.size()
                                          ? left
                                          : static_cast<int>((space - sumFull) * f[k] / sumFull);
                    out[k] += extra;
                    left -= extra;
                }
            }
            return out;
        };
        std::vector<int> widths = share(full, word, room);
        double columnsRoom = room;
        if (rowLabels) {
            // The row labels take their share, wrapped to it; the columns then share what
            // the header really leaves them.
            const int w = widths.back();
            full.pop_back();
            word.pop_back();
            const QFontMetrics vfm(vh->font());
            for (int r = 0; r < t->rowCount(); ++r) {
                QTableWidgetItem* h = t->verticalHeaderItem(r);
                const QString& label = labels[size_t(r)];
                const QString text = vfm.horizontalAdvance(label) + hpad > w
                                         ? wrapped(vfm, label, int(w - hpad))
                                         : label;
                if (h && h->text() != text)
                    h->setText(text);
            }
            columnsRoom = room - std::max(w, vh->sizeHint().width());
            widths = share(full, word, columnsRoom);
        }
        for (size_t k = 0; k < widths.size(); ++k) {
            const int c = columns[static_cast<int>(k)];
            if (t->columnWidth(c) != widths[k])
                t->setColumnWidth(c, widths[k]);
            if (QTableWidgetItem* h = t->horizontalHeaderItem(c)) {
                const QString text = hfm.horizontalAdvance(header[k]) + hpad > widths[k]
                                         ? wrapped(hfm, header[k], int(widths[k] - hpad))
                                         : header[k];
                if (h->text() != text)
                    h->setText(text);
            }
        }
        t->resizeRowsToContents();
        // A table that adjusts to its contents shows all its rows (in a scrolling panel).
        if (t->sizeAdjustPolicy() == QAbstractScrollArea::AdjustToContents) {
            int h = t->horizontalHeader()->height() + 2 * t->frameWidth();
            for (int r = 0; r < t->rowCount(); ++r)
                if (!t->isRowHidden(r))
                    h += t->rowHeight(r);
            if (t->horizontalScrollBar()->isVisible())
                h += t->horizontalScrollBar()->height();
            t->setMinimumHeight(h);
        }
        m_fitting = false;
    }

    static QString name() { return QStringLiteral("trajecta_column_fitter"); }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() == QEvent::Resize && watched == m_table->viewport())
            schedule();
        return false;
    }

private:
    void schedule()
    {
        if (m_scheduled || m_fitting)
            return;
        m_scheduled = true;
        QTimer::singleShot(0, this, [this] { fit(); });
    }

    QTableWidget* m_table;
    bool m_fitting = false;
    bool m_scheduled = false;
};
} // namespace

void fitColumnsToWidth(QTableWidget* table)
{
    if (!table->findChild<QObject*>(ColumnFitter::name(), Qt::FindDirectChildrenOnly))
        new ColumnFitter(table);
}

void refitColumns(QTableWidget* table)
{
    if (QObject* fitter = table->findChild<QObject*>(ColumnFitter::name(), Qt::FindDirectChildrenOnly))
        static_cast<ColumnFitter*>(fitter)->fit();
}

} // namespace trajecta::ui
