// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "panels/quantityrow.h"

#include "document/unitformat.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSignalBlocker>
#include <QSlider>

#include <cmath>

namespace trajecta::ui {

namespace {
constexpr int kSliderSteps = 1000;

enum UncertaintyIndex { None, PlusMinus, Range, Relative, Normal };

core::Distribution distributionAt(int i)
{
    switch (i) {
    case PlusMinus:
        return core::Distribution::PlusMinus;
    case Range:
        return core::Distribution::Range;
    case Relative:
        return core::Distribution::Relative;
    case Normal:
        return core::Distribution::Normal;
    default:
        return core::Distribution::None;
    }
}

int indexOf(core::Distribution d)
{
    switch (d) {
    case core::Distribution::PlusMinus:
        return PlusMinus;
    case core::Distribution::Range:
        return Range;
    case core::Distribution::Relative:
        return Relative;
    case core::Distribution::Normal:
        return Normal;
    case core::Distribution::None:
        break;
    }
    return None;
}

// Setters that skip work when nothing changes: a refresh runs on every edit, and each real
// change of a suffix, style or visibility costs a relayout (the 16 ms budget).
void setSuffix(QDoubleSpinBox* s, const QString& v)
{
    if (s->suffix() != v)
        s->setSuffix(v);
}
void setPrefix(QDoubleSpinBox* s, const QString& v)
{
    if (s->prefix() != v)
        s->setPrefix(v);
}
void setDecimals(QDoubleSpinBox* s, int v)
{
    if (s->decimals() != v)
        s->setDecimals(v);
}
void setShown(QWidget* w, bool shown)
{
    if (w->isHidden() == shown)
        w->setVisible(shown);
}
void setName(QWidget* w, const QString& v)
{
    if (w->accessibleName() != v)
        w->setAccessibleName(v);
}
void setStyleSheetIfChanged(QWidget* w, const QString& v)
{
    if (w->styleSheet() != v)
        w->setStyleSheet(v);
}

// Wide enough for any value a real case holds in any unit; the core's physical limits, not
// the spin box, say what is impossible (so that a typed 1e9 is an error naming the limit,
// not a value silently clamped).
constexpr double kSpinLimit = 1e9;

QuantitySpinBox* makeSpin(QWidget* parent)
{
    auto* s = new QuantitySpinBox(parent);
    s->setRange(-kSpinLimit, kSpinLimit);
    s->setKeyboardTracking(false);
    s->setAlignment(Qt::AlignRight);
    return s;
}
} // namespace

QuantitySpinBox::QuantitySpinBox(QWidget* parent) : QDoubleSpinBox(parent) {}

void QuantitySpinBox::setQuantityKind(core::Dimension dimension, core::UnitSystem system)
{
    m_dimension = dimension;
    m_system = system;
}

std::optional<double> QuantitySpinBox::parseText(const QString& text, QString* reason) const
{
    QString t = text.trimmed();
    if (!prefix().isEmpty() && t.startsWith(prefix().trimmed()))
        t = t.mid(prefix().trimmed().size()).trimmed();
    const QString unit = suffix().trimmed();
    if (!unit.isEmpty() && t.endsWith(unit))
        t = t.chopped(unit.size()).trimmed();
    if (t.isEmpty()) {
        if (reason)
            *reason = tr("Type a number (in %1) or a number with a unit.")
                          .arg(unit.isEmpty() ? tr("no unit") : unit);
        return std::nullopt;
    }
    const QLocale locale = this->locale();
    bool ok = false;
    double v = locale.toDouble(t, &ok);
    if (!ok)
        v = QLocale::c().toDouble(t, &ok); // "1e9", or a '.' typed under a comma locale
    if (!ok) {
        // A value with its own unit ("30 mph"): the core's parser, which reads '.'.
        QString c = t;
        if (locale.decimalPoint() != QLatin1String("."))
            c.replace(locale.decimalPoint(), QStringLiteral("."));
        try {
            const core::ParsedQuantity q = core::parseQuantity(c.toStdString(), m_dimension);
            v = toDisplay(q.si, m_dimension, m_system);
            ok = true;
        } catch (const core::UnitError& e) {
            if (reason)
                *reason = tr("\u201c%1\u201d is not a value here: %2")
                              .arg(t, QString::fromStdString(e.what()));
            return std::nullopt;
        }
    }
    if (!std::isfinite(v) || v < minimum() || v > maximum()) {
        if (reason)
            *reason =
                tr("\u201c%1\u201d is outside what this field takes (%2 to %3).")
                    .arg(t, locale.toString(minimum(), 'g', 3), locale.toString(maximum(), 'g', 3));
        return std::nullopt;
    }
    return v;
}

QValidator::State QuantitySpinBox::validate(QString& text, int&) const
{
    // Anything may be on its way to a valid value while it is typed; Enter or leaving the
    // field decides (fixup).
    return parseText(text, nullptr) ? QValidator::Acceptable : QValidator::Intermediate;
}

double QuantitySpinBox::valueFromText(const QString& text) const
{
    return parseText(text, nullptr).value_or(value());
}

void QuantitySpinBox::fixup(QString& input) const
{
    QString reason;
    if (!parseText(input, &reason) && onRefused)
        onRefused(reason);
}

int QuantitySpinBox::rangeExcess() const
{
    const QFontMetrics fm(font());
    const QString typical = textFromValue(-88888.0);
    const int range = std::max(fm.horizontalAdvance(textFromValue(minimum())),
                               fm.horizontalAdvance(textFromValue(maximum())));
    return std::max(0, range - fm.horizontalAdvance(typical));
}

QSize QuantitySpinBox::sizeHint() const
{
    QSize s = QDoubleSpinBox::sizeHint();
    s.rwidth() -= rangeExcess();
    return s;
}

QSize QuantitySpinBox::minimumSizeHint() const
{
    QSize s = QDoubleSpinBox::minimumSizeHint();
    s.rwidth() -= rangeExcess();
    return s;
}

QuantityRow::QuantityRow(Spec spec, QWidget* parent) : QWidget(parent), m_spec(std::move(spec))
{
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 2, 0, 2);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(1);

