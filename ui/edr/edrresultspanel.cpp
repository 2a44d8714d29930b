// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/edrresultspanel.h"

#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "panels/tableactions.h"
#include "render/displayunits.h"

#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <functional>

namespace trajecta::ui {

namespace {
using D = core::Dimension;
constexpr core::SpeedStyle kRoad = core::SpeedStyle::Road;

QString pair(const QString& a, const QString& b)
{
    return QStringLiteral("(%1, %2)").arg(a, b);
}
} // namespace

EdrResultsPanel::EdrResultsPanel(CaseDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("EdrResultsPanel"));
    m_table = new QTableWidget;
    m_table->setObjectName(QStringLiteral("EdrResultsTable"));
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setAccessibleName(tr("EDR results per recorder"));
    // As wide as the dock, its values breaking between words rather than scrolling sideways
    // at 1366 px.
    fitColumnsToWidth(m_table);
    m_diagnostics = new QListWidget;
    m_diagnostics->setObjectName(QStringLiteral("EdrDiagnostics"));
    m_diagnostics->setWordWrap(true);
    m_diagnostics->setAccessibleName(tr("EDR warnings"));
    // Student mode: in place of the results, what to do to see them.
    m_concealedPage = new QWidget;
    m_concealedPage->setObjectName(QStringLiteral("EdrResultsConcealed"));
    auto* note = new QLabel(tr("Exercise: the results are not shown until you compute them. "
                               "Set up the recorders and vehicles, then compute."));
    note->setWordWrap(true);
    m_compute = new QPushButton(tr("Compute Results"));
    m_compute->setObjectName(QStringLiteral("ComputeEdrResults"));
    auto* page = new QVBoxLayout(m_concealedPage);
    page->addWidget(note);
    page->addWidget(m_compute, 0, Qt::AlignLeft);
    page->addStretch();
    m_concealedPage->hide();
    connect(m_compute, &QPushButton::clicked, this, &EdrResultsPanel::computeRequested);
    m_warningsLabel = new QLabel(tr("Warnings and notes (as trajecta-cli run reports them)"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_concealedPage, 1);
    layout->addWidget(m_table, 3);
    layout->addWidget(m_warningsLabel);
    layout->addWidget(m_diagnostics, 2);
    const auto edited = [this] {
        m_montecarlo.reset();
        refresh();
    };
    connect(m_doc, &CaseDocument::edrChanged, this, edited);
    connect(m_doc, &CaseDocument::caseReset, this, edited);
    connect(m_doc, &CaseDocument::unitSystemChanged, this, &EdrResultsPanel::refresh);
    refresh();
}

void EdrResultsPanel::setMonteCarlo(std::shared_ptr<const core::EdrAnalysis> analysis)
{
    m_montecarlo = std::move(analysis);
    refresh();
}

void EdrResultsPanel::setConcealed(bool concealed)
{
    m_concealed = concealed;
    m_concealedPage->setVisible(concealed);
    for (QWidget* w : {static_cast<QWidget*>(m_table), static_cast<QWidget*>(m_warningsLabel),
                       static_cast<QWidget*>(m_diagnostics)})
        w->setVisible(!concealed);
    refresh();
}

void EdrResultsPanel::refresh()
{
    if (m_concealed) {
        // Nothing of the analysis is held, shown or not.
        m_table->clear();
        m_table->setRowCount(0);
        m_table->setColumnCount(0);
        m_diagnostics->clear();
        return;
    }
    const core::EdrAnalysis& a = m_doc->edrAnalysis();
    const core::UnitSystem u = m_doc->unitSystem();
    const auto speed = [u](double si) { return render::formatDisplay(si, D::Speed, u, 2, kRoad); };
    const auto length = [u](double si) { return render::formatDisplay(si, D::Length, u, 2); };
    using Row = std::pair<QString, std::function<QString(std::size_t)>>;
    const auto rec = [&a](std::size_t k) -> const core::EdrRecorderAnalysis& {
        return a.recorders[k];
    };
    const auto ok = [&](std::size_t k) { return rec(k).status == core::EdrStatus::Ok; };
    const auto own = [&](std::size_t k) { return static_cast<std::size_t>(rec(k).vehicle - 1); };
    const auto range = [&](std::size_t k, core::EdrOutput o,
                           const std::function<QString(double)>& f) -> QString {
        if (!m_montecarlo || k >= m_montecarlo->recorders.size() ||
            !m_montecarlo->recorders[k].montecarlo)
            return tr("not run");
        const core::EdrDistribution& d = (*m_montecarlo->recorders[k].montecarlo)[o];
        return tr("%1 to %2").arg(f(d.p05), f(d.p95));
    };
    const std::vector<Row> rows = {
        {tr("Vehicle"), [&](std::size_t k) { return QString::number(rec(k).vehicle); }},
        {tr("Reading, recorder axes"),
         [&](std::size_t k) {
             return pair(speed(rec(k).readingRecorder.x), speed(rec(k).readingRecorder.y));
         }},
        {tr("Reading, vehicle axes"),
         [&](std::size_t k) {
             return pair(speed(rec(k).readingVehicle.x), speed(rec(k).readingVehicle.y));
         }},
        {tr("End of pulse"),
         [&](std::size_t k) {
             // In milliseconds, as CDR reports print the pulse.
             return rec(k).pulseEnd ? tr("%1 ms").arg(*rec(k).pulseEnd * 1000.0, 0, 'f', 0)
                                    : tr("(delta-V given)");
         }},
        {tr("R = [a b; c d]"),
         [&](std::size_t k) {
             const core::OffAxisMatrix& R = rec(k).chain.R;
             return QStringLiteral("[%1 %2; %3 %4]")
                 .arg(R.a, 0, 'f', 3)
                 .arg(R.b, 0, 'f', 3)
                 .arg(R.c, 0, 'f', 3)
                 .arg(R.d, 0, 'f', 3);
         }},
        {tr("|R|"), [&](std::size_t k) { return QString::number(rec(k).chain.R.det, 'f', 4); }},
        {tr("\u0394v^CG (x, y)"),
         [&](std::size_t k) {
             if (rec(k).status == core::EdrStatus::OnR0Line)
                 return tr("none: on the R0 line");
             const core::Vec2 v = rec(k).chain.dvCg[own(k)];
             return pair(speed(v.x), speed(v.y));
         }},
        {tr("|\u0394v^CG|"),
         [&](std::size_t k) {
             return rec(k).status == core::EdrStatus::OnR0Line
                        ? QStringLiteral("\u2014")
                        : speed(core::norm(rec(k).chain.dvCg[own(k)]));
         }},
        {tr("PDOF"),
         [&](std::size_t k) {
             return ok(k) ? render::formatDisplay(rec(k).chain.pdof, D::Angle, u, 1)
                          : QStringLiteral("\u2014");
         }},
        {tr("\u0394\u03c9"),
         [&](std::size_t k) {
             return ok(k) ? render::formatDisplay(rec(k).chain.dw[own(k)], D::AngularRate, u, 3)
                          : QStringLiteral("\u2014");
         }},
        {tr("Lever arm h"),
         [&](std::size_t k) {
             return ok(k) ? length(rec(k).chain.h[own(k)]) : QStringLiteral("\u2014");
         }},
        {tr("\u03b3"),
         [&](std::size_t k) {
             return ok(k) ? QString::number(rec(k).chain.gamma[own(k)], 'f', 4)
                          : QStringLiteral("\u2014");
         }},
        {tr("Closing speed"),
         [&](std::size_t k) {
             return ok(k) ? speed(rec(k).chain.closingSpeed) : QStringLiteral("\u2014");
         }},
        {tr("\u0394v_x^CG, 5-95 %"),
         [&](std::size_t k) { return range(k, core::EdrOutput::DvCgX, speed); }},
        {tr("\u0394v_y^CG, 5-95 %"),
         [&](std::size_t k) { return range(k, core::EdrOutput::DvCgY, speed); }},
        {tr("Closing speed, 5-95 %"),
         [&](std::size_t k) { return range(k, core::EdrOutput::ClosingSpeed, speed); }},
    };
    m_table->clear();
    m_table->setRowCount(static_cast<int>(rows.size()));
    m_table->setColumnCount(static_cast<int>(a.recorders.size()));
    QStringList names, labels;
    for (const auto& r : a.recorders)
        names << QString::fromStdString(r.name);
    for (const auto& row : rows)
        labels << row.first;
    m_table->setHorizontalHeaderLabels(names);
    m_table->setVerticalHeaderLabels(labels);
    for (std::size_t k = 0; k < a.recorders.size(); ++k)
        for (std::size_t i = 0; i < rows.size(); ++i)
            m_table->setItem(static_cast<int>(i), static_cast<int>(k),
                             new QTableWidgetItem(rows[i].second(k)));

    m_diagnostics->clear();
    const core::Diagnostics all = a.allDiagnostics();
    const QStringList& texts = m_doc->edrDiagnosticTexts();
    const QColor muted = palette().color(QPalette::PlaceholderText);
    for (std::size_t i = 0; i < all.size(); ++i) {
        const core::Diagnostic& d = all[i];
        auto* item = new QListWidgetItem(
            tr("%1: %2").arg(severityText(d.severity), texts.value(static_cast<qsizetype>(i))));
        item->setToolTip(tr("%1 %2 at %3")
                             .arg(severityText(d.severity), QString::fromStdString(d.code),
                                  QString::fromStdString(d.location)));
        item->setData(Qt::UserRole, QString::fromStdString(d.code));
        if (d.severity == core::Severity::Error)
            item->setForeground(QColor(0xc0, 0x39, 0x2b));
        else if (d.severity == core::Severity::Note)
            item->setForeground(muted);
        m_diagnostics->addItem(item);
    }
    if (all.empty())
        m_diagnostics->addItem(tr("No warnings."));
}

} // namespace trajecta::ui
