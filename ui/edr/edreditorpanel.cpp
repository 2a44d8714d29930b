// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/edreditorpanel.h"

#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "document/unitformat.h"
#include "panels/quantityrow.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace trajecta::ui {

namespace {

using D = core::Dimension;
using UQ = core::UncertainQuantity;
using OptUQ = std::optional<UQ>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string vehiclePtr(int i)
{
    return "/edr/vehicles/" + std::to_string(i + 1);
}
std::string recorderPtr(int i)
{
    return "/edr/recorders/" + std::to_string(i);
}

UQ exactValue(const core::Quantity& q)
{
    UQ u;
    u.value = q;
    return u;
}

core::Quantity plainNumber(double v)
{
    core::Quantity q = core::Quantity::fromSI(v, D::None, "");
    q.jsonNumber = true;
    return q;
}

/// A value of the rule's dimension in the display unit, as a new field is written.
UQ newValue(double si, D d, core::UnitSystem units)
{
    UQ q;
    q.value = d == D::None ? plainNumber(si)
                           : core::Quantity::fromSI(si, d, unitLabel(d, units).toStdString());
    return q;
}

/// The limits in words for an inline refusal ("must be positive").
QString outsideText(const core::EdrInputRule& rule)
{
    return QString::fromLatin1(rule.outside);
}

bool inside(const core::EdrInputRule& rule, const UQ& q)
{
    if (!std::isfinite(q.si()) || !rule.physical.contains(q.si()))
        return false;
    if (rule.wholeUncertainty && q.uncertain())
        return rule.physical.contains(q.lowerSI()) && rule.physical.contains(q.upperSI());
    return true;
}

} // namespace

EdrEditorPanel::EdrEditorPanel(CaseDocument* doc, Part part, QWidget* parent)
    : QWidget(parent), m_doc(doc), m_part(part)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    if (part != Part::Settings) {
        m_selector = new QComboBox;
        m_selector->setAccessibleName(part == Part::Vehicles ? tr("Vehicle to edit")
                                                             : tr("Recorder to edit"));
        layout->addWidget(m_selector);
        connect(m_selector, &QComboBox::activated, this, [this](int i) {
            setCurrent(i);
            emit currentChanged(i);
        });
    }
    auto* top = new QFormLayout;
    layout->addLayout(top);
    m_rows = new QVBoxLayout;
    m_rows->setSpacing(2);
    layout->addLayout(m_rows);
    switch (part) {
    case Part::Vehicles:
        setObjectName(QStringLiteral("EdrVehiclesPanel"));
        buildVehicles();
        break;
    case Part::Recorders: {
        setObjectName(QStringLiteral("EdrRecordersPanel"));
        m_name = new QLineEdit;
        m_name->setAccessibleName(tr("Recorder name"));
        m_vehicle = new QComboBox;
        m_vehicle->addItems({tr("Vehicle 1"), tr("Vehicle 2")});
        m_mirrored = new QCheckBox(tr("upside down (lateral axis reversed)"));
        top->addRow(tr("Name"), m_name);
        top->addRow(tr("In"), m_vehicle);
        top->addRow(tr("Mounting"), m_mirrored);
        buildRecorders();
        break;
    }
    case Part::Settings:
        setObjectName(QStringLiteral("EdrSettingsPanel"));
        m_samples = new QSpinBox;
        m_samples->setRange(1000, static_cast<int>(core::kEdrMaxSamples));
        m_samples->setSingleStep(10000);
        m_samples->setAccessibleName(tr("Monte Carlo samples"));
        m_seed = new QSpinBox;
        m_seed->setRange(0, std::numeric_limits<int>::max());
        m_seed->setAccessibleName(tr("Monte Carlo seed"));
        m_sampleCorridor = new QCheckBox(tr("sample the recorder corridor"));
        top->addRow(tr("Monte Carlo samples"), m_samples);
        top->addRow(tr("Seed"), m_seed);
        top->addRow(QString(), m_sampleCorridor);
        buildSettings();
        break;
    }
    layout->addStretch(1);
    connect(m_doc, &CaseDocument::edrChanged, this, &EdrEditorPanel::refresh);
    connect(m_doc, &CaseDocument::caseReset, this, [this] {
        m_current = 0;
        refresh();
    });
    connect(m_doc, &CaseDocument::unitSystemChanged, this, &EdrEditorPanel::refresh);
    refresh();
}

