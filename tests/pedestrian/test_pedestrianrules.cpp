// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The rule table of the pedestrian inputs and outputs (pedestrian/rules.h) and every list
// derived from it: the info tables, the published validation ranges (each warns just
// outside and not just inside), the physical limits (errors, strict enough that no output
// stops being a finite number), the impact types' fixed, optional and ignored inputs
// (the rider vault's x_L = 0, alpha = 1, mu = f_p, s0 = s1 = 0), the default ties, the
// default solve brackets and fit weights, the measured outputs.
#include "pedestrian/analysis.h"
#include "pedestrian/error.h"
#include "pedestrian/rules.h"
#include "publishedcases.h"
#include "units/units.h"

#include <QtTest>

#include <cmath>

using namespace trajecta::core;
using namespace trajecta::testing;

namespace {

/// Inputs inside every published range for `type`.
PedestrianInputs insideEverything(ImpactType type)
{
    if (type == ImpactType::ForwardProjection)
        return arcCsiS2a();
    PedestrianInputs in = arcCsiS8();
    return applyImpactType(in, type);
}

bool hasRangeWarning(const PedestrianInputs& in, ImpactType type, const std::string& input)
{
    for (const Diagnostic& d : pedestrianRangeDiagnostics(in, type))
        if (d.code == "pedestrian.input.range" && d.location == "/pedestrian/inputs/" + input)
            return true;
    return false;
}

/// An Error located at `input` from its own limits (not one between inputs).
bool hasLimitError(const PedestrianInputs& in, ImpactType type, const std::string& input)
{
    for (const Diagnostic& d : pedestrianInputErrors(in, type))
        if (d.severity == Severity::Error && d.location == "/pedestrian/inputs/" + input &&
            d.code.rfind("pedestrian.input.", 0) == 0)
            return true;
    return false;
}

PedestrianCase riderCase()
{
    PedestrianCase pc;
    pc.impact = ImpactType::RiderVault;
    auto set = [&](const char* name, double si) {
        pc.inputs[name].value = Quantity::fromSI(si, findPedestrianInputRule(name)->dimension, "");
    };
    set("vc0", toSI(53.9, "ft/s"));
    set("h", toSI(3.3, "ft"));
    set("theta", toSI(9.9, "deg"));
    set("fp", 0.76);
    set("phi", 0.0);
    return pc;
}

} // namespace

class TestPedestrianRules : public QObject {
    Q_OBJECT
private slots:
    void infoTablesAreTheRuleTable();
    void validationRangesWarnJustOutside_data();
    void validationRangesWarnJustOutside();
    void muOverFpRatio();
    void physicalLimitsAreErrors_data();
    void physicalLimitsAreErrors();
    void tinyDragFactorIsAnError();
    void riderVaultFixesAndIgnores();
    void defaultsAndTies();
    void solveBracketsAndWeights();
    void measuredOutputs();
};

void TestPedestrianRules::infoTablesAreTheRuleTable()
{
    const auto& rules = pedestrianInputRules();
    const auto& info = pedestrianInputInfo();
    QCOMPARE(info.size(), rules.size());
    for (std::size_t i = 0; i < rules.size(); ++i) {
        QCOMPARE(std::string(info[i].name), std::string(rules[i].name));
        QCOMPARE(std::string(info[i].symbol), std::string(rules[i].symbol));
        QCOMPARE(info[i].dimension, rules[i].dimension);
        QVERIFY(info[i].member == rules[i].member);
        QCOMPARE(findPedestrianInput(rules[i].name), &info[i]);
        QCOMPARE(pedestrianInputIndex(rules[i].name), i);
    }
    const auto& outRules = pedestrianOutputRules();
    const auto& outInfo = pedestrianOutputInfo();
    QCOMPARE(outInfo.size(), outRules.size());
    for (std::size_t i = 0; i < outRules.size(); ++i) {
        QCOMPARE(std::string(outInfo[i].name), std::string(outRules[i].name));
        QCOMPARE(outInfo[i].vehicle, outRules[i].vehicle);
        QVERIFY(outInfo[i].member == outRules[i].member);
    }
    QVERIFY(!findPedestrianInputRule("speed"));
    QCOMPARE(pedestrianInputIndex("speed"), kPedestrianInputCount);
}

