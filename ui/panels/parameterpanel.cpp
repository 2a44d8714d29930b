// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "panels/parameterpanel.h"

#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "document/inputdescription.h"
#include "panels/panelscrollarea.h"
#include "panels/quantityrow.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>

namespace trajecta::ui {

namespace {

/// A row's name, symbol, label, definition, dimension and step from its description (an
/// input's or a measurement's: both carry the core's name-table entry).
template <class Description> QuantityRow::Spec describedSpec(const Description& d)
{
    QuantityRow::Spec spec;
    spec.name = QString::fromLatin1(d.info->name);
    spec.symbol = QString::fromLatin1(d.info->symbol);
    spec.label = QCoreApplication::translate("Quantity", d.info->label);
    spec.definition = d.definition;
    spec.dimension = d.info->dimension;
    spec.step = d.step;
    return spec;
}
} // namespace

ParameterPanel::ParameterPanel(CaseDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("ParameterPanel"));
    auto* layout = new QVBoxLayout(this);

    auto* top = new QFormLayout;
    m_impact = new QComboBox(this);
    m_impact->addItem(tr("Wrap"), static_cast<int>(core::ImpactType::Wrap));
    m_impact->addItem(tr("Forward projection"),
                      static_cast<int>(core::ImpactType::ForwardProjection));
    m_impact->addItem(tr("Vaulted rider"), static_cast<int>(core::ImpactType::RiderVault));
    m_impact->setAccessibleName(tr("Impact type"));
    m_impact->setToolTip(
        tr("Wrap: the torso wraps onto the hood before launch. Forward projection: a blunt or "
           "high front (or a child) launches the pedestrian about parallel to the road. "
           "Vaulted rider: a motorcycle rider vaulted over a car (x_L = 0, alpha = 1, mu = f_p, "
           "the car ignored); the speed found is a lower bound."));
    auto* impactLabel = new QLabel(tr("Impact &type:"), this);
    impactLabel->setBuddy(m_impact);
    top->addRow(impactLabel, m_impact);
    layout->addLayout(top);
    connect(m_impact, &QComboBox::activated, this, [this](int i) {
        m_doc->setImpactType(static_cast<core::ImpactType>(m_impact->itemData(i).toInt()));
    });

    QWidget* previous = m_impact;
    auto chain = [&](QuantityRow* row) {
        setTabOrder(previous, row->firstFocus());
        previous = row->lastFocus();
    };

    for (const InputDescription& d : inputDescriptions()) {
        const int g = static_cast<int>(d.group);
        if (!m_groups.count(g)) {
            auto* box = new QGroupBox(inputGroupTitle(d.group), this);
            new QVBoxLayout(box);
            box->layout()->setContentsMargins(6, 4, 6, 4);
            m_groups[g] = box;
            layout->addWidget(box);
        }
        QuantityRow::Spec spec = describedSpec(d);
        spec.sliderLo = d.sliderLo;
        spec.sliderHi = d.sliderHi;
        spec.rangeLo = d.rangeLo;
        spec.rangeHi = d.rangeHi;
        spec.rangeNote = d.rangeNote;
        auto* row = new QuantityRow(spec, m_groups[g]);
        m_groups[g]->layout()->addWidget(row);
        const std::string name = d.info->name;
        m_inputs[name] = row;
        chain(row);
        connect(row, &QuantityRow::valueEdited, this,
                [this, name](double si) { m_doc->setInputValue(name, si); });
        connect(row, &QuantityRow::dragStarted, m_doc, &CaseDocument::beginInteractiveEdit);
        connect(row, &QuantityRow::dragFinished, m_doc, &CaseDocument::endInteractiveEdit);
        connect(row, &QuantityRow::uncertaintyEdited, this,
                [this, name](const core::UncertainQuantity& q) { m_doc->setInput(name, q); });
    }

    auto* evidence = new QGroupBox(tr("&Measured evidence"), this);
    auto* evLayout = new QVBoxLayout(evidence);
    evLayout->setContentsMargins(6, 4, 6, 4);
    for (const MeasuredDescription& d : measuredDescriptions()) {
        QuantityRow::Spec spec = describedSpec(d);
        spec.rangeLo = spec.rangeHi = 0.0;
        spec.optional = true;
        auto* row = new QuantityRow(spec, evidence);
        evLayout->addWidget(row);
        const std::string name = d.info->name;
        m_measured[name] = row;
        setTabOrder(previous, row->presenceBox());
        setTabOrder(row->presenceBox(), row->firstFocus());
        previous = row->lastFocus();
        connect(row, &QuantityRow::valueEdited, this, [this, name](double si) {
            auto q = m_doc->measured(name);
            if (!q)
                return;
            q->value.setSI(si);
            m_doc->setMeasured(name, q);
        });
        connect(row, &QuantityRow::presenceEdited, this, [this, name](bool on, double si) {
            if (!on) {
                m_doc->setMeasured(name, std::nullopt);
                return;
            }
            const auto* o = core::findPedestrianOutput(name);
            core::UncertainQuantity q;
            q.value = core::Quantity::fromSI(si, o->dimension,
                                             core::displayUnit(o->dimension, m_doc->unitSystem()));
            m_doc->setMeasured(name, q);
        });
        connect(row, &QuantityRow::uncertaintyEdited, this,
                [this, name](const core::UncertainQuantity& q) { m_doc->setMeasured(name, q); });
    }
    layout->addWidget(evidence);
    layout->addStretch(1);