    m_symbolLabel = new QLabel(richSymbol(m_spec.symbol), this);
    m_symbolLabel->setMinimumWidth(38);
    m_nameLabel = new QLabel(m_spec.label, this);
    m_nameLabel->setWordWrap(true);
    m_rangeLabel = new QLabel(this);
    m_rangeLabel->setWordWrap(true);
    QFont small = m_rangeLabel->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    m_rangeLabel->setFont(small);
    m_rangeLabel->setForegroundRole(QPalette::PlaceholderText);
    m_messageLabel = new QLabel(this);
    m_messageLabel->setWordWrap(true);
    m_messageLabel->setFont(small);
    m_messageLabel->hide();

    m_spin = makeSpin(this);
    m_spin->setQuantityKind(m_spec.dimension, m_system);
    m_spin->onRefused = [this](const QString& reason) {
        m_refusal = reason;
        showMessage();
    };
    m_spin->setSingleStep(m_spec.step);
    m_spin->setDecimals(displayDecimals(m_spec.dimension));
    m_nameLabel->setBuddy(m_spin);

    grid->addWidget(m_symbolLabel, 0, 0);
    grid->addWidget(m_nameLabel, 0, 1);
    grid->addWidget(m_spin, 0, 2);

    if (m_spec.optional) {
        m_present = new QCheckBox(tr("measured"), this);
        m_present->setAccessibleName(tr("%1 measured").arg(m_spec.symbol));
        grid->addWidget(m_present, 0, 3);
        connect(m_present, &QCheckBox::toggled, this, [this](bool on) {
            emit presenceEdited(on, fromDisplay(m_spin->value(), m_spec.dimension, m_system));
        });
    } else if (m_spec.sliderHi > m_spec.sliderLo) {
        m_slider = new QSlider(Qt::Horizontal, this);
        m_slider->setRange(0, kSliderSteps);
        m_slider->setPageStep(kSliderSteps / 20);
        // Narrow enough that a German label, the value and the slider share a laptop's dock.
        m_slider->setMinimumWidth(56);
        m_slider->setAccessibleName(tr("%1 slider").arg(m_spec.symbol));
        grid->addWidget(m_slider, 0, 3);
        connect(m_slider, &QSlider::sliderPressed, this, &QuantityRow::dragStarted);
        connect(m_slider, &QSlider::sliderReleased, this, &QuantityRow::dragFinished);
        connect(m_slider, &QSlider::valueChanged, this,
                [this](int pos) { emit valueEdited(sliderValue(pos)); });
    }