void EdrEditorPanel::addField(Field f, const QString& symbol, const QString& label, D d)
{
    QuantityRow::Spec spec;
    spec.name = f.key;
    spec.symbol = symbol;
    spec.label = label;
    // The rule table's label in the interface language (context "Quantity", translations/).
    spec.definition = QCoreApplication::translate("Quantity", core::edrInputRule(f.rule).label);
    spec.dimension = d;
    spec.rangeLo = spec.rangeHi = kNaN;
    spec.optional = f.optional;
    spec.step = d == D::None ? 0.01 : 0.1;
    f.row = new QuantityRow(spec, this);
    f.row->setObjectName(QStringLiteral("EdrRow_") + f.key);
    m_rows->addWidget(f.row);
    m_fields.push_back(std::move(f));
    const std::size_t i = m_fields.size() - 1;
    QuantityRow* row = m_fields[i].row;
    connect(row, &QuantityRow::valueEdited, this, [this, i, d](double si) {
        Field& f = m_fields[i];
        OptUQ q = f.read(*m_doc->edr(), m_current);
        if (!q)
            q = newValue(si, d, m_doc->unitSystem());
        else
            q->value.setSI(si);
        edit(f, q, tr("Change %1").arg(f.row->name()));
    });
    connect(row, &QuantityRow::uncertaintyEdited, this, [this, i](const UQ& q) {
        edit(m_fields[i], q, tr("Change the uncertainty of %1").arg(m_fields[i].row->name()));
    });
    connect(row, &QuantityRow::presenceEdited, this, [this, i, d](bool on, double si) {
        Field& f = m_fields[i];
        edit(f, on ? OptUQ(newValue(si, d, m_doc->unitSystem())) : std::nullopt,
             on ? tr("Give %1").arg(f.row->name()) : tr("Remove %1").arg(f.row->name()));
    });
    connect(row, &QuantityRow::dragStarted, m_doc, &CaseDocument::beginInteractiveEdit);
    connect(row, &QuantityRow::dragFinished, m_doc, &CaseDocument::endInteractiveEdit);
}

void EdrEditorPanel::edit(Field& f, std::optional<core::UncertainQuantity> q, const QString& what)
{
    const core::EdrCase* edr = m_doc->edr();
    if (!edr)
        return;
    const core::EdrInputRule& rule = core::edrInputRule(f.rule);
    if (q && !inside(rule, *q)) {
        // Refused here, as the case reader would refuse it: the case keeps its value.
        f.row->setMessage(tr("%1 %2; the case keeps its value.")
                              .arg(QCoreApplication::translate("Quantity", rule.label),
                                   outsideText(rule)),
                          true);
        return;
    }
    if (!q && !f.optional)
        return;
    core::EdrCase c = *edr;
    f.write(c, m_current, std::move(q));
    m_doc->setEdr(c, what);
}

void EdrEditorPanel::buildVehicles()
{
    using C = core::EdrCase;
    const auto req = [](UQ core::EdrVehicle::*m) {
        return std::pair{[m](const C& c, int i) -> OptUQ { return c.vehicles[i].*m; },
                         [m](C& c, int i, OptUQ q) {
                             if (q)
                                 c.vehicles[i].*m = *q;
                         }};
    };
    const auto opt = [](OptUQ core::EdrVehicle::*m) {
        return std::pair{[m](const C& c, int i) -> OptUQ { return c.vehicles[i].*m; },
                         [m](C& c, int i, OptUQ q) { c.vehicles[i].*m = std::move(q); }};
    };
    const auto add = [this](const char* key, core::EdrInput rule, auto rw, bool optional,
                            const QString& symbol, const QString& label, D d, std::string suffix) {
        Field f;
        f.key = QString::fromLatin1(key);
        f.rule = rule;
        f.read = rw.first;
        f.write = rw.second;
        f.optional = optional;
        f.location = [suffix](int i) { return vehiclePtr(i) + suffix; };
        addField(std::move(f), symbol, label, d);
    };
    using I = core::EdrInput;
    add("weight", I::Mass, req(&core::EdrVehicle::mass), false, QStringLiteral("m"),
        tr("weight or mass"), D::Mass, "/weight");
    add("length", I::Length, req(&core::EdrVehicle::length), false, QStringLiteral("L"),
        tr("overall length"), D::Length, "/length");
    add("wheelbase", I::Wheelbase, req(&core::EdrVehicle::wheelbase), false, QStringLiteral("WB"),
        tr("wheelbase"), D::Length, "/wheelbase");
    add("width", I::Width, opt(&core::EdrVehicle::width), true, QStringLiteral("W"),
        tr("overall width (outline of maps and diagrams)"), D::Length, "/width");
    add("yaw_inertia", I::YawInertia, opt(&core::EdrVehicle::yawInertia), true, QStringLiteral("I"),
        tr("yaw inertia (absent: the MacInnis estimate)"), D::MomentOfInertia, "/yaw_inertia");
    add("impulse_x", I::ImpulseCentroid, req(&core::EdrVehicle::impulseX), false,
        QStringLiteral("r_x"), tr("impulse centroid, forward of the CG"), D::Length,
        "/impulse_centroid");
    add("impulse_y", I::ImpulseCentroid, req(&core::EdrVehicle::impulseY), false,
        QStringLiteral("r_y"), tr("impulse centroid, right of the CG"), D::Length,
        "/impulse_centroid");
    add("heading", I::Heading, opt(&core::EdrVehicle::heading), true, QStringLiteral("\u03b8_2"),
        tr("heading relative to vehicle 1"), D::Angle, "/heading");
}

