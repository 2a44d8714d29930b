// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The editors of the EDR section: the vehicles (weight, length, wheelbase, width, yaw
// inertia or the MacInnis estimate, impulse centroid, heading), the recorders (name,
// vehicle, position, mounting, and a reading or an imported pulse) and the settings
// (restitution, the corridor and threshold model, Monte Carlo samples and seed). Every
// quantity is a QuantityRow (ui/panels/quantityrow.h) with its unit, uncertainty editor and
// inline message, as in the pedestrian parameter panel: a value outside the rule table's
// physical limits (core/edr/rules.h) is refused in the row, naming the limit, and the
// core's diagnostics located at a field show under it. Every edit is one undo step through
// the document.

#include "edr/case.h"
#include "edr/rules.h"

#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QVBoxLayout;

namespace trajecta::ui {

class CaseDocument;
class QuantityRow;

class EdrEditorPanel : public QWidget {
    Q_OBJECT
public:
    /// Which editors the panel holds.
    enum class Part { Vehicles, Recorders, Settings };
    EdrEditorPanel(CaseDocument* doc, Part part, QWidget* parent = nullptr);

    /// The vehicle (0, 1) or recorder (index into the case) being edited.
    void setCurrent(int index);
    int current() const { return m_current; }
    /// The row of a field ("weight", "position_x", "restitution"...), or nullptr.
    QuantityRow* row(const QString& key) const;
    QComboBox* selector() const { return m_selector; }

signals:
    /// The user picked another vehicle or recorder in the panel's selector.
    void currentChanged(int index);
    /// The user asked to import a pulse for a recorder.
    void importPulseRequested(int recorder);

public slots:
    void refresh();

private:
    /// One editable quantity: where it is in the case and which rule checks it.
    struct Field {
        QString key;
        core::EdrInput rule;
        std::function<std::optional<core::UncertainQuantity>(const core::EdrCase&, int)> read;
        std::function<void(core::EdrCase&, int, std::optional<core::UncertainQuantity>)> write;
        std::function<std::string(int)> location; ///< JSON location for diagnostics
        bool optional = false;
        QuantityRow* row = nullptr;
    };
    void addField(Field f, const QString& symbol, const QString& label, core::Dimension d);
    void edit(Field& f, std::optional<core::UncertainQuantity> q, const QString& what);
    void buildVehicles();
    void buildRecorders();
    void buildSettings();
    void rebuildSelector();
    void showMessages();

    CaseDocument* m_doc;
    Part m_part;
    int m_current = 0;
    QComboBox* m_selector = nullptr;
    QVBoxLayout* m_rows = nullptr;
    std::vector<Field> m_fields;
    // Recorders.
    QLineEdit* m_name = nullptr;
    QComboBox* m_vehicle = nullptr;
    QCheckBox* m_mirrored = nullptr;
    QPushButton* m_import = nullptr;
    QPushButton* m_dropPulse = nullptr;
    QPushButton* m_add = nullptr;
    QPushButton* m_remove = nullptr;
    // Settings.
    QSpinBox* m_samples = nullptr;
    QSpinBox* m_seed = nullptr;
    QCheckBox* m_sampleCorridor = nullptr;
};

} // namespace trajecta::ui