    auto* unc = new QHBoxLayout;
    unc->setSpacing(4);
    m_uncertainty = new QComboBox(this);
    m_uncertainty->addItems({tr("exact"), tr("\u00b1"), tr("range"), tr("relative"), tr("sd")});
    m_uncertainty->setToolTip(tr("Uncertainty: exact, uniform on value \u00b1 half-width, "
                                 "uniform on a range, uniform on value \u00b7 (1 \u00b1 rel), "
                                 "or normal with a standard deviation."));
    m_uncertainty->setAccessibleName(tr("%1 uncertainty").arg(m_spec.symbol));
    m_uncA = makeSpin(this);
    m_uncB = makeSpin(this);
    m_uncertainty->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    unc->addWidget(m_uncertainty);
    unc->addWidget(m_uncA);
    unc->addWidget(m_uncB);
    // The range note gets a line of its own; the uncertainty editor sits under the spin box
    // and slider, so that a range (two spin boxes) never squeezes the name.
    grid->addWidget(m_rangeLabel, 1, 1, 1, 3);
    unc->insertStretch(0, 1);
    grid->addLayout(unc, 2, 1, 1, 3);
    grid->addWidget(m_messageLabel, 3, 1, 1, 3);
    grid->setColumnStretch(1, 1);

    const QString tip = QStringLiteral("<b>%1</b> &mdash; %2<br>%3")
                            .arg(richSymbol(m_spec.symbol), m_spec.label.toHtmlEscaped(),
                                 m_spec.definition.toHtmlEscaped());
    for (QWidget* w : {static_cast<QWidget*>(m_symbolLabel), static_cast<QWidget*>(m_nameLabel),
                       static_cast<QWidget*>(m_spin)})
        w->setToolTip(tip);
    if (m_slider)
        m_slider->setToolTip(tip);

    connect(m_spin, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_refusal.isEmpty()) {
            m_refusal.clear();
            showMessage();
        }
        emit valueEdited(fromDisplay(v, m_spec.dimension, m_system));
    });
    connect(m_uncertainty, &QComboBox::activated, this, &QuantityRow::onUncertaintyKind);
    connect(m_uncA, &QDoubleSpinBox::valueChanged, this, &QuantityRow::onUncertaintyValue);
    connect(m_uncB, &QDoubleSpinBox::valueChanged, this, &QuantityRow::onUncertaintyValue);
    refresh();
}

QWidget* QuantityRow::firstFocus() const
{
    return m_spin;
}

QWidget* QuantityRow::lastFocus() const
{
    return m_uncB;
}

QString QuantityRow::unit() const
{
    return unitLabel(m_spec.dimension, m_system);
}

void QuantityRow::setUnitSystem(core::UnitSystem system)
{
    m_system = system;
    m_spin->setQuantityKind(m_spec.dimension, system);
    refresh();
}

void QuantityRow::setQuantity(const std::optional<core::UncertainQuantity>& q, double effectiveSI)
{
    m_hasQuantity = q.has_value();
    if (q) {
        m_q = *q;
    } else {
        m_q = {};
        m_q.value = core::Quantity::fromSI(effectiveSI, m_spec.dimension, unit().toStdString());
    }
    refresh();
}

void QuantityRow::setConcealed(bool concealed)
{
    if (concealed == m_concealed)
        return;
    m_concealed = concealed;
    // The spin box's minimum shows as "?": no digit of the value, no slider position.
    m_spin->setSpecialValueText(concealed ? QStringLiteral("?") : QString());
    refresh();
}

void QuantityRow::setMessage(const QString& text, bool error)
{
    m_diagnostic = text;
    m_diagnosticError = error;
    showMessage();
}

