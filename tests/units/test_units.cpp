// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Units: parsing, formatting, round trips and dimension errors. Reference factors are the
// exact NIST definitions (1 ft = 0.3048 m, 1 lb = 0.45359237 kg, g0 = 9.80665 m/s^2).
#include "units/quantity.h"
#include "units/units.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace trajecta::core;

class TestUnits : public QObject {
    Q_OBJECT
private slots:
    void parse_data();
    void parse();
    void weightIsMass();
    void dimensionErrors_data();
    void dimensionErrors();
    void roundTripFormatting();
    void formatDecimals();
    void displayUnits();
    void quantityKeepsText();
};

void TestUnits::parse_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("dimension");
    QTest::addColumn<double>("si");
    QTest::newRow("ft/s") << "49.867 ft/s" << int(Dimension::Speed) << 49.867 * 0.3048;
    QTest::newRow("mph") << "34.2 mph" << int(Dimension::Speed) << 34.2 * 1609.344 / 3600;
    QTest::newRow("km/h") << "55 km/h" << int(Dimension::Speed) << 55 / 3.6;
    QTest::newRow("kph") << "4.4 kph" << int(Dimension::Speed) << 4.4 / 3.6;
    QTest::newRow("ft") << "3.5 ft" << int(Dimension::Length) << 3.5 * 0.3048;
    QTest::newRow("m") << "1.07 m" << int(Dimension::Length) << 1.07;
    QTest::newRow("in") << "84.56 in" << int(Dimension::Length) << 84.56 * 0.0254;
    QTest::newRow("slug") << "86.871 slug" << int(Dimension::Mass)
                          << 86.871 * 0.45359237 * 9.80665 / 0.3048;
    QTest::newRow("kg") << "1725 kg" << int(Dimension::Mass) << 1725.0;
    QTest::newRow("deg") << "15.996 deg" << int(Dimension::Angle) << 15.996 * M_PI / 180;
    QTest::newRow("negative deg") << "-90 deg" << int(Dimension::Angle) << -M_PI / 2;
    QTest::newRow("s") << "2.867 s" << int(Dimension::Time) << 2.867;
    QTest::newRow("ms") << "100 ms" << int(Dimension::Time) << 0.1;
    QTest::newRow("rad/s") << "3.2 rad/s" << int(Dimension::AngularRate) << 3.2;
    QTest::newRow("slug*ft^2") << "1836.7 slug*ft^2" << int(Dimension::MomentOfInertia)
                               << 1836.7 * 0.45359237 * 9.80665 / 0.3048 * 0.3048 * 0.3048;
    QTest::newRow("plain") << "0.719" << int(Dimension::None) << 0.719;
    QTest::newRow("no space") << "7ft" << int(Dimension::Length) << 7 * 0.3048;
    QTest::newRow("exponent") << "1e-3 m" << int(Dimension::Length) << 1e-3;
}

void TestUnits::parse()
{
    QFETCH(QString, text);
    QFETCH(int, dimension);
    QFETCH(double, si);
    const ParsedQuantity q = parseQuantity(text.toStdString(), Dimension(dimension));
    QVERIFY2(std::abs(q.si - si) <= 1e-12 * std::max(1.0, std::abs(si)),
             qPrintable(QString("%1 -> %2, expected %3").arg(text).arg(q.si, 0, 'g', 17).arg(si)));
}

void TestUnits::weightIsMass()
{
    // 2832 lb (a weight) is a mass of 2832 * 0.45359237 kg = 88.02 slug.
    const double kg = parseQuantity("2832 lb", Dimension::Mass).si;
    QVERIFY(std::abs(kg - 2832 * 0.45359237) < 1e-9);
    QVERIFY(std::abs(parseQuantity("2832 lbf", Dimension::Mass).si - kg) < 1e-9);
    QVERIFY(std::abs(fromSI(kg, "slug") - 2832 / 32.17404855643) < 1e-6);
    QVERIFY(std::abs(parseQuantity("9.80665 N", Dimension::Mass).si - 1.0) < 1e-12);
}

