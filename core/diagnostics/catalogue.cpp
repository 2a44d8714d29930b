// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The catalogue of every diagnostic code the core emits, with its English template. One
// table: the output module fills it in the run's units, the desktop application translates
// it (lupdate extracts TRAJECTA_TRANSLATE_NOOP under the context "Diagnostic").
// Placeholders are {name}s of the diagnostic's arguments; a quantity is shown in the
// display unit of the unit system.
// A template whose words follow a count ("1 free input", "2 free inputs") is marked with
// TRAJECTA_TRANSLATE_N_NOOP (a plural message for Qt) and has its English singular in
// diagnosticPlurals() below (diagnostics/plural.h).

#include "diagnostics/diagnostic.h"
#include "diagnostics/plural.h"

#include <cmath>

namespace trajecta::core {

const std::vector<DiagnosticTemplate>& diagnosticCatalogue()
{
    // clang-format off
    static const std::vector<DiagnosticTemplate> catalogue{
        // Add entries here as the analyses emit them; keep codes grouped by analysis.
        {"case.text", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{text}")},

        // Pedestrian: inputs and the model (pedestrian/rules.h).
        {"pedestrian.input.missing", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "input {input} ({label}) is missing; a {impact} impact needs it")},
        {"pedestrian.input.not_finite", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} ({label}) is not a finite number")},
        {"pedestrian.input.positive", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} ({label}) must be positive; found {value}")},
        {"pedestrian.input.negative", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} ({label}) must not be negative; found {value}")},
        {"pedestrian.input.minimum", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} ({label}) must be positive and at least {lo}; found {value}")},
        {"pedestrian.input.maximum", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} ({label}) must be at most {hi}; found {value}")},
        {"pedestrian.input.limit", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} ({label}) must lie between {lo} and {hi}; found {value}")},
        {"pedestrian.model.never_stops", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the pedestrian never stops: fp*cos(phi) + sin(phi) <= 0 on this downhill grade (phi = {phi}, fp = {fp})")},
        {"pedestrian.model.stops_before_separation", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the vehicle stops before separation: vc0 = {value} is below sqrt(2*a0*g*s0) = {minimum} (raise vc0 or lower a0 or s0)")},
        {"pedestrian.model.undefined", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the model is undefined at these inputs: {reason}")},
        {"pedestrian.input.range", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} = {value} is outside {basis}, {lo} to {hi}")},
        {"pedestrian.input.ratio", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "mu/fp = {ratio} is outside the published {lo} to {hi}")},
        {"pedestrian.rider_vault.lower_bound", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "vaulted rider: the speed found is a lower bound (rider contact with the motorcycle or car lowers the launch speed)")},
        {"pedestrian.rider_vault.no_validation", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "roof vaults and somersaults have no validation data; carry and fender vault are outside the model")},
        {"pedestrian.ground_impact.stops", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the ground impact stops the pedestrian along the road (v'_Rx = {value} <= 0): no slide is computed; check mu and theta")},
        {"pedestrian.measured.differs", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "measured {symbol} = {measured} differs from the model's {model} by more than 10 % and its uncertainty: the model's assumptions (one ground impact, no obstacles, planar motion) may not hold, or the inputs need a fit")},
        {"pedestrian.measured.negative", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "measured {output} = {value} is negative; a {label} is zero or more")},
        {"pedestrian.forward.tc", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "tc is computed from v''_c0, consistent with s2; the published ARC-CSI 2017 table computes it from v1 (before the momentum exchange), so its tc is longer")},
        {"pedestrian.forward.from_fit", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} is not in inputs: the forward outputs use the fit's value")},
        {"pedestrian.forward.from_solve", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} is not in inputs: the forward outputs use the solve's value")},
        {"pedestrian.forward.no_fit_value", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} is not in inputs and the fit found no value for it, so there are no forward outputs (see the fit section)")},
        {"pedestrian.forward.no_solve_value", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} is not in inputs and the solve found no value for it, so there are no forward outputs (see the solve section)")},
        {"pedestrian.error", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{text}")},
        {"pedestrian.problem.unknown_input", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "unknown input '{name}' (expected one of {known})")},
        {"pedestrian.problem.unknown_output", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "unknown output '{name}' (expected one of {known})")},
        {"pedestrian.problem.vehicle_output", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "output '{name}' describes the vehicle, which the {impact} model ignores")},
        {"pedestrian.problem.tie_self", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "input '{input}' is tied to itself")},

        // Pedestrian: the fit (pedestrian/fit.h).
        {"pedestrian.fit.no_free", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the fit needs at least one free input")},
        {"pedestrian.fit.no_measured", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the fit needs at least one measured output")},
        {"pedestrian.fit.bounds", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the bounds of free input '{input}' must be two finite values with lo < hi")},
        {"pedestrian.fit.fixed_free", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the {impact} model fixes '{input}'; it cannot be free")},
        {"pedestrian.fit.free_twice", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "input '{input}' is free twice")},
        {"pedestrian.fit.free_and_tied", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "input '{input}' is both free and tied; remove one")},
        {"pedestrian.fit.measured_not_finite", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the measured value of '{output}' is not finite")},
        {"pedestrian.fit.weight", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the weight of '{output}' must be >= 0")},
        {"pedestrian.fit.limits", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the limits of '{output}' need lo <= hi")},
        {"pedestrian.fit.cancelled", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "fit cancelled; the best point found so far is reported")},
        {"pedestrian.fit.profile_cancelled", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "cancelled while profiling; the fit itself is complete")},
        {"pedestrian.fit.undefined", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the model is undefined everywhere the search went inside the bounds")},
        {"pedestrian.fit.infeasible", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "no point inside the bounds keeps the outputs inside their limits")},
        {"pedestrian.fit.rank", TRAJECTA_TRANSLATE_N_NOOP("Diagnostic", "the Jacobian of the weighted residuals has rank {rank} for {count} free inputs: the data fix only combinations of {inputs} (a ridge of equal Q), no standard error for them")},
        {"pedestrian.fit.profile_below", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the profile of {input} reached Q = {q}, below the reported minimum: the search missed part of a ridge; add starts (samples, polish)")},
        {"pedestrian.fit.undetermined", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "not determined by the data: Q stays within {tolerance} of its minimum over {percent}% of the bounds")},
        {"pedestrian.fit.poorly_determined", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "poorly determined: +-1 standard error spans more than {percent}% of the bounds")},
        {"pedestrian.fit.no_covariance", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "not determined: no covariance (singular Jacobian)")},
        {"pedestrian.fit.at_bound", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{input} ended on a bound of its range: the data would move it further, widen the bound only with evidence")},
        {"pedestrian.fit.few_measurements", TRAJECTA_TRANSLATE_N_NOOP("Diagnostic", "{measured} measurements for {count} free inputs: the fit cannot determine them all")},
        {"pedestrian.fit.lower_bound", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "vaulted rider: the speed found is a lower bound (any rider contact with the motorcycle or car lowers the launch speed)")},
        {"pedestrian.fit.quality_units", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "Q = sum (w (u - u_data))^2 with distances in ft and times in s, as published; the same in every display unit system")},

        // Pedestrian: the solve (pedestrian/solve.h).
        {"pedestrian.solve.fixed_unknown", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the {impact} model fixes '{unknown}'; it cannot be solved for")},
        {"pedestrian.solve.no_bracket", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "input '{unknown}' has no default search range: give a bracket")},
        {"pedestrian.solve.bracket", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the bracket of '{unknown}' must be two finite values with lo < hi")},
        {"pedestrian.solve.target_not_finite", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the target value is not a finite number")},
        {"pedestrian.solve.no_root", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "no {unknown} in [{lo}, {hi}] gives {target} = {value}: there {target} ranges from {min} to {max}")},
        {"pedestrian.solve.multiple_roots", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{count} values of {unknown} give {target} = {value}, from {first} to {last}: the solution is not unique; narrow the bracket with other evidence")},
        {"pedestrian.solve.infeasible", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the model is undefined for every {unknown} in [{lo}, {hi}]: {reason}")},
        {"pedestrian.solve.outside_physical", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the bracket of {unknown} lies outside its physical range")},
        {"pedestrian.solve.below_separation", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "no vc0 in [{lo}, {hi}] is feasible: the vehicle stops before separation below vc0 = sqrt(2 a0 g s0) = {minimum}")},
        {"pedestrian.solve.restricted_separation", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "bracket [{lo}, {hi}] restricted to [{minimum}, {hi}]: the vehicle stops before separation below vc0 = sqrt(2 a0 g s0) = {minimum}")},
        {"pedestrian.solve.clipped", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "bracket [{lo}, {hi}] clipped to the physical range of {unknown}")},
        {"pedestrian.solve.feasible_part", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "bracket restricted to its feasible part [{lo}, {hi}] (elsewhere {reason})")},
        {"pedestrian.solve.feasible_parts", TRAJECTA_TRANSLATE_N_NOOP("Diagnostic", "bracket restricted to {count} feasible parts between {lo} and {hi} (elsewhere {reason})")},

        // Pedestrian: Type I checks, impact point, skid, uncertainty (pedestrian/analysis.h).
        {"pedestrian.typeone.scatter", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "Type I formulas describe the scatter of test populations, not this case: use them as a check of the Han-Brach (Type II) result")},
        {"pedestrian.typeone.undefined", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{formula} is left out: it needs a throw distance of at least fp h = {reach}, and s_p is {sp}")},
        {"pedestrian.typeone.searle_mu", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "Searle's mu is taken as the pedestrian drag factor fp; H = -h (the CG falls from the launch height h to the road)")},
        {"pedestrian.impact_point.positions", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "positions along the road from the case's reference, in the direction of travel: impact = pedestrian rest - s_p, vehicle rest = impact + s_c")},
        {"pedestrian.impact_point.momentum", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "dv_momentum = vc0 mp / (m + mp): the vehicle's speed change when the pedestrian takes up its speed (m: vehicle with occupants)")},
        {"pedestrian.impact_point.no_vehicle", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the {impact} model ignores the vehicle: no vehicle rest and no delta-V check")},
        {"pedestrian.impact_speed.no_fit_value", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the fit of vc0 found no value")},
        {"pedestrian.impact_speed.no_solve_value", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the solve of vc0 found no value")},
        {"pedestrian.impact_speed.no_inputs", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "there is no impact speed: the inputs cannot be evaluated (see the other errors)")},
        {"pedestrian.skid.formula", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "speed at the start of the skid: v^2 = v_impact^2 + 2 f g L, v_impact the impact speed vc0 (from the {source})")},
        {"pedestrian.skid.lower_bound", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "vaulted rider: the impact speed is a lower bound, so is this speed")},
        {"pedestrian.uncertainty.status", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{text}")},
        {"pedestrian.uncertainty.outside_domain", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{outside} of {samples} Monte Carlo samples fell outside the physical domain")},

        // EDR: the off-axis correction, its recorders and pulses, the Monte Carlo (edr/analysis.h).
        {"edr.method.instantaneous", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "instantaneous-collision limit: rotation during the crash pulse is neglected; a large yaw during contact makes the correction inaccurate")},
        {"edr.vehicle.macinnis", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "vehicle {vehicle}: yaw inertia from MacInnis et al. (SAE 970951), I = {coefficient} m L WB, with its +-{scatter} % scatter in the Monte Carlo")},
        {"edr.restitution.assumed", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "no restitution given: {value} assumed (closing speed at its largest)")},
        {"edr.recorder.on_r0_line", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{recorder}: the recorder is on the R0 line (|R| = 0): its reading cannot be corrected to the CG; move it off the line or use another recorder")},
        {"edr.recorder.zero_dv", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{recorder}: the corrected CG delta-V is zero: no PDOF, lever arm or closing speed")},
        {"edr.recorder.sideswipe", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{recorder}: the PDOF is perpendicular to the relative velocity (cos phi = 0): no closing speed")},
        {"edr.recorder.near_r0_line", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "|R| = {det}: the recorder is near the R0 line; errors in its delta-V are amplified by 1/|R| = {amplification} in the correction")},
        {"edr.recorder.zero_box", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "both components read below the threshold {threshold}: the recorder may be inside the zero box, where every correction yields zero")},
        {"edr.recorder.outside_outline", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the recorder position ({x}, {y}) is outside the outline of vehicle {vehicle}: check the position and the CG")},
        {"edr.recorder.crush_zone", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the recorder is nearer the impulse centroid ({toCentroid}) than the CG ({toCg}): check that it was not inside the crush zone (over-estimate, or an axis rotated by crush)")},
        {"edr.recorder.pulse_yaw", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "estimated yaw during the pulse, 1/2 |dw| t_end = {yaw}: the instantaneous-collision assumption is approximate")},
        {"edr.recorder.cos_phi", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "|cos phi| = {cosPhi}: the closing speed divides the PDOF component by it, which amplifies errors in the PDOF and the heading")},
        {"edr.pulse.enable_threshold", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the {component} record already reads {first} at its first sample ({time}): the algorithm-enable threshold may have cut the start of the pulse, so the delta-V may be under-estimated")},
        {"edr.pulse.still_rising", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the {component} delta-V is still rising at the end of the record ({time}): the recording window may be too short and the delta-V under-estimated")},
        {"edr.pulse.dip_before_end", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the {component} delta-V reaches {peak} at {peakTime}, dips to {dip} at {dipTime} and rises again until {endTime}: if the later rise is from post-impact tyre forces the crash pulse ended earlier (set pulse.end)")},
        {"edr.pulse.drift_after_end", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "after the end of the pulse the {component} delta-V dips to {dip} and then drifts upwards: post-impact tyre forces (recording window longer than the crash); the value at the end of the pulse is used")},
        {"edr.pulse.minor_changes", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the {component} reading keeps changing after the end of the pulse ({atEnd} at {endTime}, {atLast} at {lastTime}): post-impact rotation or tyre forces; the value at the end of the pulse is used")},
        {"edr.pulse.clipping", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "the {component} pulse has a flattened peak ({intervals} intervals at the largest rate, {rate}): possible clipping at the accelerometer's range, delta-V under-estimated")},
        {"edr.montecarlo.too_many", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{samples} samples is more than {max}; the Monte Carlo was skipped")},
        {"edr.montecarlo.failed", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{failed} of {samples} Monte Carlo samples fell on the R0 line, had no PDOF or had an input without a draw inside its physical limits, and were dropped")},
        {"edr.montecarlo.no_sample", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "no Monte Carlo sample passed the selection cuts")},
        // A student's work on an exercise, as its report prints it (exercise/exercise.h).
        {"exercise.work.answer", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{answer}")},
        {"exercise.work.unanswered", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "not answered")},
        {"exercise.work.unchecked", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "not checked")},
        {"exercise.work.correct", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "correct, within the tolerance of {tolerance}")},
        {"exercise.work.incorrect", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "incorrect: outside the tolerance of {tolerance}")},
        {"exercise.work.correct_relative", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "correct, within the tolerance of {percent} %")},
        {"exercise.work.incorrect_relative", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "incorrect: outside the tolerance of {percent} %")},
        {"exercise.work.expected", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{expected} (the model's answer)")},
        {"exercise.work.truth", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{truth}, measured: {source}")},
        {"exercise.work.score", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "{correct} of {tasks} correct ({checked} checked)")},
        // Free text a student's copy keeps that gives a secret away (exercise/exercise.h,
        // exerciseSecretsInText): one note for each text and secret.
        {"exercise.leak.title.hidden_input", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "title: \"{printed}\" gives away hidden input {input} (the student's copy keeps this text)")},
        {"exercise.leak.title.truth", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "title: \"{printed}\" gives away the measured truth of task {truthTask} (the student's copy keeps this text)")},
        {"exercise.leak.title.known", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "title: \"{printed}\" gives away the known true value edr.known.{known} (the student's copy keeps this text)")},
        {"exercise.leak.notes.hidden_input", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "notes: \"{printed}\" gives away hidden input {input} (the student's copy keeps this text)")},
        {"exercise.leak.notes.truth", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "notes: \"{printed}\" gives away the measured truth of task {truthTask} (the student's copy keeps this text)")},
        {"exercise.leak.notes.known", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "notes: \"{printed}\" gives away the known true value edr.known.{known} (the student's copy keeps this text)")},
        {"exercise.leak.brief.hidden_input", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "brief: \"{printed}\" gives away hidden input {input} (the student's copy keeps this text)")},
        {"exercise.leak.brief.truth", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "brief: \"{printed}\" gives away the measured truth of task {truthTask} (the student's copy keeps this text)")},
        {"exercise.leak.brief.known", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "brief: \"{printed}\" gives away the known true value edr.known.{known} (the student's copy keeps this text)")},
        {"exercise.leak.question.hidden_input", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "task {task}, question: \"{printed}\" gives away hidden input {input} (the student's copy keeps this text)")},
        {"exercise.leak.question.truth", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "task {task}, question: \"{printed}\" gives away the measured truth of task {truthTask} (the student's copy keeps this text)")},
        {"exercise.leak.question.known", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "task {task}, question: \"{printed}\" gives away the known true value edr.known.{known} (the student's copy keeps this text)")},
        {"exercise.leak.hint.hidden_input", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "task {task}, hint {hint}: \"{printed}\" gives away hidden input {input} (the student's copy keeps this text)")},
        {"exercise.leak.hint.truth", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "task {task}, hint {hint}: \"{printed}\" gives away the measured truth of task {truthTask} (the student's copy keeps this text)")},
        {"exercise.leak.hint.known", TRAJECTA_TRANSLATE_NOOP("Diagnostic", "task {task}, hint {hint}: \"{printed}\" gives away the known true value edr.known.{known} (the student's copy keeps this text)")},
    };
    // clang-format on
    return catalogue;
}