void TestPedestrianRules::validationRangesWarnJustOutside_data()
{
    QTest::addColumn<int>("type");
    QTest::addColumn<QString>("input");
    int rows = 0;
    for (ImpactType t : {ImpactType::Wrap, ImpactType::ForwardProjection, ImpactType::RiderVault})
        for (const PedestrianInputRule& r : pedestrianInputRules())
            if (r.validated[std::size_t(t)].applies && inputRole(r, t) != InputRole::Fixed &&
                inputRole(r, t) != InputRole::Ignored) {
                QTest::newRow(qPrintable(QString::fromStdString(impactTypeName(t)) + " " + r.name))
                    << int(t) << QString(r.name);
                ++rows;
            }
    QVERIFY(rows >= 12); // a0 s0 alpha xL theta h fp mu (vehicle models), h fp theta...
}

void TestPedestrianRules::validationRangesWarnJustOutside()
{
    QFETCH(int, type);
    QFETCH(QString, input);
    const ImpactType t = ImpactType(type);
    const PedestrianInputRule& r = *findPedestrianInputRule(input.toStdString());
    const ValidationRange& v = r.validated[std::size_t(type)];
    PedestrianInputs in = insideEverything(t);
    QVERIFY2(!hasRangeWarning(in, t, r.name), "the baseline is inside every range");
    // Just outside: one published step (or a millionth of the range) beyond each end.
    const double beyond = v.step > 0.0 ? v.step : 1e-6 * (v.hi - v.lo);
    const double inside = 1e-6 * (v.hi - v.lo);
    for (double x : {v.lo - beyond, v.hi + beyond}) {
        in.*r.member = x;
        QVERIFY2(hasRangeWarning(in, t, r.name), qPrintable(QString::number(x)));
    }
    for (double x : {v.lo + inside, v.hi - inside, v.lo, v.hi}) {
        in.*r.member = x;
        QVERIFY2(!hasRangeWarning(in, t, r.name), qPrintable(QString::number(x)));
    }
    // The warning carries the value and the range as quantities in SI.
    in.*r.member = v.hi + beyond;
    for (const Diagnostic& d : pedestrianRangeDiagnostics(in, t))
        if (d.location == "/pedestrian/inputs/" + std::string(r.name)) {
            QCOMPARE(d.severity, Severity::Warning);
            QCOMPARE(d.arg("value")->kind, DiagnosticArg::Kind::Quantity);
            QCOMPARE(d.arg("value")->dimension, r.dimension);
            QCOMPARE(d.arg("value")->value, v.hi + beyond);
            QCOMPARE(d.arg("hi")->value, v.hi);
        }
    // Out of the validated range is a warning only, not outside the physical limits.
    QVERIFY(!hasLimitError(in, t, r.name));
}

void TestPedestrianRules::muOverFpRatio()
{
    // Published 0.9-2.2 at one decimal: M6's mu/fp = 0.89 is inside, 0.8 is not.
    PedestrianInputs in = arcCsiM6();
    auto ratioWarned = [&] {
        for (const Diagnostic& d : pedestrianRangeDiagnostics(in, ImpactType::Wrap))
            if (d.code == "pedestrian.input.ratio")
                return true;
        return false;
    };
    QVERIFY(!ratioWarned());
    in.mu = 0.8 * in.fp;
    QVERIFY(ratioWarned());
    in.mu = 2.3 * in.fp;
    QVERIFY(ratioWarned());
}

void TestPedestrianRules::physicalLimitsAreErrors_data()
{
    QTest::addColumn<QString>("input");
    for (const PedestrianInputRule& r : pedestrianInputRules())
        QTest::newRow(r.name) << QString(r.name);
}

