// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "panels/resultspanel.h"

#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "document/unitformat.h"
#include "panels/tableactions.h"

#include <QCoreApplication>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

namespace trajecta::ui {

namespace {
enum Column { Symbol, Label, Value, Measured, Residual, Columns };
}

ResultsPanel::ResultsPanel(CaseDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("ResultsPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    layout->addWidget(splitter);

    const auto& outputs = core::pedestrianOutputRules();
    // Each output is two rows: its name as a caption across the table, then its symbol and
    // numbers. A name column beside four numbers was about 30 px wide in a 1366-px window
    // and broke German compound words letter by letter; across the table it reads whole.
    // The name column stays in the copied and exported table.
    m_table = new QTableWidget(2 * static_cast<int>(outputs.size()), Columns, splitter);
    m_table->setHorizontalHeaderLabels(
        {tr("Symbol"), tr("Output"), tr("Model"), tr("Measured"), tr("Residual")});
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setAccessibleName(tr("Model outputs"));
    m_table->horizontalHeaderItem(Label)->setData(kExportedColumnRole, true);
    m_table->setColumnHidden(Label, true);
    m_table->setShowGrid(false);
    installTableActions(m_table);
    QFont captionFont = m_table->font();
    captionFont.setItalic(true);
    for (int k = 0; k < static_cast<int>(outputs.size()); ++k) {
        const auto& o = outputs[static_cast<size_t>(k)];
        const QString name = QCoreApplication::translate("Quantity", o.label);
        auto* caption = new QTableWidgetItem(name);
        caption->setData(kCaptionRowRole, true);
        caption->setFont(captionFont);
        m_table->setItem(2 * k, Symbol, caption);
        m_table->setSpan(2 * k, Symbol, 1, Columns);
        const int r = 2 * k + 1;
        auto* symbol = new QTableWidgetItem(QString::fromLatin1(o.symbol));
        symbol->setToolTip(name);
        m_table->setItem(r, Symbol, symbol);
        m_table->setItem(r, Label, new QTableWidgetItem(name));
        for (int c = Value; c < Columns; ++c) {
            auto* item = new QTableWidgetItem;
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(r, c, item);
        }
    }
    fitColumnsToWidth(m_table);

    auto* box = new QWidget(splitter);
    auto* boxLayout = new QVBoxLayout(box);
    boxLayout->setContentsMargins(0, 0, 0, 0);
    m_stage = new QLabel(box);
    m_stage->setWordWrap(true);
    boxLayout->addWidget(m_stage);
    auto* label = new QLabel(tr("&Warnings"), box);
    m_warnings = new QListWidget(box);
    m_warnings->setWordWrap(true);
    m_warnings->setSpacing(3); // wrapped findings stay apart
    m_warnings->setAccessibleName(tr("Warnings"));
    label->setBuddy(m_warnings);
    boxLayout->addWidget(label);
    boxLayout->addWidget(m_warnings);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);

    connect(doc, &CaseDocument::evaluated, this, &ResultsPanel::refresh);
    connect(doc, &CaseDocument::unitSystemChanged, this, &ResultsPanel::refresh);
    refresh();
}

void ResultsPanel::refresh()
{
    refreshTable();
    refreshDiagnostics();
}

void ResultsPanel::refreshTable()
{
    const auto& outputs = core::pedestrianOutputRules();
    const core::PedestrianOutputs& out = m_doc->outputs();
    const core::UnitSystem units = m_doc->unitSystem();
    const bool valid = m_doc->isValid();
    for (int k = 0; k < static_cast<int>(outputs.size()); ++k) {
        const auto& o = outputs[static_cast<size_t>(k)];
        const bool applies = !o.vehicle || m_doc->impactType() != core::ImpactType::RiderVault;
        const int r = 2 * k + 1;
        m_table->setRowHidden(r - 1, !applies);
        m_table->setRowHidden(r, !applies);
        const double v = out.*(o.member);
        m_table->item(r, Value)->setText(valid ? formatDisplay(v, o.dimension, units, 3)
                                               : QStringLiteral("\u2014"));
        const auto m = m_doc->measured(o.name);
        m_table->item(r, Measured)
            ->setText(m ? formatDisplay(m->si(), o.dimension, units, 3) : QString());
        m_table->item(r, Residual)
            ->setText(m && valid ? formatDisplay(v - m->si(), o.dimension, units, 3) : QString());
    }
}

void ResultsPanel::refreshDiagnostics()
{
    m_stage->setText(m_doc->hasFullAnalysis()
                         ? tr("The full analysis (fit, solve, checks), as trajecta-cli run "
                              "computes it.")
                         : tr("Live: the forward outputs and their checks. Run the fit or the "
                              "solve for the full analysis."));
    m_warnings->clear();
    const core::Diagnostics& diagnostics = m_doc->diagnostics();
    const QStringList& texts = m_doc->diagnosticTexts();
    const QColor muted = palette().color(QPalette::PlaceholderText);
    bool limiting = false;
    for (std::size_t i = 0; i < diagnostics.size(); ++i) {
        const core::Diagnostic& d = diagnostics[i];
        auto* item = new QListWidgetItem(texts.value(static_cast<qsizetype>(i)));
        // Where the finding comes from, so that a figure can be traced to the case file.
        item->setToolTip(tr("%1 %2 at %3")
                             .arg(severityText(d.severity), QString::fromStdString(d.code),
                                  QString::fromStdString(d.location)));
        if (d.severity == core::Severity::Error)
            item->setForeground(QColor(0xc0, 0x39, 0x2b));
        else if (d.severity == core::Severity::Note)
            item->setForeground(muted);
        limiting = limiting || d.severity != core::Severity::Note;
        m_warnings->addItem(item);
    }
    if (!limiting)
        m_warnings->insertItem(0, tr("No warnings: every input lies inside the validated ranges."));
}

} // namespace trajecta::ui