const std::vector<DiagnosticPlural>& diagnosticPlurals()
{
    // clang-format off
    static const std::vector<DiagnosticPlural> plurals{
        {"pedestrian.fit.rank", "count", "the Jacobian of the weighted residuals has rank {rank} for {count} free input: the data fix only combinations of {inputs} (a ridge of equal Q), no standard error for them"},
        {"pedestrian.fit.few_measurements", "measured", "{measured} measurement for {count} free inputs: the fit cannot determine them all"},
        {"pedestrian.solve.feasible_parts", "count", "bracket restricted to {count} feasible part between {lo} and {hi} (elsewhere {reason})"},
    };
    // clang-format on
    return plurals;
}

const DiagnosticPlural* findDiagnosticPlural(std::string_view code)
{
    for (const DiagnosticPlural& p : diagnosticPlurals())
        if (code == p.code)
            return &p;
    return nullptr;
}

long long diagnosticCount(const DiagnosticPlural& plural, const Diagnostic& d)
{
    const DiagnosticArg* a = d.arg(plural.countArg);
    return a && std::isfinite(a->value) ? std::llround(a->value) : -1;
}

std::string_view diagnosticTemplate(const Diagnostic& d)
{
    const DiagnosticPlural* p = findDiagnosticPlural(d.code);
    if (p && diagnosticCount(*p, d) == 1)
        return p->singular;
    return diagnosticTemplate(d.code);
}

} // namespace trajecta::core