    // Only what an edit touched is refreshed: a live drag must repaint within 16 ms.
    connect(doc, &CaseDocument::caseReset, this, &ParameterPanel::refreshAll);
    connect(doc, &CaseDocument::unitSystemChanged, this, [this] {
        refreshAll();
        refreshMessages(); // the findings in the new units, not at the next edit
    });
    connect(doc, &CaseDocument::inputChanged, this, [this](const QString& name) {
        refreshInput(name.toStdString());
        if (name == QLatin1String("a0"))
            refreshInput("a2"); // a2 follows a0 when the case does not state it
    });
    connect(doc, &CaseDocument::impactTypeChanged, this, &ParameterPanel::refreshImpact);
    connect(doc, &CaseDocument::evaluated, this, [this] {
        // An input the case leaves out shows the value the analysis used (a2 = a0, g, or what
        // the fit or the solve found).
        for (const auto& [name, row] : m_inputs)
            if (!m_doc->pedestrian().inputs.count(name))
                refreshInput(name);
        refreshMeasured();
        refreshMessages();
    });
    refreshAll();
    refreshMessages();
}

QuantityRow* ParameterPanel::inputRow(const std::string& name) const
{
    const auto it = m_inputs.find(name);
    return it == m_inputs.end() ? nullptr : it->second;
}

QuantityRow* ParameterPanel::measuredRow(const std::string& name) const
{
    const auto it = m_measured.find(name);
    return it == m_measured.end() ? nullptr : it->second;
}

void ParameterPanel::refreshAll()
{
    const core::UnitSystem units = m_doc->unitSystem();
    for (auto& [name, row] : m_inputs)
        row->setUnitSystem(units);
    for (auto& [name, row] : m_measured)
        row->setUnitSystem(units);
    for (auto& [name, row] : m_inputs)
        refreshInput(name);
    refreshMeasured();
    refreshImpact();
}

void ParameterPanel::refreshInput(const std::string& name)
{
    if (QuantityRow* row = inputRow(name)) {
        const auto& hidden = m_doc->hiddenInputs();
        row->setConcealed(std::find(hidden.begin(), hidden.end(), name) != hidden.end());
        row->setQuantity(m_doc->input(name), m_doc->inputSI(name));
    }
}

void ParameterPanel::refreshMeasured()
{
    // An absent measurement shows the model's value, greyed, as a starting point.
    for (auto& [name, row] : m_measured) {
        const auto* o = core::findPedestrianOutput(name);
        row->setQuantity(m_doc->measured(name), m_doc->outputs().*(o->member));
    }
}

void ParameterPanel::refreshImpact()
{
    const core::ImpactType type = m_doc->impactType();
    {
        const QSignalBlocker b(m_impact);
        m_impact->setCurrentIndex(m_impact->findData(static_cast<int>(type)));
    }
    for (auto& [name, row] : m_inputs)
        row->setVisible(inputApplies(name, type));
    for (auto& [name, row] : m_measured)
        row->setVisible(type != core::ImpactType::RiderVault ||
                        !core::findPedestrianOutput(name)->vehicle);
    // A group whose every field is fixed by the impact type disappears.
    for (auto& [g, box] : m_groups) {
        bool any = false;
        for (const InputDescription& d : inputDescriptions())
            any = any || (static_cast<int>(d.group) == g && inputApplies(d.info->name, type));
        box->setVisible(any);
    }
}

void ParameterPanel::refreshMessages()
{
    // Each finding sits next to the input it is located at (its JSON pointer in the case
    // file); errors first.
    const core::Diagnostics& diagnostics = m_doc->diagnostics();
    const QStringList& texts = m_doc->diagnosticTexts();
    const auto show = [&](const std::map<std::string, QuantityRow*>& rows, const char* section) {
        std::map<std::string, QStringList> errors, warnings;
        for (std::size_t i = 0; i < diagnostics.size(); ++i) {
            const core::Diagnostic& d = diagnostics[i];
            const std::string entry = diagnosticEntry(d, section).toStdString();
            if (entry.empty() || d.severity == core::Severity::Note)
                continue;
            auto& list = d.severity == core::Severity::Error ? errors : warnings;
            list[entry] << texts.value(static_cast<qsizetype>(i));
        }
        for (const auto& [name, row] : rows) {
            if (const auto e = errors.find(name); e != errors.end())
                row->setMessage(e->second.join(QLatin1Char('\n')), true);
            else if (const auto w = warnings.find(name); w != warnings.end())
                row->setMessage(w->second.join(QLatin1Char('\n')), false);
            else
                row->setMessage(QString(), false);
        }
    };
    show(m_inputs, "inputs");
    show(m_measured, "measured");
}

QScrollArea* parameterScrollArea(ParameterPanel* panel)
{
    return panelScrollArea(panel, QStringLiteral("ParametersScroll"));
}

} // namespace trajecta::ui