void EdrEditorPanel::buildRecorders()
{
    using C = core::EdrCase;
    using I = core::EdrInput;
    const auto add = [this](const char* key, core::EdrInput rule, auto read, auto write,
                            bool optional, const QString& symbol, const QString& label, D d,
                            std::string suffix) {
        Field f;
        f.key = QString::fromLatin1(key);
        f.rule = rule;
        f.read = read;
        f.write = write;
        f.optional = optional;
        f.location = [suffix](int i) { return recorderPtr(i) + suffix; };
        addField(std::move(f), symbol, label, d);
    };
    const auto rec = [](C& c, int i) -> core::EdrRecorder& { return c.recorders[i].recorder; };
    const auto crec = [](const C& c, int i) -> const core::EdrRecorder& {
        return c.recorders[i].recorder;
    };
    add(
        "position_x", I::Position,
        [crec](const C& c, int i) -> OptUQ { return crec(c, i).positionX; },
        [rec](C& c, int i, OptUQ q) { rec(c, i).positionX = *q; }, false, QStringLiteral("r_x^A"),
        tr("position, forward of the CG"), D::Length, "/position");
    add(
        "position_y", I::Position,
        [crec](const C& c, int i) -> OptUQ { return crec(c, i).positionY; },
        [rec](C& c, int i, OptUQ q) { rec(c, i).positionY = *q; }, false, QStringLiteral("r_y^A"),
        tr("position, right of the CG"), D::Length, "/position");
    add(
        "mounting_yaw", I::MountingYaw,
        [crec](const C& c, int i) -> OptUQ { return crec(c, i).mounting.yaw; },
        [rec](C& c, int i, OptUQ q) {
            core::EdrRecorder& r = rec(c, i);
            r.mounting.yaw = std::move(q);
            r.hasMounting = r.mounting.yaw.has_value() || r.mounting.mirrored;
        },
        true, QStringLiteral("\u03c8"), tr("mounting yaw of its longitudinal axis"), D::Angle,
        "/mounting");
    add(
        "dv_longitudinal", I::DeltaV,
        [crec](const C& c, int i) -> OptUQ { return crec(c, i).dvLongitudinal; },
        [rec](C& c, int i, OptUQ q) { rec(c, i).dvLongitudinal = std::move(q); }, true,
        QStringLiteral("\u0394v_x^A"), tr("reading, its longitudinal axis"), D::Speed, "/dv");
    add(
        "dv_lateral", I::DeltaV,
        [crec](const C& c, int i) -> OptUQ { return crec(c, i).dvLateral; },
        [rec](C& c, int i, OptUQ q) { rec(c, i).dvLateral = std::move(q); }, true,
        QStringLiteral("\u0394v_y^A"), tr("reading, its lateral axis"), D::Speed, "/dv");

    m_import = new QPushButton(tr("Import Pulse\u2026"));
    m_import->setObjectName(QStringLiteral("ImportPulse"));
    m_dropPulse = new QPushButton(tr("Use the Delta-V Values"));
    m_add = new QPushButton(tr("Add Recorder"));
    m_remove = new QPushButton(tr("Remove Recorder"));
    // Two by two: in one row (459 px in English, more in German) they widened the panel
    // past its 400 px dock, and the dock's scroll area cut them off.
    auto* buttons = new QGridLayout;
    buttons->addWidget(m_import, 0, 0);
    buttons->addWidget(m_dropPulse, 0, 1);
    buttons->addWidget(m_add, 1, 0);
    buttons->addWidget(m_remove, 1, 1);
    m_rows->addLayout(buttons);
    connect(m_import, &QPushButton::clicked, this,
            [this] { emit importPulseRequested(m_current); });
    const auto change = [this](const QString& what, auto&& f) {
        if (!m_doc->edr() || m_current >= static_cast<int>(m_doc->edr()->recorders.size()))
            return;
        core::EdrCase c = *m_doc->edr();
        f(c.recorders[static_cast<size_t>(m_current)]);
        m_doc->setEdr(c, what);
    };
    connect(m_dropPulse, &QPushButton::clicked, this, [this, change] {
        change(tr("Use the delta-V values"), [](core::EdrCaseRecorder& r) {
            r.recorder.pulse.reset();
            r.recorder.pulseEnd.reset();
            r.pulseSource.reset();
            if (!r.recorder.dvLongitudinal)
                r.recorder.dvLongitudinal = exactValue(core::Quantity::fromText("0 mph", D::Speed));
            if (!r.recorder.dvLateral)
                r.recorder.dvLateral = exactValue(core::Quantity::fromText("0 mph", D::Speed));
        });
    });
    connect(m_name, &QLineEdit::editingFinished, this, [this, change] {
        const std::string name = m_name->text().trimmed().toStdString();
        if (name.empty() || name == m_doc->edr()->recorders[m_current].recorder.name)
            return;
        for (const auto& r : m_doc->edr()->recorders)
            if (r.recorder.name == name) {
                m_name->setText(
                    QString::fromStdString(m_doc->edr()->recorders[m_current].recorder.name));
                return; // names are unique in a case
            }
        change(tr("Rename recorder"), [name](core::EdrCaseRecorder& r) { r.recorder.name = name; });
    });
    connect(m_vehicle, &QComboBox::activated, this, [change](int v) {
        change(QObject::tr("Move recorder to another vehicle"),
               [v](core::EdrCaseRecorder& r) { r.recorder.vehicle = v + 1; });
    });
    connect(m_mirrored, &QCheckBox::toggled, this, [change](bool on) {
        change(QObject::tr("Change mounting"), [on](core::EdrCaseRecorder& r) {
            r.recorder.mounting.mirrored = on;
            r.recorder.hasMounting = on || r.recorder.mounting.yaw.has_value();
        });
    });
    connect(m_add, &QPushButton::clicked, this, [this] {
        if (!m_doc->edr() || m_doc->edr()->recorders.size() >= 64)
            return;
        core::EdrCase c = *m_doc->edr();
        core::EdrCaseRecorder r;
        int n = static_cast<int>(c.recorders.size()) + 1;
        const auto taken = [&c](const std::string& s) {
            for (const auto& x : c.recorders)
                if (x.recorder.name == s)
                    return true;
            return false;
        };
        while (taken("EDR " + std::to_string(n)))
            ++n;
        r.recorder.name = "EDR " + std::to_string(n);
        r.recorder.positionX = exactValue(core::Quantity::fromText("0 ft", D::Length));
        r.recorder.positionY = exactValue(core::Quantity::fromText("0 ft", D::Length));
        r.recorder.dvLongitudinal = exactValue(core::Quantity::fromText("0 mph", D::Speed));
        r.recorder.dvLateral = exactValue(core::Quantity::fromText("-5 mph", D::Speed));
        c.recorders.push_back(std::move(r));
        m_current = static_cast<int>(c.recorders.size()) - 1;
        m_doc->setEdr(c, tr("Add recorder"));
        emit currentChanged(m_current);
    });
    connect(m_remove, &QPushButton::clicked, this, [this] {
        if (!m_doc->edr() || m_doc->edr()->recorders.size() <= 1)
            return; // an EDR section has at least one recorder
        core::EdrCase c = *m_doc->edr();
        c.recorders.erase(c.recorders.begin() + m_current);
        m_current = std::max(0, m_current - 1);
        m_doc->setEdr(c, tr("Remove recorder"));
        emit currentChanged(m_current);
    });
}

