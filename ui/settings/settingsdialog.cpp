// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "settings/settingsdialog.h"

#include "document/settings.h"
#include "i18n/i18n.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSpinBox>
#include <QVBoxLayout>

#include <limits>

namespace trajecta::ui {

namespace {

void selectData(QComboBox* box, const QString& data)
{
    const int i = box->findData(data);
    box->setCurrentIndex(i >= 0 ? i : 0);
}

} // namespace

SettingsDialog::SettingsDialog(QWidget* parent) : QDialog(parent)
{
    setObjectName(QStringLiteral("SettingsDialog"));
    auto named = [](auto* w, const char* name) {
        w->setObjectName(QLatin1String(name));
        return w;
    };
    m_units = named(new QComboBox(this), "unitSystem");
    m_units->addItem(QString(), QStringLiteral("imperial"));
    m_units->addItem(QString(), QStringLiteral("metric"));
    // The languages the program ships (i18n/), each named in its own language, as every
    // program lists them.
    m_language = named(new QComboBox(this), "language");
    m_language->addItem(QString(), QString());
    for (const QString& code : availableLanguages())
        m_language->addItem(languageDisplayName(code), code);
    m_paper = named(new QComboBox(this), "paperSize");
    m_paper->addItem(QString(), QString()); // the locale's: Letter in the US, A4 elsewhere
    m_paper->addItem(QStringLiteral("A4"), QStringLiteral("A4"));
    m_paper->addItem(QStringLiteral("US Letter"), QStringLiteral("Letter"));
    m_samples = named(new QSpinBox(this), "monteCarloSamples");
    m_samples->setRange(kMinSamples, kMaxSamples);
    m_samples->setSingleStep(1000);
    m_samples->setGroupSeparatorShown(true);
    m_seed = named(new QLineEdit(this), "monteCarloSeed");
    m_seed->setValidator(
        new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9]{1,20}")), m_seed));
    m_recentLength = named(new QSpinBox(this), "recentFilesLength");
    m_recentLength->setRange(0, kMaxRecentFilesLength);
    m_clearRecent = named(new QPushButton(this), "clearRecentFiles");
    m_autosave = named(new QSpinBox(this), "autosaveInterval");
    m_autosave->setRange(0, kMaxAutosaveSeconds);
    m_autosave->setSingleStep(10);
    m_buttons = new QDialogButtonBox(
        QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);

    for (QLabel*& l : m_labels)
        l = new QLabel(this);
    auto* form = new QFormLayout;
    form->addRow(m_labels[0], m_units);
    form->addRow(m_labels[1], m_language);
    form->addRow(m_labels[2], m_paper);
    form->addRow(m_labels[3], m_samples);
    form->addRow(m_labels[4], m_seed);
    auto* recent = new QHBoxLayout;
    recent->addWidget(m_recentLength, 1);
    recent->addWidget(m_clearRecent);
    form->addRow(m_labels[5], recent);
    form->addRow(m_labels[6], m_autosave);
    m_labels[0]->setBuddy(m_units);
    m_labels[1]->setBuddy(m_language);
    m_labels[2]->setBuddy(m_paper);
    m_labels[3]->setBuddy(m_samples);
    m_labels[4]->setBuddy(m_seed);
    m_labels[5]->setBuddy(m_recentLength);
    m_labels[6]->setBuddy(m_autosave);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addStretch(1);
    layout->addWidget(m_buttons);

    connect(m_buttons, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &SettingsDialog::reject);
    connect(m_buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
            &SettingsDialog::restoreDefaults);
    connect(m_seed, &QLineEdit::textChanged, this, &SettingsDialog::updateSeedState);
    connect(m_clearRecent, &QPushButton::clicked, this, [this] {
        // At once, as a Clear button does everywhere: the list is history, not a setting.
        settings::recentFiles.set({});
        m_clearRecent->setEnabled(false);
        emit recentFilesCleared();
    });

    retranslate();
    load();
}

QString SettingsDialog::seedToolTip()
{
    return tr("Monte Carlo seed when the case file does not set one: a case file's own value "
              "wins. The same seed gives the same numbers.");
}

void SettingsDialog::retranslate()
{
    setWindowTitle(tr("Settings"));
    m_labels[0]->setText(tr("&Units of new cases:"));
    m_labels[1]->setText(tr("&Language:"));
    m_labels[2]->setText(tr("Report &paper size:"));
    m_labels[3]->setText(tr("Monte Carlo &samples:"));
    m_labels[4]->setText(tr("Monte Carlo s&eed:"));
    m_labels[5]->setText(tr("&Recent files listed:"));
    m_labels[6]->setText(tr("&Autosave every:"));
    m_units->setItemText(0, tr("Imperial (ft, mph, lb)"));
    m_units->setItemText(1, tr("Metric (m, km/h, kg)"));
    m_language->setItemText(0, tr("System default"));
    m_paper->setItemText(0, tr("System default"));
    m_paper->setToolTip(tr("Paper of printed and exported reports. System default: US Letter "
                           "where the locale uses it (the US, Canada, Mexico, ...), A4 "
                           "elsewhere."));
    m_samples->setToolTip(tr("Monte Carlo samples of the analyses and reports when the case "
                             "file does not set them: a case file's own value wins."));
    m_seed->setToolTip(seedToolTip());
    m_clearRecent->setText(tr("&Clear List"));
    m_clearRecent->setToolTip(tr("Forget the recently opened files now."));
    m_autosave->setSuffix(tr(" s"));
    m_autosave->setSpecialValueText(tr("Off"));
    m_autosave->setToolTip(tr("Unsaved changes are kept this often, so that they can be "
                              "recovered after a crash. 0 switches autosave off."));
}

void SettingsDialog::load()
{
    selectData(m_units, settings::unitSystem.get());
    selectData(m_language, settings::language.get());
    selectData(m_paper, settings::paperSize.get());
    m_samples->setValue(settings::monteCarloSamples.get());
    m_seed->setText(QString::number(settings::monteCarloSeed.get()));
    m_recentLength->setValue(settings::recentFilesLength.get());
    m_clearRecent->setEnabled(!settings::recentFiles.get().isEmpty());
    m_autosave->setValue(settings::autosaveIntervalSeconds.get());
    updateSeedState();
}

void SettingsDialog::restoreDefaults()
{
    selectData(m_units, settings::unitSystem.defaultValue());
    selectData(m_language, settings::language.defaultValue());
    selectData(m_paper, settings::paperSize.defaultValue());
    m_samples->setValue(settings::monteCarloSamples.defaultValue());
    m_seed->setText(QString::number(settings::monteCarloSeed.defaultValue()));
    m_recentLength->setValue(settings::recentFilesLength.defaultValue());
    m_autosave->setValue(settings::autosaveIntervalSeconds.defaultValue());
}

void SettingsDialog::updateSeedState()
{
    bool ok = false;
    m_seed->text().toULongLong(&ok);
    m_seed->setStyleSheet(ok ? QString() : QStringLiteral("QLineEdit { color: #b00020; }"));
    m_seed->setToolTip(ok ? seedToolTip()
                          : tr("Expected a whole number from 0 to %1.")
                                .arg(std::numeric_limits<qulonglong>::max()));
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(ok);
}

SettingsDialog::Changes SettingsDialog::apply()
{
    Changes c;
    auto store = [](const auto& option, const auto& value, bool* changed = nullptr) {
        if (changed)
            *changed = option.get() != value;
        option.set(value);
    };
    store(settings::unitSystem, m_units->currentData().toString(), &c.unitSystem);
    store(settings::language, m_language->currentData().toString(), &c.language);
    store(settings::paperSize, m_paper->currentData().toString());
    store(settings::monteCarloSamples, m_samples->value());
    bool ok = false;
    const qulonglong seed = m_seed->text().toULongLong(&ok);
    if (ok)
        store(settings::monteCarloSeed, seed);
    store(settings::recentFilesLength, m_recentLength->value(), &c.recentFilesLength);
    store(settings::autosaveIntervalSeconds, m_autosave->value(), &c.autosaveInterval);
    m_changes = c;
    return c;
}

void SettingsDialog::accept()
{
    apply();
    QDialog::accept();
}

void SettingsDialog::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(e);
}

} // namespace trajecta::ui
