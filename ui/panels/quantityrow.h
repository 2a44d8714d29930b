// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// One editable quantity of the parameter panel: symbol, name and unit, a spin box with a
// slider, the published range, its uncertainty and an inline message. The row shows values;
// it never writes the case: it emits what the user did and the panel calls the document.

#include "units/quantity.h"

#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QWidget>

#include <functional>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;

namespace trajecta::ui {

/// A spin box for one quantity in its display unit that also takes a value typed with a
/// unit ("30 mph", "9.1 m"), read by the core's quantity parser and converted to the
/// display unit. Text that is no such value is refused with the parser's reason, given to
/// `onRefused` (the row shows it under the field); the last good value stays.
class QuantitySpinBox : public QDoubleSpinBox {
    Q_DECLARE_TR_FUNCTIONS(QuantitySpinBox)
public:
    explicit QuantitySpinBox(QWidget* parent = nullptr);
    void setQuantityKind(core::Dimension dimension, core::UnitSystem system);
    /// The value `text` stands for, in the display unit, or nullopt with the reason.
    std::optional<double> parseText(const QString& text, QString* reason) const;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

    std::function<void(const QString&)> onRefused;

protected:
    QValidator::State validate(QString& text, int& pos) const override;
    double valueFromText(const QString& text) const override;
    void fixup(QString& input) const override;

private:
    /// Width the range's end values add over a typical value: the hint ignores it, so that
    /// a wide range does not widen the panel.
    int rangeExcess() const;

    core::Dimension m_dimension = core::Dimension::None;
    core::UnitSystem m_system = core::UnitSystem::Imperial;
};

class QuantityRow : public QWidget {
    Q_OBJECT
public:
    struct Spec {
        QString name, symbol, label, definition;
        core::Dimension dimension = core::Dimension::None;
        double sliderLo = 0.0, sliderHi = 0.0; ///< SI; equal: no slider
        double rangeLo = 0.0, rangeHi = 0.0;   ///< published range, SI; NaN: none
        QString rangeNote;
        double step = 0.01;
        bool optional = false; ///< measured evidence: may be absent
    };

    explicit QuantityRow(Spec spec, QWidget* parent = nullptr);

    const QString& name() const { return m_spec.name; }
    void setUnitSystem(core::UnitSystem system);
    /// Shows `q` (or, when absent, the value the model uses, `effectiveSI`).
    void setQuantity(const std::optional<core::UncertainQuantity>& q, double effectiveSI);
    /// Student mode (docs/exercises.md): a hidden input shows "?" and is locked, and its
    /// published range, whose ends can be the answer, is not shown.
    void setConcealed(bool concealed);
    bool isConcealed() const { return m_concealed; }
    /// Inline message under the field: an error (red) or a warning (amber); "" hides it.
    void setMessage(const QString& text, bool error);
    QString message() const;
    /// The reason the last typed text was refused ("" when it was not).
    QString refusal() const { return m_refusal; }

    QDoubleSpinBox* spinBox() const { return m_spin; }
    QSlider* slider() const { return m_slider; }
    QComboBox* uncertaintyBox() const { return m_uncertainty; }
    QCheckBox* presenceBox() const { return m_present; }
    /// The first and last focusable widgets, for the panel's tab order.
    QWidget* firstFocus() const;
    QWidget* lastFocus() const;

signals:
    void valueEdited(double si);
    void dragStarted();
    void dragFinished();
    void uncertaintyEdited(const core::UncertainQuantity& q);
    void presenceEdited(bool present, double si);

private:
    void refresh();
    void refreshUncertainty();
    void showMessage();
    void onUncertaintyKind(int index);
    void onUncertaintyValue();
    int sliderPosition(double si) const;
    double sliderValue(int pos) const;
    QString unit() const;

    Spec m_spec;
    core::UnitSystem m_system = core::UnitSystem::Imperial;
    core::UncertainQuantity m_q;
    bool m_hasQuantity = false;
    bool m_concealed = false;
    QLabel* m_symbolLabel;
    QLabel* m_nameLabel;
    QLabel* m_rangeLabel;
    QLabel* m_messageLabel;
    QString m_diagnostic;
    bool m_diagnosticError = false;
    QString m_refusal;
    QuantitySpinBox* m_spin;
    QSlider* m_slider = nullptr;
    QCheckBox* m_present = nullptr;
    QComboBox* m_uncertainty;
    QDoubleSpinBox* m_uncA;
    QDoubleSpinBox* m_uncB;
};

} // namespace trajecta::ui
