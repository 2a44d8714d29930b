// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Import of a recorder's crash pulse (docs/edr-offaxis.md, "Recorded pulses"): a CSV file or
// a table pasted from a CDR report, split and mapped by the core (core/edr/pulseimport.h:
// comma, semicolon or tab, decimal comma, byte-order mark, quoted headers, "Time (msec)"),
// with a column-mapping step for headers the core cannot read. A plot shows the cumulative
// longitudinal and lateral delta-V against time with the end of the pulse as a draggable
// marker (the core's automatic end until the user moves it), the engine's warnings for that
// end, and the reading in vehicle axes through the recorder's mounting. A bad table shows the
// core's message, which names the row and the column.

#include "edr/case.h"
#include "edr/pulse.h"
#include "edr/pulseimport.h"

#include <QDialog>
#include <QWidget>

#include <optional>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QListWidget;
class QPlainTextEdit;

namespace trajecta::ui {

/// The cumulative delta-V of a pulse against time, with a draggable end-of-pulse marker.
class PulsePlot : public QWidget {
    Q_OBJECT
public:
    explicit PulsePlot(QWidget* parent = nullptr);
    void setPulse(const std::optional<core::EdrPulse>& pulse, core::UnitSystem units);
    void setEndIndex(std::size_t index);
    std::size_t endIndex() const { return m_end; }
    /// The pixel of sample `index`'s time on the time axis (tests).
    double timeToPixel(double t) const;
    QSize sizeHint() const override { return QSize(520, 240); }

signals:
    void endDragged(std::size_t index);

protected:
    void paintEvent(QPaintEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;

private:
    QRectF plotRect() const;
    std::size_t nearestIndex(double x) const;

    std::optional<core::EdrPulse> m_pulse;
    core::UnitSystem m_units = core::UnitSystem::Imperial;
    std::size_t m_end = 0;
    double m_t0 = 0, m_t1 = 1, m_v0 = 0, m_v1 = 1;
    bool m_dragging = false;
};

class PulseImportDialog : public QDialog {
    Q_OBJECT
public:
    /// For `recorder` (its mounting previews the vehicle-axes reading); `units` shows values.
    PulseImportDialog(const core::EdrRecorder& recorder, core::UnitSystem units,
                      QWidget* parent = nullptr);

    /// Sets the table text (what Open File or a paste gives) and reads it.
    void setText(const QString& text, const QString& source);
    /// Reads a file as a table (regular files up to the pulse-file limit).
    bool openFile(const QString& path);
    /// The pulse read, if the table is good.
    const std::optional<core::EdrPulse>& pulse() const { return m_pulse; }
    const std::optional<core::EdrPulseColumns>& columns() const { return m_columns; }
    /// The end of the pulse: the marker's sample.
    std::size_t endIndex() const;
    /// True when the user moved the marker off the automatic end.
    bool endOverridden() const;
    /// Student mode, results concealed (docs/exercises.md): the marker starts at the last
    /// sample, not at the automatic end, which is an exercise's answer; the student picks
    /// the end. Set before the table is read.
    void setConcealAutomaticEnd(bool conceal) { m_concealEnd = conceal; }
    /// The message of a bad table ("" when good).
    QString errorText() const;
    QComboBox* columnBox(int k) const { return m_columnBoxes[static_cast<size_t>(k)]; }
    PulsePlot* plot() const { return m_plot; }
    QListWidget* warningsList() const { return m_warnings; }
    /// Applies the import to a recorder of a case: the samples (SI), the inline table as the
    /// columns wrote it, the end override when the marker was moved; the dv values go.
    void applyTo(core::EdrCaseRecorder& target) const;

private:
    void parse();
    void remap();
    void readPulse();
    void showEnd();

    core::EdrRecorder m_recorder;
    core::UnitSystem m_units;
    QString m_source;
    QPlainTextEdit* m_text;
    std::array<QComboBox*, 3> m_columnBoxes{};
    QComboBox* m_timeUnit;
    QComboBox* m_speedUnit;
    QLabel* m_error;
    QLabel* m_reading;
    PulsePlot* m_plot;
    QListWidget* m_warnings;
    QDialogButtonBox* m_buttons;
    std::optional<core::EdrPulseTable> m_table;
    std::optional<core::EdrPulseColumns> m_columns;
    std::optional<core::EdrPulse> m_pulse;
    QString m_errorText;
    bool m_concealEnd = false;
};

} // namespace trajecta::ui
