// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/pulseimportdialog.h"

#include "document/diagnostictext.h"
#include "render/displayunits.h"
#include "units/regularfile.h"
#include "units/units.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMouseEvent>
#include <QPainter>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace trajecta::ui {

namespace {
using D = core::Dimension;
constexpr core::SpeedStyle kRoad = core::SpeedStyle::Road;
const QColor kLongitudinal(0x1f, 0x77, 0xb4);
const QColor kLateral(0xd6, 0x27, 0x28);
} // namespace

// ---- PulsePlot ---------------------------------------------------------------------------

PulsePlot::PulsePlot(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("PulsePlot"));
    setAccessibleName(tr("Cumulative delta-V of the pulse with the end of the pulse"));
    setMinimumSize(320, 180);
    setMouseTracking(true);
}

void PulsePlot::setPulse(const std::optional<core::EdrPulse>& pulse, core::UnitSystem units)
{
    m_pulse = pulse;
    m_units = units;
    if (m_pulse && !m_pulse->empty()) {
        const auto& s = m_pulse->samples();
        m_t0 = std::min(0.0, s.front().time);
        m_t1 = s.back().time;
        m_v0 = 0.0;
        m_v1 = 0.0;
        for (const auto& x : s) {
            m_v0 = std::min({m_v0, x.longitudinal, x.lateral});
            m_v1 = std::max({m_v1, x.longitudinal, x.lateral});
        }
        if (m_v1 - m_v0 < 1e-9)
            m_v1 = m_v0 + 1.0;
        if (m_t1 <= m_t0)
            m_t1 = m_t0 + 1e-3;
        m_end = std::min(m_end, s.size() - 1);
    }
    update();
}

void PulsePlot::setEndIndex(std::size_t index)
{
    m_end = index;
    update();
}

QRectF PulsePlot::plotRect() const
{
    const QFontMetricsF fm(font());
    return QRectF(fm.horizontalAdvance(QStringLiteral("-88.8")) + 12, fm.height() + 6,
                  std::max(10.0, width() - fm.horizontalAdvance(QStringLiteral("-88.8")) - 24),
                  std::max(10.0, height() - 3 * fm.height() - 12));
}

double PulsePlot::timeToPixel(double t) const
{
    const QRectF r = plotRect();
    return r.left() + r.width() * (t - m_t0) / (m_t1 - m_t0);
}

std::size_t PulsePlot::nearestIndex(double x) const
{
    const auto& s = m_pulse->samples();
    std::size_t best = 0;
    double bestD = 1e300;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double d = std::abs(timeToPixel(s[i].time) - x);
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    return best;
}

void PulsePlot::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillRect(rect(), palette().color(QPalette::Base));
    const QColor fg = palette().color(QPalette::Text);
    const QRectF r = plotRect();
    const QFontMetricsF fm(font());
    if (!m_pulse || m_pulse->empty()) {
        p.setPen(fg);
        p.drawText(rect(), Qt::AlignCenter, tr("No pulse read yet."));
        return;
    }
    const auto y = [&](double v) { return r.bottom() - r.height() * (v - m_v0) / (m_v1 - m_v0); };
    // Axes and ticks in the display units.
    p.setPen(QPen(fg, 1));
    p.drawRect(r);
    const double tMs1 = m_t1 * 1000.0, tMs0 = m_t0 * 1000.0;
    const double ts = render::niceStep((tMs1 - tMs0) / 6.0);
    for (double t = std::ceil(tMs0 / ts) * ts; t <= tMs1 + 1e-9; t += ts) {
        const double x = timeToPixel(t / 1000.0);
        p.drawLine(QPointF(x, r.bottom()), QPointF(x, r.bottom() + 3));
        p.drawText(QRectF(x - 30, r.bottom() + 3, 60, fm.height()), Qt::AlignHCenter,
                   render::tickText(t, ts));
    }
    const double d0 = render::toDisplay(m_v0, D::Speed, m_units, kRoad);
    const double d1 = render::toDisplay(m_v1, D::Speed, m_units, kRoad);
    const double vs = render::niceStep((d1 - d0) / 5.0);
    for (double v = std::ceil(d0 / vs) * vs; v <= d1 + 1e-9; v += vs) {
        const double yy = y(render::fromDisplay(v, D::Speed, m_units, kRoad));
        p.drawLine(QPointF(r.left() - 3, yy), QPointF(r.left(), yy));
        p.drawText(QRectF(0, yy - fm.height() / 2, r.left() - 5, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, render::tickText(v, vs));
    }
    p.drawText(QRectF(r.left(), r.bottom() + fm.height() + 4, r.width(), fm.height()),
               Qt::AlignHCenter,
               tr("time (ms); cumulative \u0394v (%1): longitudinal blue, lateral red")
                   .arg(render::unitLabel(D::Speed, m_units, kRoad)));
    if (m_v0 < 0)
        p.drawLine(QPointF(r.left(), y(0)), QPointF(r.right(), y(0)));
    const auto& s = m_pulse->samples();
    for (int c = 0; c < 2; ++c) {
        QPolygonF line;
        for (const auto& x : s)
            line << QPointF(timeToPixel(x.time), y(c == 0 ? x.longitudinal : x.lateral));
        p.setPen(QPen(c == 0 ? kLongitudinal : kLateral, 2));
        p.drawPolyline(line);
    }
    // The end of the pulse.
    const double xe = timeToPixel(s[m_end].time);
    p.setPen(QPen(fg, 2, Qt::DashLine));
    p.drawLine(QPointF(xe, r.top()), QPointF(xe, r.bottom()));
    p.drawText(QPointF(xe + 4, r.top() + fm.ascent()),
               tr("end %1 ms").arg(s[m_end].time * 1000.0, 0, 'f', 0));
}