void EdrEditorPanel::buildSettings()
{
    using C = core::EdrCase;
    using I = core::EdrInput;
    const auto add = [this](const char* key, core::EdrInput rule, auto read, auto write,
                            const QString& symbol, const QString& label, D d, std::string loc) {
        Field f;
        f.key = QString::fromLatin1(key);
        f.rule = rule;
        f.read = read;
        f.write = write;
        f.optional = true;
        f.location = [loc](int) { return loc; };
        addField(std::move(f), symbol, label, d);
    };
    add(
        "restitution", I::Restitution, [](const C& c, int) -> OptUQ { return c.restitution; },
        [](C& c, int, OptUQ q) { c.restitution = std::move(q); }, QStringLiteral("\u03b5"),
        tr("restitution along the PDOF (absent: 0)"), D::None, "/edr/restitution");
    // The corridor's members are plain values (no uncertainty of their own).
    const auto quantity = [](std::optional<core::Quantity> core::EdrCorridorSpec::*m) {
        return std::pair{[m](const C& c, int) -> OptUQ {
                             if (!c.corridor || !(*c.corridor.*m))
                                 return std::nullopt;
                             return exactValue(*(*c.corridor.*m));
                         },
                         [m](C& c, int, OptUQ q) {
                             if (!c.corridor)
                                 c.corridor.emplace();
                             *c.corridor.*m = q ? std::optional(q->value) : std::nullopt;
                         }};
    };
    const auto factor = [](std::optional<double> core::EdrCorridorSpec::*m) {
        return std::pair{[m](const C& c, int) -> OptUQ {
                             if (!c.corridor || !(*c.corridor.*m))
                                 return std::nullopt;
                             return exactValue(plainNumber(*(*c.corridor.*m)));
                         },
                         [m](C& c, int, OptUQ q) {
                             if (!c.corridor)
                                 c.corridor.emplace();
                             *c.corridor.*m = q ? std::optional(q->si()) : std::nullopt;
                         }};
    };
    const auto t = quantity(&core::EdrCorridorSpec::threshold);
    add("threshold", I::CorridorThreshold, t.first, t.second, QStringLiteral("t"),
        tr("recording threshold (absent: 4.4 kph)"), D::Speed, "/edr/corridor/threshold");
    const auto o = quantity(&core::EdrCorridorSpec::offset);
    add("offset", I::CorridorOffset, o.first, o.second, QStringLiteral("o"),
        tr("offset above the threshold (absent: 2.9 kph)"), D::Speed, "/edr/corridor/offset");
    const auto lo = factor(&core::EdrCorridorSpec::lowerFactor);
    add("lower_factor", I::CorridorLowerFactor, lo.first, lo.second, QStringLiteral("k_lo"),
        tr("corridor lower factor (absent: 0.90)"), D::None, "/edr/corridor/lower_factor");
    const auto hi = factor(&core::EdrCorridorSpec::upperFactor);
    add("upper_factor", I::CorridorUpperFactor, hi.first, hi.second, QStringLiteral("k_hi"),
        tr("corridor upper factor (absent: 1.17)"), D::None, "/edr/corridor/upper_factor");

    const auto mc = [this](const QString& what, auto&& f) {
        if (!m_doc->edr())
            return;
        core::EdrCase c = *m_doc->edr();
        if (!c.montecarlo)
            c.montecarlo.emplace();
        f(*c.montecarlo);
        m_doc->setEdr(c, what);
    };
    connect(m_samples, &QSpinBox::editingFinished, this, [this, mc] {
        const std::size_t n = static_cast<std::size_t>(m_samples->value());
        if (core::edrMonteCarloSettings(*m_doc->edr(), {}).samples != n)
            mc(tr("Change Monte Carlo samples"),
               [n](core::EdrMonteCarloSpec& s) { s.samples = n; });
    });
    connect(m_seed, &QSpinBox::editingFinished, this, [this, mc] {
        const auto seed = static_cast<std::uint64_t>(m_seed->value());
        if (core::edrMonteCarloSettings(*m_doc->edr(), {}).seed != seed)
            mc(tr("Change Monte Carlo seed"),
               [seed](core::EdrMonteCarloSpec& s) { s.seed = seed; });
    });
    connect(m_sampleCorridor, &QCheckBox::toggled, this, [mc](bool on) {
        mc(QObject::tr("Change Monte Carlo corridor"),
           [on](core::EdrMonteCarloSpec& s) { s.corridor = on; });
    });
}