void TestUnits::dimensionErrors_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("expected");
    QTest::addColumn<QString>("words");
    QTest::newRow("wrong dimension") << "3.5 ft" << int(Dimension::Speed) << "is a length";
    QTest::newRow("bare number") << "3.5" << int(Dimension::Length) << "has no unit";
    QTest::newRow("unknown unit") << "3.5 fts" << int(Dimension::Length) << "unknown unit 'fts'";
    QTest::newRow("not a number") << "fast" << int(Dimension::Speed)
                                  << "does not start with a number";
    QTest::newRow("empty") << "" << int(Dimension::Speed) << "empty";
    QTest::newRow("unit on plain") << "0.7 g" << int(Dimension::None) << "expected a plain number";
    QTest::newRow("infinite") << "inf m" << int(Dimension::Length) << "finite";
}

void TestUnits::dimensionErrors()
{
    QFETCH(QString, text);
    QFETCH(int, expected);
    QFETCH(QString, words);
    try {
        parseQuantity(text.toStdString(), Dimension(expected));
        QFAIL("expected a UnitError");
    } catch (const UnitError& e) {
        QVERIFY2(QString(e.what()).contains(words), e.what());
    }
}

void TestUnits::roundTripFormatting()
{
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1e4, 1e4);
    for (const auto& info : knownUnits()) {
        for (int k = 0; k < 200; ++k) {
            const double si = u(rng);
            const std::string text = formatQuantityExact(si, info.symbol);
            const ParsedQuantity back = parseQuantity(text);
            QCOMPARE(back.unit, info.symbol);
            QVERIFY2(std::abs(back.si - si) <= 4e-16 * std::abs(si) + 1e-300,
                     qPrintable(QString::fromStdString(text)));
        }
    }
}

void TestUnits::formatDecimals()
{
    QCOMPARE(formatQuantity(toSI(45.5436, "ft/s"), "ft/s", 3), std::string("45.544 ft/s"));
    QCOMPARE(formatQuantity(-1e-9, "ft", 2), std::string("0.00 ft"));
    QCOMPARE(formatNumber(0.1), std::string("0.1"));
    QCOMPARE(formatNumber(49.867), std::string("49.867"));
}

void TestUnits::displayUnits()
{
    QCOMPARE(displayUnit(Dimension::Speed, UnitSystem::Imperial), std::string("ft/s"));
    QCOMPARE(displayUnit(Dimension::Speed, UnitSystem::Imperial, SpeedStyle::Road),
             std::string("mph"));
    QCOMPARE(displayUnit(Dimension::Speed, UnitSystem::Metric, SpeedStyle::Road),
             std::string("km/h"));
    QCOMPARE(displayUnit(Dimension::Length, UnitSystem::SI), std::string("m"));
    QCOMPARE(displayUnit(Dimension::Mass, UnitSystem::Imperial), std::string("slug"));
    QCOMPARE(parseUnitSystem("metric"), UnitSystem::Metric);
    QVERIFY_THROWS_EXCEPTION(UnitError, parseUnitSystem("furlongs"));
}

void TestUnits::quantityKeepsText()
{
    Quantity q = Quantity::fromText("2832 lb", Dimension::Mass);
    QCOMPARE(q.toText(), std::string("2832 lb"));
    q.setSI(q.si * 2);
    QCOMPARE(q.toText(), std::string("5664 lb"));
    Quantity v = Quantity::fromText("49.867 ft/s", Dimension::Speed);
    QCOMPARE(v.toText(), std::string("49.867 ft/s"));
    v.setSI(toSI(50, "ft/s"));
    QCOMPARE(v.toText(), std::string("50 ft/s"));
}

QTEST_APPLESS_MAIN(TestUnits)
#include "test_units.moc"