void PulsePlot::mousePressEvent(QMouseEvent* e)
{
    if (!m_pulse || m_pulse->empty() || e->button() != Qt::LeftButton)
        return;
    m_dragging = true;
    mouseMoveEvent(e);
}

void PulsePlot::mouseMoveEvent(QMouseEvent* e)
{
    if (!m_pulse || m_pulse->empty())
        return;
    const double xe = timeToPixel(m_pulse->samples()[m_end].time);
    setCursor(m_dragging || std::abs(e->position().x() - xe) < 6 ? Qt::SizeHorCursor
                                                                 : Qt::ArrowCursor);
    if (!m_dragging)
        return;
    const std::size_t i = nearestIndex(e->position().x());
    if (i != m_end) {
        m_end = i;
        update();
        emit endDragged(i);
    }
}

void PulsePlot::mouseReleaseEvent(QMouseEvent*)
{
    m_dragging = false;
}

// ---- PulseImportDialog -------------------------------------------------------------------

PulseImportDialog::PulseImportDialog(const core::EdrRecorder& recorder, core::UnitSystem units,
                                     QWidget* parent)
    : QDialog(parent), m_recorder(recorder), m_units(units)
{
    setObjectName(QStringLiteral("PulseImportDialog"));
    setWindowTitle(tr("Import Pulse for %1").arg(QString::fromStdString(recorder.name)));
    m_text = new QPlainTextEdit;
    m_text->setPlaceholderText(tr("Paste the pulse table of a CDR report here, or open a CSV "
                                  "file. Time, longitudinal and lateral delta-V columns."));
    m_text->setAccessibleName(tr("Pulse table text"));
    auto* open = new QPushButton(tr("Open File\u2026"));
    auto* paste = new QPushButton(tr("Paste"));
    const QString columnNames[3] = {tr("Time column"), tr("Longitudinal column"),
                                    tr("Lateral column")};
    auto* mapping = new QFormLayout;
    for (int k = 0; k < 3; ++k) {
        m_columnBoxes[k] = new QComboBox;
        m_columnBoxes[k]->setAccessibleName(columnNames[k]);
        mapping->addRow(columnNames[k], m_columnBoxes[k]);
        connect(m_columnBoxes[k], &QComboBox::activated, this, &PulseImportDialog::remap);
    }
    m_timeUnit = new QComboBox;
    m_timeUnit->addItems({QStringLiteral("ms"), QStringLiteral("s")});
    m_speedUnit = new QComboBox;
    m_speedUnit->addItems({QStringLiteral("mph"), QStringLiteral("kph"), QStringLiteral("m/s"),
                           QStringLiteral("ft/s")});
    mapping->addRow(tr("Time unit"), m_timeUnit);
    mapping->addRow(tr("Delta-V unit"), m_speedUnit);
    connect(m_timeUnit, &QComboBox::activated, this, &PulseImportDialog::remap);
    connect(m_speedUnit, &QComboBox::activated, this, &PulseImportDialog::remap);
    m_error = new QLabel;
    m_error->setObjectName(QStringLiteral("PulseImportError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #c0392b"));
    m_reading = new QLabel;
    m_reading->setWordWrap(true);
    m_plot = new PulsePlot;
    m_warnings = new QListWidget;
    m_warnings->setWordWrap(true);
    m_warnings->setMaximumHeight(110);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    m_buttons->button(QDialogButtonBox::Ok)->setText(tr("Use This Pulse"));
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* left = new QVBoxLayout;
    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(open);
    fileRow->addWidget(paste);
    fileRow->addStretch(1);
    left->addLayout(fileRow);
    left->addWidget(m_text, 1);
    left->addLayout(mapping);
    auto* right = new QVBoxLayout;
    right->addWidget(m_plot, 1);
    right->addWidget(m_reading);
    right->addWidget(m_warnings);
    auto* body = new QHBoxLayout;
    body->addLayout(left, 2);
    body->addLayout(right, 3);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(body, 1);
    layout->addWidget(m_error);
    layout->addWidget(m_buttons);
    resize(1000, 560);

    connect(open, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open pulse table"), QString(),
                                         tr("Tables (*.csv *.txt *.tsv);;All files (*)"));
        if (!path.isEmpty())
            openFile(path);
    });
    connect(paste, &QPushButton::clicked, this,
            [this] { setText(QApplication::clipboard()->text(), tr("pasted table")); });
    connect(m_text, &QPlainTextEdit::textChanged, this, [this] {
        if (m_source.isEmpty())
            m_source = tr("pasted table");
        parse();
    });
    connect(m_plot, &PulsePlot::endDragged, this, [this] { showEnd(); });
    parse();
}