void QuantityRow::showMessage()
{
    // A refused text comes first: it is what the user just did.
    const bool error = !m_refusal.isEmpty() || m_diagnosticError;
    const QString text = m_refusal.isEmpty()      ? m_diagnostic
                         : m_diagnostic.isEmpty() ? m_refusal
                                                  : m_refusal + QLatin1Char('\n') + m_diagnostic;
    if (m_messageLabel->text() != text)
        m_messageLabel->setText(text);
    setStyleSheetIfChanged(m_messageLabel, error ? QStringLiteral("color: #c0392b;")
                                                 : QStringLiteral("color: #a0670a;"));
    setShown(m_messageLabel, !text.isEmpty());
    setStyleSheetIfChanged(m_spin,
                           error ? QStringLiteral("QDoubleSpinBox { border: 1px solid #c0392b; }")
                                 : QString());
}

QString QuantityRow::message() const
{
    return m_messageLabel->isHidden() ? QString() : m_messageLabel->text();
}

int QuantityRow::sliderPosition(double si) const
{
    const double f = (si - m_spec.sliderLo) / (m_spec.sliderHi - m_spec.sliderLo);
    return static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSliderSteps));
}

double QuantityRow::sliderValue(int pos) const
{
    return m_spec.sliderLo + (m_spec.sliderHi - m_spec.sliderLo) * pos / kSliderSteps;
}

void QuantityRow::refresh()
{
    const QString u = unit();
    const QString suffix = u.isEmpty() ? QString() : QStringLiteral(" ") + u;
    {
        const QSignalBlocker b(m_spin);
        setSuffix(m_spin, suffix);
        m_spin->setValue(toDisplay(m_q.value.si, m_spec.dimension, m_system));
        m_spin->setEnabled(!m_concealed && (!m_spec.optional || m_hasQuantity));
        if (m_concealed)
            m_spin->setValue(m_spin->minimum());
    }
    setName(m_spin, u.isEmpty()
                        ? QStringLiteral("%1, %2").arg(m_spec.symbol, m_spec.label)
                        : QStringLiteral("%1, %2, in %3").arg(m_spec.symbol, m_spec.label, u));
    if (m_slider) {
        const QSignalBlocker b(m_slider);
        if (!m_slider->isSliderDown())
            m_slider->setValue(m_concealed ? 0 : sliderPosition(m_q.value.si));
        m_slider->setEnabled(!m_concealed);
    }
    if (m_present) {
        const QSignalBlocker b(m_present);
        m_present->setChecked(m_hasQuantity);
    }
    QString range;
    if (m_concealed) {
        range = tr("hidden in this exercise");
    } else if (std::isfinite(m_spec.rangeLo) && m_spec.rangeHi > m_spec.rangeLo) {
        const int dec = m_spec.dimension == core::Dimension::None ? 2 : 1;
        range = tr("published %1 \u2013 %2")
                    .arg(QString::number(toDisplay(m_spec.rangeLo, m_spec.dimension, m_system), 'f',
                                         dec),
                         formatDisplay(m_spec.rangeHi, m_spec.dimension, m_system, dec));
        if (!m_spec.rangeNote.isEmpty())
            range += QStringLiteral(" (") + m_spec.rangeNote + QStringLiteral(")");
    } else {
        range = m_spec.rangeNote;
    }
    m_rangeLabel->setText(range);
    refreshUncertainty();
}

