// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "about/aboutdialog.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <nlopt.h>

#include <QApplication>
#include <QDialogButtonBox>
#include <QFile>
#include <QFont>
#include <QFontDatabase>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSysInfo>
#include <QTabWidget>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QtGlobal>

// TRAJECTA_HOMEPAGE is defined once, in the top-level CMakeLists.txt.

namespace trajecta::ui {

namespace {

QString compilerName()
{
#if defined(__clang__)
    return QStringLiteral("Clang " __clang_version__);
#elif defined(__GNUC__)
    return QStringLiteral("GCC " __VERSION__);
#elif defined(_MSC_VER)
    return QStringLiteral("MSVC %1").arg(_MSC_VER);
#else
    return QStringLiteral("unknown compiler");
#endif
}

QString nloptVersion()
{
    int major = 0, minor = 0, bugfix = 0;
    nlopt_version(&major, &minor, &bugfix);
    return QStringLiteral("%1.%2.%3").arg(major).arg(minor).arg(bugfix);
}

QTextBrowser* browser(const QString& html, const char* name)
{
    auto* b = new QTextBrowser;
    b->setObjectName(QLatin1String(name));
    b->setOpenExternalLinks(true);
    b->setHtml(html);
    return b;
}

QString escaped(const QString& s)
{
    return s.toHtmlEscaped();
}

} // namespace

QString AboutDialog::buildInformation()
{
    QStringList lines;
    lines << QApplication::translate("AboutDialog", "Trajecta %1")
                 .arg(QStringLiteral(TRAJECTA_VERSION));
    lines << QApplication::translate("AboutDialog", "Compiler: %1").arg(compilerName());
    lines << QApplication::translate("AboutDialog", "Qt: %1 (built with %2)")
                 .arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR));
    lines << QApplication::translate("AboutDialog", "NLopt: %1").arg(nloptVersion());
    lines << QApplication::translate("AboutDialog", "Eigen: %1.%2.%3")
                 .arg(EIGEN_WORLD_VERSION)
                 .arg(EIGEN_MAJOR_VERSION)
                 .arg(EIGEN_MINOR_VERSION);
    lines << QApplication::translate("AboutDialog", "nlohmann-json: %1.%2.%3")
                 .arg(NLOHMANN_JSON_VERSION_MAJOR)
                 .arg(NLOHMANN_JSON_VERSION_MINOR)
                 .arg(NLOHMANN_JSON_VERSION_PATCH);
    lines << QApplication::translate("AboutDialog", "Platform: %1, %2")
                 .arg(QSysInfo::prettyProductName(), QSysInfo::buildAbi());
    return lines.join(QLatin1Char('\n'));
}

QString AboutDialog::licenceText()
{
    QFile f(QStringLiteral(":/about/LICENSE"));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll());
}

QString AboutDialog::homepage()
{
    return QStringLiteral(TRAJECTA_HOMEPAGE);
}

QString AboutDialog::citationsHtml()
{
    // The references of docs/pedestrian-throw.md and docs/edr-offaxis.md ("Sources").
    const char* const items[] = {
        "I. Han and R. M. Brach, \"Throw Model for Frontal Pedestrian Collisions\", SAE "
        "technical paper 2001-01-0898 (2001): the pedestrian throw model.",
        "R. M. Brach, D. Fortenbaugh and J. Van Poppel, \"Validation of the Han-Brach "
        "Vehicle-Pedestrian Impact Mechanics Model\", Collision magazine: the validation on the "
        "ARC-CSI 2017 crash tests, the fitting procedure and the worked examples.",
        "D. P. Wood and C. K. Simms, \"A hybrid model for pedestrian impact and projection\", "
        "International Journal of Crashworthiness 5(4), 2000: the Wood Type I check.",
        "J. A. Searle and A. Searle, \"The trajectories of pedestrians, motorcycles, "
        "motorcyclists, etc., following a road accident\", SAE 831622 (1983); J. A. Searle, "
        "\"The physics of throw distance in accident reconstruction\", SAE 930659 (1993): the "
        "Searle Type I checks.",
        "B. Scurlock, A. Rich and K. Poe, \"Corrections to Off-Axis \u0394v Measurements from "
        "Event Data Recorders\" (2019), HAL open archive hal-02319921: the EDR off-axis "
        "correction, its corridors, Monte Carlo and maps.",
        "R. D. MacInnis et al., SAE 970951 (1997): the yaw inertia estimate.",
    };
    QString html;
    for (const char* item : items)
        html += QStringLiteral("<li>%1</li>").arg(escaped(QString::fromUtf8(item)));
    return html;
}