void PulseImportDialog::setText(const QString& text, const QString& source)
{
    m_source = source;
    const QSignalBlocker block(m_text);
    m_text->setPlainText(text);
    parse();
}

bool PulseImportDialog::openFile(const QString& path)
{
    try {
        const std::string bytes =
            core::readRegularFile(path.toStdString(), core::kMaxPulseFileBytes, "pulse table");
        setText(QString::fromUtf8(bytes.data(), static_cast<qsizetype>(bytes.size())), path);
        return true;
    } catch (const std::exception& e) {
        m_errorText = tr("%1 cannot be read: %2").arg(path, QString::fromStdString(e.what()));
        m_error->setText(m_errorText);
        return false;
    }
}

void PulseImportDialog::parse()
{
    m_table.reset();
    m_columns.reset();
    const std::string text = m_text->toPlainText().toStdString();
    const std::string source = m_source.isEmpty() ? "table" : m_source.toStdString();
    if (!text.empty()) {
        try {
            m_table = core::splitPulseTable(text, source);
            m_columns = core::guessPulseColumns(*m_table);
        } catch (const core::EdrPulseError& e) {
            m_errorText = QString::fromStdString(e.what());
        }
    }
    // The mapping step: the headers in each box, the guess selected.
    for (int k = 0; k < 3; ++k) {
        const QSignalBlocker block(m_columnBoxes[k]);
        m_columnBoxes[k]->clear();
        if (m_table)
            for (const auto& h : m_table->headers)
                m_columnBoxes[k]->addItem(QString::fromStdString(h));
    }
    if (m_table) {
        core::EdrPulseColumns c = m_columns.value_or(core::EdrPulseColumns{});
        if (!m_columns) {
            // Headers that say nothing: the first three columns, for the user to correct.
            c.time = 0;
            c.longitudinal = std::min<int>(1, int(m_table->headers.size()) - 1);
            c.lateral = std::min<int>(2, int(m_table->headers.size()) - 1);
        }
        m_columnBoxes[0]->setCurrentIndex(c.time);
        m_columnBoxes[1]->setCurrentIndex(c.longitudinal);
        m_columnBoxes[2]->setCurrentIndex(c.lateral);
        m_timeUnit->setCurrentText(QString::fromStdString(c.timeUnit));
        m_speedUnit->setCurrentText(QString::fromStdString(c.speedUnit));
        m_columns = c;
    }
    readPulse();
}