void QuantityRow::refreshUncertainty()
{
    const QSignalBlocker b0(m_uncertainty), b1(m_uncA), b2(m_uncB);
    m_uncertainty->setCurrentIndex(indexOf(m_q.distribution));
    m_uncertainty->setEnabled(!m_concealed && (!m_spec.optional || m_hasQuantity));
    m_uncA->setEnabled(!m_concealed);
    m_uncB->setEnabled(!m_concealed);
    const QString u = unit();
    const QString suffix = u.isEmpty() ? QString() : QStringLiteral(" ") + u;
    const int dec = displayDecimals(m_spec.dimension);
    bool showA = false, showB = false;
    auto show = [&](QDoubleSpinBox* s, double si, const QString& prefix) {
        setDecimals(s, dec);
        s->setSingleStep(m_spec.step);
        setPrefix(s, prefix);
        setSuffix(s, suffix);
        s->setValue(toDisplay(si, m_spec.dimension, m_system));
    };
    switch (m_q.distribution) {
    case core::Distribution::None:
        break;
    case core::Distribution::PlusMinus:
        show(m_uncA, m_q.pm.si, QStringLiteral("\u00b1 "));
        showA = true;
        setName(m_uncA, tr("%1 half-width").arg(m_spec.symbol));
        break;
    case core::Distribution::Range:
        show(m_uncA, m_q.lo.si, QString());
        show(m_uncB, m_q.hi.si, QString());
        showA = showB = true;
        setName(m_uncA, tr("%1 range low").arg(m_spec.symbol));
        setName(m_uncB, tr("%1 range high").arg(m_spec.symbol));
        break;
    case core::Distribution::Relative:
        setDecimals(m_uncA, 1);
        m_uncA->setSingleStep(1.0);
        setPrefix(m_uncA, QStringLiteral("\u00b1 "));
        setSuffix(m_uncA, QStringLiteral(" %"));
        m_uncA->setValue(m_q.rel * 100.0);
        showA = true;
        setName(m_uncA, tr("%1 relative half-width in percent").arg(m_spec.symbol));
        break;
    case core::Distribution::Normal:
        show(m_uncA, m_q.sd.si, tr("sd "));
        showA = true;
        setName(m_uncA, tr("%1 standard deviation").arg(m_spec.symbol));
        break;
    }
    setShown(m_uncA, showA);
    setShown(m_uncB, showB);
}

void QuantityRow::onUncertaintyKind(int index)
{
    core::UncertainQuantity q = m_q;
    q.distribution = distributionAt(index);
    // Start a new uncertainty at 10 % of the value (or one step for a zero value), written
    // in the value's own unit so that the file keeps one unit per field.
    const double v = q.value.si;
    const double w =
        v != 0.0 ? 0.1 * std::abs(v) : fromDisplay(m_spec.step, m_spec.dimension, m_system);
    auto qty = [&](double si) {
        core::Quantity r = core::Quantity::fromSI(si, m_spec.dimension, q.value.unit);
        r.jsonNumber = q.value.unit.empty();
        return r;
    };
    if (q.distribution == core::Distribution::PlusMinus && !(q.pm.si > 0.0))
        q.pm = qty(w);
    if (q.distribution == core::Distribution::Range && !(q.hi.si > q.lo.si)) {
        q.lo = qty(v - w);
        q.hi = qty(v + w);
    }
    if (q.distribution == core::Distribution::Relative && !(q.rel > 0.0))
        q.rel = 0.1;
    if (q.distribution == core::Distribution::Normal && !(q.sd.si > 0.0))
        q.sd = qty(w);
    emit uncertaintyEdited(q);
}

void QuantityRow::onUncertaintyValue()
{
    core::UncertainQuantity q = m_q;
    auto qty = [&](const core::Quantity& old, double display) {
        core::Quantity r = old;
        if (r.unit.empty() && r.dimension == core::Dimension::None && !r.jsonNumber)
            r.jsonNumber = q.value.unit.empty();
        if (r.unit.empty() && m_spec.dimension != core::Dimension::None)
            r.unit = q.value.unit;
        r.dimension = m_spec.dimension;
        r.setSI(fromDisplay(display, m_spec.dimension, m_system));
        return r;
    };
    switch (q.distribution) {
    case core::Distribution::None:
        return;
    case core::Distribution::PlusMinus:
        q.pm = qty(q.pm, m_uncA->value());
        break;
    case core::Distribution::Range:
        q.lo = qty(q.lo, m_uncA->value());
        q.hi = qty(q.hi, m_uncB->value());
        break;
    case core::Distribution::Relative:
        q.rel = m_uncA->value() / 100.0;
        break;
    case core::Distribution::Normal:
        q.sd = qty(q.sd, m_uncA->value());
        break;
    }
    emit uncertaintyEdited(q);
}

} // namespace trajecta::ui
