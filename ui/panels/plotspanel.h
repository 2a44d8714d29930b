// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The two live plots side by side, each with its cursor readout.

#include <QWidget>

class QLabel;

namespace trajecta::ui {

class CaseDocument;
class ThrowPlot;
class TimePlot;

class PlotsPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlotsPanel(CaseDocument* doc, QWidget* parent = nullptr);

    ThrowPlot* throwPlot() const { return m_throw; }
    TimePlot* timePlot() const { return m_time; }
    QLabel* throwReadout() const { return m_throwReadout; }
    QLabel* timeReadout() const { return m_timeReadout; }

private:
    ThrowPlot* m_throw;
    TimePlot* m_time;
    QLabel* m_throwReadout;
    QLabel* m_timeReadout;
};

} // namespace trajecta::ui
