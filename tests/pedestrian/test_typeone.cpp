// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Type I throw formulas (typeone.h) against the published use (docs/pedestrian-throw.md, "Type I
// checks": s_p = 40.6 ft -> 19.7, 28.3, 35.4 mph with the Wood hybrid minimum, mean and
// maximum) and against their own definitions (Searle's minimum over the launch angle).
#include "pedestrian/typeone.h"
#include "units/units.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace trajecta::core;

class TestTypeOne : public QObject {
    Q_OBJECT
private slots:
    void woodPublished_data();
    void woodPublished();
    void searle1983MinimumOverTheta();
    void searle1983Maximum();
    void searle1993_data();
    void searle1993();
    void inverseRoundTrip();
    void curves();
    void everyFormulaHasASource();
};

void TestTypeOne::woodPublished_data()
{
    QTest::addColumn<int>("formula");
    QTest::addColumn<double>("mph");
    QTest::newRow("minimum") << int(TypeOneFormula::WoodMinimum) << 19.7;
    QTest::newRow("mean") << int(TypeOneFormula::WoodMean) << 28.3;
    QTest::newRow("maximum") << int(TypeOneFormula::WoodMaximum) << 35.4;
}

void TestTypeOne::woodPublished()
{
    QFETCH(int, formula);
    QFETCH(double, mph);
    const double v = typeOneSpeed(TypeOneFormula(formula), toSI(40.6, "ft"));
    // Published to 0.1 mph.
    QVERIFY2(std::abs(fromSI(v, "mph") - mph) < 0.05,
             qPrintable(QString::number(fromSI(v, "mph"))));
}

void TestTypeOne::searle1983MinimumOverTheta()
{
    TypeOneParameters p;
    p.mu = 0.7;
    const double s = toSI(40.6, "ft");
    const double vmin = typeOneSpeed(TypeOneFormula::Searle1983Min, s, p);
    QVERIFY(std::abs(vmin - std::sqrt(2.0 * p.mu * p.g * s / (1.0 + p.mu * p.mu))) < 1e-12);
    // No launch angle needs less speed; tan(theta) = mu reaches it.
    double lowest = 1e9;
    for (int i = 0; i <= 900; ++i)
        lowest = std::min(lowest, searle1983Speed(s, p.mu, toSI(0.1 * i, "deg"), p.g));
    QVERIFY(lowest >= vmin - 1e-12);
    QVERIFY(lowest - vmin < 1e-5);
    QVERIFY(std::abs(searle1983Speed(s, p.mu, std::atan(p.mu), p.g) - vmin) < 1e-12);
}

void TestTypeOne::searle1983Maximum()
{
    TypeOneParameters p;
    p.mu = 0.65;
    const double s = toSI(40.6, "ft");
    QVERIFY(std::abs(typeOneSpeed(TypeOneFormula::Searle1983Max, s, p) -
                     std::sqrt(2.0 * p.mu * p.g * s)) < 1e-12);
    QVERIFY(typeOneSpeed(TypeOneFormula::Searle1983Max, s, p) >
            typeOneSpeed(TypeOneFormula::Searle1983Min, s, p));
}

void TestTypeOne::searle1993_data()
{
    QTest::addColumn<double>("H");
    QTest::newRow("level") << 0.0;
    QTest::newRow("CG falls 1 m") << -1.0;
    QTest::newRow("CG rises 0.5 m") << 0.5;
}

void TestTypeOne::searle1993()
{
    QFETCH(double, H);
    TypeOneParameters p;
    p.mu = 0.7;
    p.H = H;
    const double s = 12.0;
    const double reach = s + p.mu * H;
    QVERIFY(std::abs(typeOneSpeed(TypeOneFormula::Searle1993Max, s, p) -
                     std::sqrt(2.0 * p.mu * p.g * reach)) < 1e-12);
    QVERIFY(std::abs(typeOneSpeed(TypeOneFormula::Searle1993Min, s, p) -
                     std::sqrt(2.0 * p.mu * p.g * reach / (1.0 + p.mu * p.mu))) < 1e-12);
    if (H == 0.0)
        QCOMPARE(typeOneSpeed(TypeOneFormula::Searle1993Min, s, p),
                 typeOneSpeed(TypeOneFormula::Searle1983Min, s, p));
    // A fall from height carries the pedestrian further: less speed for the same distance.
    if (H < 0.0)
        QVERIFY(typeOneSpeed(TypeOneFormula::Searle1993Min, s, p) <
                typeOneSpeed(TypeOneFormula::Searle1983Min, s, p));
    // Undefined where s + mu H < 0.
    QVERIFY(std::isnan(searle1993Speed(0.1, 0.7, -1.0, 0.0)));
}

void TestTypeOne::inverseRoundTrip()
{
    TypeOneParameters p;
    p.mu = 0.8;
    p.H = -1.0;
    for (TypeOneFormula f : typeOneFormulas()) {
        const double s = 20.0;
        const double v = typeOneSpeed(f, s, p);
        QVERIFY2(std::abs(typeOneThrowDistance(f, v, p) - s) < 1e-9, typeOneKey(f).c_str());
    }
}

void TestTypeOne::curves()
{
    const TypeOneCurve c = typeOneCurve(TypeOneFormula::WoodMean, 5.0, 25.0, 41);
    QCOMPARE(c.speed.size(), std::size_t(41));
    QCOMPARE(c.throwDistance.size(), std::size_t(41));
    QCOMPARE(c.speed.front(), 5.0);
    QCOMPARE(c.speed.back(), 25.0);
    for (std::size_t i = 1; i < c.speed.size(); ++i)
        QVERIFY(c.throwDistance[i] > c.throwDistance[i - 1]);
    QVERIFY(std::abs(typeOneSpeed(TypeOneFormula::WoodMean, c.throwDistance[20]) - c.speed[20]) <
            1e-12);
}

void TestTypeOne::everyFormulaHasASource()
{
    for (TypeOneFormula f : typeOneFormulas()) {
        QVERIFY(!typeOneKey(f).empty());
        QVERIFY(!typeOneLabel(f).empty());
        const std::string src = typeOneSource(f);
        QVERIFY(src.find("19") != std::string::npos || src.find("20") != std::string::npos);
    }
    QVERIFY(typeOneSource(TypeOneFormula::WoodMean).find("Wood") != std::string::npos);
    QVERIFY(typeOneSource(TypeOneFormula::Searle1983Min).find("SAE 831622") != std::string::npos);
    QVERIFY(typeOneSource(TypeOneFormula::Searle1993Max).find("SAE 930659") != std::string::npos);
}

QTEST_APPLESS_MAIN(TestTypeOne)
#include "test_typeone.moc"
