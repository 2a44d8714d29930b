// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The typed analyses (pedestrian/analysis.h, analysis/caseanalysis.h): diagnostics with their
// codes, JSON locations and quantity arguments in SI; the checks the GUI used to make alone
// (a ground impact that stops the pedestrian, evidence the model misses by more than 10 %,
// the rider vault's missing validation) now in `run`; the forward stage is the first stage
// of the full analysis; `check` refuses what `run` refuses for the case's content.
#include "analysis/caseanalysis.h"
#include "casefile/casefile.h"
#include "clirunner.h"
#include "output/diagnostictext.h"
#include "testfiles.h"
#include "units/units.h"

#include <nlohmann/json.hpp>

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace trajecta::core;
using nlohmann::json;
using trajecta::testing::runCli;

using trajecta::testing::example;
using trajecta::testing::exampleJson;

namespace {

/// S8 without its fit (each analysis then takes milliseconds).
json s8WithoutFit()
{
    json d = exampleJson("arc-csi-2017-s8.trajecta.json");
    d["pedestrian"].erase("fit");
    return d;
}

Case caseOf(const json& d)
{
    return readCase(d.dump(), "test.trajecta.json");
}

const Diagnostic* find(const Diagnostics& d, const std::string& code)
{
    for (const Diagnostic& x : d)
        if (x.code == code)
            return &x;
    return nullptr;
}

AnalysisOptions forwardOnly()
{
    AnalysisOptions o;
    o.stages = AnalysisStages::Forward;
    return o;
}

AnalysisOptions fewSamples()
{
    AnalysisOptions o;
    o.samples = 200;
    return o;
}

bool anyContains(const json& array, const std::string& text)
{
    for (const auto& s : array)
        if (s.is_string() && s.get<std::string>().find(text) != std::string::npos)
            return true;
    return false;
}

} // namespace

class TestCaseAnalysis : public QObject {
    Q_OBJECT
private slots:
    void impossibleInputIsALocatedError();
    void rangeWarningCarriesQuantities();
    void evidenceTheModelMisses();
    void groundImpactThatStops();
    void riderVaultHasNoValidationData();
    void forwardStageIsTheFirstStage();
    void fitAndSolveAreTyped();
    void everyCodeIsInTheCatalogue();
    void movedChecksAppearInRun();
    void typeOneOutsideItsDomainIsANote();
    void checkRefusesWhatRunRefuses_data();
    void checkRefusesWhatRunRefuses();
};

void TestCaseAnalysis::impossibleInputIsALocatedError()
{
    json d = s8WithoutFit();
    d["pedestrian"]["inputs"]["h"] = "-1 ft";
    const CaseAnalysis a = analyseCase(caseOf(d), fewSamples());
    QCOMPARE(a.exitStatus(), kExitImpossible);
    const Diagnostic* e = find(a.diagnostics, "pedestrian.input.negative");
    QVERIFY(e);
    QCOMPARE(e->severity, Severity::Error);
    QCOMPARE(QString::fromStdString(e->location), QString("/pedestrian/inputs/h"));
    const DiagnosticArg* v = e->arg("value");
    QVERIFY(v);
    QCOMPARE(v->kind, DiagnosticArg::Kind::Quantity);
    QCOMPARE(v->dimension, Dimension::Length);
    QCOMPARE(v->value, toSI(-1.0, "ft"));
    QVERIFY(!a.pedestrian->outputs);
    // The text follows the unit system; control flow never reads it.
    QVERIFY(QString::fromStdString(diagnosticText(*e, UnitSystem::Metric)).contains("negative"));
    QVERIFY(QString::fromStdString(diagnosticText(*e, UnitSystem::Metric)).contains("-0.305 m"));
}

void TestCaseAnalysis::rangeWarningCarriesQuantities()
{
    json d = s8WithoutFit();
    d["pedestrian"]["inputs"]["s0"] = "20 ft";
    const CaseAnalysis a = analyseCase(caseOf(d), forwardOnly());
    QCOMPARE(a.exitStatus(), kExitOk);
    const Diagnostic* w = find(a.diagnostics, "pedestrian.input.range");
    QVERIFY(w);
    QCOMPARE(w->severity, Severity::Warning);
    QCOMPARE(QString::fromStdString(w->location), QString("/pedestrian/inputs/s0"));
    QCOMPARE(w->arg("value")->value, toSI(20.0, "ft"));
    QCOMPARE(w->arg("hi")->value, toSI(14.0, "ft"));
    QCOMPARE(w->arg("hi")->dimension, Dimension::Length);
    const QString imperial = QString::fromStdString(diagnosticText(*w, UnitSystem::Imperial));
    const QString metric = QString::fromStdString(diagnosticText(*w, UnitSystem::Metric));
    QVERIFY2(imperial.contains("20 ft") && imperial.contains("14 ft"), qPrintable(imperial));
    QVERIFY2(metric.contains("6.096 m") && !metric.contains("ft"), qPrintable(metric));
}