void EdrEditorPanel::setCurrent(int index)
{
    m_current = std::max(0, index);
    refresh();
}

QuantityRow* EdrEditorPanel::row(const QString& key) const
{
    for (const Field& f : m_fields)
        if (f.key == key)
            return f.row;
    return nullptr;
}

void EdrEditorPanel::rebuildSelector()
{
    if (!m_selector)
        return;
    const QSignalBlocker block(m_selector);
    m_selector->clear();
    const core::EdrCase* edr = m_doc->edr();
    if (!edr)
        return;
    if (m_part == Part::Vehicles) {
        for (int i = 0; i < 2; ++i)
            m_selector->addItem(
                tr("Vehicle %1: %2").arg(i + 1).arg(QString::fromStdString(edr->vehicles[i].name)));
    } else {
        for (const auto& r : edr->recorders)
            m_selector->addItem(QString::fromStdString(r.recorder.name));
    }
    m_current = std::clamp(m_current, 0, std::max(0, m_selector->count() - 1));
    m_selector->setCurrentIndex(m_current);
}

void EdrEditorPanel::refresh()
{
    const core::EdrCase* edr = m_doc->edr();
    setEnabled(edr != nullptr);
    if (!edr)
        return;
    rebuildSelector();
    const core::UnitSystem u = m_doc->unitSystem();
    for (Field& f : m_fields) {
        f.row->setUnitSystem(u);
        const OptUQ q = f.read(*edr, m_current);
        double effective = q ? q->si() : 0.0;
        if (f.key == QLatin1String("yaw_inertia") && !q)
            effective = edr->vehicles[static_cast<size_t>(m_current)].yawInertiaSI();
        f.row->setQuantity(q, effective);
        f.row->setMessage(QString(), false);
    }
    if (m_part == Part::Vehicles)
        if (QuantityRow* h = row(QStringLiteral("heading")))
            h->setVisible(m_current == 1);
    if (m_part == Part::Recorders && m_current < static_cast<int>(edr->recorders.size())) {
        const core::EdrRecorder& r = edr->recorders[static_cast<size_t>(m_current)].recorder;
        const QSignalBlocker b1(m_name), b2(m_vehicle), b3(m_mirrored);
        m_name->setText(QString::fromStdString(r.name));
        m_vehicle->setCurrentIndex(r.vehicle - 1);
        m_mirrored->setChecked(r.mounting.mirrored);
        const bool pulse = r.pulse.has_value();
        for (const char* k : {"dv_longitudinal", "dv_lateral"})
            row(QString::fromLatin1(k))->setEnabled(!pulse);
        m_dropPulse->setEnabled(pulse);
        m_import->setText(pulse ? tr("Replace Pulse\u2026") : tr("Import Pulse\u2026"));
        m_remove->setEnabled(edr->recorders.size() > 1);
    }
    if (m_part == Part::Settings) {
        const core::EdrMonteCarloSettings s = core::edrMonteCarloSettings(*edr, {});
        const QSignalBlocker b1(m_samples), b2(m_seed), b3(m_sampleCorridor);
        m_samples->setValue(
            static_cast<int>(std::min<std::size_t>(s.samples, core::kEdrMaxSamples)));
        m_seed->setValue(
            static_cast<int>(std::min<std::uint64_t>(s.seed, std::numeric_limits<int>::max())));
        m_sampleCorridor->setChecked(edr->montecarlo && edr->montecarlo->corridor);
    }
    showMessages();
}

void EdrEditorPanel::showMessages()
{
    // The core's findings located at a field, under that field (errors before warnings).
    const core::Diagnostics all = m_doc->edrAnalysis().allDiagnostics();
    const QStringList& texts = m_doc->edrDiagnosticTexts();
    for (Field& f : m_fields) {
        const std::string loc = f.location(m_current);
        QString message;
        bool error = false;
        for (std::size_t i = 0; i < all.size(); ++i) {
            const core::Diagnostic& d = all[i];
            if (d.severity == core::Severity::Note)
                continue;
            // The MacInnis estimate is a finding about the vehicle: it belongs to the inertia.
            const bool inertia = f.key == QLatin1String("yaw_inertia") &&
                                 d.code == "edr.vehicle.macinnis" &&
                                 d.location == vehiclePtr(m_current);
            if (!inertia && d.location != loc && d.location.rfind(loc + "/", 0) != 0)
                continue;
            if (!message.isEmpty() && error && d.severity != core::Severity::Error)
                continue;
            error = error || d.severity == core::Severity::Error;
            message = texts.value(static_cast<qsizetype>(i));
        }
        f.row->setMessage(message, error);
    }
}

} // namespace trajecta::ui
