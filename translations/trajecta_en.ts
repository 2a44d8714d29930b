<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>Diagnostic</name>
    <message numerus="yes">
        <source>the Jacobian of the weighted residuals has rank {rank} for {count} free inputs: the data fix only combinations of {inputs} (a ridge of equal Q), no standard error for them</source>
        <translation>
            <numerusform>the Jacobian of the weighted residuals has rank {rank} for {count} free input: the data fix only combinations of {inputs} (a ridge of equal Q), no standard error for them</numerusform>
            <numerusform>the Jacobian of the weighted residuals has rank {rank} for {count} free inputs: the data fix only combinations of {inputs} (a ridge of equal Q), no standard error for them</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>{measured} measurements for {count} free inputs: the fit cannot determine them all</source>
        <translation>
            <numerusform>{measured} measurement for {count} free inputs: the fit cannot determine them all</numerusform>
            <numerusform>{measured} measurements for {count} free inputs: the fit cannot determine them all</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>bracket restricted to {count} feasible parts between {lo} and {hi} (elsewhere {reason})</source>
        <translation>
            <numerusform>bracket restricted to {count} feasible part between {lo} and {hi} (elsewhere {reason})</numerusform>
            <numerusform>bracket restricted to {count} feasible parts between {lo} and {hi} (elsewhere {reason})</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::render::HistogramFigure</name>
    <message numerus="yes">
        <source>%1: %n samples</source>
        <translation>
            <numerusform>%1: %n sample</numerusform>
            <numerusform>%1: %n samples</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrMonteCarloPanel</name>
    <message numerus="yes">
        <source>Sampling %n draws per recorder…</source>
        <translation>
            <numerusform>Sampling %n draw per recorder…</numerusform>
            <numerusform>Sampling %n draws per recorder…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n draws per recorder, seed as the case gives it (the command line&apos;s numbers).</source>
        <translation>
            <numerusform>%n draw per recorder, seed as the case gives it (the command line&apos;s numbers).</numerusform>
            <numerusform>%n draws per recorder, seed as the case gives it (the command line&apos;s numbers).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrSection</name>
    <message numerus="yes">
        <source>%n samples drawn, %1 accepted, %2 refused by the correction, %3 removed by the selection cuts%4.</source>
        <translation>
            <numerusform>%n sample drawn, %1 accepted, %2 refused by the correction, %3 removed by the selection cuts%4.</numerusform>
            <numerusform>%n samples drawn, %1 accepted, %2 refused by the correction, %3 removed by the selection cuts%4.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::ui::FitPanel</name>
    <message numerus="yes">
        <source>%1: Q = %2 after %n evaluations; condition number %3.</source>
        <translation>
            <numerusform>%1: Q = %2 after %n evaluation; condition number %3.</numerusform>
            <numerusform>%1: Q = %2 after %n evaluations; condition number %3.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::ui::HistogramView</name>
    <message numerus="yes">
        <source>%1 from %2 to %3: %4 of %n samples</source>
        <translation>
            <numerusform>%1 from %2 to %3: %4 of %n sample</numerusform>
            <numerusform>%1 from %2 to %3: %4 of %n samples</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::ui::PedestrianSection</name>
    <message numerus="yes">
        <source>%n samples drawn (seed %1), %2 valid, %3 outside the model&apos;s domain. 95 % confidence of the percentiles: p05 %4 – %5, p95 %6 – %7.</source>
        <translation>
            <numerusform>%n sample drawn (seed %1), %2 valid, %3 outside the model&apos;s domain. 95 % confidence of the percentiles: p05 %4 – %5, p95 %6 – %7.</numerusform>
            <numerusform>%n samples drawn (seed %1), %2 valid, %3 outside the model&apos;s domain. 95 % confidence of the percentiles: p05 %4 – %5, p95 %6 – %7.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n samples, seed %1</source>
        <translation>
            <numerusform>%n sample, seed %1</numerusform>
            <numerusform>%n samples, seed %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::ui::SolvePanel</name>
    <message numerus="yes">
        <source>
From the uncertain inputs (%n Monte Carlo samples, seed %1, %2 outside the model&apos;s domain): 5 % %3, median %4, 95 % %5.</source>
        <translation>
            <numerusform>
From the uncertain inputs (%n Monte Carlo sample, seed %1, %2 outside the model&apos;s domain): 5 % %3, median %4, 95 % %5.</numerusform>
            <numerusform>
From the uncertain inputs (%n Monte Carlo samples, seed %1, %2 outside the model&apos;s domain): 5 % %3, median %4, 95 % %5.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::ui::TaskPanel</name>
    <message numerus="yes">
        <source>%n task(s)</source>
        <translation>
            <numerusform>%n task</numerusform>
            <numerusform>%n tasks</numerusform>
        </translation>
    </message>
</context>
</TS>