void TestPedestrianRules::physicalLimitsAreErrors()
{
    QFETCH(QString, input);
    const PedestrianInputRule& r = *findPedestrianInputRule(input.toStdString());
    const ValueRange& p = r.physical;
    // Every limit is finite: nothing in the model divides by a value that may be ~0.
    QVERIFY(std::isfinite(p.lo) && std::isfinite(p.hi) && p.lo < p.hi);
    const double width = p.hi - p.lo;
    PedestrianInputs in = arcCsiS8();
    for (double x :
         {p.lo - 1e-6 * width, p.hi + 1e-6 * width, p.loOpen ? p.lo : p.lo - 1e-9 * width,
          p.hiOpen ? p.hi : p.hi + 1e-9 * width, std::nan("")}) {
        in.*r.member = x;
        QVERIFY2(hasLimitError(in, ImpactType::Wrap, r.name), qPrintable(QString::number(x)));
        QVERIFY_THROWS_EXCEPTION(ModelError, validatePedestrianInputs(in, ImpactType::Wrap));
    }
    for (double x : {p.lo + 1e-6 * width, p.hi - 1e-6 * width}) {
        in.*r.member = x;
        QVERIFY2(!hasLimitError(in, ImpactType::Wrap, r.name), qPrintable(QString::number(x)));
    }
    // physicalLimits() (the Monte Carlo's truncation) is the same range.
    const PhysicalLimits l = physicalLimits(r.name);
    QCOMPARE(l.lo, p.lo);
    QCOMPARE(l.hi, p.hi);
    QCOMPARE(l.loOpen, p.loOpen);
    QCOMPARE(l.hiOpen, p.hiOpen);
}

void TestPedestrianRules::tinyDragFactorIsAnError()
{
    PedestrianInputs in = arcCsiS8();
    in.fp = 1e-308;
    const Diagnostics e = pedestrianInputErrors(in, ImpactType::Wrap);
    QVERIFY(!e.empty());
    QCOMPARE(e.front().severity, Severity::Error);
    QCOMPARE(QString::fromStdString(e.front().location), QString("/pedestrian/inputs/fp"));
    try {
        evaluatePedestrianChecked(in, ImpactType::Wrap);
        QFAIL("no ModelError for fp = 1e-308");
    } catch (const ModelError& err) {
        QCOMPARE(QString::fromStdString(err.field()), QString("fp"));
        QVERIFY2(QString(err.what()).contains("positive"), err.what());
    }
    // Not a warning of the validation ranges only: the analysis refuses it.
    PedestrianCase pc;
    for (const PedestrianInputRule& r : pedestrianInputRules())
        pc.inputs[r.name].value = Quantity::fromSI(in.*r.member, r.dimension, "");
    AnalysisOptions o;
    o.stages = AnalysisStages::Forward;
    const PedestrianAnalysis a = analysePedestrian(pc, o);
    QVERIFY(a.hasErrors());
    QVERIFY(!a.outputs);
}

void TestPedestrianRules::riderVaultFixesAndIgnores()
{
    PedestrianInputs in = arcCsiS8();
    in.fp = 0.76;
    const PedestrianInputs v = applyImpactType(in, ImpactType::RiderVault);
    QCOMPARE(v.xL, 0.0);
    QCOMPARE(v.alpha, 1.0);
    QCOMPARE(v.mu, v.fp);
    QCOMPARE(v.s0, 0.0);
    QCOMPARE(v.s1, 0.0);
    // The vehicle models keep what the case says.
    QCOMPARE(applyImpactType(in, ImpactType::ForwardProjection).xL, in.xL);
    // The case needs none of the fixed or ignored inputs...
    PedestrianCase pc = riderCase();
    const PedestrianInputs m = pc.modelInputs();
    QCOMPARE(m.mu, 0.76);
    QCOMPARE(m.m, 0.0);
    for (const char* name : {"xL", "alpha", "mu", "s0", "s1"})
        QCOMPARE(inputRole(*findPedestrianInputRule(name), ImpactType::RiderVault),
                 InputRole::Fixed);
    for (const char* name : {"a0", "a2", "m", "mp"})
        QCOMPARE(inputRole(*findPedestrianInputRule(name), ImpactType::RiderVault),
                 InputRole::Ignored);
    // ... and writing the values back adds none of them.
    pc.setModelInputs(m);
    for (const char* name : {"xL", "alpha", "mu", "s0", "s1", "a0", "a2", "m", "mp", "g"})
        QVERIFY2(!pc.inputs.count(name), name);
    // The analysis says where each came from.
    AnalysisOptions o;
    o.stages = AnalysisStages::Forward;
    const PedestrianAnalysis a = analysePedestrian(riderCase(), o);
    QCOMPARE(a.inputSource("xL"), InputSource::Fixed);
    QCOMPARE(a.inputSource("m"), InputSource::Ignored);
    QCOMPARE(a.inputSource("g"), InputSource::Default);
    QCOMPARE(a.inputSource("vc0"), InputSource::Case);
    // A fixed input cannot be free in a fit or the unknown of a solve.
    PedestrianFitProblem fit;
    fit.type = ImpactType::RiderVault;
    fit.inputs = m;
    fit.free = {{"alpha", 0.8, 1.2}};
    fit.measured = {{"R", 10.0, 1.0}};
    const Diagnostics fd = checkFitProblem(fit);
    QVERIFY(!fd.empty());
    QCOMPARE(QString::fromStdString(fd.front().code), QString("pedestrian.fit.fixed_free"));
    QCOMPARE(QString::fromStdString(fd.front().location), QString("/pedestrian/fit/free/alpha"));
    PedestrianSolveProblem solve;
    solve.type = ImpactType::RiderVault;
    solve.inputs = m;
    solve.unknown = "mu";
    solve.target = "sp";
    solve.targetSI = 20.0;
    QCOMPARE(QString::fromStdString(checkSolveProblem(solve).front().code),
             QString("pedestrian.solve.fixed_unknown"));
}