void TestCaseAnalysis::evidenceTheModelMisses()
{
    json d = s8WithoutFit();
    const CaseAnalysis good = analyseCase(caseOf(d), forwardOnly());
    QVERIFY(!find(good.diagnostics, "pedestrian.measured.differs"));
    d["pedestrian"]["measured"]["sp"] = "150 ft";
    const CaseAnalysis a = analyseCase(caseOf(d), forwardOnly());
    const Diagnostic* w = find(a.diagnostics, "pedestrian.measured.differs");
    QVERIFY(w);
    QCOMPARE(w->severity, Severity::Warning);
    QCOMPARE(QString::fromStdString(w->location), QString("/pedestrian/measured/sp"));
    QCOMPARE(w->arg("measured")->value, toSI(150.0, "ft"));
    QCOMPARE(w->arg("model")->value, a.pedestrian->outputs->sp);
    // Within the evidence's own uncertainty it is not a finding.
    d["pedestrian"]["measured"]["sp"] = json{{"value", "150 ft"}, {"pm", "80 ft"}};
    QVERIFY(
        !find(analyseCase(caseOf(d), forwardOnly()).diagnostics, "pedestrian.measured.differs"));
}

void TestCaseAnalysis::groundImpactThatStops()
{
    json d = s8WithoutFit();
    d["pedestrian"].erase("measured");
    d["pedestrian"]["inputs"]["mu"] = 3.0;
    d["pedestrian"]["inputs"]["theta"] = "30 deg";
    d["pedestrian"]["inputs"]["h"] = "5 ft";
    const CaseAnalysis a = analyseCase(caseOf(d), forwardOnly());
    QVERIFY(a.pedestrian->outputs);
    QCOMPARE(a.pedestrian->outputs->vRx1, 0.0);
    const Diagnostic* w = find(a.diagnostics, "pedestrian.ground_impact.stops");
    QVERIFY(w);
    QVERIFY(w->arg("value")->value <= 0.0);
    QCOMPARE(w->arg("value")->dimension, Dimension::Speed);
    QVERIFY(!find(analyseCase(caseOf(s8WithoutFit()), forwardOnly()).diagnostics,
                  "pedestrian.ground_impact.stops"));
}

void TestCaseAnalysis::riderVaultHasNoValidationData()
{
    const Case c = readCaseFile(example("rider-vault-2017.trajecta.json").toStdString());
    const CaseAnalysis a = analyseCase(c, forwardOnly());
    const Diagnostic* n = find(a.diagnostics, "pedestrian.rider_vault.no_validation");
    QVERIFY(n);
    QCOMPARE(n->severity, Severity::Note);
    // The forward stage has no fit result: vc0 and fp are left to the fit.
    QVERIFY(!a.pedestrian->inputs);
    QCOMPARE(a.exitStatus(), kExitOk);
}

void TestCaseAnalysis::forwardStageIsTheFirstStage()
{
    // Nothing left out: the GUI's live evaluation equals the first stage of the full run.
    json d = exampleJson("arc-csi-2017-s8.trajecta.json");
    d["pedestrian"]["measured"]["sp"] = "90 ft";
    const Case c = caseOf(d);
    const CaseAnalysis live = analyseCase(c, forwardOnly());
    const CaseAnalysis full = analyseCase(c, fewSamples());
    QVERIFY(live.pedestrian->inputs && full.pedestrian->inputs);
    QVERIFY(live.pedestrian->outputs && full.pedestrian->outputs);
    QCOMPARE(live.pedestrian->outputs->sp, full.pedestrian->outputs->sp);
    QCOMPARE(live.pedestrian->forward, full.pedestrian->forward);
    QVERIFY(!live.pedestrian->fit->result && full.pedestrian->fit->result);
    QVERIFY(find(live.diagnostics, "pedestrian.measured.differs"));
}

