// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The pedestrian analysis' inputs, grouped as the model's phases (vehicle, contact, launch,
// ground, road, after separation), the impact type and the measured evidence. It shows
// the document and forwards edits to it; it holds no case data of its own.

#include <QWidget>

#include <map>
#include <string>

class QComboBox;
class QGroupBox;
class QScrollArea;

namespace trajecta::ui {

class CaseDocument;
class QuantityRow;

class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(CaseDocument* doc, QWidget* parent = nullptr);

    QuantityRow* inputRow(const std::string& name) const;
    QuantityRow* measuredRow(const std::string& name) const;
    QComboBox* impactTypeBox() const { return m_impact; }

private:
    void refreshAll();
    void refreshInput(const std::string& name);
    void refreshMeasured();
    void refreshImpact();
    void refreshMessages();

    CaseDocument* m_doc;
    QComboBox* m_impact;
    std::map<std::string, QuantityRow*> m_inputs;
    std::map<std::string, QuantityRow*> m_measured;
    std::map<int, QGroupBox*> m_groups;
};

/// The parameter dock's scroll area (panels/panelscrollarea.h: as wide as the panel needs).
QScrollArea* parameterScrollArea(ParameterPanel* panel);

} // namespace trajecta::ui
