<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>AboutDialog</name>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="+68"/>
        <source>Trajecta %1</source>
        <translation>Trajecta %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Compiler: %1</source>
        <translation>Compiler: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Qt: %1 (built with %2)</source>
        <translation>Qt: %1 (erstellt mit %2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>NLopt: %1</source>
        <translation>NLopt: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eigen: %1.%2.%3</source>
        <translation>Eigen: %1.%2.%3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>nlohmann-json: %1.%2.%3</source>
        <translation>nlohmann-json: %1.%2.%3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Platform: %1, %2</source>
        <translation>Plattform: %1, %2</translation>
    </message>
    <message>
        <location line="+73"/>
        <source>Component</source>
        <translation>Komponente</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Licence</source>
        <translation>Lizenz</translation>
    </message>
</context>
<context>
    <name>Diagnostic</name>
    <message>
        <source>{answer}</source>
        <translation>{answer}</translation>
    </message>
    <message>
        <source>not answered</source>
        <translation>nicht beantwortet</translation>
    </message>
    <message>
        <source>not checked</source>
        <translation>nicht geprüft</translation>
    </message>
    <message>
        <source>correct, within the tolerance of {tolerance}</source>
        <translation>richtig, innerhalb der Toleranz von {tolerance}</translation>
    </message>
    <message>
        <source>incorrect: outside the tolerance of {tolerance}</source>
        <translation>falsch: außerhalb der Toleranz von {tolerance}</translation>
    </message>
    <message>
        <source>correct, within the tolerance of {percent} %</source>
        <translation>richtig, innerhalb der Toleranz von {percent} %</translation>
    </message>
    <message>
        <source>incorrect: outside the tolerance of {percent} %</source>
        <translation>falsch: außerhalb der Toleranz von {percent} %</translation>
    </message>
    <message>
        <source>{expected} (the model&apos;s answer)</source>
        <translation>{expected} (die Antwort des Modells)</translation>
    </message>
    <message>
        <source>{truth}, measured: {source}</source>
        <translation>{truth}, gemessen: {source}</translation>
    </message>
    <message>
        <source>{correct} of {tasks} correct ({checked} checked)</source>
        <translation>{correct} von {tasks} richtig ({checked} geprüft)</translation>
    </message>
    <message>
        <source>title: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>Titel: „{printed}“ verrät die verborgene Eingabe {input} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>title: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>Titel: „{printed}“ verrät den gemessenen wahren Wert der Aufgabe {truthTask} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>title: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>Titel: „{printed}“ verrät den bekannten wahren Wert edr.known.{known} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>notes: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>Notizen: „{printed}“ verrät die verborgene Eingabe {input} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>notes: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>Notizen: „{printed}“ verrät den gemessenen wahren Wert der Aufgabe {truthTask} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>notes: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>Notizen: „{printed}“ verrät den bekannten wahren Wert edr.known.{known} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>brief: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>Aufgabenstellung: „{printed}“ verrät die verborgene Eingabe {input} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>brief: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>Aufgabenstellung: „{printed}“ verrät den gemessenen wahren Wert der Aufgabe {truthTask} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>brief: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>Aufgabenstellung: „{printed}“ verrät den bekannten wahren Wert edr.known.{known} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>task {task}, question: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>Aufgabe {task}, Frage: „{printed}“ verrät die verborgene Eingabe {input} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>task {task}, question: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>Aufgabe {task}, Frage: „{printed}“ verrät den gemessenen wahren Wert der Aufgabe {truthTask} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>task {task}, question: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>Aufgabe {task}, Frage: „{printed}“ verrät den bekannten wahren Wert edr.known.{known} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>task {task}, hint {hint}: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>Aufgabe {task}, Hinweis {hint}: „{printed}“ verrät die verborgene Eingabe {input} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>task {task}, hint {hint}: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>Aufgabe {task}, Hinweis {hint}: „{printed}“ verrät den gemessenen wahren Wert der Aufgabe {truthTask} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <source>task {task}, hint {hint}: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>Aufgabe {task}, Hinweis {hint}: „{printed}“ verrät den bekannten wahren Wert edr.known.{known} (die Kopie für Lernende behält diesen Text)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="+16"/>
        <location line="+25"/>
        <location line="+56"/>
        <source>{text}</source>
        <translation>{text}</translation>
    </message>
    <message>
        <location line="-78"/>
        <source>input {input} ({label}) is missing; a {impact} impact needs it</source>
        <translation>Eingabe {input} ({label}) fehlt; ein Anprall der Art {impact} benötigt sie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} ({label}) is not a finite number</source>
        <translation>{input} ({label}) ist keine endliche Zahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} ({label}) must be positive; found {value}</source>
        <translation>{input} ({label}) muss positiv sein; gefunden: {value}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} ({label}) must not be negative; found {value}</source>
        <translation>{input} ({label}) darf nicht negativ sein; gefunden: {value}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} ({label}) must be positive and at least {lo}; found {value}</source>
        <translation>{input} ({label}) muss positiv und mindestens {lo} sein; gefunden: {value}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} ({label}) must be at most {hi}; found {value}</source>
        <translation>{input} ({label}) darf höchstens {hi} sein; gefunden: {value}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} ({label}) must lie between {lo} and {hi}; found {value}</source>
        <translation>{input} ({label}) muss zwischen {lo} und {hi} liegen; gefunden: {value}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the pedestrian never stops: fp*cos(phi) + sin(phi) &lt;= 0 on this downhill grade (phi = {phi}, fp = {fp})</source>
        <translation>der Fußgänger kommt nie zum Stillstand: fp*cos(phi) + sin(phi) &lt;= 0 bei diesem Gefälle (phi = {phi}, fp = {fp})</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the vehicle stops before separation: vc0 = {value} is below sqrt(2*a0*g*s0) = {minimum} (raise vc0 or lower a0 or s0)</source>
        <translation>das Fahrzeug steht vor der Trennung still: vc0 = {value} liegt unter sqrt(2*a0*g*s0) = {minimum} (vc0 erhöhen oder a0 bzw. s0 verringern)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the model is undefined at these inputs: {reason}</source>
        <translation>das Modell ist bei diesen Eingaben nicht definiert: {reason}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} = {value} is outside {basis}, {lo} to {hi}</source>
        <translation>{input} = {value} liegt außerhalb von {basis}, {lo} bis {hi}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mu/fp = {ratio} is outside the published {lo} to {hi}</source>
        <translation>mu/fp = {ratio} liegt außerhalb des veröffentlichten Bereichs {lo} bis {hi}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vaulted rider: the speed found is a lower bound (rider contact with the motorcycle or car lowers the launch speed)</source>
        <translation>überschleuderter Aufsasse: die gefundene Geschwindigkeit ist eine Untergrenze (Kontakt des Aufsassen mit Kraftrad oder Pkw verringert die Abwurfgeschwindigkeit)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roof vaults and somersaults have no validation data; carry and fender vault are outside the model</source>
        <translation>für Dachüberschlag und Salto gibt es keine Validierungsdaten; Mitnahme (Carry) und Kotflügelüberschlag liegen außerhalb des Modells</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the ground impact stops the pedestrian along the road (v&apos;_Rx = {value} &lt;= 0): no slide is computed; check mu and theta</source>
        <translation>der Bodenaufprall bringt den Fußgänger in Fahrbahnrichtung zum Stillstand (v&apos;_Rx = {value} &lt;= 0): keine Rutschphase berechnet; mu und theta prüfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>measured {symbol} = {measured} differs from the model&apos;s {model} by more than 10 % and its uncertainty: the model&apos;s assumptions (one ground impact, no obstacles, planar motion) may not hold, or the inputs need a fit</source>
        <translation>gemessenes {symbol} = {measured} weicht vom Modellwert {model} um mehr als 10 % und seine Unsicherheit ab: die Modellannahmen (ein Bodenaufprall, keine Hindernisse, ebene Bewegung) gelten möglicherweise nicht, oder die Eingaben müssen angepasst werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>measured {output} = {value} is negative; a {label} is zero or more</source>
        <translation>gemessenes {output} = {value} ist negativ; {label} ist null oder größer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>tc is computed from v&apos;&apos;_c0, consistent with s2; the published ARC-CSI 2017 table computes it from v1 (before the momentum exchange), so its tc is longer</source>
        <translation>tc wird aus v&apos;&apos;_c0 berechnet, konsistent mit s2; die veröffentlichte ARC-CSI-2017-Tabelle berechnet es aus v1 (vor dem Impulsaustausch), daher ist ihr tc länger</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} is not in inputs: the forward outputs use the fit&apos;s value</source>
        <translation>{input} steht nicht in den Eingaben: die Vorwärtsrechnung verwendet den Wert der Anpassung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} is not in inputs: the forward outputs use the solve&apos;s value</source>
        <translation>{input} steht nicht in den Eingaben: die Vorwärtsrechnung verwendet den Wert der Rückrechnung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} is not in inputs and the fit found no value for it, so there are no forward outputs (see the fit section)</source>
        <translation>{input} steht nicht in den Eingaben und die Anpassung fand keinen Wert dafür, daher gibt es keine Vorwärtsergebnisse (siehe Abschnitt Anpassung)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} is not in inputs and the solve found no value for it, so there are no forward outputs (see the solve section)</source>
        <translation>{input} steht nicht in den Eingaben und die Rückrechnung fand keinen Wert dafür, daher gibt es keine Vorwärtsergebnisse (siehe Abschnitt Rückrechnung)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>unknown input &apos;{name}&apos; (expected one of {known})</source>
        <translation>unbekannte Eingabe „{name}“ (erwartet: eine von {known})</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unknown output &apos;{name}&apos; (expected one of {known})</source>
        <translation>unbekannte Ausgabe „{name}“ (erwartet: eine von {known})</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>output &apos;{name}&apos; describes the vehicle, which the {impact} model ignores</source>
        <translation>Ausgabe „{name}“ beschreibt das Fahrzeug, das das Modell {impact} nicht berücksichtigt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>input &apos;{input}&apos; is tied to itself</source>
        <translation>Eingabe „{input}“ ist an sich selbst gekoppelt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the fit needs at least one free input</source>
        <translation>die Anpassung benötigt mindestens eine freie Eingabe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the fit needs at least one measured output</source>
        <translation>die Anpassung benötigt mindestens eine gemessene Ausgabe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the bounds of free input &apos;{input}&apos; must be two finite values with lo &lt; hi</source>
        <translation>die Grenzen der freien Eingabe „{input}“ müssen zwei endliche Werte mit lo &lt; hi sein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the {impact} model fixes &apos;{input}&apos;; it cannot be free</source>
        <translation>das Modell {impact} legt „{input}“ fest; die Eingabe kann nicht frei sein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>input &apos;{input}&apos; is free twice</source>
        <translation>Eingabe „{input}“ ist zweimal frei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>input &apos;{input}&apos; is both free and tied; remove one</source>
        <translation>Eingabe „{input}“ ist zugleich frei und gekoppelt; eines entfernen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the measured value of &apos;{output}&apos; is not finite</source>
        <translation>der Messwert von „{output}“ ist nicht endlich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the weight of &apos;{output}&apos; must be &gt;= 0</source>
        <translation>das Gewicht von „{output}“ muss &gt;= 0 sein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the limits of &apos;{output}&apos; need lo &lt;= hi</source>
        <translation>die Grenzen von „{output}“ erfordern lo &lt;= hi</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fit cancelled; the best point found so far is reported</source>
        <translation>Anpassung abgebrochen; der bisher beste Punkt wird ausgegeben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cancelled while profiling; the fit itself is complete</source>
        <translation>beim Profilieren abgebrochen; die Anpassung selbst ist vollständig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the model is undefined everywhere the search went inside the bounds</source>
        <translation>das Modell ist überall, wo die Suche innerhalb der Grenzen war, nicht definiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no point inside the bounds keeps the outputs inside their limits</source>
        <translation>kein Punkt innerhalb der Grenzen hält die Ausgaben innerhalb ihrer Schranken</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>the Jacobian of the weighted residuals has rank {rank} for {count} free inputs: the data fix only combinations of {inputs} (a ridge of equal Q), no standard error for them</source>
        <translation>
            <numerusform>die Jacobi-Matrix der gewichteten Residuen hat Rang {rank} bei {count} freien Eingabe: die Daten legen nur Kombinationen von {inputs} fest (ein Grat gleichen Q-Werts), kein Standardfehler für sie</numerusform>
            <numerusform>die Jacobi-Matrix der gewichteten Residuen hat Rang {rank} bei {count} freien Eingaben: die Daten legen nur Kombinationen von {inputs} fest (ein Grat gleichen Q-Werts), kein Standardfehler für sie</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the profile of {input} reached Q = {q}, below the reported minimum: the search missed part of a ridge; add starts (samples, polish)</source>
        <translation>das Profil von {input} erreichte Q = {q}, unter dem ausgegebenen Minimum: die Suche hat einen Teil eines Grats verfehlt; mehr Startpunkte verwenden (samples, polish)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not determined by the data: Q stays within {tolerance} of its minimum over {percent}% of the bounds</source>
        <translation>durch die Daten nicht bestimmt: Q bleibt über {percent}% des Grenzbereichs innerhalb von {tolerance} seines Minimums</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>poorly determined: +-1 standard error spans more than {percent}% of the bounds</source>
        <translation>schlecht bestimmt: ±1 Standardfehler überspannt mehr als {percent}% des Grenzbereichs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not determined: no covariance (singular Jacobian)</source>
        <translation>nicht bestimmt: keine Kovarianz (singuläre Jacobi-Matrix)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{input} ended on a bound of its range: the data would move it further, widen the bound only with evidence</source>
        <translation>{input} endete an einer Grenze seines Bereichs: die Daten würden den Wert weiter verschieben; die Grenze nur mit Belegen erweitern</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>{measured} measurements for {count} free inputs: the fit cannot determine them all</source>
        <translation>
            <numerusform>{measured} Messwert für {count} freie Eingaben: die Anpassung kann nicht alle bestimmen</numerusform>
            <numerusform>{measured} Messwerte für {count} freie Eingaben: die Anpassung kann nicht alle bestimmen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vaulted rider: the speed found is a lower bound (any rider contact with the motorcycle or car lowers the launch speed)</source>
        <translation>überschleuderter Aufsasse: die gefundene Geschwindigkeit ist eine Untergrenze (jeder Kontakt des Aufsassen mit Kraftrad oder Pkw verringert die Abwurfgeschwindigkeit)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Q = sum (w (u - u_data))^2 with distances in ft and times in s, as published; the same in every display unit system</source>
        <translation>Q = Summe (w (u - u_data))^2 mit Strecken in ft und Zeiten in s, wie veröffentlicht; gleich in jedem Anzeige-Einheitensystem</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the {impact} model fixes &apos;{unknown}&apos;; it cannot be solved for</source>
        <translation>das Modell {impact} legt „{unknown}“ fest; danach kann nicht aufgelöst werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>input &apos;{unknown}&apos; has no default search range: give a bracket</source>
        <translation>Eingabe „{unknown}“ hat keinen voreingestellten Suchbereich: ein Suchintervall angeben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the bracket of &apos;{unknown}&apos; must be two finite values with lo &lt; hi</source>
        <translation>das Suchintervall von „{unknown}“ müssen zwei endliche Werte mit lo &lt; hi sein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the target value is not a finite number</source>
        <translation>der Zielwert ist keine endliche Zahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no {unknown} in [{lo}, {hi}] gives {target} = {value}: there {target} ranges from {min} to {max}</source>
        <translation>kein {unknown} in [{lo}, {hi}] ergibt {target} = {value}: dort reicht {target} von {min} bis {max}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{count} values of {unknown} give {target} = {value}, from {first} to {last}: the solution is not unique; narrow the bracket with other evidence</source>
        <translation>{count} Werte von {unknown} ergeben {target} = {value}, von {first} bis {last}: die Lösung ist nicht eindeutig; das Suchintervall mit weiteren Befunden eingrenzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the model is undefined for every {unknown} in [{lo}, {hi}]: {reason}</source>
        <translation>das Modell ist für jedes {unknown} in [{lo}, {hi}] nicht definiert: {reason}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the bracket of {unknown} lies outside its physical range</source>
        <translation>das Suchintervall von {unknown} liegt außerhalb seines physikalischen Bereichs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no vc0 in [{lo}, {hi}] is feasible: the vehicle stops before separation below vc0 = sqrt(2 a0 g s0) = {minimum}</source>
        <translation>kein vc0 in [{lo}, {hi}] ist zulässig: unterhalb vc0 = sqrt(2 a0 g s0) = {minimum} steht das Fahrzeug vor der Trennung still</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>bracket [{lo}, {hi}] restricted to [{minimum}, {hi}]: the vehicle stops before separation below vc0 = sqrt(2 a0 g s0) = {minimum}</source>
        <translation>Suchintervall [{lo}, {hi}] auf [{minimum}, {hi}] eingeschränkt: unterhalb vc0 = sqrt(2 a0 g s0) = {minimum} steht das Fahrzeug vor der Trennung still</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>bracket [{lo}, {hi}] clipped to the physical range of {unknown}</source>
        <translation>Suchintervall [{lo}, {hi}] auf den physikalischen Bereich von {unknown} beschnitten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>bracket restricted to its feasible part [{lo}, {hi}] (elsewhere {reason})</source>
        <translation>Suchintervall auf seinen zulässigen Teil [{lo}, {hi}] eingeschränkt (sonst {reason})</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>bracket restricted to {count} feasible parts between {lo} and {hi} (elsewhere {reason})</source>
        <translation>
            <numerusform>Suchintervall auf {count} zulässigen Teil zwischen {lo} und {hi} eingeschränkt (sonst {reason})</numerusform>
            <numerusform>Suchintervall auf {count} zulässige Teile zwischen {lo} und {hi} eingeschränkt (sonst {reason})</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Type I formulas describe the scatter of test populations, not this case: use them as a check of the Han-Brach (Type II) result</source>
        <translation>Typ-I-Formeln beschreiben die Streuung von Versuchsreihen, nicht diesen Fall: nur zur Kontrolle des Han-Brach-Ergebnisses (Typ II) verwenden</translation>
    </message>
    <message>
        <source>{formula} is left out: it needs a throw distance of at least fp h = {reach}, and s_p is {sp}</source>
        <translation>{formula} entfällt: die Formel braucht eine Wurfweite von mindestens fp h = {reach}, und s_p ist {sp}</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Searle&apos;s mu is taken as the pedestrian drag factor fp; H = -h (the CG falls from the launch height h to the road)</source>
        <translation>Searles mu wird als Verzögerungsbeiwert fp des Fußgängers genommen; H = -h (der Schwerpunkt fällt von der Abwurfhöhe h auf die Fahrbahn)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>positions along the road from the case&apos;s reference, in the direction of travel: impact = pedestrian rest - s_p, vehicle rest = impact + s_c</source>
        <translation>Positionen entlang der Fahrbahn ab dem Bezugspunkt des Falls, in Fahrtrichtung: Kollision = Endlage Fußgänger - s_p, Endlage Fahrzeug = Kollision + s_c</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>dv_momentum = vc0 mp / (m + mp): the vehicle&apos;s speed change when the pedestrian takes up its speed (m: vehicle with occupants)</source>
        <translation>dv_momentum = vc0 mp / (m + mp): die Geschwindigkeitsänderung des Fahrzeugs, wenn der Fußgänger dessen Geschwindigkeit annimmt (m: Fahrzeug mit Insassen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the {impact} model ignores the vehicle: no vehicle rest and no delta-V check</source>
        <translation>das Modell {impact} berücksichtigt das Fahrzeug nicht: keine Fahrzeug-Endlage und keine Delta-V-Prüfung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the fit of vc0 found no value</source>
        <translation>die Anpassung von vc0 fand keinen Wert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the solve of vc0 found no value</source>
        <translation>die Rückrechnung von vc0 fand keinen Wert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>there is no impact speed: the inputs cannot be evaluated (see the other errors)</source>
        <translation>es gibt keine Aufprallgeschwindigkeit: die Eingaben lassen sich nicht auswerten (siehe die anderen Fehler)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>speed at the start of the skid: v^2 = v_impact^2 + 2 f g L, v_impact the impact speed vc0 (from the {source})</source>
        <translation>Geschwindigkeit bei Beginn der Bremsspur: v^2 = v_impact^2 + 2 f g L, v_impact die Aufprallgeschwindigkeit vc0 (aus {source})</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vaulted rider: the impact speed is a lower bound, so is this speed</source>
        <translation>überschleuderter Aufsasse: die Aufprallgeschwindigkeit ist eine Untergrenze, ebenso diese Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>{outside} of {samples} Monte Carlo samples fell outside the physical domain</source>
        <translation>{outside} von {samples} Monte-Carlo-Stichproben lagen außerhalb des physikalischen Bereichs</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>instantaneous-collision limit: rotation during the crash pulse is neglected; a large yaw during contact makes the correction inaccurate</source>
        <translation>Grenzfall des momentanen Stoßes: die Drehung während des Crashpulses wird vernachlässigt; ein großes Gieren während des Kontakts macht die Korrektur ungenau</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vehicle {vehicle}: yaw inertia from MacInnis et al. (SAE 970951), I = {coefficient} m L WB, with its +-{scatter} % scatter in the Monte Carlo</source>
        <translation>Fahrzeug {vehicle}: Gierträgheitsmoment nach MacInnis et al. (SAE 970951), I = {coefficient} m L WB, mit seiner Streuung von ±{scatter} % in der Monte-Carlo-Simulation</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no restitution given: {value} assumed (closing speed at its largest)</source>
        <translation>keine Stoßzahl angegeben: {value} angenommen (Annäherungsgeschwindigkeit am größten)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{recorder}: the recorder is on the R0 line (|R| = 0): its reading cannot be corrected to the CG; move it off the line or use another recorder</source>
        <translation>{recorder}: der Rekorder liegt auf der R0-Linie (|R| = 0): sein Messwert lässt sich nicht auf den Schwerpunkt korrigieren; ihn von der Linie weg verlegen oder einen anderen Rekorder verwenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{recorder}: the corrected CG delta-V is zero: no PDOF, lever arm or closing speed</source>
        <translation>{recorder}: das korrigierte Schwerpunkt-Delta-V ist null: keine Kraftrichtung (PDOF), kein Hebelarm und keine Annäherungsgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{recorder}: the PDOF is perpendicular to the relative velocity (cos phi = 0): no closing speed</source>
        <translation>{recorder}: die Kraftrichtung (PDOF) steht senkrecht auf der Relativgeschwindigkeit (cos phi = 0): keine Annäherungsgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>|R| = {det}: the recorder is near the R0 line; errors in its delta-V are amplified by 1/|R| = {amplification} in the correction</source>
        <translation>|R| = {det}: der Rekorder liegt nahe der R0-Linie; Fehler in seinem Delta-V werden in der Korrektur um 1/|R| = {amplification} verstärkt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>both components read below the threshold {threshold}: the recorder may be inside the zero box, where every correction yields zero</source>
        <translation>beide Komponenten liegen unter der Schwelle {threshold}: der Rekorder liegt möglicherweise in der Nullbox, wo jede Korrektur null ergibt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the recorder position ({x}, {y}) is outside the outline of vehicle {vehicle}: check the position and the CG</source>
        <translation>die Rekorderposition ({x}, {y}) liegt außerhalb des Umrisses von Fahrzeug {vehicle}: Position und Schwerpunkt prüfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the recorder is nearer the impulse centroid ({toCentroid}) than the CG ({toCg}): check that it was not inside the crush zone (over-estimate, or an axis rotated by crush)</source>
        <translation>der Rekorder liegt näher am Stoßpunkt ({toCentroid}) als am Schwerpunkt ({toCg}): prüfen, dass er nicht in der Deformationszone lag (Überschätzung oder durch Deformation gedrehte Achse)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>estimated yaw during the pulse, 1/2 |dw| t_end = {yaw}: the instantaneous-collision assumption is approximate</source>
        <translation>geschätztes Gieren während des Pulses, 1/2 |dw| t_end = {yaw}: die Annahme des momentanen Stoßes ist nur näherungsweise erfüllt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>|cos phi| = {cosPhi}: the closing speed divides the PDOF component by it, which amplifies errors in the PDOF and the heading</source>
        <translation>|cos phi| = {cosPhi}: die Annäherungsgeschwindigkeit teilt die PDOF-Komponente durch diesen Wert, was Fehler in Kraftrichtung und Kurswinkel verstärkt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the {component} record already reads {first} at its first sample ({time}): the algorithm-enable threshold may have cut the start of the pulse, so the delta-V may be under-estimated</source>
        <translation>die Aufzeichnung {component} zeigt schon beim ersten Abtastwert ({time}) {first}: die Auslöseschwelle des Algorithmus hat möglicherweise den Pulsbeginn abgeschnitten, das Delta-V ist dann unterschätzt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the {component} delta-V is still rising at the end of the record ({time}): the recording window may be too short and the delta-V under-estimated</source>
        <translation>das Delta-V {component} steigt am Ende der Aufzeichnung ({time}) noch an: das Aufzeichnungsfenster ist möglicherweise zu kurz und das Delta-V unterschätzt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the {component} delta-V reaches {peak} at {peakTime}, dips to {dip} at {dipTime} and rises again until {endTime}: if the later rise is from post-impact tyre forces the crash pulse ended earlier (set pulse.end)</source>
        <translation>das Delta-V {component} erreicht {peak} bei {peakTime}, fällt auf {dip} bei {dipTime} und steigt bis {endTime} wieder an: stammt der spätere Anstieg von Reifenkräften nach dem Stoß, endete der Crashpuls früher (pulse.end setzen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>after the end of the pulse the {component} delta-V dips to {dip} and then drifts upwards: post-impact tyre forces (recording window longer than the crash); the value at the end of the pulse is used</source>
        <translation>nach dem Pulsende fällt das Delta-V {component} auf {dip} und driftet dann nach oben: Reifenkräfte nach dem Stoß (Aufzeichnungsfenster länger als der Crash); der Wert am Pulsende wird verwendet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the {component} reading keeps changing after the end of the pulse ({atEnd} at {endTime}, {atLast} at {lastTime}): post-impact rotation or tyre forces; the value at the end of the pulse is used</source>
        <translation>der Messwert {component} ändert sich nach dem Pulsende weiter ({atEnd} bei {endTime}, {atLast} bei {lastTime}): Drehung oder Reifenkräfte nach dem Stoß; der Wert am Pulsende wird verwendet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the {component} pulse has a flattened peak ({intervals} intervals at the largest rate, {rate}): possible clipping at the accelerometer&apos;s range, delta-V under-estimated</source>
        <translation>der Puls {component} hat eine abgeflachte Spitze ({intervals} Intervalle mit der größten Rate, {rate}): mögliche Begrenzung am Messbereich des Beschleunigungssensors, Delta-V unterschätzt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{samples} samples is more than {max}; the Monte Carlo was skipped</source>
        <translation>{samples} Stichproben sind mehr als {max}; die Monte-Carlo-Simulation wurde übersprungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>{failed} of {samples} Monte Carlo samples fell on the R0 line, had no PDOF or had an input without a draw inside its physical limits, and were dropped</source>
        <translation>{failed} von {samples} Monte-Carlo-Stichproben lagen auf der R0-Linie, hatten keine Kraftrichtung (PDOF) oder eine Eingabe ohne Ziehung innerhalb ihrer physikalischen Grenzen und wurden verworfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no Monte Carlo sample passed the selection cuts</source>
        <translation>keine Monte-Carlo-Stichprobe hat die Auswahlkriterien erfüllt</translation>
    </message>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="+31"/>
        <source>infinity</source>
        <translation>unendlich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>-infinity</source>
        <translation>-unendlich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not a number</source>
        <translation>keine Zahl</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Note</source>
        <translation>Anmerkung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>FileSafety</name>
    <message>
        <location filename="../ui/document/filesafety.cpp" line="+74"/>
        <location line="+19"/>
        <source>Could not write %1: %2. The previous file, if any, is unchanged.</source>
        <translation>%1 konnte nicht geschrieben werden: %2. Eine vorhandene frühere Datei ist unverändert.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Could not read %1 to keep it as %2: %3</source>
        <translation>%1 konnte nicht gelesen werden, um es als %2 aufzubewahren: %3</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Could not keep the previous version of %1: %2</source>
        <translation>Die frühere Fassung von %1 konnte nicht aufbewahrt werden: %2</translation>
    </message>
</context>
<context>
    <name>FitWords</name>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="+21"/>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>, at a bound</source>
        <translation>, an einer Grenze</translation>
    </message>
</context>
<context>
    <name>QDockWidget</name>
    <message>
        <location filename="../ui/training/traininggallery.cpp" line="+115"/>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="+340"/>
        <source>Move recorder to another vehicle</source>
        <translation>Rekorder an ein anderes Fahrzeug verlegen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Change mounting</source>
        <translation>Einbaulage ändern</translation>
    </message>
    <message>
        <location line="+119"/>
        <source>Change Monte Carlo corridor</source>
        <translation>Monte-Carlo-Korridor ändern</translation>
    </message>
</context>
<context>
    <name>ExerciseLevel</name>
    <message>
        <source>introductory</source>
        <translation>Einstieg</translation>
    </message>
    <message>
        <source>intermediate</source>
        <translation>Fortgeschritten</translation>
    </message>
    <message>
        <source>advanced</source>
        <translation>Experte</translation>
    </message>
</context>
<context>
    <name>ExerciseTopic</name>
    <message>
        <source>Impact speed from throw distance</source>
        <translation>Aufprallgeschwindigkeit aus der Wurfweite</translation>
    </message>
    <message>
        <source>Speed from rest-position separation</source>
        <translation>Geschwindigkeit aus dem Abstand der Endlagen</translation>
    </message>
    <message>
        <source>Fitting to the evidence</source>
        <translation>Anpassung an die Spuren</translation>
    </message>
    <message>
        <source>Vaulted rider: a lower bound</source>
        <translation>Überschleuderter Aufsasse: eine Untergrenze</translation>
    </message>
    <message>
        <source>Type I against Type II</source>
        <translation>Typ I gegen Typ II</translation>
    </message>
    <message>
        <source>EDR: correcting to the CG</source>
        <translation>EDR: Korrektur auf den Schwerpunkt</translation>
    </message>
    <message>
        <source>EDR: closing speed</source>
        <translation>EDR: Annäherungsgeschwindigkeit</translation>
    </message>
    <message>
        <source>EDR: which recorder to trust</source>
        <translation>EDR: welchem Rekorder trauen</translation>
    </message>
    <message>
        <source>EDR: the end of the pulse</source>
        <translation>EDR: das Ende des Pulses</translation>
    </message>
    <message>
        <source>Reading an uncertainty range</source>
        <translation>Einen Unsicherheitsbereich lesen</translation>
    </message>
</context>
<context>
    <name>Quantity</name>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="+65"/>
        <source>vehicle speed at first contact</source>
        <translation>Fahrzeuggeschwindigkeit beim Erstkontakt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>vehicle deceleration during contact (g)</source>
        <translation>Fahrzeugverzögerung im Kontakt (g)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>vehicle deceleration after separation (g)</source>
        <translation>Fahrzeugverzögerung nach der Trennung (g)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>vehicle travel during contact</source>
        <translation>Fahrzeugweg im Kontakt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>vehicle travel at constant speed after separation</source>
        <translation>Fahrzeugweg mit konstanter Geschwindigkeit nach der Trennung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>pedestrian CG travel from first contact to launch</source>
        <translation>Weg des Fußgängerschwerpunkts vom Erstkontakt bis zum Abwurf</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>pedestrian CG height at launch</source>
        <translation>Schwerpunkthöhe des Fußgängers beim Abwurf</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>launch angle above the road</source>
        <translation>Abwurfwinkel über der Fahrbahn</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>pedestrian launch speed / vehicle speed</source>
        <translation>Abwurfgeschwindigkeit Fußgänger / Fahrzeuggeschwindigkeit</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>impulse ratio of the pedestrian-ground impact</source>
        <translation>Impulsverhältnis des Bodenaufpralls</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>pedestrian-road drag factor (g)</source>
        <translation>Verzögerungsbeiwert Fußgänger–Fahrbahn (g)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>road grade, positive uphill</source>
        <translation>Fahrbahnneigung, positiv bergauf</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>vehicle mass</source>
        <translation>Fahrzeugmasse</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>pedestrian mass</source>
        <translation>Masse des Fußgängers</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>gravity</source>
        <translation>Erdbeschleunigung</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>vehicle speed after the momentum exchange</source>
        <translation>Fahrzeuggeschwindigkeit nach dem Impulsaustausch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pedestrian launch speed</source>
        <translation>Abwurfgeschwindigkeit des Fußgängers</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>end of contact</source>
        <translation>Ende des Kontakts</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>flight range</source>
        <translation>Flugweite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>first ground contact</source>
        <translation>erster Bodenkontakt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>slide/tumble distance to rest</source>
        <translation>Rutsch-/Rollstrecke bis zur Endlage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>throw distance, first contact to rest</source>
        <translation>Wurfweite, Erstkontakt bis Endlage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pedestrian at rest</source>
        <translation>Fußgänger in Endlage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>end of constant-speed travel</source>
        <translation>Ende der Fahrt mit konstanter Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vehicle braking distance after separation</source>
        <translation>Bremsweg des Fahrzeugs nach der Trennung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vehicle travel, first contact to rest</source>
        <translation>Fahrzeugweg, Erstkontakt bis Endlage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vehicle at rest</source>
        <translation>Fahrzeug in Endlage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rest separation s_c - s_p</source>
        <translation>Endlagenabstand s_c - s_p</translation>
    </message>
    <message>
        <source>the vehicle&apos;s weight</source>
        <translation>das Gewicht des Fahrzeugs</translation>
    </message>
    <message>
        <source>the overall length</source>
        <translation>die Gesamtlänge</translation>
    </message>
    <message>
        <source>the wheelbase</source>
        <translation>der Radstand</translation>
    </message>
    <message>
        <source>the overall width</source>
        <translation>die Gesamtbreite</translation>
    </message>
    <message>
        <source>the yaw moment of inertia</source>
        <translation>das Gierträgheitsmoment</translation>
    </message>
    <message>
        <source>an axle weight</source>
        <translation>eine Achslast</translation>
    </message>
    <message>
        <source>the front bumper to CG distance</source>
        <translation>der Abstand von der vorderen Stoßstange zum Schwerpunkt</translation>
    </message>
    <message>
        <source>vehicle 2&apos;s heading relative to vehicle 1</source>
        <translation>die Ausrichtung von Fahrzeug 2 relativ zu Fahrzeug 1</translation>
    </message>
    <message>
        <source>the impulse centroid</source>
        <translation>der Stoßpunkt</translation>
    </message>
    <message>
        <source>the restitution</source>
        <translation>die Stoßzahl</translation>
    </message>
    <message>
        <source>the recorder position</source>
        <translation>die Position des Rekorders</translation>
    </message>
    <message>
        <source>the recorder&apos;s mounting yaw</source>
        <translation>der Einbau-Gierwinkel des Rekorders</translation>
    </message>
    <message>
        <source>the recorded delta-V</source>
        <translation>das aufgezeichnete Delta-V</translation>
    </message>
    <message>
        <source>the corridor threshold</source>
        <translation>die Schwelle des Korridors</translation>
    </message>
    <message>
        <source>the corridor offset</source>
        <translation>der Versatz des Korridors</translation>
    </message>
    <message>
        <source>the corridor&apos;s lower factor</source>
        <translation>der untere Faktor des Korridors</translation>
    </message>
    <message>
        <source>the corridor&apos;s upper factor</source>
        <translation>der obere Faktor des Korridors</translation>
    </message>
    <message>
        <source>the Monte Carlo samples</source>
        <translation>die Monte-Carlo-Stichproben</translation>
    </message>
    <message>
        <source>the Monte Carlo seed</source>
        <translation>der Monte-Carlo-Startwert</translation>
    </message>
    <message>
        <source>the histogram bins</source>
        <translation>die Histogrammklassen</translation>
    </message>
    <message>
        <source>a pulse time</source>
        <translation>ein Zeitpunkt des Pulses</translation>
    </message>
    <message>
        <source>the MacInnis yaw-inertia factor</source>
        <translation>der Gierträgheitsfaktor nach MacInnis</translation>
    </message>
</context>
<context>
    <name>QuantitySpinBox</name>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="+125"/>
        <source>Type a number (in %1) or a number with a unit.</source>
        <translation>Eine Zahl (in %1) oder eine Zahl mit Einheit eingeben.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no unit</source>
        <translation>ohne Einheit</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>“%1” is not a value here: %2</source>
        <translation>„%1“ ist hier kein gültiger Wert: %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>“%1” is outside what this field takes (%2 to %3).</source>
        <translation>„%1“ liegt außerhalb dessen, was dieses Feld annimmt (%2 bis %3).</translation>
    </message>
</context>
<context>
    <name>TableActions</name>
    <message>
        <location filename="../ui/panels/tableactions.cpp" line="+80"/>
        <location line="+6"/>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Copy (TSV)</source>
        <translation>&amp;Kopieren (TSV)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Export CSV…</source>
        <translation>Als CSV e&amp;xportieren…</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+8"/>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="+73"/>
        <source>Traffic-crash reconstruction: pedestrian throw (Han-Brach) with scene diagram and live plots.</source>
        <translation>Unfallrekonstruktion: Fußgängerwurf (Han-Brach) mit maßstäblicher Skizze und Live-Diagrammen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Case file to open (.trajecta.json). Without one, the bundled S8 example opens.</source>
        <translation>Zu öffnende Falldatei (.trajecta.json). Ohne Angabe öffnet sich das mitgelieferte Beispiel S8.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Render the main window to FILE (PNG) and quit.</source>
        <translation>Das Hauptfenster in FILE (PNG) zeichnen und beenden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Print the time from start to the first paint and quit.</source>
        <translation>Die Zeit vom Start bis zum ersten Zeichnen ausgeben und beenden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Show the case in &apos;imperial&apos; or &apos;metric&apos; units.</source>
        <translation>Den Fall in angloamerikanischen (&apos;imperial&apos;) oder metrischen (&apos;metric&apos;) Einheiten zeigen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Window size WxH.</source>
        <translation>Fenstergröße BxH (WxH).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Bring the &apos;results&apos;, &apos;fit&apos; or &apos;solve&apos; panel to the front.</source>
        <translation>Die Ansicht &apos;results&apos; (Ergebnisse), &apos;fit&apos; (Anpassung) oder &apos;solve&apos; (Rückrechnung) nach vorn holen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Run the case&apos;s fit at start (with --panel fit).</source>
        <translation>Die Anpassung des Falls beim Start ausführen (mit --panel fit).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the interface in LANGUAGE (&apos;en&apos;, &apos;de&apos; or &apos;es&apos;) for this run, whatever the settings say.</source>
        <translation>Die Oberfläche für diesen Lauf in LANGUAGE (&apos;en&apos;, &apos;de&apos; oder &apos;es&apos;) zeigen, unabhängig von den Einstellungen.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>could not open %1</source>
        <translation>%1 konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>expected results, fit or solve</source>
        <translation>erwartet: results, fit oder solve</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
</context>
<context>
    <name>trajecta::render::EdrHeatMapFigure</name>
    <message>
        <location filename="../render/edrheatmapfigure.cpp" line="+149"/>
        <source>No map to show.</source>
        <translation>Keine Karte vorhanden.</translation>
    </message>
    <message>
        <location line="+156"/>
        <source>recorder x from the CG (%1), forward →</source>
        <translation>Rekorder x ab Schwerpunkt (%1), nach vorn →</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>y (%1), right ↓</source>
        <translation>y (%1), rechts ↓</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>|Δv_%1^CG| estimated at each recorder position; reading: %2</source>
        <translation>|Δv_%1^CG| geschätzt an jeder Rekorderposition; Messwert: %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>, corrected</source>
        <translation>, korrigiert</translation>
    </message>
</context>
<context>
    <name>trajecta::render::EdrSummaryFigure</name>
    <message>
        <location filename="../render/edrsummaryfigure.cpp" line="+85"/>
        <source>|Δv| (%1)</source>
        <translation>|Δv| (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>|Δv^CG| per recorder: estimate ●, 5–95 % bar, min–max whiskers; raw reading ◇</source>
        <translation>|Δv^CG| je Rekorder: Schätzung ●, Balken 5–95 %, Antennen min–max; Rohmesswert ◇</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>reference</source>
        <translation>Referenz</translation>
    </message>
</context>
<context>
    <name>trajecta::render::HistogramFigure</name>
    <message>
        <location filename="../render/histogramfigure.cpp" line="+36"/>
        <source>Δv_x^CG</source>
        <translation>Δv_x^CG</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Δv_y^CG</source>
        <translation>Δv_y^CG</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>|Δv^CG|</source>
        <translation>|Δv^CG|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>closing speed</source>
        <translation>Annäherungsgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>samples</source>
        <translation>Stichproben</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>best</source>
        <translation>Bestwert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>p05</source>
        <translation>p05</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>p50</source>
        <translation>p50</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>p95</source>
        <translation>p95</translation>
    </message>
    <message numerus="yes">
        <location line="+34"/>
        <source>%1: %n samples</source>
        <translation>
            <numerusform>%1: %n Stichprobe</numerusform>
            <numerusform>%1: %n Stichproben</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>samples per bin</source>
        <translation>Stichproben je Klasse</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No sample to show.</source>
        <translation>Keine Stichprobe vorhanden.</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>true %1</source>
        <translation>wahrer Wert %1</translation>
    </message>
</context>
<context>
    <name>trajecta::render::SceneFigure</name>
    <message>
        <location filename="../render/scenefigure.cpp" line="+36"/>
        <source>CG in contact</source>
        <translation>Schwerpunkt im Kontakt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CG in flight</source>
        <translation>Schwerpunkt im Flug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>slide / tumble</source>
        <translation>Rutschen / Rollen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>vehicle at first contact</source>
        <translation>Fahrzeug beim Erstkontakt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>vehicle at separation</source>
        <translation>Fahrzeug bei der Trennung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>vehicle at rest</source>
        <translation>Fahrzeug in Endlage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>measured rest positions</source>
        <translation>gemessene Endlagen</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>The model cannot be evaluated: %1</source>
        <translation>Das Modell lässt sich nicht auswerten: %1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>road grade φ = %1</source>
        <translation>Fahrbahnneigung φ = %1</translation>
    </message>
    <message>
        <location line="+94"/>
        <source>launch</source>
        <translation>Abwurf</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>landing</source>
        <translation>Landung</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rest</source>
        <translation>Endlage</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>measured rest</source>
        <translation>gemessene Endlage</translation>
    </message>
</context>
<context>
    <name>trajecta::render::ThrowPlotFigure</name>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="+37"/>
        <source>Wood min</source>
        <translation>Wood min</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Wood mean</source>
        <translation>Wood Mittel</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Wood max</source>
        <translation>Wood max</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Searle min</source>
        <translation>Searle min</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Searle max</source>
        <translation>Searle max</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Throw distance vs impact speed</source>
        <translation>Wurfweite über Aufprallgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Han-Brach 5–95 % band</source>
        <translation>Han-Brach-Band 5–95 %</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Han-Brach</source>
        <translation>Han-Brach</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>solved v_c0</source>
        <translation>zurückgerechnetes v_c0</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>current v_c0</source>
        <translation>aktuelles v_c0</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>measured s_p</source>
        <translation>gemessenes s_p</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>impact speed v_c0 (%1)</source>
        <translation>Aufprallgeschwindigkeit v_c0 (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>throw distance s_p (%1)</source>
        <translation>Wurfweite s_p (%1)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The model cannot be evaluated: %1</source>
        <translation>Das Modell lässt sich nicht auswerten: %1</translation>
    </message>
    <message>
        <source>Wood min / max</source>
        <translation>Wood min. / max.</translation>
    </message>
    <message>
        <source>Searle min / max</source>
        <translation>Searle min. / max.</translation>
    </message>
</context>
<context>
    <name>trajecta::render::TimePlotFigure</name>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="+21"/>
        <source>Pedestrian and vehicle vs time</source>
        <translation>Fußgänger und Fahrzeug über der Zeit</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>pedestrian x</source>
        <translation>Fußgänger x</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>vehicle front</source>
        <translation>Fahrzeugfront</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>CG height</source>
        <translation>Schwerpunkthöhe</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>time from first contact (s)</source>
        <translation>Zeit ab Erstkontakt (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>distance along the road (%1)</source>
        <translation>Weg entlang der Fahrbahn (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CG height (%1)</source>
        <translation>Schwerpunkthöhe (%1)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The model cannot be evaluated: %1</source>
        <translation>Das Modell lässt sich nicht auswerten: %1</translation>
    </message>
</context>
<context>
    <name>trajecta::render::TornadoFigure</name>
    <message>
        <location filename="../render/tornadofigure.cpp" line="+99"/>
        <source>No input carries an uncertainty.</source>
        <translation>Keine Eingabe hat eine Unsicherheit.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>undefined: %1</source>
        <translation>nicht definiert: %1</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>best estimate %1</source>
        <translation>Bestschätzung %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>input at its low end</source>
        <translation>Eingabe am unteren Ende</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>input at its high end</source>
        <translation>Eingabe am oberen Ende</translation>
    </message>
</context>
<context>
    <name>trajecta::render::VehicleDiagramFigure</name>
    <message>
        <source>Vehicle %1</source>
        <translation>Fahrzeug %1</translation>
    </message>
    <message>
        <location filename="../render/vehiclediagramfigure.cpp" line="+176"/>
        <source>R0 line</source>
        <translation>R0-Linie</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>R0 point</source>
        <translation>R0-Punkt</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>Vehicle to scale, SAE axes (x forward, y right)</source>
        <translation>Fahrzeug maßstäblich, SAE-Achsen (x nach vorn, y nach rechts)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 to scale, SAE axes (x forward, y right)</source>
        <translation>%1 maßstäblich, SAE-Achsen (x nach vorn, y nach rechts)</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::AboutDialog</name>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="+11"/>
        <source>About Trajecta</source>
        <translation>Über Trajecta</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Traffic-crash reconstruction: pedestrian throw with the Han-Brach model and the off-axis correction of event data recorder delta-V.</source>
        <translation>Unfallrekonstruktion: Fußgängerwurf mit dem Han-Brach-Modell und Off-Axis-Korrektur des Delta-V aus dem Unfalldatenspeicher (EDR).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Trajecta is free software: you can redistribute it and/or modify it under the terms of the GNU General Public License as published by the Free Software Foundation, either version 3 of the License, or (at your option) any later version (GPL-3.0-or-later).</source>
        <translation>Trajecta ist freie Software: Sie können sie unter den Bedingungen der GNU General Public License, wie von der Free Software Foundation veröffentlicht, weitergeben und/oder ändern, entweder gemäß Version 3 der Lizenz oder (nach Ihrer Wahl) jeder späteren Version (GPL-3.0-or-later).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>It is distributed in the hope that it will be useful, but WITHOUT ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE. See the licence for details.</source>
        <translation>Sie wird in der Hoffnung verbreitet, dass sie nützlich ist, aber OHNE JEDE GEWÄHRLEISTUNG; sogar ohne die implizite Gewährleistung der MARKTREIFE oder der EIGNUNG FÜR EINEN BESTIMMTEN ZWECK. Einzelheiten stehen in der Lizenz.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Show &amp;Licence…</source>
        <translation>&amp;Lizenz anzeigen…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;About</source>
        <translation>Ü&amp;ber</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Build</source>
        <translation>&amp;Erstellung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Trajecta is built with these components:</source>
        <translation>Trajecta ist mit diesen Komponenten erstellt:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Components</source>
        <translation>&amp;Komponenten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The methods are those of these publications; the manual (docs/) gives the equations and their limits.</source>
        <translation>Die Methoden stammen aus diesen Veröffentlichungen; das Handbuch (docs/) nennt die Gleichungen und ihre Grenzen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Methods</source>
        <translation>&amp;Methoden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Licence: GPL-3.0-or-later</source>
        <translation>Lizenz: GPL-3.0-or-later</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::Autosave</name>
    <message>
        <location filename="../ui/document/autosave.cpp" line="+122"/>
        <source>Could not create the autosave folder %1.</source>
        <translation>Der Ordner für automatische Sicherungen %1 konnte nicht angelegt werden.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Could not lock the autosave file %1.</source>
        <translation>Die Sicherungsdatei %1 konnte nicht gesperrt werden.</translation>
    </message>
    <message>
        <location line="+82"/>
        <source>%1 is not a readable recovery file.</source>
        <translation>%1 ist keine lesbare Wiederherstellungsdatei.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::CaseDocument</name>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="+81"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Untitled case</source>
        <translation>Unbenannter Fall</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+18"/>
        <source>%1 holds neither a pedestrian nor an EDR analysis.</source>
        <translation>%1 enthält weder eine Fußgänger- noch eine EDR-Analyse.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Could not save %1: %2</source>
        <translation>%1 konnte nicht gespeichert werden: %2</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>recovered case</source>
        <translation>wiederhergestellter Fall</translation>
    </message>
    <message>
        <location line="+111"/>
        <source>the case leaves inputs to its fit or solve: run the fit or the solve for the forward outputs</source>
        <translation>der Fall überlässt Eingaben seiner Anpassung oder Rückrechnung: für die Vorwärtsergebnisse die Anpassung oder die Rückrechnung ausführen</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Change uncertainty of %1</source>
        <translation>Unsicherheit von %1 ändern</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Change measured %1</source>
        <translation>Gemessenes %1 ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove measured %1</source>
        <translation>Gemessenes %1 entfernen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Change impact type</source>
        <translation>Anprallart ändern</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Change fit settings</source>
        <translation>Einstellungen der Anpassung ändern</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Change solve settings</source>
        <translation>Einstellungen der Rückrechnung ändern</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Change point-of-impact settings</source>
        <translation>Einstellungen zum Kollisionsort ändern</translation>
    </message>
    <message>
        <location line="+151"/>
        <source>Untitled EDR case</source>
        <translation>Unbenannter EDR-Fall</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Edit case details</source>
        <translation>Falldaten bearbeiten</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrEditorPanel</name>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="-377"/>
        <source>Vehicle to edit</source>
        <translation>Zu bearbeitendes Fahrzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recorder to edit</source>
        <translation>Zu bearbeitender Rekorder</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Recorder name</source>
        <translation>Name des Rekorders</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vehicle 1</source>
        <translation>Fahrzeug 1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Vehicle 2</source>
        <translation>Fahrzeug 2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>upside down (lateral axis reversed)</source>
        <translation>kopfüber (Querachse umgekehrt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>In</source>
        <translation>In</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mounting</source>
        <translation>Einbaulage</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+5"/>
        <source>Monte Carlo samples</source>
        <translation>Monte-Carlo-Stichproben</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Monte Carlo seed</source>
        <translation>Monte-Carlo-Startwert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sample the recorder corridor</source>
        <translation>Rekorderkorridor mitziehen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Change the uncertainty of %1</source>
        <translation>Unsicherheit von %1 ändern</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Give %1</source>
        <translation>%1 angeben</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 %2; the case keeps its value.</source>
        <translation>%1 %2; der Fall behält seinen Wert.</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>weight or mass</source>
        <translation>Gewicht oder Masse</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>overall length</source>
        <translation>Gesamtlänge</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>wheelbase</source>
        <translation>Radstand</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>overall width (outline of maps and diagrams)</source>
        <translation>Gesamtbreite (Umriss in Karten und Skizzen)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>yaw inertia (absent: the MacInnis estimate)</source>
        <translation>Gierträgheitsmoment (fehlt: Schätzung nach MacInnis)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>impulse centroid, forward of the CG</source>
        <translation>Stoßpunkt, vor dem Schwerpunkt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>impulse centroid, right of the CG</source>
        <translation>Stoßpunkt, rechts vom Schwerpunkt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>heading relative to vehicle 1</source>
        <translation>Ausrichtung relativ zu Fahrzeug 1</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>position, forward of the CG</source>
        <translation>Position, vor dem Schwerpunkt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>position, right of the CG</source>
        <translation>Position, rechts vom Schwerpunkt</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>mounting yaw of its longitudinal axis</source>
        <translation>Einbau-Gierwinkel seiner Längsachse</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>reading, its longitudinal axis</source>
        <translation>Messwert, seine Längsachse</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>reading, its lateral axis</source>
        <translation>Messwert, seine Querachse</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+235"/>
        <source>Import Pulse…</source>
        <translation>Puls importieren…</translation>
    </message>
    <message>
        <location line="-233"/>
        <source>Use the Delta-V Values</source>
        <translation>Die Delta-V-Werte verwenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add Recorder</source>
        <translation>Rekorder hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove Recorder</source>
        <translation>Rekorder entfernen</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Use the delta-V values</source>
        <translation>Die Delta-V-Werte verwenden</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Rename recorder</source>
        <translation>Rekorder umbenennen</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Add recorder</source>
        <translation>Rekorder hinzufügen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Remove recorder</source>
        <translation>Rekorder entfernen</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>restitution along the PDOF (absent: 0)</source>
        <translation>Stoßzahl entlang der Kraftrichtung (PDOF) (fehlt: 0)</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>recording threshold (absent: 4.4 kph)</source>
        <translation>Aufzeichnungsschwelle (fehlt: 4,4 km/h)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>offset above the threshold (absent: 2.9 kph)</source>
        <translation>Versatz über der Schwelle (fehlt: 2,9 km/h)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>corridor lower factor (absent: 0.90)</source>
        <translation>unterer Korridorfaktor (fehlt: 0,90)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>corridor upper factor (absent: 1.17)</source>
        <translation>oberer Korridorfaktor (fehlt: 1,17)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Change Monte Carlo samples</source>
        <translation>Monte-Carlo-Stichproben ändern</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Change Monte Carlo seed</source>
        <translation>Monte-Carlo-Startwert ändern</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Vehicle %1: %2</source>
        <translation>Fahrzeug %1: %2</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Replace Pulse…</source>
        <translation>Puls ersetzen…</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrMapsPanel</name>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="+31"/>
        <source>Map scenario</source>
        <translation>Szenario der Karte</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recorder model</source>
        <translation>Rekordermodell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reading exact</source>
        <translation>Messwert exakt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Threshold and offset</source>
        <translation>Schwelle und Versatz</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Corridor upper bound</source>
        <translation>Obere Korridorgrenze</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Longitudinal only</source>
        <translation>Nur längs</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Corrections</source>
        <translation>Korrekturen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Undo the modelled offset or corridor before the correction</source>
        <translation>Modellierten Versatz oder Korridor vor der Korrektur rückgängig machen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Custom PDOF</source>
        <translation>Eigene Kraftrichtung (PDOF)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Custom |Δv^CG|</source>
        <translation>Eigenes |Δv^CG|</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Truth:</source>
        <translation>Wahrer Wert:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>|Δv^CG|</source>
        <translation>|Δv^CG|</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reading:</source>
        <translation>Messwert:</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>%1&apos;s estimate</source>
        <translation>Schätzung von %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Preset %1</source>
        <translation>Vorgabe %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Custom PDOF and magnitude</source>
        <translation>Eigene Kraftrichtung und eigener Betrag</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1 has no estimate to map (%2): pick another truth.</source>
        <translation>%1 hat keine Schätzung für die Karte (%2): einen anderen wahren Wert wählen.</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>The case has no EDR section.</source>
        <translation>Der Fall hat keinen EDR-Abschnitt.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Vehicle %1 has no width: the map assumes half its length.</source>
        <translation>Fahrzeug %1 hat keine Breite: die Karte nimmt die halbe Länge an.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrMonteCarloPanel</name>
    <message>
        <source>Exercise: run the Monte Carlo (or compute the results) to see the recorders&apos; estimates.</source>
        <translation>Übung: Starten Sie die Monte-Carlo-Simulation (oder berechnen Sie die Ergebnisse), um die Schätzungen der Rekorder zu sehen.</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="+50"/>
        <source>Run Monte Carlo</source>
        <translation>Monte-Carlo-Simulation starten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Not run: the ranges need the Monte Carlo.</source>
        <translation>Nicht ausgeführt: die Bereiche erfordern die Monte-Carlo-Simulation.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recorder of the histograms</source>
        <translation>Rekorder der Histogramme</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>True Δv_x^CG</source>
        <translation>Wahres Δv_x^CG</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>True Δv_y^CG</source>
        <translation>Wahres Δv_y^CG</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>True closing speed</source>
        <translation>Wahre Annäherungsgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Reference |Δv^CG|</source>
        <translation>Referenz |Δv^CG|</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Histograms of</source>
        <translation>Histogramme von</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The case changed since the last run: run the Monte Carlo again for its ranges.</source>
        <translation>Der Fall hat sich seit dem letzten Lauf geändert: für seine Bereiche die Monte-Carlo-Simulation erneut ausführen.</translation>
    </message>
    <message numerus="yes">
        <location line="+49"/>
        <source>Sampling %n draws per recorder…</source>
        <translation>
            <numerusform>Ziehe %n Stichprobe je Rekorder…</numerusform>
            <numerusform>Ziehe %n Stichproben je Rekorder…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+69"/>
        <source>%n draws per recorder, seed as the case gives it (the command line&apos;s numbers).</source>
        <translation>
            <numerusform>%n Stichprobe je Rekorder, Startwert wie im Fall angegeben (die Zahlen der Kommandozeile).</numerusform>
            <numerusform>%n Stichproben je Rekorder, Startwert wie im Fall angegeben (die Zahlen der Kommandozeile).</numerusform>
        </translation>
    </message>
    <message>
        <location line="-11"/>
        <source>Cancelled: no ranges.</source>
        <translation>Abgebrochen: keine Bereiche.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The case changed during the run: run the Monte Carlo again.</source>
        <translation>Der Fall hat sich während des Laufs geändert: die Monte-Carlo-Simulation erneut ausführen.</translation>
    </message>
    <message>
        <source>Vehicle 1&apos;s, at its CG: marked on the histograms of vehicle 1&apos;s recorders. Saved in the case.</source>
        <translation>Von Fahrzeug 1, an seinem Schwerpunkt: markiert in den Histogrammen der Rekorder von Fahrzeug 1. Wird im Fall gespeichert.</translation>
    </message>
    <message>
        <source>Edit known true values</source>
        <translation>Bekannte wahre Werte bearbeiten</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrResultsPanel</name>
    <message>
        <source>Exercise: the results are not shown until you compute them. Set up the recorders and vehicles, then compute.</source>
        <translation>Übung: Die Ergebnisse erscheinen erst, wenn Sie sie berechnen. Richten Sie Rekorder und Fahrzeuge ein, dann berechnen Sie.</translation>
    </message>
    <message>
        <source>Compute Results</source>
        <translation>Ergebnisse berechnen</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="+35"/>
        <source>EDR results per recorder</source>
        <translation>EDR-Ergebnisse je Rekorder</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>EDR warnings</source>
        <translation>EDR-Warnungen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Warnings and notes (as trajecta-cli run reports them)</source>
        <translation>Warnungen und Hinweise (wie trajecta-cli run sie meldet)</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>not run</source>
        <translation>offen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 to %2</source>
        <translation>%1 bis %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Vehicle</source>
        <translation>Fahrzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reading, recorder axes</source>
        <translation>Messwert, Rekorderachsen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reading, vehicle axes</source>
        <translation>Messwert, Fahrzeugachsen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>End of pulse</source>
        <translation>Pulsende</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(delta-V given)</source>
        <translation>(nur Δv)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>R = [a b; c d]</source>
        <translation>R = [a b; c d]</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>|R|</source>
        <translation>|R|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Δv^CG (x, y)</source>
        <translation>Δv^CG (x, y)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>none: on the R0 line</source>
        <translation>keine: auf der R0-Linie</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>|Δv^CG|</source>
        <translation>|Δv^CG|</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Δω</source>
        <translation>Δω</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Lever arm h</source>
        <translation>Hebelarm h</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>γ</source>
        <translation>γ</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Closing speed</source>
        <translation>Annäherungs­geschwindigkeit</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Δv_x^CG, 5-95 %</source>
        <translation>Δv_x^CG, 5–95 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Δv_y^CG, 5-95 %</source>
        <translation>Δv_y^CG, 5–95 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Closing speed, 5-95 %</source>
        <translation>Annäherungs­geschwindigkeit, 5–95 %</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 %2 at %3</source>
        <translation>%1 %2 bei %3</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>No warnings.</source>
        <translation>Keine Warnungen.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrSection</name>
    <message>
        <source>Vehicle %1</source>
        <translation>Fahrzeug %1</translation>
    </message>
    <message>
        <source>vehicle %1</source>
        <translation>Fahrzeug %1</translation>
    </message>
    <message>
        <source>Vehicle %1, %2</source>
        <translation>Fahrzeug %1, %2</translation>
    </message>
    <message>
        <source>vehicle %1, %2</source>
        <translation>Fahrzeug %1, %2</translation>
    </message>
    <message>
        <source>Figure %1. %2 to scale in SAE axes (x forward, y right): outline and axles; plus: the CG; diamond and arrow: the impulse centroid and the direction of the estimated CG delta-V (PDOF); each recorder with its longitudinal axis as mounted and its zero box (dashed); solid line: the R0 line, where no correction exists; cross: the R0 point.</source>
        <translation>Abbildung %1. %2 maßstäblich in SAE-Achsen (x nach vorn, y nach rechts): Umriss und Achsen; Plus: der Schwerpunkt; Raute und Pfeil: der Stoßpunkt und die Richtung des geschätzten Schwerpunkt-Delta-V (PDOF); jeder Rekorder mit seiner Längsachse wie eingebaut und seiner Nullbox (gestrichelt); durchgezogene Linie: die R0-Linie, auf der keine Korrektur existiert; Kreuz: der R0-Punkt.</translation>
    </message>
    <message>
        <source>All recorders</source>
        <translation>Alle Rekorder</translation>
    </message>
    <message>
        <source>Figure %1. |CG delta-V| of each recorder&apos;s vehicle as corrected from that recorder: the best estimate (dot), the Monte Carlo&apos;s 5th to 95th percentile (bar) and its minimum and maximum (whiskers) where it ran, and the module&apos;s raw reading |Δv^A| before the correction (diamond).</source>
        <translation>Abbildung %1. |Schwerpunkt-Delta-V| des Fahrzeugs jedes Rekorders, aus diesem Rekorder korrigiert: der beste Schätzwert (Punkt), das 5. bis 95. Perzentil der Monte-Carlo-Simulation (Balken) und ihr Minimum und Maximum (Antennen), wo sie lief, und der Rohwert des Moduls |Δv^A| vor der Korrektur (Raute).</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="+94"/>
        <location line="+115"/>
        <source>Not computed: the analysis shown does not cover the EDR section.</source>
        <translation>Nicht berechnet: die gezeigte Analyse umfasst den EDR-Abschnitt nicht.</translation>
    </message>
    <message>
        <location line="-111"/>
        <source>Recorder</source>
        <translation>Rekorder</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 (vehicle %2)</source>
        <translation>%1 (Fahrzeug %2)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Closing speed from recorders %1 and %2: %3 (along the PDOF %4).</source>
        <translation>Annäherungsgeschwindigkeit aus den Rekordern %1 und %2: %3 (entlang der Kraftrichtung %4).</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>recorder %1: %2</source>
        <translation>Rekorder %1: %2</translation>
    </message>
    <message>
        <location line="+87"/>
        <source>EDR delta-V: off-axis correction</source>
        <translation>EDR-Delta-V: Off-Axis-Korrektur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A recorder away from the centre of gravity measures the CG delta-V changed by the vehicle&apos;s rotation; the correction inverts that relation (R matrix) for each recorder.</source>
        <translation>Ein Rekorder außerhalb des Schwerpunkts misst das Schwerpunkt-Delta-V, verändert durch die Drehung des Fahrzeugs; die Korrektur kehrt diese Beziehung (R-Matrix) für jeden Rekorder um.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>B. Scurlock, A. Rich, K. Poe, &quot;Corrections to Off-Axis Δv Measurements from Event Data Recorders&quot;, 2019.</source>
        <translation>B. Scurlock, A. Rich, K. Poe, &quot;Corrections to Off-Axis Δv Measurements from Event Data Recorders&quot;, 2019.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Vehicles</source>
        <translation>Fahrzeuge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Input</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Vehicle 1</source>
        <translation>Fahrzeug 1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Vehicle 2</source>
        <translation>Fahrzeug 2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mass</source>
        <translation>Masse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length, wheelbase</source>
        <translation>Länge, Radstand</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not given</source>
        <translation>nicht angegeben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Yaw inertia</source>
        <translation>Gierträgheitsmoment</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>(MacInnis et al., SAE 970951)</source>
        <translation>(MacInnis et al., SAE 970951)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Impulse centroid r (x, y)</source>
        <translation>Stoßpunkt r (x, y)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Heading relative to vehicle 1</source>
        <translation>Ausrichtung relativ zu Fahrzeug 1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Restitution</source>
        <translation>Stoßzahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>0 (not given)</source>
        <translation>0 (nicht angegeben)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Position rᴬ from the CG (x, y)</source>
        <translation>Position rᴬ ab Schwerpunkt (x, y)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reading, recorder axes (long., lat.)</source>
        <translation>Messwert, Rekorderachsen (längs, quer)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reading, vehicle axes (x, y)</source>
        <translation>Messwert, Fahrzeugachsen (x, y)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>End of the crash pulse</source>
        <translation>Ende des Crashpulses</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>R matrix [[a, b], [c, d]]</source>
        <translation>R-Matrix [[a, b], [c, d]]</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>|R|</source>
        <translation>|R|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CG delta-V, vehicle %1 (x, y)</source>
        <translation>Schwerpunkt-Delta-V, Fahrzeug %1 (x, y)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>|CG delta-V|, vehicle %1</source>
        <translation>|Schwerpunkt-Delta-V|, Fahrzeug %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CG delta-V, vehicle %1 by momentum (x, y)</source>
        <translation>Schwerpunkt-Delta-V, Fahrzeug %1 aus Impulssatz (x, y)</translation>
    </message>
    <message numerus="yes">
        <location line="+54"/>
        <source>%n samples drawn, %1 accepted, %2 refused by the correction, %3 removed by the selection cuts%4.</source>
        <translation>
            <numerusform>%n Stichprobe gezogen, %1 angenommen, %2 von der Korrektur zurückgewiesen, %3 durch die Auswahlkriterien entfernt%4.</numerusform>
            <numerusform>%n Stichproben gezogen, %1 angenommen, %2 von der Korrektur zurückgewiesen, %3 durch die Auswahlkriterien entfernt%4.</numerusform>
        </translation>
    </message>
    <message>
        <location line="-255"/>
        <location line="+202"/>
        <location line="+36"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location line="-34"/>
        <source>Δω, vehicle %1</source>
        <translation>Δω, Fahrzeug %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lever arm h, vehicle %1</source>
        <translation>Hebelarm h, Fahrzeug %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>γ, vehicle %1</source>
        <translation>γ, Fahrzeug %1</translation>
    </message>
    <message>
        <location line="-207"/>
        <location line="+209"/>
        <location line="+30"/>
        <location line="+39"/>
        <source>Closing speed</source>
        <translation>Annäherungsgeschwindigkeit</translation>
    </message>
    <message>
        <location line="-289"/>
        <source>%1 (p05 – p95: %2 – %3)</source>
        <translation>%1 (p05 – p95: %2 – %3)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>EDR delta-V, corrected to the centre of gravity</source>
        <translation>EDR-Delta-V, auf den Schwerpunkt korrigiert</translation>
    </message>
    <message>
        <location line="+222"/>
        <source>Recorder %1 (vehicle %2)</source>
        <translation>Rekorder %1 (Fahrzeug %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Monte Carlo</source>
        <translation>Monte-Carlo-Simulation</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Best</source>
        <translation>Bestwert</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p05</source>
        <translation>p05</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p50</source>
        <translation>p50</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p95</source>
        <translation>p95</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>CG delta-V x</source>
        <translation>Schwerpunkt-Delta-V x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CG delta-V y</source>
        <translation>Schwerpunkt-Delta-V y</translation>
    </message>
    <message>
        <location line="-236"/>
        <location line="+237"/>
        <source>|CG delta-V|</source>
        <translation>|Schwerpunkt-Delta-V|</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>; the recorder corridor is sampled</source>
        <translation>; der Rekorderkorridor wird mitgezogen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Figure %1. Monte Carlo of recorder %2: distributions of Δv_x^CG, Δv_y^CG and the closing speed, with the best estimate, the 5th, 50th and 95th percentiles and the range.</source>
        <translation>Abbildung %1. Monte-Carlo-Simulation von Rekorder %2: Verteilungen von Δv_x^CG, Δv_y^CG und der Annäherungsgeschwindigkeit mit Bestschätzung, 5., 50. und 95. Perzentil und Spannweite.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Closing speed from both vehicles&apos; recorders</source>
        <translation>Annäherungsgeschwindigkeit aus den Rekordern beider Fahrzeuge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recorders</source>
        <translation>Rekorder</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Along the PDOF</source>
        <translation>Entlang der Kraftrichtung (PDOF)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Momentum ratio m1|Δv1| / m2|Δv2|</source>
        <translation>Impulsverhältnis m1|Δv1| / m2|Δv2|</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>No map for vehicle %1: %2</source>
        <translation>Keine Karte für Fahrzeug %1: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Figure %1. |Δv_y^CG estimate| over candidate recorder positions on %2, for the CG delta-V corrected from recorder %3 at the impulse centroid, recorded through the threshold-offset model; grey: no estimate. Solid line: R0 line (no correction exists); cross: R0 point; dotted lines: zero corridors; dashed box: zero box; diamond and arrow: impulse centroid and the direction of the CG delta-V; plus: the CG; dots: the case&apos;s recorders.</source>
        <translation>Abbildung %1. |Δv_y^CG-Schätzung| über möglichen Rekorderpositionen an %2, für das von Rekorder %3 korrigierte Schwerpunkt-Delta-V am Stoßpunkt, aufgezeichnet über das Schwellen-Offset-Modell; grau: keine Schätzung. Durchgezogene Linie: R0-Linie (keine Korrektur möglich); Kreuz: R0-Punkt; gepunktete Linien: Nullkorridore; gestrichelter Kasten: Nullbox; Raute und Pfeil: Stoßpunkt und Richtung des Schwerpunkt-Delta-V; Plus: der Schwerpunkt; Punkte: die Rekorder des Falls.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Warnings</source>
        <translation>Warnungen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>None beyond the recorders&apos; own.</source>
        <translation>Keine über die der Rekorder hinaus.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrSummaryView</name>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="-199"/>
        <source>Monte Carlo summary of every recorder</source>
        <translation>Monte-Carlo-Übersicht aller Rekorder</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrWorkspace</name>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="+30"/>
        <source>Vehicle shown</source>
        <translation>Angezeigtes Fahrzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vehicle 1</source>
        <translation>Fahrzeug 1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Vehicle 2</source>
        <translation>Fahrzeug 2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Show</source>
        <translation>Anzeigen</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Vehicles</source>
        <translation>Fahrzeuge</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Recorders</source>
        <translation>Rekorder</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>EDR Settings</source>
        <translation>EDR-Einstellungen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>EDR Results</source>
        <translation>EDR-Ergebnisse</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Monte Carlo</source>
        <translation>Monte-Carlo-Simulation</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>Import pulse for %1</source>
        <translation>Puls für %1 importieren</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::FigureView</name>
    <message>
        <location filename="../ui/views/figureview.cpp" line="+47"/>
        <source>%1: a figure is exported as .png, .svg or .pdf.</source>
        <translation>%1: eine Abbildung wird als .png, .svg oder .pdf exportiert.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Could not write the figure to %1.</source>
        <translation>Die Abbildung konnte nicht nach %1 geschrieben werden.</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+10"/>
        <source>Export Figure</source>
        <translation>Abbildung exportieren</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg);;PDF-Dokument (*.pdf)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Export Figure as PNG, SVG or PDF…</source>
        <translation>Abbildung als PNG, SVG oder PDF exportieren…</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::FitPanel</name>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="+41"/>
        <source>&amp;Free inputs and bounds</source>
        <translation>&amp;Freie Eingaben und Grenzen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Fit %1 free</source>
        <translation>%1 frei anpassen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1 lower bound</source>
        <translation>%1 untere Grenze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 upper bound</source>
        <translation>%1 obere Grenze</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>a2 = a0 (braking throughout)</source>
        <translation>a2 = a0 (durchgehend gebremst)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Run fit</source>
        <translation>Anpassung &amp;starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Apply fitted values</source>
        <translation>Angepasste Werte &amp;übernehmen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Fit progress</source>
        <translation>Fortschritt der Anpassung</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Input</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+3"/>
        <source>Fitted</source>
        <translation>Angepasst</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Profile range</source>
        <translation>Profil­bereich</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Std. error</source>
        <translation>Std.-fehler</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Determined</source>
        <translation>Bestimmt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Output</source>
        <translation>Ausgabe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Measured</source>
        <translation>Gemessen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Residual</source>
        <translation>Residuum</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Part of Q</source>
        <translation>Anteil an Q</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Fitted parameters</source>
        <translation>Angepasste Parameter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit residuals</source>
        <translation>Residuen der Anpassung</translation>
    </message>
    <message>
        <location line="+82"/>
        <source>Tie a2 to a0 in the fit, the solve and the Monte Carlo.</source>
        <translation>a2 in Anpassung, Rückrechnung und Monte-Carlo-Simulation an a0 koppeln.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a2 is not in the inputs: it follows a0 (the default). Give a2 a value to fit it on its own.</source>
        <translation>a2 steht nicht in den Eingaben: es folgt a0 (Voreinstellung). a2 einen Wert geben, um es eigenständig anzupassen.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>No measured evidence: enter measured outputs in the parameter panel to fit to.</source>
        <translation>Keine gemessenen Befunde: für die Anpassung gemessene Ausgaben in der Parameteransicht eingeben.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fits to %1. Q = Σ (w · (model − measured))² with distances in ft and times in s, whatever the display units.</source>
        <translation>Passt an %1 an. Q = Σ (w · (Modell − gemessen))² mit Strecken in ft und Zeiten in s, unabhängig von den Anzeigeeinheiten.</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>The case asks for no fit: choose at least one free input.</source>
        <translation>Der Fall verlangt keine Anpassung: mindestens eine freie Eingabe wählen.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Fitting…</source>
        <translation>Anpassung läuft…</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The case asks for no fit.</source>
        <translation>Der Fall verlangt keine Anpassung.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The fit could not run: %1</source>
        <translation>Die Anpassung konnte nicht laufen: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cancelled before the fit ran.</source>
        <translation>Abgebrochen, bevor die Anpassung lief.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Fit complete</source>
        <translation>Anpassung abgeschlossen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No feasible point</source>
        <translation>Kein zulässiger Punkt</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>%1: Q = %2 after %n evaluations; condition number %3.</source>
        <translation>
            <numerusform>%1: Q = %2 nach %n Auswertung; Konditionszahl %3.</numerusform>
            <numerusform>%1: Q = %2 nach %n Auswertungen; Konditionszahl %3.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+10"/>
        <source>This result is of other free inputs than the case now has: run the fit again to apply it.</source>
        <translation>Dieses Ergebnis gehört zu anderen freien Eingaben, als der Fall jetzt hat: zum Übernehmen die Anpassung erneut ausführen.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1 fitted at %2 lies outside its uncertainty range %3 – %4: review the range (the Monte Carlo and the tornado use it) or the fit&apos;s bounds.</source>
        <translation>%1, angepasst auf %2, liegt außerhalb seines Unsicherheitsbereichs %3 – %4: den Bereich (Monte-Carlo-Simulation und Tornado verwenden ihn) oder die Grenzen der Anpassung überprüfen.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>The result is of other free inputs than the case has now.</source>
        <translation>Das Ergebnis gehört zu anderen freien Eingaben, als der Fall jetzt hat.</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The evidence does not fix this input (singular: no standard error).</source>
        <translation>Die Befunde legen diese Eingabe nicht fest (singulär: kein Standardfehler).</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>singular</source>
        <translation>singulär</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>Apply fit (Q = %1)</source>
        <translation>Anpassung übernehmen (Q = %1)</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::HeatMapView</name>
    <message>
        <location filename="../ui/views/heatmapview.cpp" line="+15"/>
        <source>Map of the off-axis correction over recorder positions</source>
        <translation>Karte der Off-Axis-Korrektur über den Rekorderpositionen</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>recorder at x = %1, y = %2</source>
        <translation>Rekorder bei x = %1, y = %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: on the R0 line, no estimate</source>
        <translation>%1: auf der R0-Linie, keine Schätzung</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: |Δv_%2^CG| estimated %3</source>
        <translation>%1: |Δv_%2^CG| geschätzt %3</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::HistogramView</name>
    <message>
        <location filename="../ui/views/histogramview.cpp" line="+13"/>
        <source>Monte Carlo histogram</source>
        <translation>Monte-Carlo-Histogramm</translation>
    </message>
    <message numerus="yes">
        <location line="+22"/>
        <source>%1 from %2 to %3: %4 of %n samples</source>
        <translation>
            <numerusform>%1 von %2 bis %3: %4 von %n Stichprobe</numerusform>
            <numerusform>%1 von %2 bis %3: %4 von %n Stichproben</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::ui::InputDescription</name>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="+46"/>
        <source>solved or from an EDR</source>
        <translation>zurückgerechnet oder aus einem EDR</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vehicle speed at first contact with the pedestrian (rider vault: the rider&apos;s launch speed).</source>
        <translation>Fahrzeuggeschwindigkeit beim Erstkontakt mit dem Fußgänger (überschleuderter Aufsasse: dessen Abwurfgeschwindigkeit).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>vehicle weight / g</source>
        <translation>Fahrzeuggewicht / g</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vehicle mass (with occupants). Only the vehicle mass enters the momentum exchange.</source>
        <translation>Fahrzeugmasse (mit Insassen). Nur die Fahrzeugmasse geht in den Impulsaustausch ein.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>fitted; bounds 0.5-0.9</source>
        <translation>angepasst; Grenzen 0,5–0,9</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vehicle deceleration during contact (over s0), in g.</source>
        <translation>Fahrzeugverzögerung während des Kontakts (über s0), in g.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>from video in the tests</source>
        <translation>aus Videoaufnahmen der Versuche</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vehicle travel while in contact with the pedestrian.</source>
        <translation>Fahrzeugweg während des Kontakts mit dem Fußgänger.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>wrap tests</source>
        <translation>Aufladeversuche (Wrap)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pedestrian CG travel from first contact to launch (wrap: while the torso wraps onto the hood).</source>
        <translation>Weg des Fußgängerschwerpunkts vom Erstkontakt bis zum Abwurf (Aufladen: während der Oberkörper auf die Motorhaube aufgeladen wird).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>in the tests</source>
        <translation>in den Versuchen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height of the pedestrian&apos;s centre of gravity at launch.</source>
        <translation>Höhe des Fußgängerschwerpunkts beim Abwurf.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>wrap; forward projection 0 deg</source>
        <translation>Aufladen; Vorwärtswurf 0°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Launch angle above the road at separation.</source>
        <translation>Abwurfwinkel über der Fahrbahn bei der Trennung.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>wrap 1.0; forward projection 1.1-1.3</source>
        <translation>Aufladen 1,0; Vorwärtswurf 1,1–1,3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pedestrian launch speed divided by the vehicle speed after the momentum exchange, v_p0 / v&apos;&apos;_c0.</source>
        <translation>Abwurfgeschwindigkeit des Fußgängers geteilt durch die Fahrzeuggeschwindigkeit nach dem Impulsaustausch, v_p0 / v&apos;&apos;_c0.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>pedestrian weight / g</source>
        <translation>Fußgängergewicht / g</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pedestrian mass.</source>
        <translation>Masse des Fußgängers.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>bounds; mu/f_p 0.9-2.2, mean 1.5</source>
        <translation>Grenzen; mu/f_p 0,9–2,2, Mittel 1,5</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Impulse ratio of the pedestrian-ground impact: tangential over normal impulse (often set equal to f_p).</source>
        <translation>Impulsverhältnis des Bodenaufpralls des Fußgängers: Tangential- zu Normalimpuls (oft gleich f_p gesetzt).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>fitted, mean 0.53, sd 0.09; literature 0.55-0.9</source>
        <translation>angepasst, Mittel 0,53, Std.-abw. 0,09; Literatur 0,55–0,9</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pedestrian-road drag factor over the slide/tumble distance s, in g.</source>
        <translation>Verzögerungsbeiwert Fußgänger–Fahrbahn über die Rutsch-/Rollstrecke s, in g.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>positive uphill</source>
        <translation>positiv bergauf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Road grade along the direction of travel, positive uphill; the same for vehicle and pedestrian.</source>
        <translation>Fahrbahnneigung in Fahrtrichtung, positiv bergauf; gleich für Fahrzeug und Fußgänger.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>standard 9.80665 m/s^2</source>
        <translation>Normwert 9,80665 m/s^2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Acceleration of gravity.</source>
        <translation>Erdbeschleunigung.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>usually = a0</source>
        <translation>meist = a0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vehicle deceleration after separation (over s2), in g.</source>
        <translation>Fahrzeugverzögerung nach der Trennung (über s2), in g.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>0 when braking throughout</source>
        <translation>0 bei durchgehender Bremsung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vehicle travel at constant speed after separation, before braking.</source>
        <translation>Fahrzeugweg mit konstanter Geschwindigkeit nach der Trennung, vor dem Bremsen.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Ve&amp;hicle</source>
        <translation>&amp;Fahrzeug</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>C&amp;ontact</source>
        <translation>K&amp;ontakt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Launch</source>
        <translation>&amp;Abwurf</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>G&amp;round</source>
        <translation>&amp;Boden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Roa&amp;d</source>
        <translation>&amp;Straße</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>After se&amp;paration</source>
        <translation>Nach der &amp;Trennung</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Measured throw distance: first contact to the pedestrian&apos;s rest.</source>
        <translation>Gemessene Wurfweite: vom Erstkontakt bis zur Endlage des Fußgängers.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Measured vehicle travel: first contact to the vehicle&apos;s rest.</source>
        <translation>Gemessener Fahrzeugweg: vom Erstkontakt bis zur Endlage des Fahrzeugs.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Time from first contact to the pedestrian at rest (video).</source>
        <translation>Zeit vom Erstkontakt bis zum Stillstand des Fußgängers (Video).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Time from first contact to the vehicle at rest (video).</source>
        <translation>Zeit vom Erstkontakt bis zum Stillstand des Fahrzeugs (Video).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Measured flight range (first ground contact), e.g. from video.</source>
        <translation>Gemessene Flugweite (erster Bodenkontakt), z. B. aus Video.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Measured slide/tumble distance from first ground contact to rest.</source>
        <translation>Gemessene Rutsch-/Rollstrecke vom ersten Bodenkontakt bis zur Endlage.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Measured rest separation s_c - s_p (negative: pedestrian beyond the car).</source>
        <translation>Gemessener Endlagenabstand s_c - s_p (negativ: Fußgänger jenseits des Fahrzeugs).</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::MainWindow</name>
    <message>
        <source>Save as Exer&amp;cise…</source>
        <translation>Als Übun&amp;g speichern…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="+149"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location line="+37"/>
        <location line="+1"/>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fit</source>
        <translation>Anpassung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Solve</source>
        <translation>Rückrechnung</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <location line="-141"/>
        <source>File changed on disk</source>
        <translation>Datei auf dem Datenträger geändert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 was changed on disk since it was opened or last saved.</source>
        <translation>%1 wurde seit dem Öffnen oder letzten Speichern auf dem Datenträger geändert.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Overwrite those changes with this case? The file on disk is kept as %1.</source>
        <translation>Diese Änderungen mit diesem Fall überschreiben? Die Datei auf dem Datenträger wird als %1 aufbewahrt.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Overwrite</source>
        <translation>&amp;Überschreiben</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Pedestrian</source>
        <translation>Fußgänger</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>EDR</source>
        <translation>EDR</translation>
    </message>
    <message>
        <location line="+113"/>
        <source>&amp;New Pedestrian Case</source>
        <translation>&amp;Neuer Fußgängerfall</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+93"/>
        <source>New</source>
        <translation>Neu</translation>
    </message>
    <message>
        <location line="-90"/>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Re&amp;vert</source>
        <translation>Zu&amp;rücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Export Report as PDF…</source>
        <translation>Bericht als PDF e&amp;xportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Print…</source>
        <translation>&amp;Drucken…</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Case &amp;Details…</source>
        <translation>Fall&amp;daten…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Settings…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Imperial units</source>
        <translation>&amp;Angloamerikanische Einheiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Metric units</source>
        <translation>&amp;Metrische Einheiten</translation>
    </message>
    <message>
        <location line="-61"/>
        <source>New E&amp;DR Case</source>
        <translation>Neuer &amp;EDR-Fall</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Print Previe&amp;w…</source>
        <translation>Druck&amp;vorschau…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open E&amp;xample</source>
        <translation>Beispie&amp;l öffnen</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>&amp;Zoom In</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Fit Scene to View</source>
        <translation>Szene &amp;einpassen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Reset Layout</source>
        <translation>Anordnung &amp;zurücksetzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Manual</source>
        <translation>&amp;Handbuch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Training Gallery...</source>
        <translation>&amp;Trainingsgalerie…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About Trajecta</source>
        <translation>Ü&amp;ber Trajecta</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>Example</source>
        <translation>Beispiel</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Opened the bundled example %1</source>
        <translation>Mitgeliefertes Beispiel %1 geöffnet</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+105"/>
        <source>Open case</source>
        <translation>Fall öffnen</translation>
    </message>
    <message>
        <location line="-98"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1[*] — Trajecta</source>
        <translation>%1[*] — Trajecta</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 has unsaved changes. Save them?</source>
        <translation>%1 hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+25"/>
        <source>Save case</source>
        <translation>Fall speichern</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Save case as</source>
        <translation>Fall speichern unter</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+24"/>
        <source>Trajecta cases (*.trajecta.json);;JSON (*.json)</source>
        <translation>Trajecta-Fälle (*.trajecta.json);;JSON (*.json)</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+6"/>
        <source>Revert</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Discard every change since %1 was last saved?</source>
        <translation>Alle Änderungen seit dem letzten Speichern von %1 verwerfen?</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The case has no pedestrian analysis.</source>
        <translation>Der Fall hat keine Fußgängeranalyse.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The case has no EDR analysis.</source>
        <translation>Der Fall hat keine EDR-Analyse.</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>Export Report as PDF</source>
        <translation>Bericht als PDF exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF files (*.pdf)</source>
        <translation>PDF-Dateien (*.pdf)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Report written to %1</source>
        <translation>Bericht nach %1 geschrieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export Report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+8"/>
        <source>Print Report</source>
        <translation>Bericht drucken</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The printer could not be started.</source>
        <translation>Der Drucker konnte nicht gestartet werden.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>case</source>
        <translation>Fall</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Case Details</source>
        <translation>Falldaten</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>YYYY-MM-DD</source>
        <translation>JJJJ-MM-TT</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Title:</source>
        <translation>&amp;Titel:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Investigator:</source>
        <translation>&amp;Sachverständiger:</translation>
    </message>
    <message>
        <source>&amp;Agency:</source>
        <translation>Dienst&amp;stelle:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Date:</source>
        <translation>&amp;Datum:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Notes:</source>
        <translation>&amp;Anmerkungen:</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Trajecta Manual</source>
        <translation>Trajecta-Handbuch</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Print Preview</source>
        <translation>Druckvorschau</translation>
    </message>
    <message>
        <location line="+43"/>
        <location line="+24"/>
        <source>Recover unsaved work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Trajecta did not close normally. Unsaved changes to %1 were kept on %2.</source>
        <translation>Trajecta wurde nicht normal beendet. Ungespeicherte Änderungen an %1 wurden am %2 gesichert.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Recover them, or discard them for good?</source>
        <translation>Wiederherstellen oder endgültig verwerfen?</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Recover</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Discard</source>
        <translation>&amp;Verwerfen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Later</source>
        <translation>&amp;Später</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Recovered the unsaved changes to %1</source>
        <translation>Ungespeicherte Änderungen an %1 wiederhergestellt</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ParameterPanel</name>
    <message>
        <location filename="../ui/panels/parameterpanel.cpp" line="+42"/>
        <source>Wrap</source>
        <translation>Aufladen (Wrap)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Forward projection</source>
        <translation>Vorwärtswurf</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vaulted rider</source>
        <translation>Überschleuderter Aufsasse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Impact type</source>
        <translation>Anprallart</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Wrap: the torso wraps onto the hood before launch. Forward projection: a blunt or high front (or a child) launches the pedestrian about parallel to the road. Vaulted rider: a motorcycle rider vaulted over a car (x_L = 0, alpha = 1, mu = f_p, the car ignored); the speed found is a lower bound.</source>
        <translation>Aufladen: der Oberkörper wird vor dem Abwurf auf die Motorhaube aufgeladen. Vorwärtswurf: eine stumpfe oder hohe Front (oder ein Kind) wirft den Fußgänger etwa parallel zur Fahrbahn ab. Überschleuderter Aufsasse: ein Kraftradfahrer wird über einen Pkw geschleudert (x_L = 0, alpha = 1, mu = f_p, Pkw unberücksichtigt); die gefundene Geschwindigkeit ist eine Untergrenze.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Impact &amp;type:</source>
        <translation>&amp;Anprallart:</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>&amp;Measured evidence</source>
        <translation>&amp;Gemessene Befunde</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::PedestrianSection</name>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="+223"/>
        <source>Pedestrian throw: method</source>
        <translation>Fußgängerwurf: Methode</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Han-Brach vehicle-pedestrian impact mechanics model (a Type II, physics-based throw model), impact type: %1.</source>
        <translation>Stoßmechanisches Fahrzeug-Fußgänger-Modell nach Han-Brach (ein physikalisches Wurfmodell vom Typ II), Anprallart: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>I. Han and R. M. Brach, &quot;Throw Model for Frontal Pedestrian Collisions&quot;, SAE 2001-01-0898.</source>
        <translation>I. Han und R. M. Brach, &quot;Throw Model for Frontal Pedestrian Collisions&quot;, SAE 2001-01-0898.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>R. M. Brach, D. Fortenbaugh, J. Van Poppel, &quot;Validation of the Han-Brach Vehicle-Pedestrian Impact Mechanics Model&quot;, on the ARC-CSI 2017 crash tests.</source>
        <translation>R. M. Brach, D. Fortenbaugh, J. Van Poppel, &quot;Validation of the Han-Brach Vehicle-Pedestrian Impact Mechanics Model&quot;, an den Crashversuchen ARC-CSI 2017.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Assumptions of the model</source>
        <translation>Annahmen des Modells</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planar motion: negligible lateral motion of pedestrian and vehicle.</source>
        <translation>Ebene Bewegung: vernachlässigbare Querbewegung von Fußgänger und Fahrzeug.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The pedestrian&apos;s own pre-impact speed is small enough for (1).</source>
        <translation>Die Eigengeschwindigkeit des Fußgängers vor dem Anprall ist klein genug für (1).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point-mass impact; vehicle and pedestrian interact once (no run-over, no carry).</source>
        <translation>Punktmassenstoß; Fahrzeug und Fußgänger wirken einmal aufeinander ein (kein Überrollen, keine Mitnahme).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No rotational motion of the pedestrian in the ground impact.</source>
        <translation>Keine Drehbewegung des Fußgängers beim Bodenaufprall.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Only the vehicle mass enters; the front shape decides wrap vs forward projection.</source>
        <translation>Nur die Fahrzeugmasse geht ein; die Frontform entscheidet zwischen Aufladen und Vorwärtswurf.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>One ground impact with a delta-V, then uniform deceleration.</source>
        <translation>Ein Bodenaufprall mit einem Delta-V, danach gleichmäßige Verzögerung.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No impacts with curbs, poles, parked vehicles on the way to rest.</source>
        <translation>Keine Anstöße an Bordsteinen, Masten oder parkenden Fahrzeugen auf dem Weg in die Endlage.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No aerodynamic drag in flight.</source>
        <translation>Kein Luftwiderstand im Flug.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Validated for wrap and forward projection. Roof vault and somersault can be computed but have no validation data; carry and fender vault are out of scope.</source>
        <translation>Validiert für Aufladen und Vorwärtswurf. Dachüberschlag und Salto lassen sich berechnen, es gibt aber keine Validierungsdaten; Mitnahme und Kotflügelüberschlag liegen außerhalb des Anwendungsbereichs.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Method notes</source>
        <translation>Hinweise zur Methode</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Inputs</source>
        <translation>Eingaben</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+32"/>
        <source>Symbol</source>
        <translation>Symbol</translation>
    </message>
    <message>
        <location line="-32"/>
        <location line="+356"/>
        <source>Input</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <location line="-356"/>
        <location line="+248"/>
        <location line="+34"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="-282"/>
        <location line="+300"/>
        <source>Uncertainty</source>
        <translation>Unsicherheit</translation>
    </message>
    <message>
        <location line="-300"/>
        <location line="+114"/>
        <source>Note</source>
        <translation>Anmerkung</translation>
    </message>
    <message>
        <location line="-264"/>
        <source>default</source>
        <translation>Voreinstellung</translation>
    </message>
    <message>
        <location line="+157"/>
        <source>missing</source>
        <translation>fehlt</translation>
    </message>
    <message>
        <location line="-153"/>
        <source>not used for this impact type</source>
        <translation>bei dieser Anprallart nicht verwendet</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>converged</source>
        <translation>konvergiert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>cancelled (the best point found so far)</source>
        <translation>abgebrochen (der bisher beste Punkt)</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+16"/>
        <source>infeasible</source>
        <translation>unzulässig</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+26"/>
        <source>solved</source>
        <translation>gelöst</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>no solution in the bracket</source>
        <translation>keine Lösung im Suchintervall</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>several solutions</source>
        <translation>mehrere Lösungen</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>fixed by the impact type</source>
        <translation>durch die Anprallart festgelegt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>fitted</source>
        <translation>angepasst</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>tied to a fitted or solved input</source>
        <translation>an eine angepasste oder zurückgerechnete Eingabe gekoppelt</translation>
    </message>
    <message>
        <location line="+77"/>
        <source>Not computed: %1</source>
        <translation>Nicht berechnet: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not computed: the analysis shown is the forward stage only.</source>
        <translation>Nicht berechnet: die gezeigte Analyse umfasst nur die Vorwärtsrechnung.</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>The fit quality Q is evaluated with distances in feet and times in seconds whatever the display units, so that a fit gives the same parameters and the same Q in a metric and an imperial view.</source>
        <translation>Die Anpassungsgüte Q wird unabhängig von den Anzeigeeinheiten mit Strecken in Fuß und Zeiten in Sekunden ausgewertet, damit eine Anpassung in metrischer und angloamerikanischer Ansicht dieselben Parameter und dasselbe Q liefert.</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Outputs</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The best-estimate inputs cannot be evaluated: %1</source>
        <translation>Die Eingaben der Bestschätzung lassen sich nicht auswerten: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>an input is missing</source>
        <translation>eine Eingabe fehlt</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+104"/>
        <source>Output</source>
        <translation>Ausgabe</translation>
    </message>
    <message>
        <location line="-104"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+104"/>
        <source>Measured</source>
        <translation>Gemessen</translation>
    </message>
    <message>
        <location line="-104"/>
        <location line="+104"/>
        <source>Residual</source>
        <translation>Residuum</translation>
    </message>
    <message>
        <location line="-83"/>
        <source>Figures</source>
        <translation>Abbildungen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No figures: the model cannot be evaluated at the best-estimate inputs.</source>
        <translation>Keine Abbildungen: das Modell lässt sich bei den Eingaben der Bestschätzung nicht auswerten.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Figure %1. The scene to scale: vehicle at first contact, separation and rest; the pedestrian&apos;s CG path through contact, flight and slide; measured rest positions and dimensions.</source>
        <translation>Abbildung %1. Die Unfallstelle maßstäblich: Fahrzeug bei Erstkontakt, Trennung und in Endlage; Bahn des Fußgängerschwerpunkts durch Kontakt, Flug und Rutschen; gemessene Endlagen und Maße.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Figure %1. Throw distance against impact speed: the Han-Brach curve at the case&apos;s inputs with the 5-95 % band from their uncertainties, Type I (Wood, Searle) curves, the inputs&apos; point and the measured throw distance.</source>
        <translation>Abbildung %1. Wurfweite über Aufprallgeschwindigkeit: die Han-Brach-Kurve bei den Eingaben des Falls mit dem 5–95-%-Band aus ihren Unsicherheiten, Typ-I-Kurven (Wood, Searle), der Punkt der Eingaben und die gemessene Wurfweite.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Figure %1. Pedestrian CG height and distance along the road against time, with the vehicle front&apos;s position and the measured times.</source>
        <translation>Abbildung %1. Schwerpunkthöhe des Fußgängers und Weg entlang der Fahrbahn über der Zeit, mit der Position der Fahrzeugfront und den gemessenen Zeiten.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Fit to the evidence</source>
        <translation>Anpassung an die Befunde</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Status: %1. Q = %2 (distances in feet, times in seconds).</source>
        <translation>Status: %1. Q = %2 (Strecken in Fuß, Zeiten in Sekunden).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Determination: profile: each parameter held on a grid over its bounds with the others re-fitted; its range is where Q &lt;= Qmin + %1. Std. error: linearised from the Jacobian of the weighted residuals (pseudo-inverse of J^T J).</source>
        <translation>Bestimmtheit: Profil: jeder Parameter wird auf einem Gitter über seine Grenzen festgehalten und die übrigen neu angepasst; sein Bereich ist dort, wo Q &lt;= Qmin + %1. Std.-fehler: linearisiert aus der Jacobi-Matrix der gewichteten Residuen (Pseudoinverse von J^T J).</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>All roots in the bracket: %1</source>
        <translation>Alle Nullstellen im Suchintervall: %1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>D. P. Wood, C. K. Simms, &quot;A hybrid model for pedestrian impact and projection&quot;, Int. J. Crashworthiness 5(4), 2000: V = c_W sqrt(s_p), c_W = %1 %5 per sqrt(%6) (minimum / mean / maximum; as published, s_p = %2 gives %3 %4)</source>
        <translation>D. P. Wood, C. K. Simms, &quot;A hybrid model for pedestrian impact and projection&quot;, Int. J. Crashworthiness 5(4), 2000: V = c_W sqrt(s_p), c_W = %1 %5 je sqrt(%6) (Minimum / Mittel / Maximum; wie veröffentlicht ergibt s_p = %2 %3 %4)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Throw distance s_p = %1 (%2), pedestrian-ground friction μ = %3, CG height change H = %4.</source>
        <translation>Wurfweite s_p = %1 (%2), Reibung Fußgänger–Boden μ = %3, Änderung der Schwerpunkthöhe H = %4.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Point of impact from the recorded speed</source>
        <translation>Kollisionsort aus der aufgezeichneten Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+34"/>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>Impact speed v_c0 (from the %1)</source>
        <translation>Aufprallgeschwindigkeit v_c0 (aus %1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Throw distance s_p at that speed</source>
        <translation>Wurfweite s_p bei dieser Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pedestrian rest position</source>
        <translation>Endlage des Fußgängers</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Impact position</source>
        <translation>Kollisionsort</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vehicle travel to rest s_c</source>
        <translation>Fahrzeugweg bis zur Endlage s_c</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vehicle rest position</source>
        <translation>Endlage des Fahrzeugs</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Vehicle delta-V by momentum</source>
        <translation>Fahrzeug-Delta-V aus Impulssatz</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Recorded delta-V</source>
        <translation>Aufgezeichnetes Delta-V</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Difference (momentum - recorded)</source>
        <translation>Differenz (Impulssatz - aufgezeichnet)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Skid to impact</source>
        <translation>Bremsspur bis zur Kollision</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Skid length L</source>
        <translation>Bremsspurlänge L</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag factor f</source>
        <translation>Verzögerungsbeiwert f</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Impact speed (from the %1)</source>
        <translation>Aufprallgeschwindigkeit (aus %1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Speed at the start of the skid (a lower bound)</source>
        <translation>Geschwindigkeit bei Beginn der Bremsspur (Untergrenze)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+189"/>
        <source>Speed at the start of the skid</source>
        <translation>Geschwindigkeit bei Beginn der Bremsspur</translation>
    </message>
    <message>
        <location line="-136"/>
        <source>Figure %1. Monte Carlo distribution of %2 with the best estimate, the 5th, 50th and 95th percentiles and the range.</source>
        <translation>Abbildung %1. Monte-Carlo-Verteilung von %2 mit Bestschätzung, 5., 50. und 95. Perzentil und Spannweite.</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Figure %1. Tornado diagram of %2: each bar spans %2 from the best estimate to its value at the input&apos;s low or high end; the line is the best estimate.</source>
        <translation>Abbildung %1. Tornado-Diagramm von %2: jeder Balken reicht für %2 von der Bestschätzung bis zu seinem Wert am unteren oder oberen Ende der Eingabe; die Linie ist die Bestschätzung.</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>fit: </source>
        <translation>Anpassung: </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>solve: </source>
        <translation>Rückrechnung: </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>uncertainty: </source>
        <translation>Unsicherheit: </translation>
    </message>
    <message>
        <location line="-309"/>
        <source>Condition number of the fit: %1</source>
        <translation>Konditionszahl der Anpassung: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The output limits are not all satisfied.</source>
        <translation>Die Grenzen der Ausgaben sind nicht alle eingehalten.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+23"/>
        <source>Fitted</source>
        <translation>Angepasst</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Bounds</source>
        <translation>Grenzen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Profile range</source>
        <translation>Profilbereich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Std. error</source>
        <translation>Std.-fehler</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Determined</source>
        <translation>Bestimmt</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Weight</source>
        <translation>Gewicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Contribution to Q</source>
        <translation>Beitrag zu Q</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Solve</source>
        <translation>Rückrechnung</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Status: %1</source>
        <translation>Status: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Target: %1 = %2</source>
        <translation>Ziel: %1 = %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Solved %1 = %2</source>
        <translation>Gelöst %1 = %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Search bracket: %1 – %2</source>
        <translation>Suchintervall: %1 – %2</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Type I checks (empirical throw-distance formulas)</source>
        <translation>Typ-I-Kontrollen (empirische Wurfweitenformeln)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Formula</source>
        <translation>Formel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Impact speed</source>
        <translation>Aufprallgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Han-Brach (this case&apos;s v_c0)</source>
        <translation>Han-Brach (v_c0 dieses Falls)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>I. Han and R. M. Brach, SAE 2001-01-0898</source>
        <translation>I. Han und R. M. Brach, SAE 2001-01-0898</translation>
    </message>
    <message>
        <location line="+84"/>
        <source>Monte Carlo of %1</source>
        <translation>Monte-Carlo-Simulation von %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Best</source>
        <translation>Bestwert</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p05</source>
        <translation>p05</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p50</source>
        <translation>p50</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p95</source>
        <translation>p95</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mean</source>
        <translation>Mittel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>SD</source>
        <translation>Std.-abw.</translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>%n samples drawn (seed %1), %2 valid, %3 outside the model&apos;s domain. 95 % confidence of the percentiles: p05 %4 – %5, p95 %6 – %7.</source>
        <translation>
            <numerusform>%n Stichprobe gezogen (Startwert %1), %2 gültig, %3 außerhalb des Modellbereichs. 95-%-Konfidenz der Perzentile: p05 %4 – %5, p95 %6 – %7.</numerusform>
            <numerusform>%n Stichproben gezogen (Startwert %1), %2 gültig, %3 außerhalb des Modellbereichs. 95-%-Konfidenz der Perzentile: p05 %4 – %5, p95 %6 – %7.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Tornado: %1 at each input&apos;s low and high end, the others at their best estimates (best %2)</source>
        <translation>Tornado: %1 am unteren und oberen Ende jeder Eingabe, die übrigen bei ihrer Bestschätzung (Bestwert %2)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Low</source>
        <translation>Unten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>High</source>
        <translation>Oben</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 at low</source>
        <translation>%1 unten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 at high</source>
        <translation>%1 oben</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Swing</source>
        <translation>Spannweite</translation>
    </message>
    <message>
        <location line="+72"/>
        <source>below the range of the Type I formulas</source>
        <translation>unterhalb des Bereichs der Typ-I-Formeln</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>above the range of the Type I formulas</source>
        <translation>oberhalb des Bereichs der Typ-I-Formeln</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inside the range of the Type I formulas</source>
        <translation>innerhalb des Bereichs der Typ-I-Formeln</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Type II against Type I: the Han-Brach impact speed %1 lies %2, %3 to %4, at the throw distance s_p = %5 (%6). The Type I formulas describe the scatter of test populations; the Han-Brach model is this case&apos;s.</source>
        <translation>Typ II gegen Typ I: die Aufprallgeschwindigkeit nach Han-Brach %1 liegt %2, %3 bis %4, bei der Wurfweite s_p = %5 (%6). Die Typ-I-Formeln beschreiben die Streuung von Versuchsreihen; das Han-Brach-Modell beschreibt diesen Fall.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Pedestrian impact speed</source>
        <translation>Aufprallgeschwindigkeit Fußgänger</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Best estimate</source>
        <translation>Bestschätzung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Range</source>
        <translation>Bereich</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>From</source>
        <translation>Aus</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: %2 – %3</source>
        <translation>%1: %2 – %3</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+11"/>
        <source>p05 – p95</source>
        <translation>p05 – p95</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Han-Brach (Type II) v_c0</source>
        <translation>Han-Brach (Typ II) v_c0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the case&apos;s input</source>
        <translation>Eingabe des Falls</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Han-Brach Monte Carlo of %1</source>
        <translation>Han-Brach-Monte-Carlo-Simulation von %1</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%n samples, seed %1</source>
        <translation>
            <numerusform>%n Stichprobe, Startwert %1</numerusform>
            <numerusform>%n Stichproben, Startwert %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Speed at the start of the skid (lower bound)</source>
        <translation>Geschwindigkeit bei Beginn der Bremsspur (Untergrenze)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>skid to impact</source>
        <translation>Bremsspur bis zur Kollision</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Type I: %1</source>
        <translation>Typ I: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>s_p = %1</source>
        <translation>s_p = %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Warnings</source>
        <translation>Warnungen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>None: the inputs are inside the published validation ranges and no evidence breaks an assumption.</source>
        <translation>Keine: die Eingaben liegen in den veröffentlichten Validierungsbereichen und kein Befund verletzt eine Annahme.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/panels/plotspanel.cpp" line="+17"/>
        <source>Move the cursor over a plot for a readout.</source>
        <translation>Den Mauszeiger über ein Diagramm bewegen, um Werte abzulesen.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Throw plot readout</source>
        <translation>Ablesewert Wurfdiagramm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time plot readout</source>
        <translation>Ablesewert Zeitdiagramm</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::PulseImportDialog</name>
    <message>
        <source>your choice</source>
        <translation>Ihre Wahl</translation>
    </message>
    <message>
        <source>Exercise: the pulse warnings are shown with the results (Compute Results in the EDR results).</source>
        <translation>Übung: Die Warnungen zum Puls erscheinen mit den Ergebnissen (Ergebnisse berechnen unter EDR-Ergebnisse).</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="+196"/>
        <source>Import Pulse for %1</source>
        <translation>Puls für %1 importieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Paste the pulse table of a CDR report here, or open a CSV file. Time, longitudinal and lateral delta-V columns.</source>
        <translation>Die Pulstabelle eines CDR-Berichts hier einfügen oder eine CSV-Datei öffnen. Spalten für Zeit, Längs- und Quer-Delta-V.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pulse table text</source>
        <translation>Text der Pulstabelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open File…</source>
        <translation>Datei öffnen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paste</source>
        <translation>Einfügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time column</source>
        <translation>Zeitspalte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Longitudinal column</source>
        <translation>Längsspalte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lateral column</source>
        <translation>Querspalte</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Time unit</source>
        <translation>Zeiteinheit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delta-V unit</source>
        <translation>Delta-V-Einheit</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Use This Pulse</source>
        <translation>Diesen Puls verwenden</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Open pulse table</source>
        <translation>Pulstabelle öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tables (*.csv *.txt *.tsv);;All files (*)</source>
        <translation>Tabellen (*.csv *.txt *.tsv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+3"/>
        <source>pasted table</source>
        <translation>eingefügte Tabelle</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1 cannot be read: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>At %1 ms (%2): recorder axes (%3, %4); mounting yaw %5%6 gives vehicle axes (%7, %8).</source>
        <translation>Bei %1 ms (%2): Rekorderachsen (%3, %4); Einbau-Gierwinkel %5%6 ergibt Fahrzeugachsen (%7, %8).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>set by hand</source>
        <translation>von Hand gesetzt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the automatic end</source>
        <translation>das automatische Ende</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>, upside down</source>
        <translation>, kopfüber</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No pulse warnings at this end.</source>
        <translation>Keine Pulswarnungen bei diesem Ende.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::PulsePlot</name>
    <message>
        <location line="-373"/>
        <source>Cumulative delta-V of the pulse with the end of the pulse</source>
        <translation>Kumuliertes Delta-V des Pulses mit dem Pulsende</translation>
    </message>
    <message>
        <location line="+73"/>
        <source>No pulse read yet.</source>
        <translation>Noch kein Puls eingelesen.</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>time (ms); cumulative Δv (%1): longitudinal blue, lateral red</source>
        <translation>Zeit (ms); kumuliertes Δv (%1): längs blau, quer rot</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>end %1 ms</source>
        <translation>Ende %1 ms</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::QuantityRow</name>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="+86"/>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 measured</source>
        <translation>%1 gemessen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 slider</source>
        <translation>%1 Schieberegler</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>exact</source>
        <translation>exakt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>±</source>
        <translation>±</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>range</source>
        <translation>Bereich</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>relative</source>
        <translation>relativ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>sd</source>
        <translation>Std.-abw.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Uncertainty: exact, uniform on value ± half-width, uniform on a range, uniform on value · (1 ± rel), or normal with a standard deviation.</source>
        <translation>Unsicherheit: exakt, gleichverteilt auf Wert ± halbe Breite, gleichverteilt auf einem Bereich, gleichverteilt auf Wert · (1 ± rel) oder normalverteilt mit einer Standardabweichung.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 uncertainty</source>
        <translation>%1 Unsicherheit</translation>
    </message>
    <message>
        <location line="+138"/>
        <source>published %1 – %2</source>
        <translation>veröffentlicht %1 – %2</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1 half-width</source>
        <translation>%1 halbe Breite</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 range low</source>
        <translation>%1 Bereich unten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 range high</source>
        <translation>%1 Bereich oben</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 relative half-width in percent</source>
        <translation>%1 relative halbe Breite in Prozent</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>sd </source>
        <translation>Std.-abw. </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 standard deviation</source>
        <translation>%1 Standardabweichung</translation>
    </message>
    <message>
        <source>hidden in this exercise</source>
        <translation>in dieser Übung verborgen</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ReportAppendix</name>
    <message>
        <location filename="../ui/report/appendix.cpp" line="+79"/>
        <source>The case has not been read from a file (%1): it is shown as Trajecta writes it.</source>
        <translation>Der Fall wurde nicht aus einer Datei gelesen (%1): er wird so gezeigt, wie Trajecta ihn schreibt.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no file name</source>
        <translation>kein Dateiname</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>The file on disk no longer holds the case this report analysed (unsaved edits): the case is shown as Trajecta writes it. Save the case and write the report again to have the file&apos;s own bytes here.</source>
        <translation>Die Datei auf dem Datenträger enthält nicht mehr den Fall, den dieser Bericht analysiert hat (ungespeicherte Änderungen): der Fall wird so gezeigt, wie Trajecta ihn schreibt. Den Fall speichern und den Bericht erneut schreiben, um hier die Bytes der Datei selbst zu erhalten.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>pulse of recorder %1</source>
        <translation>Puls von Rekorder %1</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>Appendix: reproducibility</source>
        <translation>Anhang: Reproduzierbarkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Everything needed to repeat this report and every number in it: the case file as read, its fingerprint, the program that read it and the options of the run.</source>
        <translation>Alles, was nötig ist, um diesen Bericht und jede Zahl darin zu wiederholen: die Falldatei wie gelesen, ihr Fingerabdruck, das Programm, das sie gelesen hat, und die Optionen des Laufs.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Fingerprints (SHA-256)</source>
        <translation>Fingerabdrücke (SHA-256)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>SHA-256</source>
        <translation>SHA-256</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>case file, as read</source>
        <translation>Falldatei, wie gelesen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>case, as Trajecta writes it</source>
        <translation>Fall, wie Trajecta ihn schreibt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>cannot be read: %1</source>
        <translation>nicht lesbar: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Program and build</source>
        <translation>Programm und Erstellung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Component</source>
        <translation>Komponente</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trajecta</source>
        <translation>Trajecta</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compiler</source>
        <translation>Compiler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Qt</source>
        <translation>Qt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 (built against %2)</source>
        <translation>%1 (erstellt gegen %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>NLopt</source>
        <translation>NLopt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eigen</source>
        <translation>Eigen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Build type</source>
        <translation>Erstellungsart</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Platform</source>
        <translation>Plattform</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Options of the run</source>
        <translation>Optionen des Laufs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Option</source>
        <translation>Option</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Units</source>
        <translation>Einheiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Monte Carlo samples</source>
        <translation>Monte-Carlo-Stichproben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Monte Carlo seed</source>
        <translation>Monte-Carlo-Startwert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paper</source>
        <translation>Papier</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Commands</source>
        <translation>Befehle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>In the case file&apos;s folder, the first command prints every number of this report (as JSON, in the same units); the second writes this report again.</source>
        <translation>Im Ordner der Falldatei gibt der erste Befehl jede Zahl dieses Berichts aus (als JSON, in denselben Einheiten); der zweite schreibt diesen Bericht erneut.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Case file as read (verbatim)</source>
        <translation>Falldatei wie gelesen (wörtlich)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The bytes of %1 (UTF-8; a line too long for the page continues on the next, marked ↪ in the margin).</source>
        <translation>Die Bytes von %1 (UTF-8; eine für die Seite zu lange Zeile wird in der nächsten fortgesetzt, am Rand mit ↪ markiert).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The case as Trajecta writes it (see above).</source>
        <translation>Der Fall, wie Trajecta ihn schreibt (siehe oben).</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ReportLayout</name>
    <message>
        <location filename="../ui/report/reportlayout.cpp" line="+379"/>
        <source>Page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ReportText</name>
    <message>
        <location filename="../ui/report/reporttext.cpp" line="+79"/>
        <source>exact</source>
        <translation>exakt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>uniform ± %1</source>
        <translation>gleichverteilt ± %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>uniform %1 to %2</source>
        <translation>gleichverteilt %1 bis %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>uniform ± %1 %</source>
        <translation>gleichverteilt ± %1 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>normal, sd %1</source>
        <translation>normalverteilt, Std.-abw. %1</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ReportWriter</name>
    <message>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>Question</source>
        <translation>Frage</translation>
    </message>
    <message>
        <source>Answer</source>
        <translation>Antwort</translation>
    </message>
    <message>
        <source>Grade</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>Expected</source>
        <translation>Erwartet</translation>
    </message>
    <message>
        <source>Measured truth</source>
        <translation>Gemessener Wert</translation>
    </message>
    <message>
        <source>Score: %1</source>
        <translation>Ergebnis: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="+71"/>
        <source>Reconstruction report of %1, case file SHA-256 %2</source>
        <translation>Rekonstruktionsbericht zu %1, SHA-256 der Falldatei %2</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>Reconstruction report</source>
        <translation>Rekonstruktionsbericht</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Investigator: %1</source>
        <translation>Sachverständiger: %1</translation>
    </message>
    <message>
        <source>Agency: %1</source>
        <translation>Dienststelle: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Date: %1</source>
        <translation>Datum: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Case file: %1</source>
        <translation>Falldatei: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Units: %1 (every value converted from the file through one unit module)</source>
        <translation>Einheiten: %1 (jeder Wert aus der Datei über ein einziges Einheitenmodul umgerechnet)</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Notes</source>
        <translation>Anmerkungen</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>Summary of conclusions</source>
        <translation>Zusammenfassung der Ergebnisse</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The case holds no analysis.</source>
        <translation>Der Fall enthält keine Analyse.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What limits these conclusions</source>
        <translation>Was diese Ergebnisse einschränkt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No warning: the inputs are inside the published validation ranges and no evidence breaks an assumption of the methods.</source>
        <translation>Keine Warnung: die Eingaben liegen in den veröffentlichten Validierungsbereichen und kein Befund verletzt eine Annahme der Methoden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The body gives the method, the inputs and every stage behind these numbers; the appendix holds the case file as read, its SHA-256 %1 and the commands that reproduce them.</source>
        <translation>Der Hauptteil nennt die Methode, die Eingaben und jede Stufe hinter diesen Zahlen; der Anhang enthält die Falldatei wie gelesen, ihren SHA-256 %1 und die Befehle, die sie reproduzieren.</translation>
    </message>
    <message>
        <location line="+89"/>
        <source>Trajecta %1 · run %2</source>
        <translation>Trajecta %1 · Lauf %2</translation>
    </message>
    <message>
        <location line="+28"/>
        <location line="+28"/>
        <source>%1: cannot write: %2</source>
        <translation>%1: kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>%1: the PDF could not be started</source>
        <translation>%1: das PDF konnte nicht begonnen werden</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ResultsPanel</name>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="+33"/>
        <source>Symbol</source>
        <translation>Symbol</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Output</source>
        <translation>Ausgabe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Measured</source>
        <translation>Gemessen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Residual</source>
        <translation>Residuum</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Model outputs</source>
        <translation>Modellergebnisse</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>&amp;Warnings</source>
        <translation>&amp;Warnungen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Warnings</source>
        <translation>Warnungen</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>The full analysis (fit, solve, checks), as trajecta-cli run computes it.</source>
        <translation>Die vollständige Analyse (Anpassung, Rückrechnung, Prüfungen), wie trajecta-cli run sie berechnet.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Live: the forward outputs and their checks. Run the fit or the solve for the full analysis.</source>
        <translation>Live: die Vorwärtsergebnisse und ihre Prüfungen. Für die vollständige Analyse die Anpassung oder die Rückrechnung ausführen.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 %2 at %3</source>
        <translation>%1 %2 bei %3</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>No warnings: every input lies inside the validated ranges.</source>
        <translation>Keine Warnungen: jede Eingabe liegt innerhalb der validierten Bereiche.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::SceneView</name>
    <message>
        <location filename="../ui/views/sceneview.cpp" line="+19"/>
        <source>Scene diagram</source>
        <translation>Unfallskizze</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Wheel or +/- to zoom, drag to pan, 0 to fit</source>
        <translation>Mausrad oder +/- zum Zoomen, Ziehen zum Verschieben, 0 zum Einpassen</translation>
    </message>
    <message>
        <location line="+105"/>
        <source>%1 along the road from first contact, %2 above it</source>
        <translation>%1 entlang der Fahrbahn ab Erstkontakt, %2 darüber</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::SettingsDialog</name>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="+113"/>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Units of new cases:</source>
        <translation>&amp;Einheiten neuer Fälle:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Report &amp;paper size:</source>
        <translation>&amp;Papierformat des Berichts:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Monte Carlo &amp;samples:</source>
        <translation>&amp;Monte-Carlo-Stichproben:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Monte Carlo s&amp;eed:</source>
        <translation>Monte-Carlo-S&amp;tartwert:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Recent files listed:</source>
        <translation>&amp;Zuletzt geöffnete Dateien:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Autosave every:</source>
        <translation>&amp;Automatisch sichern alle:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Imperial (ft, mph, lb)</source>
        <translation>Angloamerikanisch (ft, mph, lb)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Metric (m, km/h, kg)</source>
        <translation>Metrisch (m, km/h, kg)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>System default</source>
        <translation>Systemvorgabe</translation>
    </message>
    <message>
        <location line="-48"/>
        <source>&amp;Clear List</source>
        <translation>Liste &amp;leeren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Forget the recently opened files now.</source>
        <translation>Die zuletzt geöffneten Dateien jetzt vergessen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unsaved changes are kept this often, so that they can be recovered after a crash. 0 switches autosave off.</source>
        <translation>So oft werden ungespeicherte Änderungen gesichert, damit sie nach einem Absturz wiederhergestellt werden können. 0 schaltet die automatische Sicherung aus.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Expected a whole number from 0 to %1.</source>
        <translation>Erwartet: eine ganze Zahl von 0 bis %1.</translation>
    </message>
    <message>
        <source>Paper of printed and exported reports. System default: US Letter where the locale uses it (the US, Canada, Mexico, ...), A4 elsewhere.</source>
        <translation>Papierformat gedruckter und exportierter Berichte. Systemstandard: US Letter, wo die Region es verwendet (USA, Kanada, Mexiko, ...), sonst A4.</translation>
    </message>
    <message>
        <source>Monte Carlo samples of the analyses and reports when the case file does not set them: a case file&apos;s own value wins.</source>
        <translation>Monte-Carlo-Stichproben der Analysen und Berichte, wenn die Falldatei keine angibt: der eigene Wert einer Falldatei hat Vorrang.</translation>
    </message>
    <message>
        <source>Monte Carlo seed when the case file does not set one: a case file&apos;s own value wins. The same seed gives the same numbers.</source>
        <translation>Monte-Carlo-Startwert, wenn die Falldatei keinen angibt: der eigene Wert einer Falldatei hat Vorrang. Derselbe Startwert ergibt dieselben Zahlen.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::SolvePanel</name>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="+66"/>
        <source>Impact speed from the throw distance s_p</source>
        <translation>Aufprallgeschwindigkeit aus der Wurfweite s_p</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Impact speed from the rest separation d</source>
        <translation>Aufprallgeschwindigkeit aus dem Endlagenabstand d</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point of impact from an EDR speed</source>
        <translation>Kollisionsort aus einer EDR-Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Solve for</source>
        <translation>Auflösen nach</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Solve:</source>
        <translation>&amp;Rückrechnung:</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>EDR speed at impact</source>
        <translation>EDR-Geschwindigkeit bei der Kollision</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The case&apos;s impact speed v_c0: the point of impact is computed from it.</source>
        <translation>Die Aufprallgeschwindigkeit v_c0 des Falls: aus ihr wird der Kollisionsort berechnet.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pedestrian &amp;rest position along the road:</source>
        <translation>Endlage des &amp;Fußgängers entlang der Fahrbahn:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pedestrian rest position</source>
        <translation>Endlage des Fußgängers</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>S&amp;olve</source>
        <translation>&amp;Lösen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cance&amp;l</source>
        <translation>Abbre&amp;chen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Use this &amp;speed</source>
        <translation>Diese &amp;Geschwindigkeit verwenden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Solve progress</source>
        <translation>Fortschritt der Rückrechnung</translation>
    </message>
    <message>
        <location line="+83"/>
        <source>Measured rest separation &amp;d:</source>
        <translation>Gemessener Endlagenabstand &amp;d:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured throw distance s_&amp;p:</source>
        <translation>Gemessene Wurfweite s_&amp;p:</translation>
    </message>
    <message>
        <location line="+157"/>
        <source>
Roots: %1</source>
        <translation>
Nullstellen: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+26"/>
        <source>
From the uncertain inputs (%n Monte Carlo samples, seed %1, %2 outside the model&apos;s domain): 5 % %3, median %4, 95 % %5.</source>
        <translation>
            <numerusform>
Aus den unsicheren Eingaben (%n Monte-Carlo-Stichprobe, Startwert %1, %2 außerhalb des Modellbereichs): 5 % %3, Median %4, 95 % %5.</numerusform>
            <numerusform>
Aus den unsicheren Eingaben (%n Monte-Carlo-Stichproben, Startwert %1, %2 außerhalb des Modellbereichs): 5 % %3, Median %4, 95 % %5.</numerusform>
        </translation>
    </message>
    <message>
        <location line="-112"/>
        <location line="+64"/>
        <source>Cannot solve: %1</source>
        <translation>Rückrechnung nicht möglich: %1</translation>
    </message>
    <message>
        <location line="-240"/>
        <source>&amp;EDR speed at impact (v_c0):</source>
        <translation>&amp;EDR-Geschwindigkeit bei der Kollision (v_c0):</translation>
    </message>
    <message>
        <location line="+200"/>
        <source>Solving…</source>
        <translation>Rückrechnung läuft…</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The case asks for no solve.</source>
        <translation>Der Fall verlangt keine Rückrechnung.</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+65"/>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <location line="-65"/>
        <source>The solve did not run.</source>
        <translation>Die Rückrechnung lief nicht.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 = %2
with s_p = %3, d = %4, s_c = %5.</source>
        <translation>%1 = %2
mit s_p = %3, d = %4, s_c = %5.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>
No input is uncertain: give inputs an uncertainty for an interval.</source>
        <translation>
Keine Eingabe ist unsicher: für ein Intervall Eingaben mit einer Unsicherheit versehen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>
No interval: %1</source>
        <translation>
Kein Intervall: %1</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>The case asks for no point of impact.</source>
        <translation>Der Fall verlangt keinen Kollisionsort.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot place the impact: %1</source>
        <translation>Kollisionsort nicht bestimmbar: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The point of impact was not computed.</source>
        <translation>Der Kollisionsort wurde nicht berechnet.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the fit</source>
        <translation>der Anpassung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the solve</source>
        <translation>der Rückrechnung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the inputs</source>
        <translation>den Eingaben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>At %1 (from %2) the throw distance is s_p = %3 and the vehicle travels s_c = %4.
Point of impact: %5 along the road (the pedestrian rests at %6); the vehicle comes to rest at %7.</source>
        <translation>Bei %1 (aus %2) beträgt die Wurfweite s_p = %3 und der Fahrzeugweg s_c = %4.
Kollisionsort: %5 entlang der Fahrbahn (Endlage des Fußgängers bei %6); das Fahrzeug kommt bei %7 zum Stillstand.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>
Momentum gives a vehicle delta-V of %1; the EDR recorded %2 (difference %3).</source>
        <translation>
Der Impulssatz ergibt ein Fahrzeug-Delta-V von %1; der EDR zeichnete %2 auf (Differenz %3).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>
Momentum gives a vehicle delta-V of %1; compare it with the recorded delta-V.</source>
        <translation>
Der Impulssatz ergibt ein Fahrzeug-Delta-V von %1; mit dem aufgezeichneten Delta-V vergleichen.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Use solved speed</source>
        <translation>Zurückgerechnete Geschwindigkeit verwenden</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::TaskPanel</name>
    <message>
        <source>Task %1: expected %2</source>
        <translation>Aufgabe %1: erwartet %2</translation>
    </message>
    <message>
        <source>Task %1: measured %2</source>
        <translation>Aufgabe %1: gemessen %2</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="+33"/>
        <source>Task %1</source>
        <translation>Aufgabe %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>a number</source>
        <translation>eine Zahl</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>answer in %1</source>
        <translation>Antwort in %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Check</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hint</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reveal</source>
        <translation>Aufdecken</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Export Score...</source>
        <translation>Ergebnis exportieren…</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>Type an answer first.</source>
        <translation>Zuerst eine Antwort eingeben.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot read the answer: %1</source>
        <translation>Die Antwort ist nicht lesbar: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+32"/>
        <source>This exercise cannot be graded here: %1</source>
        <translation>Diese Übung kann hier nicht bewertet werden: %1</translation>
    </message>
    <message>
        <location line="-25"/>
        <source>Correct.</source>
        <translation>Richtig.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not within the tolerance. Check your method, or ask for a hint.</source>
        <translation>Nicht innerhalb der Toleranz. Die Methode prüfen oder einen Hinweis anfordern.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>This task has no hints.</source>
        <translation>Diese Aufgabe hat keine Hinweise.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>No more hints.</source>
        <translation>Keine weiteren Hinweise.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Hint %1: %2</source>
        <translation>Hinweis %1: %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Expected (the model&apos;s answer): %1</source>
        <translation>Erwartet (Antwort des Modells): %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Measured truth: %1 (%2)</source>
        <translation>Gemessener wahrer Wert: %1 (%2)</translation>
    </message>
    <message numerus="yes">
        <location line="+24"/>
        <source>%n task(s)</source>
        <translation>
            <numerusform>%n Aufgabe</numerusform>
            <numerusform>%n Aufgaben</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Score: %1 of %2 correct</source>
        <translation>Ergebnis: %1 von %2 richtig</translation>
    </message>
    <message>
        <location line="+27"/>
        <location line="+5"/>
        <source>Export Score</source>
        <translation>Ergebnis exportieren</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Score (*.json)</source>
        <translation>Ergebnis (*.json)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ThrowPlot</name>
    <message>
        <location filename="../ui/views/throwplot.cpp" line="+17"/>
        <source>Throw distance against impact speed</source>
        <translation>Wurfweite über Aufprallgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>v_c0 = %1, s_p = %2</source>
        <translation>v_c0 = %1, s_p = %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>  |  Han-Brach: s_p = %1</source>
        <translation>  |  Han-Brach: s_p = %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>  |  solved v_c0 = %1</source>
        <translation>  |  zurückgerechnet v_c0 = %1</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::TimePlot</name>
    <message>
        <location filename="../ui/views/timeplot.cpp" line="+16"/>
        <source>Pedestrian height and distance against time</source>
        <translation>Höhe und Weg des Fußgängers über der Zeit</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>contact</source>
        <translation>Kontakt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>flight</source>
        <translation>Flug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>slide</source>
        <translation>Rutschen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rest</source>
        <translation>Endlage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>t = %1 s: pedestrian at %2, CG height %3 (%4)</source>
        <translation>t = %1 s: Fußgänger bei %2, Schwerpunkthöhe %3 (%4)</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::TornadoView</name>
    <message>
        <location filename="../ui/views/tornadoview.cpp" line="+13"/>
        <source>Tornado diagram</source>
        <translation>Tornado-Diagramm</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>%1 at %2: %3 = %4; at %5: %3 = %6</source>
        <translation>%1 bei %2: %3 = %4; bei %5: %3 = %6</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::TrainingGallery</name>
    <message>
        <location filename="../ui/training/traininggallery.cpp" line="-54"/>
        <location line="+67"/>
        <location line="+5"/>
        <location line="+5"/>
        <source>Training Gallery</source>
        <translation>Trainingsgalerie</translation>
    </message>
    <message>
        <location line="-75"/>
        <source>Exercises on instrumented crash tests with published data. Opening one starts student mode: the hidden inputs are not in the case you work, and the task panel grades your answers against the model and shows the measured truth.</source>
        <translation>Übungen an instrumentierten Crashversuchen mit veröffentlichten Daten. Das Öffnen einer Übung startet den Übungsmodus: die verborgenen Eingaben fehlen im bearbeiteten Fall, und die Aufgabenansicht bewertet Ihre Antworten anhand des Modells und zeigt den gemessenen wahren Wert.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1
%2 - %3</source>
        <translation>%1
%2 - %3</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>Discard the unsaved changes of the open case?</source>
        <translation>Die ungespeicherten Änderungen des geöffneten Falls verwerfen?</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::VehicleDiagramView</name>
    <message>
        <location filename="../ui/edr/vehiclediagramview.cpp" line="+16"/>
        <source>Vehicle diagram with the recorders and the impulse centroid</source>
        <translation>Fahrzeugskizze mit den Rekordern und dem Stoßpunkt</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Vehicle %1</source>
        <translation>Fahrzeug %1</translation>
    </message>
    <message>
        <location line="+96"/>
        <source>x = %1, y = %2 from the CG</source>
        <translation>x = %1, y = %2 ab Schwerpunkt</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Move %1</source>
        <translation>%1 verschieben</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Move the impulse centroid of vehicle %1</source>
        <translation>Stoßpunkt von Fahrzeug %1 verschieben</translation>
    </message>
</context>
<context>
    <name>PulseFiles</name>
    <message>
        <source>Could not copy the pulse table %1 next to the case: %2</source>
        <translation>Die Pulstabelle %1 konnte nicht neben den Fall kopiert werden: %2</translation>
    </message>
    <message>
        <source>%1 already holds a different pulse table %2: the case names its table %3 by that name. Save the case in another folder.</source>
        <translation>%1 enthält bereits eine andere Pulstabelle %2: Der Fall nennt seine Tabelle %3 mit diesem Namen. Speichern Sie den Fall in einem anderen Ordner.</translation>
    </message>
    <message>
        <source>The pulse table %1 lies outside the case&apos;s folder: copy it into the new folder yourself, or name it by its absolute path.</source>
        <translation>Die Pulstabelle %1 liegt außerhalb des Ordners des Falls: Kopieren Sie sie selbst in den neuen Ordner oder geben Sie sie mit ihrem absoluten Pfad an.</translation>
    </message>
    <message>
        <source>There is no bundled example %1.</source>
        <translation>Es gibt kein mitgeliefertes Beispiel %1.</translation>
    </message>
    <message>
        <source>Could not create the folder %1 for the bundled example.</source>
        <translation>Der Ordner %1 für das mitgelieferte Beispiel konnte nicht angelegt werden.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ExerciseTaskEditor</name>
    <message>
        <source>Task id:</source>
        <translation>Aufgaben-ID:</translation>
    </message>
    <message>
        <source>The question as the student reads it</source>
        <translation>Die Frage, wie sie der Lernende liest</translation>
    </message>
    <message>
        <source>Question:</source>
        <translation>Frage:</translation>
    </message>
    <message>
        <source>Input (the fit&apos;s or solve&apos;s value)</source>
        <translation>Eingabe (Wert der Anpassung oder Lösung)</translation>
    </message>
    <message>
        <source>Pedestrian output</source>
        <translation>Fußgänger-Ergebnis</translation>
    </message>
    <message>
        <source>Type I speed</source>
        <translation>Typ-I-Geschwindigkeit</translation>
    </message>
    <message>
        <source>Speed at the start of the skid</source>
        <translation>Geschwindigkeit zu Beginn der Bremsspur</translation>
    </message>
    <message>
        <source>Uncertainty percentile</source>
        <translation>Perzentil der Unsicherheit</translation>
    </message>
    <message>
        <source>EDR recorder result</source>
        <translation>Ergebnis eines EDR</translation>
    </message>
    <message>
        <source>best estimate</source>
        <translation>beste Schätzung</translation>
    </message>
    <message>
        <source>Quantity asked:</source>
        <translation>Gefragte Größe:</translation>
    </message>
    <message>
        <source>Recorder:</source>
        <translation>Rekorder:</translation>
    </message>
    <message>
        <source>Answer unit:</source>
        <translation>Einheit der Antwort:</translation>
    </message>
    <message>
        <source>relative (%)</source>
        <translation>relativ (%)</translation>
    </message>
    <message>
        <source>absolute</source>
        <translation>absolut</translation>
    </message>
    <message>
        <source>Tolerance:</source>
        <translation>Toleranz:</translation>
    </message>
    <message>
        <source>One hint a line, shown one at a time</source>
        <translation>Ein Hinweis je Zeile, einzeln gezeigt</translation>
    </message>
    <message>
        <source>Hints:</source>
        <translation>Hinweise:</translation>
    </message>
    <message>
        <source>Shown after the answer: why it is what it is, and why it differs from the truth</source>
        <translation>Nach der Antwort gezeigt: warum sie so ist und warum sie vom wahren Wert abweicht</translation>
    </message>
    <message>
        <source>Explanation:</source>
        <translation>Erklärung:</translation>
    </message>
    <message>
        <source>Measured truth</source>
        <translation>Gemessener wahrer Wert</translation>
    </message>
    <message>
        <source>Value:</source>
        <translation>Wert:</translation>
    </message>
    <message>
        <source>Where it was measured and published</source>
        <translation>Wo er gemessen und veröffentlicht wurde</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Quelle:</translation>
    </message>
    <message>
        <source>speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>CG delta-V, x (dv_cg_x)</source>
        <translation>Delta-V am SP, x (dv_cg_x)</translation>
    </message>
    <message>
        <source>CG delta-V, y (dv_cg_y)</source>
        <translation>Delta-V am SP, y (dv_cg_y)</translation>
    </message>
    <message>
        <source>CG delta-V magnitude (dv_cg)</source>
        <translation>Betrag des Delta-V am SP (dv_cg)</translation>
    </message>
    <message>
        <source>PDOF (pdof)</source>
        <translation>PDOF (pdof)</translation>
    </message>
    <message>
        <source>closing speed (closing_speed)</source>
        <translation>Annäherungsgeschwindigkeit (closing_speed)</translation>
    </message>
    <message>
        <source>end of the pulse (pulse_end)</source>
        <translation>Ende des Pulses (pulse_end)</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::SaveExerciseDialog</name>
    <message>
        <source>The student&apos;s copy would give secrets away:</source>
        <translation>Die Kopie für Lernende würde Geheimnisse verraten:</translation>
    </message>
    <message>
        <source>(plain number)</source>
        <translation>(reine Zahl)</translation>
    </message>
    <message>
        <source>Save as Exercise</source>
        <translation>Als Übung speichern</translation>
    </message>
    <message>
        <source>(untitled: Edit &gt; Case Details)</source>
        <translation>(ohne Titel: Bearbeiten &gt; Falldetails)</translation>
    </message>
    <message>
        <source>Title:</source>
        <translation>Titel:</translation>
    </message>
    <message>
        <source>What happened, what the student must find, and where the data come from. Keep measured speeds out of it.</source>
        <translation>Was geschah, was der Lernende finden soll und woher die Daten stammen. Ohne gemessene Geschwindigkeiten.</translation>
    </message>
    <message>
        <source>Brief:</source>
        <translation>Aufgabenstellung:</translation>
    </message>
    <message>
        <source>The student&apos;s copy keeps the case&apos;s notes as written: take the measured values and the answers out of them.</source>
        <translation>Die Kopie für Lernende übernimmt die Notizen des Falls unverändert: entfernen Sie daraus Messwerte und Antworten.</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Notizen:</translation>
    </message>
    <message>
        <source>Topic:</source>
        <translation>Thema:</translation>
    </message>
    <message>
        <source>Level:</source>
        <translation>Stufe:</translation>
    </message>
    <message>
        <source> (the solve&apos;s unknown)</source>
        <translation> (Unbekannte der Lösung)</translation>
    </message>
    <message>
        <source> (free in the fit)</source>
        <translation> (frei in der Anpassung)</translation>
    </message>
    <message>
        <source>Each hidden input must be the solve&apos;s unknown or free in the fit.</source>
        <translation>Jede verborgene Eingabe muss die Unbekannte der Lösung oder frei in der Anpassung sein.</translation>
    </message>
    <message>
        <source>Hidden inputs:</source>
        <translation>Verborgene Eingaben:</translation>
    </message>
    <message>
        <source>No pedestrian inputs to hide. The EDR section&apos;s known true values are left out of the student&apos;s copy.</source>
        <translation>Keine Fußgänger-Eingaben zu verbergen. Die bekannten wahren Werte des EDR-Teils fehlen in der Kopie für Lernende.</translation>
    </message>
    <message>
        <source>Add Task</source>
        <translation>Aufgabe hinzufügen</translation>
    </message>
    <message>
        <source>Remove Task</source>
        <translation>Aufgabe entfernen</translation>
    </message>
    <message>
        <source>Tasks:</source>
        <translation>Aufgaben:</translation>
    </message>
    <message>
        <source>Add a task: what the student must find.</source>
        <translation>Fügen Sie eine Aufgabe hinzu: was der Lernende finden soll.</translation>
    </message>
    <message>
        <source>Also write the student&apos;s copy (NAME.student.trajecta.json)</source>
        <translation>Auch die Kopie für Lernende schreiben (NAME.student.trajecta.json)</translation>
    </message>
    <message>
        <source>Leave the solve and fit to the student</source>
        <translation>Lösung und Anpassung dem Lernenden überlassen</translation>
    </message>
    <message>
        <source>Brief</source>
        <translation>Aufgabenstellung</translation>
    </message>
    <message>
        <source>Topic</source>
        <translation>Thema</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <source>Hidden input %1</source>
        <translation>Verborgene Eingabe %1</translation>
    </message>
    <message>
        <source>Hidden inputs</source>
        <translation>Verborgene Eingaben</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>Aufgaben</translation>
    </message>
    <message>
        <source>Task %1 (%2)</source>
        <translation>Aufgabe %1 (%2)</translation>
    </message>
    <message>
        <source>id</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>question</source>
        <translation>Frage</translation>
    </message>
    <message>
        <source>quantity asked</source>
        <translation>gefragte Größe</translation>
    </message>
    <message>
        <source>answer unit</source>
        <translation>Einheit der Antwort</translation>
    </message>
    <message>
        <source>tolerance</source>
        <translation>Toleranz</translation>
    </message>
    <message>
        <source>hints</source>
        <translation>Hinweise</translation>
    </message>
    <message>
        <source>explanation</source>
        <translation>Erklärung</translation>
    </message>
    <message>
        <source>truth&apos;s source</source>
        <translation>Quelle des wahren Werts</translation>
    </message>
    <message>
        <source>measured truth</source>
        <translation>gemessener wahrer Wert</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Could not save %1: %2</source>
        <translation>%1 konnte nicht gespeichert werden: %2</translation>
    </message>
    <message>
        <source>Trajecta cases (*.trajecta.json)</source>
        <translation>Trajecta-Fälle (*.trajecta.json)</translation>
    </message>
    <message>
        <source>This is a student&apos;s copy: it holds no hidden values. Open the trainer&apos;s copy or a case to make an exercise of it.</source>
        <translation>Dies ist eine Kopie für Lernende: sie enthält keine verborgenen Werte. Öffnen Sie die Kopie des Trainers oder einen Fall, um daraus eine Übung zu machen.</translation>
    </message>
</context>
</TS>