void TestCaseAnalysis::fitAndSolveAreTyped()
{
    // The published rider vault: vc0 and fp left to the fit feed the forward outputs.
    const Case c = readCaseFile(example("rider-vault-2017.trajecta.json").toStdString());
    const CaseAnalysis a = analyseCase(c, fewSamples());
    const PedestrianAnalysis& p = *a.pedestrian;
    QVERIFY(p.fit && p.fit->result && p.fit->problem);
    QCOMPARE(p.fit->result->status, PedestrianFitResult::Status::Ok);
    QCOMPARE(p.inputSource("vc0"), InputSource::Fit);
    QCOMPARE(p.inputSource("fp"), InputSource::Fit);
    QCOMPARE(p.inputSource("mu"), InputSource::Fixed);
    QCOMPARE(p.inputs->vc0, p.fit->result->inputs.vc0);
    QVERIFY(std::abs(fromSI(p.inputs->vc0, "ft/s") - 53.9) < 0.05);
    QVERIFY(find(p.forward, "pedestrian.forward.from_fit"));
    QVERIFY(find(p.fit->result->diagnostics, "pedestrian.fit.lower_bound"));
    QVERIFY(p.skid && p.skid->speed);
    QCOMPARE(p.skid->source, ImpactSpeedSource::Fit);
    QVERIFY(p.skid->lowerBound);
    QCOMPARE(a.exitStatus(), kExitOk);

    // A solve that finds nothing: a Warning with its numbers, and the forward outputs need
    // the unknown, so they are an Error.
    json d = s8WithoutFit();
    d["pedestrian"]["inputs"].erase("vc0");
    d["pedestrian"]["solve"] = {{"unknown", "vc0"}, {"target", {{"sp", "5000 ft"}}}};
    const CaseAnalysis s = analyseCase(caseOf(d), fewSamples());
    const PedestrianAnalysis& ps = *s.pedestrian;
    QCOMPARE(ps.solve->result->status, PedestrianSolveResult::Status::NoRoot);
    const Diagnostic& why = *ps.solve->result->statusDiagnostic;
    QCOMPARE(QString::fromStdString(why.code), QString("pedestrian.solve.no_root"));
    QCOMPARE(why.arg("value")->value, toSI(5000.0, "ft"));
    QVERIFY(why.arg("max")->value < toSI(5000.0, "ft"));
    QVERIFY(find(ps.forward, "pedestrian.forward.no_solve_value"));
    QCOMPARE(s.exitStatus(), kExitImpossible);
}

void TestCaseAnalysis::everyCodeIsInTheCatalogue()
{
    // Every code the analyses of the examples and of the cases above emit has a template.
    std::vector<std::string> cases{"arc-csi-2017-s8.trajecta.json", "arc-csi-2017-m6.trajecta.json",
                                   "rider-vault-2017.trajecta.json"};
    for (const std::string& name : cases) {
        const Case c = readCaseFile(example(name.c_str()).toStdString());
        for (const Diagnostic& d : analyseCase(c, fewSamples()).diagnostics)
            QVERIFY2(diagnosticTemplate(d.code) != d.code, d.code.c_str());
    }
}