QString AboutDialog::componentsHtml()
{
    struct Component {
        const char* name;
        QString version;
        const char* licence;
        const char* url;
    };
    const Component components[] = {
        {"Qt 6", QString::fromLatin1(qVersion()), "LGPL-3.0-only or GPL-3.0-only",
         "https://www.qt.io/"},
        {"Qt Charts", QString::fromLatin1(qVersion()), "GPL-3.0-only", "https://www.qt.io/"},
        {"Eigen",
         QStringLiteral("%1.%2.%3")
             .arg(EIGEN_WORLD_VERSION)
             .arg(EIGEN_MAJOR_VERSION)
             .arg(EIGEN_MINOR_VERSION),
         "MPL-2.0", "https://eigen.tuxfamily.org/"},
        {"NLopt", nloptVersion(), "LGPL-2.1-or-later; some algorithms MIT",
         "https://github.com/stevengj/nlopt"},
        {"nlohmann-json",
         QStringLiteral("%1.%2.%3")
             .arg(NLOHMANN_JSON_VERSION_MAJOR)
             .arg(NLOHMANN_JSON_VERSION_MINOR)
             .arg(NLOHMANN_JSON_VERSION_PATCH),
         "MIT", "https://github.com/nlohmann/json"},
    };
    QString html = QStringLiteral("<table cellpadding=\"4\"><tr><th align=\"left\">%1</th>"
                                  "<th align=\"left\">%2</th><th align=\"left\">%3</th></tr>")
                       .arg(QApplication::translate("AboutDialog", "Component"),
                            QApplication::translate("AboutDialog", "Version"),
                            QApplication::translate("AboutDialog", "Licence"));
    for (const Component& c : components)
        html += QStringLiteral("<tr><td><a href=\"%1\">%2</a></td><td>%3</td><td>%4</td></tr>")
                    .arg(QLatin1String(c.url), QLatin1String(c.name), c.version,
                         QLatin1String(c.licence));
    return html + QStringLiteral("</table>");
}

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent), m_tabs(new QTabWidget(this))
{
    setObjectName(QStringLiteral("AboutDialog"));
    setWindowTitle(tr("About Trajecta"));

    const QString about =
        QStringLiteral(
            "<h2>Trajecta %1</h2><p>%2</p><p>%3</p><p>%4</p><p><a href=\"%5\">%5</a></p>")
            .arg(QStringLiteral(TRAJECTA_VERSION),
                 tr("Traffic-crash reconstruction: pedestrian throw with the Han-Brach model "
                    "and the off-axis correction of event data recorder delta-V."),
                 tr("Trajecta is free software: you can redistribute it and/or modify it under "
                    "the terms of the GNU General Public License as published by the Free "
                    "Software Foundation, either version 3 of the License, or (at your option) "
                    "any later version (GPL-3.0-or-later)."),
                 tr("It is distributed in the hope that it will be useful, but WITHOUT ANY "
                    "WARRANTY; without even the implied warranty of MERCHANTABILITY or FITNESS "
                    "FOR A PARTICULAR PURPOSE. See the licence for details."),
                 homepage());
    auto* aboutPage = new QWidget;
    auto* aboutLayout = new QVBoxLayout(aboutPage);
    aboutLayout->addWidget(browser(about, "aboutText"));
    auto* licence = new QPushButton(tr("Show &Licence\u2026"), aboutPage);
    licence->setObjectName(QStringLiteral("showLicence"));
    connect(licence, &QPushButton::clicked, this, &AboutDialog::showLicence);
    aboutLayout->addWidget(licence, 0, Qt::AlignLeft);
    m_tabs->addTab(aboutPage, tr("&About"));

    QString build;
    for (const QString& line : buildInformation().split(QLatin1Char('\n')))
        build += escaped(line) + QStringLiteral("<br>");
    m_tabs->addTab(browser(build, "buildText"), tr("&Build"));
    m_tabs->addTab(browser(QStringLiteral("<p>%1</p>")
                                   .arg(tr("Trajecta is built with these "
                                           "components:")) +
                               componentsHtml(),
                           "componentsText"),
                   tr("&Components"));
    m_tabs->addTab(browser(QStringLiteral("<p>%1</p><ul>%2</ul>")
                               .arg(tr("The methods are those of these publications; the "
                                       "manual (docs/) gives the equations and their limits."),
                                    citationsHtml()),
                           "citationsText"),
                   tr("&Methods"));

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    QPushButton* aboutQt = buttons->addButton(tr("About &Qt"), QDialogButtonBox::ActionRole);
    aboutQt->setObjectName(QStringLiteral("aboutQt"));
    connect(aboutQt, &QPushButton::clicked, this, [] { QApplication::aboutQt(); });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_tabs);
    layout->addWidget(buttons);
    resize(640, 480);
}

void AboutDialog::showLicence()
{
    auto* dialog = new QDialog(this);
    dialog->setObjectName(QStringLiteral("LicenceDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Licence: GPL-3.0-or-later"));
    auto* text = new QPlainTextEdit(licenceText(), dialog);
    text->setObjectName(QStringLiteral("licenceText"));
    text->setReadOnly(true);
    text->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(text);
    layout->addWidget(buttons);
    dialog->resize(720, 560);
    dialog->show();
}

} // namespace trajecta::ui