void PulseImportDialog::remap()
{
    if (!m_table)
        return;
    core::EdrPulseColumns c;
    c.time = m_columnBoxes[0]->currentIndex();
    c.longitudinal = m_columnBoxes[1]->currentIndex();
    c.lateral = m_columnBoxes[2]->currentIndex();
    c.timeUnit = m_timeUnit->currentText().toStdString();
    c.speedUnit = m_speedUnit->currentText().toStdString();
    m_columns = c;
    readPulse();
}

void PulseImportDialog::readPulse()
{
    m_pulse.reset();
    if (m_table && m_columns) {
        try {
            m_pulse = core::importPulse(*m_table, *m_columns,
                                        m_source.isEmpty() ? "table" : m_source.toStdString());
            m_errorText.clear();
        } catch (const core::EdrPulseError& e) {
            m_errorText = QString::fromStdString(e.what());
        }
    } else if (m_text->toPlainText().trimmed().isEmpty()) {
        m_errorText.clear();
    }
    m_error->setText(m_errorText);
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(m_pulse.has_value());
    m_plot->setPulse(m_pulse, m_units);
    if (m_pulse)
        m_plot->setEndIndex(m_concealEnd ? m_pulse->samples().size() - 1
                                         : m_pulse->automaticEndIndex());
    showEnd();
}

std::size_t PulseImportDialog::endIndex() const
{
    return m_plot->endIndex();
}

bool PulseImportDialog::endOverridden() const
{
    return m_pulse && m_plot->endIndex() != m_pulse->automaticEndIndex();
}

QString PulseImportDialog::errorText() const
{
    return m_errorText;
}

void PulseImportDialog::showEnd()
{
    m_warnings->clear();
    if (!m_pulse) {
        m_reading->clear();
        return;
    }
    const std::size_t end = endIndex();
    const core::Vec2 rec = m_pulse->readingAt(end);
    const core::Vec2 veh = m_recorder.mounting.toVehicle(rec);
    const auto speed = [this](double si) {
        return render::formatDisplay(si, D::Speed, m_units, 2, kRoad);
    };
    // The mounting preview: what the module's axes read, and what that is in vehicle axes.
    m_reading->setText(
        tr("At %1 ms (%2): recorder axes (%3, %4); mounting yaw %5%6 gives vehicle axes (%7, %8).")
            .arg(m_pulse->samples()[end].time * 1000.0, 0, 'f', 0)
            .arg(m_concealEnd      ? tr("your choice")
                 : endOverridden() ? tr("set by hand")
                                   : tr("the automatic end"))
            .arg(speed(rec.x), speed(rec.y),
                 render::formatDisplay(m_recorder.mounting.yawSI(), D::Angle, m_units, 1),
                 m_recorder.mounting.mirrored ? tr(", upside down") : QString(), speed(veh.x),
                 speed(veh.y)));
    if (m_concealEnd) {
        // The warnings on an end name the times where the reading levels off: the answer.
        m_warnings->addItem(tr("Exercise: the pulse warnings are shown with the results "
                               "(Compute Results in the EDR results)."));
        return;
    }
    for (const core::Diagnostic& d : m_pulse->diagnostics(end, "/pulse"))
        m_warnings->addItem(diagnosticMessage(d, m_units));
    if (m_warnings->count() == 0)
        m_warnings->addItem(tr("No pulse warnings at this end."));
}

void PulseImportDialog::applyTo(core::EdrCaseRecorder& target) const
{
    if (!m_pulse || !m_columns)
        return;
    core::EdrRecorder& r = target.recorder;
    r.pulse = m_pulse;
    r.dvLongitudinal.reset();
    r.dvLateral.reset();
    core::EdrPulseSource src;
    src.timeUnit = m_columns->timeUnit;
    src.unit = m_columns->speedUnit;
    for (const auto& s : m_pulse->samples()) {
        src.time.push_back(core::fromSI(s.time, src.timeUnit));
        src.longitudinal.push_back(core::fromSI(s.longitudinal, src.unit));
        src.lateral.push_back(core::fromSI(s.lateral, src.unit));
    }
    target.pulseSource = std::move(src);
    if (endOverridden()) {
        const double t = m_pulse->samples()[endIndex()].time;
        r.pulseEnd = core::Quantity::fromSI(t, D::Time, "ms");
    } else {
        r.pulseEnd.reset();
    }
}

} // namespace trajecta::ui