void TestCaseAnalysis::movedChecksAppearInRun()
{
    QTemporaryDir dir;
    json d = s8WithoutFit();
    d["pedestrian"]["measured"]["sp"] = "150 ft";
    const QString path = dir.filePath("far.trajecta.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(d.dump()));
    f.close();
    const auto r = runCli({"run", path, "--samples", "200"});
    QCOMPARE(r.exitCode, 0);
    const json out = json::parse(r.out.toStdString());
    QVERIFY2(anyContains(out["pedestrian"]["warnings"], "measured s_p = 150 ft differs from the "
                                                        "model's"),
             out["pedestrian"]["warnings"].dump().c_str());
    const auto m = runCli({"run", path, "--samples", "200", "--units", "metric"});
    const json mout = json::parse(m.out.toStdString());
    QVERIFY(anyContains(mout["pedestrian"]["warnings"], "measured s_p = 45.72 m"));
    // The rider vault's note.
    const auto v = runCli({"run", example("rider-vault-2017.trajecta.json"), "--samples", "200"});
    QVERIFY(
        anyContains(json::parse(v.out.toStdString())["pedestrian"]["notes"], "no validation data"));
}

void TestCaseAnalysis::typeOneOutsideItsDomainIsANote()
{
    // s_p = 0.1 ft is shorter than fp h (about 1.9 ft for S8): Searle 1993 has no speed
    // there. Both of its checks are left out with a note; the others stay.
    json d = exampleJson("arc-csi-2017-s8.trajecta.json");
    d["pedestrian"]["measured"]["sp"] = "0.1 ft";
    const CaseAnalysis a = analyseCase(caseOf(d), fewSamples());
    QVERIFY(a.pedestrian && a.pedestrian->typeOne);
    const auto& checks = a.pedestrian->typeOne->checks;
    QVERIFY(!checks.empty());
    for (const auto& c : checks) {
        QVERIFY2(std::isfinite(c.speed), c.key.c_str());
        QVERIFY2(c.key.rfind("searle1993", 0) != 0, c.key.c_str());
    }
    int notes = 0;
    for (const Diagnostic& n : a.pedestrian->typeOne->notes)
        if (n.code == "pedestrian.typeone.undefined") {
            ++notes;
            QCOMPARE(n.severity, Severity::Note);
            QVERIFY(n.location.rfind("/pedestrian/typeI/checks/searle1993", 0) == 0);
        }
    QCOMPARE(notes, 2);
    // Through the command line: exit 0, no internal error, no non-finite value.
    QTemporaryDir dir;
    const QString path = dir.filePath("short.trajecta.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(d.dump()));
    f.close();
    const auto run = runCli({"run", path, "--samples", "200"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY2(!run.err.contains("internal error"), run.err.constData());
    QVERIFY(run.out.contains("is left out: it needs a throw distance of at least fp h"));
}

void TestCaseAnalysis::checkRefusesWhatRunRefuses_data()
{
    QTest::addColumn<QString>("change");
    QTest::addColumn<QString>("location");
    QTest::newRow("fit without free inputs") << "free-empty"
                                             << "/pedestrian/fit/free";
    QTest::newRow("fit with empty bounds") << "bounds-empty"
                                           << "/pedestrian/fit/free/fp";
    QTest::newRow("fit without measured outputs") << "no-measured"
                                                  << "/pedestrian/measured";
    QTest::newRow("negative measured s_p") << "negative-sp"
                                           << "/pedestrian/measured/sp";
    QTest::newRow("drag factor 1e-308") << "tiny-fp"
                                        << "/pedestrian/inputs/fp";
    QTest::newRow("missing input") << "missing-h"
                                   << "/pedestrian/inputs/h";
    QTest::newRow("solve unknown fixed by the rider vault") << "vault-solve-mu"
                                                            << "/pedestrian/solve/unknown";
}

void TestCaseAnalysis::checkRefusesWhatRunRefuses()
{
    QFETCH(QString, change);
    QFETCH(QString, location);
    json d = exampleJson("arc-csi-2017-s8.trajecta.json");
    json& p = d["pedestrian"];
    if (change == "free-empty")
        p["fit"]["free"] = json::object();
    else if (change == "bounds-empty")
        p["fit"]["free"]["fp"] = {0.5, 0.5};
    else if (change == "no-measured")
        p.erase("measured");
    else if (change == "negative-sp")
        p["measured"]["sp"] = "-5 ft";
    else if (change == "tiny-fp")
        p["inputs"]["fp"] = 1e-308;
    else if (change == "missing-h")
        p["inputs"].erase("h");
    else if (change == "vault-solve-mu") {
        d = exampleJson("rider-vault-2017.trajecta.json");
        d["pedestrian"].erase("fit");
        d["pedestrian"]["inputs"]["vc0"] = "53.9 ft/s";
        d["pedestrian"]["inputs"]["fp"] = 0.76;
        d["pedestrian"]["solve"] = {{"unknown", "mu"}, {"target", {{"sp", "76 ft"}}}};
    }
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.trajecta.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(d.dump()));
    f.close();
    const auto check = runCli({"check", path});
    const auto run = runCli({"run", path, "--samples", "200"});
    QCOMPARE(check.exitCode, 3);
    QCOMPARE(run.exitCode, 3);
    const QString pointer = path + ": " + location + ": ";
    QVERIFY2(QString::fromUtf8(check.err).contains(pointer), check.err.constData());
    QVERIFY2(QString::fromUtf8(run.err).contains(pointer), run.err.constData());
    // Every line check prints, run prints too: one validation, not two.
    for (const QByteArray& line : check.err.split('\n'))
        if (!line.isEmpty())
            QVERIFY2(run.err.contains(line), line.constData());
    QVERIFY(run.out.startsWith('{')); // the other analyses are still computed
    // A refused input stops the results that depend on it: none reaches the output's
    // non-finite guard (core/output/finiteguard).
    QVERIFY2(!run.err.contains("internal error"), run.err.constData());
    QVERIFY2(!run.out.contains("internal_errors"), run.out.constData());
}

QTEST_GUILESS_MAIN(TestCaseAnalysis)
#include "test_caseanalysis.moc"