void TestPedestrianRules::defaultsAndTies()
{
    PedestrianCase pc;
    const PedestrianInputs s8 = arcCsiS8();
    for (const PedestrianInputRule& r : pedestrianInputRules())
        if (std::string(r.name) != "a2" && std::string(r.name) != "g")
            pc.inputs[r.name].value = Quantity::fromSI(s8.*r.member, r.dimension, "");
    pc.inputs["a0"].value = Quantity::fromSI(0.6, Dimension::None, "");
    const PedestrianInputs in = pc.modelInputs();
    QCOMPARE(in.a2, 0.6); // a2 = a0 when absent
    QCOMPARE(in.g, kStandardGravity);
    // The same tie for the fit, the solve and the Monte Carlo.
    const auto ties = caseTies(pc);
    QCOMPARE(ties.size(), std::size_t(1));
    QCOMPARE(ties.front().first, std::string("a2"));
    QCOMPARE(ties.front().second, std::string("a0"));
    // No default tie for an a2 of the case's own, a free a2 or a solved a2.
    PedestrianCase given = pc;
    given.inputs["a2"].value = Quantity::fromSI(0.5, Dimension::None, "");
    QVERIFY(caseTies(given).empty());
    PedestrianCase free = pc;
    free.fit.emplace().free["a2"] = {Quantity::fromSI(0.3, Dimension::None, ""),
                                     Quantity::fromSI(0.9, Dimension::None, "")};
    QVERIFY(caseTies(free).empty());
    PedestrianCase solved = pc;
    solved.solve.emplace().unknown = "a2";
    QVERIFY(caseTies(solved).empty());
    // A missing required input is an Error located at it.
    PedestrianCase missing = pc;
    missing.inputs.erase("h");
    try {
        missing.modelInputs();
        QFAIL("no ModelError");
    } catch (const ModelError& e) {
        QCOMPARE(QString::fromStdString(e.diagnostic().code), QString("pedestrian.input.missing"));
        QCOMPARE(QString::fromStdString(e.diagnostic().location), QString("/pedestrian/inputs/h"));
    }
}

void TestPedestrianRules::solveBracketsAndWeights()
{
    for (const PedestrianInputRule& r : pedestrianInputRules()) {
        if (!r.solveBracket) {
            QVERIFY_THROWS_EXCEPTION(ReconstructionError, defaultSolveBracket(r.name));
            continue;
        }
        const auto [lo, hi] = defaultSolveBracket(r.name);
        QCOMPARE(lo, r.solveBracket->first);
        // A default bracket lies inside the physical range: it is never clipped.
        QVERIFY2(r.physical.contains(lo) && r.physical.contains(hi), r.name);
    }
    QCOMPARE(defaultSolveBracket("vc0").second, 100.0);
    for (const PedestrianOutputRule& o : pedestrianOutputRules())
        QCOMPARE(defaultFitWeight(o.name), o.dimension == Dimension::Time ? 10.0 : 1.0);
}

void TestPedestrianRules::measuredOutputs()
{
    const std::vector<std::string> expected{"sp", "sc", "tp", "tc", "R", "s", "d"};
    QCOMPARE(measurableOutputNames(), expected);
    QCOMPARE(measuredOutputNames(), expected);
}

QTEST_APPLESS_MAIN(TestPedestrianRules)
#include "test_pedestrianrules.moc"
