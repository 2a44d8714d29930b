<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>AboutDialog</name>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="68"/>
        <source>Trajecta %1</source>
        <translation>Trajecta %1</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="70"/>
        <source>Compiler: %1</source>
        <translation>Compilador: %1</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="71"/>
        <source>Qt: %1 (built with %2)</source>
        <translation>Qt: %1 (compilado con %2)</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="73"/>
        <source>NLopt: %1</source>
        <translation>NLopt: %1</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="74"/>
        <source>Eigen: %1.%2.%3</source>
        <translation>Eigen: %1.%2.%3</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="78"/>
        <source>nlohmann-json: %1.%2.%3</source>
        <translation>nlohmann-json: %1.%2.%3</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="82"/>
        <source>Platform: %1, %2</source>
        <translation>Plataforma: %1, %2</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="155"/>
        <source>Component</source>
        <translation>Componente</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="156"/>
        <source>Version</source>
        <translation>Versión</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="157"/>
        <source>Licence</source>
        <translation>Licencia</translation>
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
        <translation>sin respuesta</translation>
    </message>
    <message>
        <source>not checked</source>
        <translation>sin comprobar</translation>
    </message>
    <message>
        <source>correct, within the tolerance of {tolerance}</source>
        <translation>correcta, dentro de la tolerancia de {tolerance}</translation>
    </message>
    <message>
        <source>incorrect: outside the tolerance of {tolerance}</source>
        <translation>incorrecta: fuera de la tolerancia de {tolerance}</translation>
    </message>
    <message>
        <source>correct, within the tolerance of {percent} %</source>
        <translation>correcta, dentro de la tolerancia de {percent} %</translation>
    </message>
    <message>
        <source>incorrect: outside the tolerance of {percent} %</source>
        <translation>incorrecta: fuera de la tolerancia de {percent} %</translation>
    </message>
    <message>
        <source>{expected} (the model&apos;s answer)</source>
        <translation>{expected} (la respuesta del modelo)</translation>
    </message>
    <message>
        <source>{truth}, measured: {source}</source>
        <translation>{truth}, medido: {source}</translation>
    </message>
    <message>
        <source>{correct} of {tasks} correct ({checked} checked)</source>
        <translation>{correct} de {tasks} correctas ({checked} comprobadas)</translation>
    </message>
    <message>
        <source>title: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>título: «{printed}» revela la entrada oculta {input} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>title: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>título: «{printed}» revela el valor real medido de la tarea {truthTask} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>title: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>título: «{printed}» revela el valor real conocido edr.known.{known} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>notes: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>notas: «{printed}» revela la entrada oculta {input} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>notes: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>notas: «{printed}» revela el valor real medido de la tarea {truthTask} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>notes: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>notas: «{printed}» revela el valor real conocido edr.known.{known} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>brief: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>enunciado: «{printed}» revela la entrada oculta {input} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>brief: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>enunciado: «{printed}» revela el valor real medido de la tarea {truthTask} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>brief: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>enunciado: «{printed}» revela el valor real conocido edr.known.{known} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>task {task}, question: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>tarea {task}, pregunta: «{printed}» revela la entrada oculta {input} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>task {task}, question: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>tarea {task}, pregunta: «{printed}» revela el valor real medido de la tarea {truthTask} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>task {task}, question: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>tarea {task}, pregunta: «{printed}» revela el valor real conocido edr.known.{known} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>task {task}, hint {hint}: &quot;{printed}&quot; gives away hidden input {input} (the student&apos;s copy keeps this text)</source>
        <translation>tarea {task}, pista {hint}: «{printed}» revela la entrada oculta {input} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>task {task}, hint {hint}: &quot;{printed}&quot; gives away the measured truth of task {truthTask} (the student&apos;s copy keeps this text)</source>
        <translation>tarea {task}, pista {hint}: «{printed}» revela el valor real medido de la tarea {truthTask} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <source>task {task}, hint {hint}: &quot;{printed}&quot; gives away the known true value edr.known.{known} (the student&apos;s copy keeps this text)</source>
        <translation>tarea {task}, pista {hint}: «{printed}» revela el valor real conocido edr.known.{known} (la copia del alumno conserva este texto)</translation>
    </message>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="31"/>
        <source>infinity</source>
        <translation>infinito</translation>
    </message>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="32"/>
        <source>-infinity</source>
        <translation>-infinito</translation>
    </message>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="33"/>
        <source>not a number</source>
        <translation>no es un número</translation>
    </message>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="75"/>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="77"/>
        <source>Warning</source>
        <translation>Advertencia</translation>
    </message>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="79"/>
        <source>Error</source>
        <translation>Error</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="16"/>
        <location filename="../core/diagnostics/catalogue.cpp" line="41"/>
        <location filename="../core/diagnostics/catalogue.cpp" line="97"/>
        <source>{text}</source>
        <translation>{text}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="19"/>
        <source>input {input} ({label}) is missing; a {impact} impact needs it</source>
        <translation>falta la entrada {input} ({label}); un impacto de tipo {impact} la necesita</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="20"/>
        <source>{input} ({label}) is not a finite number</source>
        <translation>{input} ({label}) no es un número finito</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="21"/>
        <source>{input} ({label}) must be positive; found {value}</source>
        <translation>{input} ({label}) debe ser positivo; se encontró {value}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="22"/>
        <source>{input} ({label}) must not be negative; found {value}</source>
        <translation>{input} ({label}) no debe ser negativo; se encontró {value}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="23"/>
        <source>{input} ({label}) must be positive and at least {lo}; found {value}</source>
        <translation>{input} ({label}) debe ser positivo y al menos {lo}; se encontró {value}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="24"/>
        <source>{input} ({label}) must be at most {hi}; found {value}</source>
        <translation>{input} ({label}) debe ser como máximo {hi}; se encontró {value}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="25"/>
        <source>{input} ({label}) must lie between {lo} and {hi}; found {value}</source>
        <translation>{input} ({label}) debe estar entre {lo} y {hi}; se encontró {value}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="26"/>
        <source>the pedestrian never stops: fp*cos(phi) + sin(phi) &lt;= 0 on this downhill grade (phi = {phi}, fp = {fp})</source>
        <translation>el peatón nunca se detiene: fp*cos(phi) + sin(phi) &lt;= 0 en esta pendiente descendente (phi = {phi}, fp = {fp})</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="27"/>
        <source>the vehicle stops before separation: vc0 = {value} is below sqrt(2*a0*g*s0) = {minimum} (raise vc0 or lower a0 or s0)</source>
        <translation>el vehículo se detiene antes de la separación: vc0 = {value} es menor que sqrt(2*a0*g*s0) = {minimum} (aumente vc0 o reduzca a0 o s0)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="28"/>
        <source>the model is undefined at these inputs: {reason}</source>
        <translation>el modelo no está definido con estas entradas: {reason}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="29"/>
        <source>{input} = {value} is outside {basis}, {lo} to {hi}</source>
        <translation>{input} = {value} está fuera de {basis}, de {lo} a {hi}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="30"/>
        <source>mu/fp = {ratio} is outside the published {lo} to {hi}</source>
        <translation>mu/fp = {ratio} está fuera del intervalo publicado de {lo} a {hi}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="31"/>
        <source>vaulted rider: the speed found is a lower bound (rider contact with the motorcycle or car lowers the launch speed)</source>
        <translation>motorista proyectado por encima: la velocidad hallada es un límite inferior (el contacto del motorista con la motocicleta o el turismo reduce la velocidad de lanzamiento)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="32"/>
        <source>roof vaults and somersaults have no validation data; carry and fender vault are outside the model</source>
        <translation>el salto sobre el techo y el salto mortal no tienen datos de validación; el arrastre y el salto sobre la aleta quedan fuera del modelo</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="33"/>
        <source>the ground impact stops the pedestrian along the road (v&apos;_Rx = {value} &lt;= 0): no slide is computed; check mu and theta</source>
        <translation>el impacto contra el suelo detiene al peatón a lo largo de la vía (v&apos;_Rx = {value} &lt;= 0): no se calcula deslizamiento; compruebe mu y theta</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="34"/>
        <source>measured {symbol} = {measured} differs from the model&apos;s {model} by more than 10 % and its uncertainty: the model&apos;s assumptions (one ground impact, no obstacles, planar motion) may not hold, or the inputs need a fit</source>
        <translation>el valor medido {symbol} = {measured} difiere del valor del modelo {model} en más del 10 % y de su incertidumbre: puede que no se cumplan las hipótesis del modelo (un impacto contra el suelo, sin obstáculos, movimiento plano) o que las entradas necesiten un ajuste</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="35"/>
        <source>measured {output} = {value} is negative; a {label} is zero or more</source>
        <translation>el valor medido {output} = {value} es negativo; {label} es cero o mayor</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="36"/>
        <source>tc is computed from v&apos;&apos;_c0, consistent with s2; the published ARC-CSI 2017 table computes it from v1 (before the momentum exchange), so its tc is longer</source>
        <translation>tc se calcula a partir de v&apos;&apos;_c0, coherente con s2; la tabla publicada de ARC-CSI 2017 lo calcula a partir de v1 (antes del intercambio de cantidad de movimiento), por eso su tc es más largo</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="37"/>
        <source>{input} is not in inputs: the forward outputs use the fit&apos;s value</source>
        <translation>{input} no está en las entradas: el cálculo directo usa el valor del ajuste</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="38"/>
        <source>{input} is not in inputs: the forward outputs use the solve&apos;s value</source>
        <translation>{input} no está en las entradas: el cálculo directo usa el valor de la resolución</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="39"/>
        <source>{input} is not in inputs and the fit found no value for it, so there are no forward outputs (see the fit section)</source>
        <translation>{input} no está en las entradas y el ajuste no halló ningún valor, así que no hay resultados directos (véase la sección del ajuste)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="40"/>
        <source>{input} is not in inputs and the solve found no value for it, so there are no forward outputs (see the solve section)</source>
        <translation>{input} no está en las entradas y la resolución no halló ningún valor, así que no hay resultados directos (véase la sección de la resolución)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="42"/>
        <source>unknown input &apos;{name}&apos; (expected one of {known})</source>
        <translation>entrada desconocida «{name}» (se esperaba una de {known})</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="43"/>
        <source>unknown output &apos;{name}&apos; (expected one of {known})</source>
        <translation>salida desconocida «{name}» (se esperaba una de {known})</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="44"/>
        <source>output &apos;{name}&apos; describes the vehicle, which the {impact} model ignores</source>
        <translation>la salida «{name}» describe el vehículo, que el modelo {impact} no tiene en cuenta</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="45"/>
        <source>input &apos;{input}&apos; is tied to itself</source>
        <translation>la entrada «{input}» está vinculada a sí misma</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="48"/>
        <source>the fit needs at least one free input</source>
        <translation>el ajuste necesita al menos una entrada libre</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="49"/>
        <source>the fit needs at least one measured output</source>
        <translation>el ajuste necesita al menos una salida medida</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="50"/>
        <source>the bounds of free input &apos;{input}&apos; must be two finite values with lo &lt; hi</source>
        <translation>los límites de la entrada libre «{input}» deben ser dos valores finitos con lo &lt; hi</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="51"/>
        <source>the {impact} model fixes &apos;{input}&apos;; it cannot be free</source>
        <translation>el modelo {impact} fija «{input}»; no puede ser libre</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="52"/>
        <source>input &apos;{input}&apos; is free twice</source>
        <translation>la entrada «{input}» es libre dos veces</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="53"/>
        <source>input &apos;{input}&apos; is both free and tied; remove one</source>
        <translation>la entrada «{input}» es libre y vinculada a la vez; elimine una de las dos</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="54"/>
        <source>the measured value of &apos;{output}&apos; is not finite</source>
        <translation>el valor medido de «{output}» no es finito</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="55"/>
        <source>the weight of &apos;{output}&apos; must be &gt;= 0</source>
        <translation>el peso de «{output}» debe ser &gt;= 0</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="56"/>
        <source>the limits of &apos;{output}&apos; need lo &lt;= hi</source>
        <translation>los límites de «{output}» requieren lo &lt;= hi</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="57"/>
        <source>fit cancelled; the best point found so far is reported</source>
        <translation>ajuste cancelado; se informa del mejor punto hallado hasta ahora</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="58"/>
        <source>cancelled while profiling; the fit itself is complete</source>
        <translation>cancelado durante el perfilado; el ajuste en sí está completo</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="59"/>
        <source>the model is undefined everywhere the search went inside the bounds</source>
        <translation>el modelo no está definido en ningún punto que la búsqueda recorrió dentro de los límites</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="60"/>
        <source>no point inside the bounds keeps the outputs inside their limits</source>
        <translation>ningún punto dentro de los límites mantiene las salidas dentro de sus cotas</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/diagnostics/catalogue.cpp" line="61"/>
        <source>the Jacobian of the weighted residuals has rank {rank} for {count} free inputs: the data fix only combinations of {inputs} (a ridge of equal Q), no standard error for them</source>
        <translation>
            <numerusform>el jacobiano de los residuos ponderados tiene rango {rank} para {count} entrada libre: los datos solo fijan combinaciones de {inputs} (una cresta de igual Q), sin error estándar para ellas</numerusform>
            <numerusform>el jacobiano de los residuos ponderados tiene rango {rank} para {count} entradas libres: los datos solo fijan combinaciones de {inputs} (una cresta de igual Q), sin error estándar para ellas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="62"/>
        <source>the profile of {input} reached Q = {q}, below the reported minimum: the search missed part of a ridge; add starts (samples, polish)</source>
        <translation>el perfil de {input} alcanzó Q = {q}, por debajo del mínimo indicado: la búsqueda omitió parte de una cresta; añada puntos de partida (samples, polish)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="63"/>
        <source>not determined by the data: Q stays within {tolerance} of its minimum over {percent}% of the bounds</source>
        <translation>no determinado por los datos: Q se mantiene a menos de {tolerance} de su mínimo en el {percent}% del intervalo de límites</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="64"/>
        <source>poorly determined: +-1 standard error spans more than {percent}% of the bounds</source>
        <translation>mal determinado: ±1 error estándar abarca más del {percent}% del intervalo de límites</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="65"/>
        <source>not determined: no covariance (singular Jacobian)</source>
        <translation>no determinado: sin covarianza (jacobiano singular)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="66"/>
        <source>{input} ended on a bound of its range: the data would move it further, widen the bound only with evidence</source>
        <translation>{input} terminó en un límite de su intervalo: los datos lo desplazarían más allá; amplíe el límite solo con evidencias</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/diagnostics/catalogue.cpp" line="67"/>
        <source>{measured} measurements for {count} free inputs: the fit cannot determine them all</source>
        <translation>
            <numerusform>{measured} medición para {count} entradas libres: el ajuste no puede determinarlas todas</numerusform>
            <numerusform>{measured} mediciones para {count} entradas libres: el ajuste no puede determinarlas todas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="68"/>
        <source>vaulted rider: the speed found is a lower bound (any rider contact with the motorcycle or car lowers the launch speed)</source>
        <translation>motorista proyectado por encima: la velocidad hallada es un límite inferior (cualquier contacto del motorista con la motocicleta o el turismo reduce la velocidad de lanzamiento)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="69"/>
        <source>Q = sum (w (u - u_data))^2 with distances in ft and times in s, as published; the same in every display unit system</source>
        <translation>Q = suma (w (u - u_data))^2 con distancias en ft y tiempos en s, como se publicó; igual en cualquier sistema de unidades de visualización</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="72"/>
        <source>the {impact} model fixes &apos;{unknown}&apos;; it cannot be solved for</source>
        <translation>el modelo {impact} fija «{unknown}»; no se puede despejar</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="73"/>
        <source>input &apos;{unknown}&apos; has no default search range: give a bracket</source>
        <translation>la entrada «{unknown}» no tiene intervalo de búsqueda predeterminado: indique un intervalo</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="74"/>
        <source>the bracket of &apos;{unknown}&apos; must be two finite values with lo &lt; hi</source>
        <translation>el intervalo de búsqueda de «{unknown}» debe ser dos valores finitos con lo &lt; hi</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="75"/>
        <source>the target value is not a finite number</source>
        <translation>el valor objetivo no es un número finito</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="76"/>
        <source>no {unknown} in [{lo}, {hi}] gives {target} = {value}: there {target} ranges from {min} to {max}</source>
        <translation>ningún {unknown} en [{lo}, {hi}] da {target} = {value}: ahí {target} va de {min} a {max}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="77"/>
        <source>{count} values of {unknown} give {target} = {value}, from {first} to {last}: the solution is not unique; narrow the bracket with other evidence</source>
        <translation>{count} valores de {unknown} dan {target} = {value}, de {first} a {last}: la solución no es única; acote el intervalo con otras evidencias</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="78"/>
        <source>the model is undefined for every {unknown} in [{lo}, {hi}]: {reason}</source>
        <translation>el modelo no está definido para ningún {unknown} en [{lo}, {hi}]: {reason}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="79"/>
        <source>the bracket of {unknown} lies outside its physical range</source>
        <translation>el intervalo de búsqueda de {unknown} está fuera de su rango físico</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="80"/>
        <source>no vc0 in [{lo}, {hi}] is feasible: the vehicle stops before separation below vc0 = sqrt(2 a0 g s0) = {minimum}</source>
        <translation>ningún vc0 en [{lo}, {hi}] es factible: por debajo de vc0 = sqrt(2 a0 g s0) = {minimum} el vehículo se detiene antes de la separación</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="81"/>
        <source>bracket [{lo}, {hi}] restricted to [{minimum}, {hi}]: the vehicle stops before separation below vc0 = sqrt(2 a0 g s0) = {minimum}</source>
        <translation>intervalo [{lo}, {hi}] restringido a [{minimum}, {hi}]: por debajo de vc0 = sqrt(2 a0 g s0) = {minimum} el vehículo se detiene antes de la separación</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="82"/>
        <source>bracket [{lo}, {hi}] clipped to the physical range of {unknown}</source>
        <translation>intervalo [{lo}, {hi}] recortado al rango físico de {unknown}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="83"/>
        <source>bracket restricted to its feasible part [{lo}, {hi}] (elsewhere {reason})</source>
        <translation>intervalo restringido a su parte factible [{lo}, {hi}] (en el resto, {reason})</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/diagnostics/catalogue.cpp" line="84"/>
        <source>bracket restricted to {count} feasible parts between {lo} and {hi} (elsewhere {reason})</source>
        <translation>
            <numerusform>intervalo restringido a {count} parte factible entre {lo} y {hi} (en el resto, {reason})</numerusform>
            <numerusform>intervalo restringido a {count} partes factibles entre {lo} y {hi} (en el resto, {reason})</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="87"/>
        <source>Type I formulas describe the scatter of test populations, not this case: use them as a check of the Han-Brach (Type II) result</source>
        <translation>las fórmulas de tipo I describen la dispersión de series de ensayos, no este caso: úselas como comprobación del resultado de Han-Brach (tipo II)</translation>
    </message>
    <message>
        <source>{formula} is left out: it needs a throw distance of at least fp h = {reach}, and s_p is {sp}</source>
        <translation>{formula} se omite: la fórmula necesita una distancia de proyección de al menos fp h = {reach}, y s_p es {sp}</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="88"/>
        <source>Searle&apos;s mu is taken as the pedestrian drag factor fp; H = -h (the CG falls from the launch height h to the road)</source>
        <translation>el mu de Searle se toma como factor de arrastre del peatón fp; H = -h (el centro de gravedad cae desde la altura de lanzamiento h hasta la calzada)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="89"/>
        <source>positions along the road from the case&apos;s reference, in the direction of travel: impact = pedestrian rest - s_p, vehicle rest = impact + s_c</source>
        <translation>posiciones a lo largo de la vía desde la referencia del caso, en el sentido de la marcha: impacto = posición final del peatón - s_p, posición final del vehículo = impacto + s_c</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="90"/>
        <source>dv_momentum = vc0 mp / (m + mp): the vehicle&apos;s speed change when the pedestrian takes up its speed (m: vehicle with occupants)</source>
        <translation>dv_momentum = vc0 mp / (m + mp): el cambio de velocidad del vehículo cuando el peatón adquiere su velocidad (m: vehículo con ocupantes)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="91"/>
        <source>the {impact} model ignores the vehicle: no vehicle rest and no delta-V check</source>
        <translation>el modelo {impact} no tiene en cuenta el vehículo: sin posición final del vehículo ni comprobación de delta-V</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="92"/>
        <source>the fit of vc0 found no value</source>
        <translation>el ajuste de vc0 no halló ningún valor</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="93"/>
        <source>the solve of vc0 found no value</source>
        <translation>la resolución de vc0 no halló ningún valor</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="94"/>
        <source>there is no impact speed: the inputs cannot be evaluated (see the other errors)</source>
        <translation>no hay velocidad de impacto: las entradas no se pueden evaluar (véanse los demás errores)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="95"/>
        <source>speed at the start of the skid: v^2 = v_impact^2 + 2 f g L, v_impact the impact speed vc0 (from the {source})</source>
        <translation>velocidad al inicio de la huella de frenado: v^2 = v_impact^2 + 2 f g L, con v_impact la velocidad de impacto vc0 (de {source})</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="96"/>
        <source>vaulted rider: the impact speed is a lower bound, so is this speed</source>
        <translation>motorista proyectado por encima: la velocidad de impacto es un límite inferior, y también esta velocidad</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="98"/>
        <source>{outside} of {samples} Monte Carlo samples fell outside the physical domain</source>
        <translation>{outside} de {samples} muestras de Monte Carlo cayeron fuera del dominio físico</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="101"/>
        <source>instantaneous-collision limit: rotation during the crash pulse is neglected; a large yaw during contact makes the correction inaccurate</source>
        <translation>límite de colisión instantánea: se desprecia la rotación durante el pulso de colisión; una guiñada grande durante el contacto hace imprecisa la corrección</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="102"/>
        <source>vehicle {vehicle}: yaw inertia from MacInnis et al. (SAE 970951), I = {coefficient} m L WB, with its +-{scatter} % scatter in the Monte Carlo</source>
        <translation>vehículo {vehicle}: momento de inercia de guiñada según MacInnis et al. (SAE 970951), I = {coefficient} m L WB, con su dispersión de ±{scatter} % en el Monte Carlo</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="103"/>
        <source>no restitution given: {value} assumed (closing speed at its largest)</source>
        <translation>no se indica restitución: se supone {value} (velocidad de aproximación máxima)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="104"/>
        <source>{recorder}: the recorder is on the R0 line (|R| = 0): its reading cannot be corrected to the CG; move it off the line or use another recorder</source>
        <translation>{recorder}: el registrador está sobre la línea R0 (|R| = 0): su lectura no se puede corregir al centro de gravedad; sáquelo de la línea o use otro registrador</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="105"/>
        <source>{recorder}: the corrected CG delta-V is zero: no PDOF, lever arm or closing speed</source>
        <translation>{recorder}: el delta-V corregido en el centro de gravedad es cero: sin PDOF, brazo de palanca ni velocidad de aproximación</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="106"/>
        <source>{recorder}: the PDOF is perpendicular to the relative velocity (cos phi = 0): no closing speed</source>
        <translation>{recorder}: la PDOF es perpendicular a la velocidad relativa (cos phi = 0): sin velocidad de aproximación</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="107"/>
        <source>|R| = {det}: the recorder is near the R0 line; errors in its delta-V are amplified by 1/|R| = {amplification} in the correction</source>
        <translation>|R| = {det}: el registrador está cerca de la línea R0; los errores de su delta-V se amplifican por 1/|R| = {amplification} en la corrección</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="108"/>
        <source>both components read below the threshold {threshold}: the recorder may be inside the zero box, where every correction yields zero</source>
        <translation>ambas componentes leen por debajo del umbral {threshold}: puede que el registrador esté dentro de la caja cero, donde toda corrección da cero</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="109"/>
        <source>the recorder position ({x}, {y}) is outside the outline of vehicle {vehicle}: check the position and the CG</source>
        <translation>la posición del registrador ({x}, {y}) está fuera del contorno del vehículo {vehicle}: compruebe la posición y el centro de gravedad</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="110"/>
        <source>the recorder is nearer the impulse centroid ({toCentroid}) than the CG ({toCg}): check that it was not inside the crush zone (over-estimate, or an axis rotated by crush)</source>
        <translation>el registrador está más cerca del centroide del impulso ({toCentroid}) que del centro de gravedad ({toCg}): compruebe que no estaba dentro de la zona de deformación (sobrestimación o un eje girado por la deformación)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="111"/>
        <source>estimated yaw during the pulse, 1/2 |dw| t_end = {yaw}: the instantaneous-collision assumption is approximate</source>
        <translation>guiñada estimada durante el pulso, 1/2 |dw| t_end = {yaw}: la hipótesis de colisión instantánea es aproximada</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="112"/>
        <source>|cos phi| = {cosPhi}: the closing speed divides the PDOF component by it, which amplifies errors in the PDOF and the heading</source>
        <translation>|cos phi| = {cosPhi}: la velocidad de aproximación divide la componente según la PDOF por este valor, lo que amplifica los errores de la PDOF y de la orientación</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="113"/>
        <source>the {component} record already reads {first} at its first sample ({time}): the algorithm-enable threshold may have cut the start of the pulse, so the delta-V may be under-estimated</source>
        <translation>el registro {component} ya marca {first} en su primera muestra ({time}): puede que el umbral de activación del algoritmo haya cortado el inicio del pulso, y el delta-V esté subestimado</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="114"/>
        <source>the {component} delta-V is still rising at the end of the record ({time}): the recording window may be too short and the delta-V under-estimated</source>
        <translation>el delta-V {component} sigue aumentando al final del registro ({time}): puede que la ventana de registro sea demasiado corta y el delta-V esté subestimado</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="115"/>
        <source>the {component} delta-V reaches {peak} at {peakTime}, dips to {dip} at {dipTime} and rises again until {endTime}: if the later rise is from post-impact tyre forces the crash pulse ended earlier (set pulse.end)</source>
        <translation>el delta-V {component} alcanza {peak} en {peakTime}, baja a {dip} en {dipTime} y vuelve a subir hasta {endTime}: si la subida posterior se debe a fuerzas de los neumáticos tras el impacto, el pulso de colisión terminó antes (ajuste pulse.end)</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="116"/>
        <source>after the end of the pulse the {component} delta-V dips to {dip} and then drifts upwards: post-impact tyre forces (recording window longer than the crash); the value at the end of the pulse is used</source>
        <translation>tras el final del pulso el delta-V {component} baja a {dip} y luego deriva hacia arriba: fuerzas de los neumáticos tras el impacto (ventana de registro más larga que la colisión); se usa el valor al final del pulso</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="117"/>
        <source>the {component} reading keeps changing after the end of the pulse ({atEnd} at {endTime}, {atLast} at {lastTime}): post-impact rotation or tyre forces; the value at the end of the pulse is used</source>
        <translation>la lectura {component} sigue cambiando tras el final del pulso ({atEnd} en {endTime}, {atLast} en {lastTime}): rotación o fuerzas de los neumáticos tras el impacto; se usa el valor al final del pulso</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="118"/>
        <source>the {component} pulse has a flattened peak ({intervals} intervals at the largest rate, {rate}): possible clipping at the accelerometer&apos;s range, delta-V under-estimated</source>
        <translation>el pulso {component} tiene un pico aplanado ({intervals} intervalos con la tasa máxima, {rate}): posible saturación en el rango del acelerómetro, delta-V subestimado</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="119"/>
        <source>{samples} samples is more than {max}; the Monte Carlo was skipped</source>
        <translation>{samples} muestras son más de {max}; se omitió el Monte Carlo</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="120"/>
        <source>{failed} of {samples} Monte Carlo samples fell on the R0 line, had no PDOF or had an input without a draw inside its physical limits, and were dropped</source>
        <translation>{failed} de {samples} muestras de Monte Carlo cayeron sobre la línea R0, no tenían PDOF o tenían una entrada sin extracción dentro de sus límites físicos, y se descartaron</translation>
    </message>
    <message>
        <location filename="../core/diagnostics/catalogue.cpp" line="121"/>
        <source>no Monte Carlo sample passed the selection cuts</source>
        <translation>ninguna muestra de Monte Carlo superó los criterios de selección</translation>
    </message>
</context>
<context>
    <name>FileSafety</name>
    <message>
        <location filename="../ui/document/filesafety.cpp" line="74"/>
        <location filename="../ui/document/filesafety.cpp" line="93"/>
        <source>Could not write %1: %2. The previous file, if any, is unchanged.</source>
        <translation>No se pudo escribir %1: %2. El archivo anterior, si existía, no ha cambiado.</translation>
    </message>
    <message>
        <location filename="../ui/document/filesafety.cpp" line="112"/>
        <source>Could not read %1 to keep it as %2: %3</source>
        <translation>No se pudo leer %1 para conservarlo como %2: %3</translation>
    </message>
    <message>
        <location filename="../ui/document/filesafety.cpp" line="121"/>
        <source>Could not keep the previous version of %1: %2</source>
        <translation>No se pudo conservar la versión anterior de %1: %2</translation>
    </message>
</context>
<context>
    <name>FitWords</name>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="100"/>
        <source>yes</source>
        <translation>sí</translation>
    </message>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="101"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location filename="../ui/document/diagnostictext.cpp" line="103"/>
        <source>, at a bound</source>
        <translation>, en un límite</translation>
    </message>
</context>
<context>
    <name>QDockWidget</name>
    <message>
        <location filename="../ui/training/traininggallery.cpp" line="115"/>
        <source>Exercise</source>
        <translation>Ejercicio</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="340"/>
        <source>Move recorder to another vehicle</source>
        <translation>Mover el registrador a otro vehículo</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="344"/>
        <source>Change mounting</source>
        <translation>Cambiar el montaje</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="463"/>
        <source>Change Monte Carlo corridor</source>
        <translation>Cambiar el corredor de Monte Carlo</translation>
    </message>
</context>
<context>
    <name>ExerciseLevel</name>
    <message>
        <source>introductory</source>
        <translation>inicial</translation>
    </message>
    <message>
        <source>intermediate</source>
        <translation>intermedio</translation>
    </message>
    <message>
        <source>advanced</source>
        <translation>avanzado</translation>
    </message>
</context>
<context>
    <name>ExerciseTopic</name>
    <message>
        <source>Impact speed from throw distance</source>
        <translation>Velocidad de impacto a partir de la distancia de proyección</translation>
    </message>
    <message>
        <source>Speed from rest-position separation</source>
        <translation>Velocidad a partir de la separación de las posiciones finales</translation>
    </message>
    <message>
        <source>Fitting to the evidence</source>
        <translation>Ajuste a las evidencias</translation>
    </message>
    <message>
        <source>Vaulted rider: a lower bound</source>
        <translation>Motorista proyectado: un límite inferior</translation>
    </message>
    <message>
        <source>Type I against Type II</source>
        <translation>Tipo I frente a Tipo II</translation>
    </message>
    <message>
        <source>EDR: correcting to the CG</source>
        <translation>EDR: corrección al CG</translation>
    </message>
    <message>
        <source>EDR: closing speed</source>
        <translation>EDR: velocidad de aproximación</translation>
    </message>
    <message>
        <source>EDR: which recorder to trust</source>
        <translation>EDR: en qué registrador confiar</translation>
    </message>
    <message>
        <source>EDR: the end of the pulse</source>
        <translation>EDR: el fin del pulso</translation>
    </message>
    <message>
        <source>Reading an uncertainty range</source>
        <translation>Leer un intervalo de incertidumbre</translation>
    </message>
</context>
<context>
    <name>Quantity</name>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="65"/>
        <source>vehicle speed at first contact</source>
        <translation>velocidad del vehículo en el primer contacto</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="67"/>
        <source>vehicle deceleration during contact (g)</source>
        <translation>deceleración del vehículo durante el contacto (g)</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="71"/>
        <source>vehicle deceleration after separation (g)</source>
        <translation>deceleración del vehículo tras la separación (g)</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="75"/>
        <source>vehicle travel during contact</source>
        <translation>recorrido del vehículo durante el contacto</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="78"/>
        <source>vehicle travel at constant speed after separation</source>
        <translation>recorrido del vehículo a velocidad constante tras la separación</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="80"/>
        <source>pedestrian CG travel from first contact to launch</source>
        <translation>recorrido del CG del peatón del primer contacto al lanzamiento</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="85"/>
        <source>pedestrian CG height at launch</source>
        <translation>altura del CG del peatón en el lanzamiento</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="88"/>
        <source>launch angle above the road</source>
        <translation>ángulo de lanzamiento sobre la calzada</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="95"/>
        <source>pedestrian launch speed / vehicle speed</source>
        <translation>velocidad de lanzamiento del peatón / velocidad del vehículo</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="100"/>
        <source>impulse ratio of the pedestrian-ground impact</source>
        <translation>relación de impulsos del impacto peatón-suelo</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="105"/>
        <source>pedestrian-road drag factor (g)</source>
        <translation>factor de arrastre peatón-calzada (g)</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="109"/>
        <source>road grade, positive uphill</source>
        <translation>pendiente de la vía, positiva cuesta arriba</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="112"/>
        <source>vehicle mass</source>
        <translation>masa del vehículo</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="114"/>
        <source>pedestrian mass</source>
        <translation>masa del peatón</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="116"/>
        <source>gravity</source>
        <translation>gravedad</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="131"/>
        <source>vehicle speed after the momentum exchange</source>
        <translation>velocidad del vehículo tras el intercambio de cantidad de movimiento</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="132"/>
        <source>pedestrian launch speed</source>
        <translation>velocidad de lanzamiento del peatón</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="133"/>
        <source>end of contact</source>
        <translation>fin del contacto</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="134"/>
        <source>flight range</source>
        <translation>alcance del vuelo</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="135"/>
        <source>first ground contact</source>
        <translation>primer contacto con el suelo</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="136"/>
        <source>slide/tumble distance to rest</source>
        <translation>distancia de deslizamiento/rodadura hasta la posición final</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="137"/>
        <source>throw distance, first contact to rest</source>
        <translation>distancia de proyección, del primer contacto a la posición final</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="138"/>
        <source>pedestrian at rest</source>
        <translation>peatón en posición final</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="139"/>
        <source>end of constant-speed travel</source>
        <translation>fin del recorrido a velocidad constante</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="140"/>
        <source>vehicle braking distance after separation</source>
        <translation>distancia de frenado del vehículo tras la separación</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="141"/>
        <source>vehicle travel, first contact to rest</source>
        <translation>recorrido del vehículo, del primer contacto a la posición final</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="142"/>
        <source>vehicle at rest</source>
        <translation>vehículo en posición final</translation>
    </message>
    <message>
        <location filename="../core/pedestrian/rules.cpp" line="143"/>
        <source>rest separation s_c - s_p</source>
        <translation>separación entre posiciones finales s_c - s_p</translation>
    </message>
    <message>
        <source>the vehicle&apos;s weight</source>
        <translation>el peso del vehículo</translation>
    </message>
    <message>
        <source>the overall length</source>
        <translation>la longitud total</translation>
    </message>
    <message>
        <source>the wheelbase</source>
        <translation>la batalla</translation>
    </message>
    <message>
        <source>the overall width</source>
        <translation>la anchura total</translation>
    </message>
    <message>
        <source>the yaw moment of inertia</source>
        <translation>el momento de inercia de guiñada</translation>
    </message>
    <message>
        <source>an axle weight</source>
        <translation>una carga por eje</translation>
    </message>
    <message>
        <source>the front bumper to CG distance</source>
        <translation>la distancia del paragolpes delantero al CG</translation>
    </message>
    <message>
        <source>vehicle 2&apos;s heading relative to vehicle 1</source>
        <translation>la orientación del vehículo 2 respecto al vehículo 1</translation>
    </message>
    <message>
        <source>the impulse centroid</source>
        <translation>el centroide del impulso</translation>
    </message>
    <message>
        <source>the restitution</source>
        <translation>la restitución</translation>
    </message>
    <message>
        <source>the recorder position</source>
        <translation>la posición del registrador</translation>
    </message>
    <message>
        <source>the recorder&apos;s mounting yaw</source>
        <translation>la guiñada de montaje del registrador</translation>
    </message>
    <message>
        <source>the recorded delta-V</source>
        <translation>el delta-V registrado</translation>
    </message>
    <message>
        <source>the corridor threshold</source>
        <translation>el umbral del corredor</translation>
    </message>
    <message>
        <source>the corridor offset</source>
        <translation>el desplazamiento del corredor</translation>
    </message>
    <message>
        <source>the corridor&apos;s lower factor</source>
        <translation>el factor inferior del corredor</translation>
    </message>
    <message>
        <source>the corridor&apos;s upper factor</source>
        <translation>el factor superior del corredor</translation>
    </message>
    <message>
        <source>the Monte Carlo samples</source>
        <translation>las muestras de Monte Carlo</translation>
    </message>
    <message>
        <source>the Monte Carlo seed</source>
        <translation>la semilla de Monte Carlo</translation>
    </message>
    <message>
        <source>the histogram bins</source>
        <translation>las clases del histograma</translation>
    </message>
    <message>
        <source>a pulse time</source>
        <translation>un instante del pulso</translation>
    </message>
    <message>
        <source>the MacInnis yaw-inertia factor</source>
        <translation>el factor de inercia de guiñada de MacInnis</translation>
    </message>
</context>
<context>
    <name>QuantitySpinBox</name>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="125"/>
        <source>Type a number (in %1) or a number with a unit.</source>
        <translation>Escriba un número (en %1) o un número con unidad.</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="126"/>
        <source>no unit</source>
        <translation>sin unidad</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="145"/>
        <source>“%1” is not a value here: %2</source>
        <translation>«%1» no es un valor válido aquí: %2</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="153"/>
        <source>“%1” is outside what this field takes (%2 to %3).</source>
        <translation>«%1» está fuera de lo que admite este campo (%2 a %3).</translation>
    </message>
</context>
<context>
    <name>TableActions</name>
    <message>
        <location filename="../ui/panels/tableactions.cpp" line="80"/>
        <location filename="../ui/panels/tableactions.cpp" line="86"/>
        <source>Cannot write %1: %2</source>
        <translation>No se puede escribir %1: %2</translation>
    </message>
    <message>
        <location filename="../ui/panels/tableactions.cpp" line="95"/>
        <source>&amp;Copy (TSV)</source>
        <translation>&amp;Copiar (TSV)</translation>
    </message>
    <message>
        <location filename="../ui/panels/tableactions.cpp" line="101"/>
        <source>&amp;Export CSV…</source>
        <translation>&amp;Exportar CSV…</translation>
    </message>
    <message>
        <location filename="../ui/panels/tableactions.cpp" line="104"/>
        <location filename="../ui/panels/tableactions.cpp" line="112"/>
        <source>Export CSV</source>
        <translation>Exportar CSV</translation>
    </message>
    <message>
        <location filename="../ui/panels/tableactions.cpp" line="105"/>
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="73"/>
        <source>Traffic-crash reconstruction: pedestrian throw (Han-Brach) with scene diagram and live plots.</source>
        <translation>Reconstrucción de accidentes de tráfico: proyección de peatones (Han-Brach) con croquis a escala y gráficos en vivo.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="78"/>
        <source>Case file to open (.trajecta.json). Without one, the bundled S8 example opens.</source>
        <translation>Archivo de caso que abrir (.trajecta.json). Sin él, se abre el ejemplo incluido S8.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="84"/>
        <source>Render the main window to FILE (PNG) and quit.</source>
        <translation>Dibujar la ventana principal en FILE (PNG) y salir.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="88"/>
        <source>Print the time from start to the first paint and quit.</source>
        <translation>Mostrar el tiempo desde el inicio hasta el primer dibujado y salir.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="92"/>
        <source>Show the case in &apos;imperial&apos; or &apos;metric&apos; units.</source>
        <translation>Mostrar el caso en unidades anglosajonas (&apos;imperial&apos;) o métricas (&apos;metric&apos;).</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="95"/>
        <source>Window size WxH.</source>
        <translation>Tamaño de la ventana AnchoxAlto (WxH).</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="99"/>
        <source>Bring the &apos;results&apos;, &apos;fit&apos; or &apos;solve&apos; panel to the front.</source>
        <translation>Traer al frente el panel &apos;results&apos; (resultados), &apos;fit&apos; (ajuste) o &apos;solve&apos; (resolución).</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="104"/>
        <source>Run the case&apos;s fit at start (with --panel fit).</source>
        <translation>Ejecutar el ajuste del caso al inicio (con --panel fit).</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="107"/>
        <source>Show the interface in LANGUAGE (&apos;en&apos;, &apos;de&apos; or &apos;es&apos;) for this run, whatever the settings say.</source>
        <translation>Mostrar la interfaz en LANGUAGE (&apos;en&apos;, &apos;de&apos; o &apos;es&apos;) en esta ejecución, sea cual sea la configuración.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="122"/>
        <source>could not open %1</source>
        <translation>no se pudo abrir %1</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="143"/>
        <source>expected results, fit or solve</source>
        <translation>se esperaba results, fit o solve</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="169"/>
        <source>cannot write %1</source>
        <translation>no se puede escribir %1</translation>
    </message>
</context>
<context>
    <name>trajecta::render::EdrHeatMapFigure</name>
    <message>
        <location filename="../render/edrheatmapfigure.cpp" line="149"/>
        <source>No map to show.</source>
        <translation>No hay mapa que mostrar.</translation>
    </message>
    <message>
        <location filename="../render/edrheatmapfigure.cpp" line="305"/>
        <source>recorder x from the CG (%1), forward →</source>
        <translation>x del registrador desde el CG (%1), hacia delante →</translation>
    </message>
    <message>
        <location filename="../render/edrheatmapfigure.cpp" line="310"/>
        <source>y (%1), right ↓</source>
        <translation>y (%1), derecha ↓</translation>
    </message>
    <message>
        <location filename="../render/edrheatmapfigure.cpp" line="314"/>
        <source>|Δv_%1^CG| estimated at each recorder position; reading: %2</source>
        <translation>|Δv_%1^CG| estimado en cada posición del registrador; lectura: %2</translation>
    </message>
    <message>
        <location filename="../render/edrheatmapfigure.cpp" line="318"/>
        <source>, corrected</source>
        <translation>, corregida</translation>
    </message>
</context>
<context>
    <name>trajecta::render::EdrSummaryFigure</name>
    <message>
        <location filename="../render/edrsummaryfigure.cpp" line="85"/>
        <source>|Δv| (%1)</source>
        <translation>|Δv| (%1)</translation>
    </message>
    <message>
        <location filename="../render/edrsummaryfigure.cpp" line="87"/>
        <source>|Δv^CG| per recorder: estimate ●, 5–95 % bar, min–max whiskers; raw reading ◇</source>
        <translation>|Δv^CG| por registrador: estimación ●, barra 5–95 %, bigotes mín–máx; lectura bruta ◇</translation>
    </message>
    <message>
        <location filename="../render/edrsummaryfigure.cpp" line="125"/>
        <source>reference</source>
        <translation>referencia</translation>
    </message>
</context>
<context>
    <name>trajecta::render::HistogramFigure</name>
    <message>
        <location filename="../render/histogramfigure.cpp" line="36"/>
        <source>Δv_x^CG</source>
        <translation>Δv_x^CG</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="37"/>
        <source>Δv_y^CG</source>
        <translation>Δv_y^CG</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="38"/>
        <source>|Δv^CG|</source>
        <translation>|Δv^CG|</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="39"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="40"/>
        <source>closing speed</source>
        <translation>velocidad de aproximación</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="76"/>
        <source>samples</source>
        <translation>muestras</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="84"/>
        <source>best</source>
        <translation>mejor</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="85"/>
        <source>min</source>
        <translation>mín</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="86"/>
        <source>max</source>
        <translation>máx</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="87"/>
        <source>p05</source>
        <translation>p05</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="88"/>
        <source>p50</source>
        <translation>p50</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="89"/>
        <source>p95</source>
        <translation>p95</translation>
    </message>
    <message numerus="yes">
        <location filename="../render/histogramfigure.cpp" line="123"/>
        <source>%1: %n samples</source>
        <translation>
            <numerusform>%1: %n muestra</numerusform>
            <numerusform>%1: %n muestras</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="126"/>
        <source>samples per bin</source>
        <translation>muestras por clase</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="128"/>
        <source>No sample to show.</source>
        <translation>No hay muestras que mostrar.</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="154"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location filename="../render/histogramfigure.cpp" line="164"/>
        <source>true %1</source>
        <translation>valor real %1</translation>
    </message>
</context>
<context>
    <name>trajecta::render::SceneFigure</name>
    <message>
        <location filename="../render/scenefigure.cpp" line="36"/>
        <source>CG in contact</source>
        <translation>CG en contacto</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="37"/>
        <source>CG in flight</source>
        <translation>CG en vuelo</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="38"/>
        <source>slide / tumble</source>
        <translation>deslizamiento / rodadura</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="40"/>
        <source>vehicle at first contact</source>
        <translation>vehículo en el primer contacto</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="42"/>
        <source>vehicle at separation</source>
        <translation>vehículo en la separación</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="44"/>
        <source>vehicle at rest</source>
        <translation>vehículo en posición final</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="46"/>
        <source>measured rest positions</source>
        <translation>posiciones finales medidas</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="83"/>
        <source>The model cannot be evaluated: %1</source>
        <translation>El modelo no se puede evaluar: %1</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="109"/>
        <source>road grade φ = %1</source>
        <translation>pendiente de la vía φ = %1</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="203"/>
        <source>launch</source>
        <translation>lanzamiento</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="205"/>
        <source>landing</source>
        <translation>caída</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="210"/>
        <source>rest</source>
        <translation>posición final</translation>
    </message>
    <message>
        <location filename="../render/scenefigure.cpp" line="213"/>
        <source>measured rest</source>
        <translation>posición final medida</translation>
    </message>
</context>
<context>
    <name>trajecta::render::ThrowPlotFigure</name>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="37"/>
        <source>Wood min</source>
        <translation>Wood mín</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="40"/>
        <source>Wood mean</source>
        <translation>Wood media</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="43"/>
        <source>Wood max</source>
        <translation>Wood máx</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="46"/>
        <source>Searle min</source>
        <translation>Searle mín</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="49"/>
        <source>Searle max</source>
        <translation>Searle máx</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="55"/>
        <source>Throw distance vs impact speed</source>
        <translation>Distancia de proyección frente a velocidad de impacto</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="66"/>
        <source>Han-Brach 5–95 % band</source>
        <translation>Banda Han-Brach 5–95 %</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="76"/>
        <source>Han-Brach</source>
        <translation>Han-Brach</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="79"/>
        <source>solved v_c0</source>
        <translation>v_c0 resuelta</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="82"/>
        <source>current v_c0</source>
        <translation>v_c0 actual</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="85"/>
        <source>measured s_p</source>
        <translation>s_p medida</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="143"/>
        <source>impact speed v_c0 (%1)</source>
        <translation>velocidad de impacto v_c0 (%1)</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="144"/>
        <source>throw distance s_p (%1)</source>
        <translation>distancia de proyección s_p (%1)</translation>
    </message>
    <message>
        <location filename="../render/throwplotfigure.cpp" line="148"/>
        <source>The model cannot be evaluated: %1</source>
        <translation>El modelo no se puede evaluar: %1</translation>
    </message>
    <message>
        <source>Wood min / max</source>
        <translation>Wood mín. / máx.</translation>
    </message>
    <message>
        <source>Searle min / max</source>
        <translation>Searle mín. / máx.</translation>
    </message>
</context>
<context>
    <name>trajecta::render::TimePlotFigure</name>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="21"/>
        <source>Pedestrian and vehicle vs time</source>
        <translation>Peatón y vehículo frente al tiempo</translation>
    </message>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="27"/>
        <source>pedestrian x</source>
        <translation>peatón x</translation>
    </message>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="30"/>
        <source>vehicle front</source>
        <translation>frontal del vehículo</translation>
    </message>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="33"/>
        <source>measured</source>
        <translation>medido</translation>
    </message>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="43"/>
        <source>CG height</source>
        <translation>altura del CG</translation>
    </message>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="84"/>
        <source>time from first contact (s)</source>
        <translation>tiempo desde el primer contacto (s)</translation>
    </message>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="85"/>
        <source>distance along the road (%1)</source>
        <translation>distancia a lo largo de la vía (%1)</translation>
    </message>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="86"/>
        <source>CG height (%1)</source>
        <translation>altura del CG (%1)</translation>
    </message>
    <message>
        <location filename="../render/timeplotfigure.cpp" line="92"/>
        <source>The model cannot be evaluated: %1</source>
        <translation>El modelo no se puede evaluar: %1</translation>
    </message>
</context>
<context>
    <name>trajecta::render::TornadoFigure</name>
    <message>
        <location filename="../render/tornadofigure.cpp" line="99"/>
        <source>No input carries an uncertainty.</source>
        <translation>Ninguna entrada tiene incertidumbre.</translation>
    </message>
    <message>
        <location filename="../render/tornadofigure.cpp" line="115"/>
        <source>undefined: %1</source>
        <translation>no definido: %1</translation>
    </message>
    <message>
        <location filename="../render/tornadofigure.cpp" line="169"/>
        <source>best estimate %1</source>
        <translation>mejor estimación %1</translation>
    </message>
    <message>
        <location filename="../render/tornadofigure.cpp" line="173"/>
        <source>input at its low end</source>
        <translation>entrada en su extremo inferior</translation>
    </message>
    <message>
        <location filename="../render/tornadofigure.cpp" line="174"/>
        <source>input at its high end</source>
        <translation>entrada en su extremo superior</translation>
    </message>
</context>
<context>
    <name>trajecta::render::VehicleDiagramFigure</name>
    <message>
        <source>Vehicle %1</source>
        <translation>Vehículo %1</translation>
    </message>
    <message>
        <location filename="../render/vehiclediagramfigure.cpp" line="176"/>
        <source>R0 line</source>
        <translation>línea R0</translation>
    </message>
    <message>
        <location filename="../render/vehiclediagramfigure.cpp" line="184"/>
        <source>R0 point</source>
        <translation>punto R0</translation>
    </message>
    <message>
        <location filename="../render/vehiclediagramfigure.cpp" line="202"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location filename="../render/vehiclediagramfigure.cpp" line="262"/>
        <source>Vehicle to scale, SAE axes (x forward, y right)</source>
        <translation>Vehículo a escala, ejes SAE (x hacia delante, y a la derecha)</translation>
    </message>
    <message>
        <location filename="../render/vehiclediagramfigure.cpp" line="263"/>
        <source>%1 to scale, SAE axes (x forward, y right)</source>
        <translation>%1 a escala, ejes SAE (x hacia delante, y a la derecha)</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::AboutDialog</name>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="168"/>
        <source>About Trajecta</source>
        <translation>Acerca de Trajecta</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="174"/>
        <source>Traffic-crash reconstruction: pedestrian throw with the Han-Brach model and the off-axis correction of event data recorder delta-V.</source>
        <translation>Reconstrucción de accidentes de tráfico: proyección de peatones con el modelo de Han-Brach y corrección fuera de eje del delta-V del registrador de datos de eventos (EDR).</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="176"/>
        <source>Trajecta is free software: you can redistribute it and/or modify it under the terms of the GNU General Public License as published by the Free Software Foundation, either version 3 of the License, or (at your option) any later version (GPL-3.0-or-later).</source>
        <translation>Trajecta es software libre: puede redistribuirlo y/o modificarlo según los términos de la Licencia Pública General GNU publicada por la Free Software Foundation, ya sea la versión 3 de la Licencia o (a su elección) cualquier versión posterior (GPL-3.0-or-later).</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="180"/>
        <source>It is distributed in the hope that it will be useful, but WITHOUT ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE. See the licence for details.</source>
        <translation>Se distribuye con la esperanza de que sea útil, pero SIN NINGUNA GARANTÍA; ni siquiera la garantía implícita de COMERCIABILIDAD o IDONEIDAD PARA UN FIN DETERMINADO. Consulte la licencia para más detalles.</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="187"/>
        <source>Show &amp;Licence…</source>
        <translation>Mostrar &amp;licencia…</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="191"/>
        <source>&amp;About</source>
        <translation>&amp;Acerca de</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="196"/>
        <source>&amp;Build</source>
        <translation>&amp;Compilación</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="198"/>
        <source>Trajecta is built with these components:</source>
        <translation>Trajecta está compilado con estos componentes:</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="202"/>
        <source>&amp;Components</source>
        <translation>C&amp;omponentes</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="204"/>
        <source>The methods are those of these publications; the manual (docs/) gives the equations and their limits.</source>
        <translation>Los métodos son los de estas publicaciones; el manual (docs/) recoge las ecuaciones y sus límites.</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="208"/>
        <source>&amp;Methods</source>
        <translation>&amp;Métodos</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="211"/>
        <source>About &amp;Qt</source>
        <translation>Acerca de &amp;Qt</translation>
    </message>
    <message>
        <location filename="../ui/about/aboutdialog.cpp" line="227"/>
        <source>Licence: GPL-3.0-or-later</source>
        <translation>Licencia: GPL-3.0-or-later</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::Autosave</name>
    <message>
        <location filename="../ui/document/autosave.cpp" line="122"/>
        <source>Could not create the autosave folder %1.</source>
        <translation>No se pudo crear la carpeta de guardado automático %1.</translation>
    </message>
    <message>
        <location filename="../ui/document/autosave.cpp" line="130"/>
        <source>Could not lock the autosave file %1.</source>
        <translation>No se pudo bloquear el archivo de guardado automático %1.</translation>
    </message>
    <message>
        <location filename="../ui/document/autosave.cpp" line="212"/>
        <source>%1 is not a readable recovery file.</source>
        <translation>%1 no es un archivo de recuperación legible.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::CaseDocument</name>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="81"/>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="90"/>
        <source>Untitled case</source>
        <translation>Caso sin título</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="111"/>
        <location filename="../ui/document/casedocument.cpp" line="129"/>
        <source>%1 holds neither a pedestrian nor an EDR analysis.</source>
        <translation>%1 no contiene ni un análisis de peatón ni uno de EDR.</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="148"/>
        <source>Could not save %1: %2</source>
        <translation>No se pudo guardar %1: %2</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="181"/>
        <source>recovered case</source>
        <translation>caso recuperado</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="292"/>
        <source>the case leaves inputs to its fit or solve: run the fit or the solve for the forward outputs</source>
        <translation>el caso deja entradas a su ajuste o resolución: ejecute el ajuste o la resolución para obtener los resultados directos</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="353"/>
        <source>Change %1</source>
        <translation>Cambiar %1</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="360"/>
        <source>Change uncertainty of %1</source>
        <translation>Cambiar la incertidumbre de %1</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="373"/>
        <source>Change measured %1</source>
        <translation>Cambiar %1 medido</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="374"/>
        <source>Remove measured %1</source>
        <translation>Eliminar %1 medido</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="384"/>
        <source>Change impact type</source>
        <translation>Cambiar el tipo de impacto</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="391"/>
        <source>Change fit settings</source>
        <translation>Cambiar la configuración del ajuste</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="398"/>
        <source>Change solve settings</source>
        <translation>Cambiar la configuración de la resolución</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="405"/>
        <source>Change point-of-impact settings</source>
        <translation>Cambiar la configuración del punto de impacto</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="556"/>
        <source>Untitled EDR case</source>
        <translation>Caso EDR sin título</translation>
    </message>
    <message>
        <location filename="../ui/document/casedocument.cpp" line="596"/>
        <source>Edit case details</source>
        <translation>Editar los datos del caso</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrEditorPanel</name>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="86"/>
        <source>Vehicle to edit</source>
        <translation>Vehículo que editar</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="87"/>
        <source>Recorder to edit</source>
        <translation>Registrador que editar</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="107"/>
        <source>Recorder name</source>
        <translation>Nombre del registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="109"/>
        <source>Vehicle 1</source>
        <translation>Vehículo 1</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="109"/>
        <source>Vehicle 2</source>
        <translation>Vehículo 2</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="110"/>
        <source>upside down (lateral axis reversed)</source>
        <translation>invertido (eje lateral al revés)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="111"/>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="112"/>
        <source>In</source>
        <translation>En</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="113"/>
        <source>Mounting</source>
        <translation>Montaje</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="122"/>
        <location filename="../ui/edr/edreditorpanel.cpp" line="127"/>
        <source>Monte Carlo samples</source>
        <translation>Muestras de Monte Carlo</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="125"/>
        <source>Monte Carlo seed</source>
        <translation>Semilla de Monte Carlo</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="126"/>
        <source>sample the recorder corridor</source>
        <translation>muestrear el corredor del registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="128"/>
        <source>Seed</source>
        <translation>Semilla</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="167"/>
        <source>Change %1</source>
        <translation>Cambiar %1</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="170"/>
        <source>Change the uncertainty of %1</source>
        <translation>Cambiar la incertidumbre de %1</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="175"/>
        <source>Give %1</source>
        <translation>Indicar %1</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="175"/>
        <source>Remove %1</source>
        <translation>Eliminar %1</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="189"/>
        <source>%1 %2; the case keeps its value.</source>
        <translation>%1 %2; el caso conserva su valor.</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="228"/>
        <source>weight or mass</source>
        <translation>peso o masa</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="230"/>
        <source>overall length</source>
        <translation>longitud total</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="232"/>
        <source>wheelbase</source>
        <translation>batalla</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="234"/>
        <source>overall width (outline of maps and diagrams)</source>
        <translation>anchura total (contorno de mapas y esquemas)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="236"/>
        <source>yaw inertia (absent: the MacInnis estimate)</source>
        <translation>momento de inercia de guiñada (si falta: estimación de MacInnis)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="238"/>
        <source>impulse centroid, forward of the CG</source>
        <translation>centroide del impulso, por delante del CG</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="241"/>
        <source>impulse centroid, right of the CG</source>
        <translation>centroide del impulso, a la derecha del CG</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="244"/>
        <source>heading relative to vehicle 1</source>
        <translation>orientación respecto al vehículo 1</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="271"/>
        <source>position, forward of the CG</source>
        <translation>posición, por delante del CG</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="276"/>
        <source>position, right of the CG</source>
        <translation>posición, a la derecha del CG</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="285"/>
        <source>mounting yaw of its longitudinal axis</source>
        <translation>guiñada de montaje de su eje longitudinal</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="291"/>
        <source>reading, its longitudinal axis</source>
        <translation>lectura, su eje longitudinal</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="296"/>
        <source>reading, its lateral axis</source>
        <translation>lectura, su eje lateral</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="298"/>
        <location filename="../ui/edr/edreditorpanel.cpp" line="533"/>
        <source>Import Pulse…</source>
        <translation>Importar pulso…</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="300"/>
        <source>Use the Delta-V Values</source>
        <translation>Usar los valores de delta-V</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="301"/>
        <source>Add Recorder</source>
        <translation>Añadir registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="302"/>
        <source>Remove Recorder</source>
        <translation>Eliminar registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="317"/>
        <source>Use the delta-V values</source>
        <translation>Usar los valores de delta-V</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="337"/>
        <source>Rename recorder</source>
        <translation>Renombrar registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="370"/>
        <source>Add recorder</source>
        <translation>Añadir registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="379"/>
        <source>Remove recorder</source>
        <translation>Eliminar registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="402"/>
        <source>restitution along the PDOF (absent: 0)</source>
        <translation>restitución según la PDOF (si falta: 0)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="430"/>
        <source>recording threshold (absent: 4.4 kph)</source>
        <translation>umbral de registro (si falta: 4,4 km/h)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="433"/>
        <source>offset above the threshold (absent: 2.9 kph)</source>
        <translation>desplazamiento sobre el umbral (si falta: 2,9 km/h)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="436"/>
        <source>corridor lower factor (absent: 0.90)</source>
        <translation>factor inferior del corredor (si falta: 0,90)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="439"/>
        <source>corridor upper factor (absent: 1.17)</source>
        <translation>factor superior del corredor (si falta: 1,17)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="453"/>
        <source>Change Monte Carlo samples</source>
        <translation>Cambiar las muestras de Monte Carlo</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="459"/>
        <source>Change Monte Carlo seed</source>
        <translation>Cambiar la semilla de Monte Carlo</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="494"/>
        <source>Vehicle %1: %2</source>
        <translation>Vehículo %1: %2</translation>
    </message>
    <message>
        <location filename="../ui/edr/edreditorpanel.cpp" line="533"/>
        <source>Replace Pulse…</source>
        <translation>Sustituir pulso…</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrMapsPanel</name>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="31"/>
        <source>Map scenario</source>
        <translation>Escenario del mapa</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="34"/>
        <source>Recorder model</source>
        <translation>Modelo del registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="35"/>
        <source>Reading exact</source>
        <translation>Lectura exacta</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="36"/>
        <source>Threshold and offset</source>
        <translation>Umbral y desplazamiento</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="38"/>
        <source>Corridor upper bound</source>
        <translation>Límite superior del corredor</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="40"/>
        <source>Longitudinal only</source>
        <translation>Solo longitudinal</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="43"/>
        <source>Corrections</source>
        <translation>Correcciones</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="44"/>
        <source>Undo the modelled offset or corridor before the correction</source>
        <translation>Deshacer el desplazamiento o el corredor modelados antes de la corrección</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="50"/>
        <source>Custom PDOF</source>
        <translation>PDOF personalizada</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="55"/>
        <source>Custom |Δv^CG|</source>
        <translation>|Δv^CG| personalizado</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="72"/>
        <source>Truth:</source>
        <translation>Valor real:</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="74"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="76"/>
        <source>|Δv^CG|</source>
        <translation>|Δv^CG|</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="80"/>
        <source>Reading:</source>
        <translation>Lectura:</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="140"/>
        <source>%1&apos;s estimate</source>
        <translation>Estimación de %1</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="145"/>
        <source>Preset %1</source>
        <translation>Predefinido %1</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="146"/>
        <source>Custom PDOF and magnitude</source>
        <translation>PDOF y magnitud personalizadas</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="164"/>
        <source>%1 has no estimate to map (%2): pick another truth.</source>
        <translation>%1 no tiene estimación que representar (%2): elija otro valor real.</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="204"/>
        <source>The case has no EDR section.</source>
        <translation>El caso no tiene sección EDR.</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmapspanel.cpp" line="224"/>
        <source>Vehicle %1 has no width: the map assumes half its length.</source>
        <translation>El vehículo %1 no tiene anchura: el mapa supone la mitad de su longitud.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrMonteCarloPanel</name>
    <message>
        <source>Exercise: run the Monte Carlo (or compute the results) to see the recorders&apos; estimates.</source>
        <translation>Ejercicio: ejecute el Monte Carlo (o calcule los resultados) para ver las estimaciones de los registradores.</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="50"/>
        <source>Run Monte Carlo</source>
        <translation>Ejecutar Monte Carlo</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="52"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="57"/>
        <source>Not run: the ranges need the Monte Carlo.</source>
        <translation>No ejecutado: los rangos necesitan el Monte Carlo.</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="60"/>
        <source>Recorder of the histograms</source>
        <translation>Registrador de los histogramas</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="66"/>
        <source>True Δv_x^CG</source>
        <translation>Δv_x^CG real</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="66"/>
        <source>True Δv_y^CG</source>
        <translation>Δv_y^CG real</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="67"/>
        <source>True closing speed</source>
        <translation>Velocidad de aproximación real</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="80"/>
        <source>Reference |Δv^CG|</source>
        <translation>|Δv^CG| de referencia</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="106"/>
        <source>Histograms of</source>
        <translation>Histogramas de</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="120"/>
        <source>The case changed since the last run: run the Monte Carlo again for its ranges.</source>
        <translation>El caso ha cambiado desde la última ejecución: vuelva a ejecutar el Monte Carlo para obtener sus rangos.</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="169"/>
        <source>Sampling %n draws per recorder…</source>
        <translation>
            <numerusform>Extrayendo %n muestra por registrador…</numerusform>
            <numerusform>Extrayendo %n muestras por registrador…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="238"/>
        <source>%n draws per recorder, seed as the case gives it (the command line&apos;s numbers).</source>
        <translation>
            <numerusform>%n muestra por registrador, semilla según el caso (los números de la línea de órdenes).</numerusform>
            <numerusform>%n muestras por registrador, semilla según el caso (los números de la línea de órdenes).</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="227"/>
        <source>Cancelled: no ranges.</source>
        <translation>Cancelado: sin rangos.</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="230"/>
        <source>The case changed during the run: run the Monte Carlo again.</source>
        <translation>El caso cambió durante la ejecución: vuelva a ejecutar el Monte Carlo.</translation>
    </message>
    <message>
        <source>Vehicle 1&apos;s, at its CG: marked on the histograms of vehicle 1&apos;s recorders. Saved in the case.</source>
        <translation>Del vehículo 1, en su centro de gravedad: marcado en los histogramas de los registradores del vehículo 1. Se guarda en el caso.</translation>
    </message>
    <message>
        <source>Edit known true values</source>
        <translation>Editar los valores verdaderos conocidos</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrResultsPanel</name>
    <message>
        <source>Exercise: the results are not shown until you compute them. Set up the recorders and vehicles, then compute.</source>
        <translation>Ejercicio: los resultados no se muestran hasta que los calcule. Configure los registradores y los vehículos y luego calcule.</translation>
    </message>
    <message>
        <source>Compute Results</source>
        <translation>Calcular resultados</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="35"/>
        <source>EDR results per recorder</source>
        <translation>Resultados EDR por registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="39"/>
        <source>EDR warnings</source>
        <translation>Advertencias EDR</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="43"/>
        <source>Warnings and notes (as trajecta-cli run reports them)</source>
        <translation>Advertencias y notas (tal como las indica trajecta-cli run)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="77"/>
        <source>not run</source>
        <translation>no ejecutado</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="79"/>
        <source>%1 to %2</source>
        <translation>%1 a %2</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="82"/>
        <source>Vehicle</source>
        <translation>Vehículo</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="83"/>
        <source>Reading, recorder axes</source>
        <translation>Lectura, ejes del registrador</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="87"/>
        <source>Reading, vehicle axes</source>
        <translation>Lectura, ejes del vehículo</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="91"/>
        <source>End of pulse</source>
        <translation>Fin del pulso</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="94"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="95"/>
        <source>(delta-V given)</source>
        <translation>(delta-V indicado)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="97"/>
        <source>R = [a b; c d]</source>
        <translation>R = [a b; c d]</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="106"/>
        <source>|R|</source>
        <translation>|R|</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="107"/>
        <source>Δv^CG (x, y)</source>
        <translation>Δv^CG (x, y)</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="110"/>
        <source>none: on the R0 line</source>
        <translation>ninguna: sobre la línea R0</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="114"/>
        <source>|Δv^CG|</source>
        <translation>|Δv^CG|</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="120"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="125"/>
        <source>Δω</source>
        <translation>Δω</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="130"/>
        <source>Lever arm h</source>
        <translation>Brazo de palanca h</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="134"/>
        <source>γ</source>
        <translation>γ</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="139"/>
        <source>Closing speed</source>
        <translation>Velocidad de aproximación</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="143"/>
        <source>Δv_x^CG, 5-95 %</source>
        <translation>Δv_x^CG, 5–95 %</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="145"/>
        <source>Δv_y^CG, 5-95 %</source>
        <translation>Δv_y^CG, 5–95 %</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="147"/>
        <source>Closing speed, 5-95 %</source>
        <translation>Velocidad de aproximación, 5–95 %</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="172"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="173"/>
        <source>%1 %2 at %3</source>
        <translation>%1 %2 en %3</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrresultspanel.cpp" line="184"/>
        <source>No warnings.</source>
        <translation>Sin advertencias.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrSection</name>
    <message>
        <source>Vehicle %1</source>
        <translation>Vehículo %1</translation>
    </message>
    <message>
        <source>vehicle %1</source>
        <translation>vehículo %1</translation>
    </message>
    <message>
        <source>Vehicle %1, %2</source>
        <translation>Vehículo %1, %2</translation>
    </message>
    <message>
        <source>vehicle %1, %2</source>
        <translation>vehículo %1, %2</translation>
    </message>
    <message>
        <source>Figure %1. %2 to scale in SAE axes (x forward, y right): outline and axles; plus: the CG; diamond and arrow: the impulse centroid and the direction of the estimated CG delta-V (PDOF); each recorder with its longitudinal axis as mounted and its zero box (dashed); solid line: the R0 line, where no correction exists; cross: the R0 point.</source>
        <translation>Figura %1. %2 a escala en ejes SAE (x hacia delante, y a la derecha): contorno y ejes; más: el CG; rombo y flecha: el centroide del impulso y la dirección del delta-V estimado en el CG (PDOF); cada registrador con su eje longitudinal tal como está montado y su caja cero (a trazos); línea continua: la línea R0, donde no existe corrección; cruz: el punto R0.</translation>
    </message>
    <message>
        <source>All recorders</source>
        <translation>Todos los registradores</translation>
    </message>
    <message>
        <source>Figure %1. |CG delta-V| of each recorder&apos;s vehicle as corrected from that recorder: the best estimate (dot), the Monte Carlo&apos;s 5th to 95th percentile (bar) and its minimum and maximum (whiskers) where it ran, and the module&apos;s raw reading |Δv^A| before the correction (diamond).</source>
        <translation>Figura %1. |Delta-V en el CG| del vehículo de cada registrador, corregido a partir de ese registrador: la mejor estimación (punto), los percentiles 5 a 95 del Monte Carlo (barra) y su mínimo y máximo (bigotes) donde se ejecutó, y la lectura bruta del módulo |Δv^A| antes de la corrección (rombo).</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="94"/>
        <location filename="../ui/report/edrsection.cpp" line="209"/>
        <source>Not computed: the analysis shown does not cover the EDR section.</source>
        <translation>No calculado: el análisis mostrado no abarca la sección EDR.</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="98"/>
        <source>Recorder</source>
        <translation>Registrador</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="102"/>
        <source>%1 (vehicle %2)</source>
        <translation>%1 (vehículo %2)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="117"/>
        <source>Closing speed from recorders %1 and %2: %3 (along the PDOF %4).</source>
        <translation>Velocidad de aproximación a partir de los registradores %1 y %2: %3 (según la PDOF %4).</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="136"/>
        <source>recorder %1: %2</source>
        <translation>registrador %1: %2</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="223"/>
        <source>EDR delta-V: off-axis correction</source>
        <translation>Delta-V del EDR: corrección fuera de eje</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="224"/>
        <source>A recorder away from the centre of gravity measures the CG delta-V changed by the vehicle&apos;s rotation; the correction inverts that relation (R matrix) for each recorder.</source>
        <translation>Un registrador alejado del centro de gravedad mide el delta-V del CG alterado por la rotación del vehículo; la corrección invierte esa relación (matriz R) para cada registrador.</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="227"/>
        <source>B. Scurlock, A. Rich, K. Poe, &quot;Corrections to Off-Axis Δv Measurements from Event Data Recorders&quot;, 2019.</source>
        <translation>B. Scurlock, A. Rich, K. Poe, &quot;Corrections to Off-Axis Δv Measurements from Event Data Recorders&quot;, 2019.</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="234"/>
        <source>Vehicles</source>
        <translation>Vehículos</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="235"/>
        <source>Input</source>
        <translation>Entrada</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="235"/>
        <source>Vehicle 1</source>
        <translation>Vehículo 1</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="235"/>
        <source>Vehicle 2</source>
        <translation>Vehículo 2</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="240"/>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="241"/>
        <source>Mass</source>
        <translation>Masa</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="242"/>
        <source>Length, wheelbase</source>
        <translation>Longitud, batalla</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="246"/>
        <source>Width</source>
        <translation>Anchura</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="247"/>
        <source>not given</source>
        <translation>no indicado</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="249"/>
        <source>Yaw inertia</source>
        <translation>Momento de inercia de guiñada</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="252"/>
        <source>(MacInnis et al., SAE 970951)</source>
        <translation>(MacInnis et al., SAE 970951)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="255"/>
        <source>Impulse centroid r (x, y)</source>
        <translation>Centroide del impulso r (x, y)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="259"/>
        <source>Heading relative to vehicle 1</source>
        <translation>Orientación respecto al vehículo 1</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="263"/>
        <source>Restitution</source>
        <translation>Restitución</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="264"/>
        <source>0 (not given)</source>
        <translation>0 (no indicado)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="281"/>
        <source>Position rᴬ from the CG (x, y)</source>
        <translation>Posición rᴬ desde el CG (x, y)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="283"/>
        <source>Reading, recorder axes (long., lat.)</source>
        <translation>Lectura, ejes del registrador (long., lat.)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="284"/>
        <source>Reading, vehicle axes (x, y)</source>
        <translation>Lectura, ejes del vehículo (x, y)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="286"/>
        <source>End of the crash pulse</source>
        <translation>Fin del pulso de colisión</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="288"/>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="292"/>
        <source>R matrix [[a, b], [c, d]]</source>
        <translation>Matriz R [[a, b], [c, d]]</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="295"/>
        <source>|R|</source>
        <translation>|R|</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="296"/>
        <source>CG delta-V, vehicle %1 (x, y)</source>
        <translation>Delta-V del CG, vehículo %1 (x, y)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="297"/>
        <source>|CG delta-V|, vehicle %1</source>
        <translation>|Delta-V del CG|, vehículo %1</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="299"/>
        <source>CG delta-V, vehicle %1 by momentum (x, y)</source>
        <translation>Delta-V del CG, vehículo %1 por cantidad de movimiento (x, y)</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/edrsection.cpp" line="353"/>
        <source>%n samples drawn, %1 accepted, %2 refused by the correction, %3 removed by the selection cuts%4.</source>
        <translation>
            <numerusform>%n muestra extraída, %1 aceptadas, %2 rechazadas por la corrección, %3 eliminadas por los criterios de selección%4.</numerusform>
            <numerusform>%n muestras extraídas, %1 aceptadas, %2 rechazadas por la corrección, %3 eliminadas por los criterios de selección%4.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="98"/>
        <location filename="../ui/report/edrsection.cpp" line="300"/>
        <location filename="../ui/report/edrsection.cpp" line="336"/>
        <source>PDOF</source>
        <translation>PDOF</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="302"/>
        <source>Δω, vehicle %1</source>
        <translation>Δω, vehículo %1</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="304"/>
        <source>Lever arm h, vehicle %1</source>
        <translation>Brazo de palanca h, vehículo %1</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="305"/>
        <source>γ, vehicle %1</source>
        <translation>γ, vehículo %1</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="98"/>
        <location filename="../ui/report/edrsection.cpp" line="307"/>
        <location filename="../ui/report/edrsection.cpp" line="337"/>
        <location filename="../ui/report/edrsection.cpp" line="376"/>
        <source>Closing speed</source>
        <translation>Velocidad de aproximación</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="87"/>
        <source>%1 (p05 – p95: %2 – %3)</source>
        <translation>%1 (p05 – p95: %2 – %3)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="92"/>
        <source>EDR delta-V, corrected to the centre of gravity</source>
        <translation>Delta-V del EDR, corregido al centro de gravedad</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="314"/>
        <source>Recorder %1 (vehicle %2)</source>
        <translation>Registrador %1 (vehículo %2)</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="315"/>
        <source>Quantity</source>
        <translation>Magnitud</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="315"/>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="329"/>
        <source>Monte Carlo</source>
        <translation>Monte Carlo</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="329"/>
        <source>Best</source>
        <translation>Mejor</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="329"/>
        <source>Min</source>
        <translation>Mín</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="329"/>
        <source>Max</source>
        <translation>Máx</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="329"/>
        <source>p05</source>
        <translation>p05</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="329"/>
        <source>p50</source>
        <translation>p50</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="329"/>
        <source>p95</source>
        <translation>p95</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="333"/>
        <source>CG delta-V x</source>
        <translation>Delta-V del CG x</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="334"/>
        <source>CG delta-V y</source>
        <translation>Delta-V del CG y</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="98"/>
        <location filename="../ui/report/edrsection.cpp" line="335"/>
        <source>|CG delta-V|</source>
        <translation>|Delta-V del CG|</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="359"/>
        <source>; the recorder corridor is sampled</source>
        <translation>; se muestrea el corredor del registrador</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="363"/>
        <source>Figure %1. Monte Carlo of recorder %2: distributions of Δv_x^CG, Δv_y^CG and the closing speed, with the best estimate, the 5th, 50th and 95th percentiles and the range.</source>
        <translation>Figura %1. Monte Carlo del registrador %2: distribuciones de Δv_x^CG, Δv_y^CG y la velocidad de aproximación, con la mejor estimación, los percentiles 5, 50 y 95 y el rango.</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="375"/>
        <source>Closing speed from both vehicles&apos; recorders</source>
        <translation>Velocidad de aproximación a partir de los registradores de ambos vehículos</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="376"/>
        <source>Recorders</source>
        <translation>Registradores</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="376"/>
        <source>Along the PDOF</source>
        <translation>Según la PDOF</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="377"/>
        <source>Momentum ratio m1|Δv1| / m2|Δv2|</source>
        <translation>Relación de cantidades de movimiento m1|Δv1| / m2|Δv2|</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="392"/>
        <source>No map for vehicle %1: %2</source>
        <translation>Sin mapa para el vehículo %1: %2</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="397"/>
        <source>Figure %1. |Δv_y^CG estimate| over candidate recorder positions on %2, for the CG delta-V corrected from recorder %3 at the impulse centroid, recorded through the threshold-offset model; grey: no estimate. Solid line: R0 line (no correction exists); cross: R0 point; dotted lines: zero corridors; dashed box: zero box; diamond and arrow: impulse centroid and the direction of the CG delta-V; plus: the CG; dots: the case&apos;s recorders.</source>
        <translation>Figura %1. |Estimación de Δv_y^CG| sobre las posiciones candidatas del registrador en el %2, para el delta-V del CG corregido desde el registrador %3 en el centroide del impulso, registrado mediante el modelo de umbral y desplazamiento; gris: sin estimación. Línea continua: línea R0 (no existe corrección); cruz: punto R0; líneas de puntos: corredores cero; caja discontinua: caja cero; rombo y flecha: centroide del impulso y dirección del delta-V del CG; más: el CG; puntos: los registradores del caso.</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="414"/>
        <source>Warnings</source>
        <translation>Advertencias</translation>
    </message>
    <message>
        <location filename="../ui/report/edrsection.cpp" line="421"/>
        <source>None beyond the recorders&apos; own.</source>
        <translation>Ninguna más allá de las de los registradores.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrSummaryView</name>
    <message>
        <location filename="../ui/edr/edrmontecarlopanel.cpp" line="31"/>
        <source>Monte Carlo summary of every recorder</source>
        <translation>Resumen de Monte Carlo de todos los registradores</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::EdrWorkspace</name>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="30"/>
        <source>Vehicle shown</source>
        <translation>Vehículo mostrado</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="31"/>
        <source>Vehicle 1</source>
        <translation>Vehículo 1</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="31"/>
        <source>Vehicle 2</source>
        <translation>Vehículo 2</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="36"/>
        <source>Show</source>
        <translation>Mostrar</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="64"/>
        <source>Vehicles</source>
        <translation>Vehículos</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="66"/>
        <source>Recorders</source>
        <translation>Registradores</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="68"/>
        <source>EDR Settings</source>
        <translation>Configuración EDR</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="75"/>
        <source>EDR Results</source>
        <translation>Resultados EDR</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="77"/>
        <source>Monte Carlo</source>
        <translation>Monte Carlo</translation>
    </message>
    <message>
        <location filename="../ui/edr/edrworkspace.cpp" line="134"/>
        <source>Import pulse for %1</source>
        <translation>Importar pulso para %1</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::FigureView</name>
    <message>
        <location filename="../ui/views/figureview.cpp" line="47"/>
        <source>%1: a figure is exported as .png, .svg or .pdf.</source>
        <translation>%1: una figura se exporta como .png, .svg o .pdf.</translation>
    </message>
    <message>
        <location filename="../ui/views/figureview.cpp" line="55"/>
        <source>Cannot write %1: %2</source>
        <translation>No se puede escribir %1: %2</translation>
    </message>
    <message>
        <location filename="../ui/views/figureview.cpp" line="100"/>
        <source>Could not write the figure to %1.</source>
        <translation>No se pudo escribir la figura en %1.</translation>
    </message>
    <message>
        <location filename="../ui/views/figureview.cpp" line="108"/>
        <location filename="../ui/views/figureview.cpp" line="118"/>
        <source>Export Figure</source>
        <translation>Exportar figura</translation>
    </message>
    <message>
        <location filename="../ui/views/figureview.cpp" line="109"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>Imagen PNG (*.png);;Dibujo SVG (*.svg);;Documento PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/views/figureview.cpp" line="124"/>
        <source>Export Figure as PNG, SVG or PDF…</source>
        <translation>Exportar figura como PNG, SVG o PDF…</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::FitPanel</name>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="41"/>
        <source>&amp;Free inputs and bounds</source>
        <translation>Entradas &amp;libres y límites</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="49"/>
        <source>Fit %1 free</source>
        <translation>Ajustar %1 libre</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="61"/>
        <source>%1 lower bound</source>
        <translation>%1 límite inferior</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="62"/>
        <source>%1 upper bound</source>
        <translation>%1 límite superior</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="72"/>
        <source>a2 = a0 (braking throughout)</source>
        <translation>a2 = a0 (frenada continua)</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="82"/>
        <source>&amp;Run fit</source>
        <translation>&amp;Ejecutar ajuste</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="83"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="84"/>
        <source>&amp;Apply fitted values</source>
        <translation>&amp;Aplicar valores ajustados</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="90"/>
        <source>Fit progress</source>
        <translation>Progreso del ajuste</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="106"/>
        <source>Input</source>
        <translation>Entrada</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="106"/>
        <location filename="../ui/panels/fitpanel.cpp" line="109"/>
        <source>Fitted</source>
        <translation>Ajustado</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="106"/>
        <source>Profile range</source>
        <translation>Rango del perfil</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="106"/>
        <source>Std. error</source>
        <translation>Error est.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="106"/>
        <source>Determined</source>
        <translation>Determinado</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="109"/>
        <source>Output</source>
        <translation>Salida</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="109"/>
        <source>Measured</source>
        <translation>Medido</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="109"/>
        <source>Residual</source>
        <translation>Residuo</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="109"/>
        <source>Part of Q</source>
        <translation>Parte de Q</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="118"/>
        <source>Fitted parameters</source>
        <translation>Parámetros ajustados</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="119"/>
        <source>Fit residuals</source>
        <translation>Residuos del ajuste</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="201"/>
        <source>Tie a2 to a0 in the fit, the solve and the Monte Carlo.</source>
        <translation>Vincular a2 a a0 en el ajuste, la resolución y el Monte Carlo.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="202"/>
        <source>a2 is not in the inputs: it follows a0 (the default). Give a2 a value to fit it on its own.</source>
        <translation>a2 no está en las entradas: sigue a a0 (valor predeterminado). Dé un valor a a2 para ajustarlo por separado.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="225"/>
        <source>No measured evidence: enter measured outputs in the parameter panel to fit to.</source>
        <translation>No hay evidencia medida: introduzca salidas medidas en el panel de parámetros para ajustar.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="227"/>
        <source>Fits to %1. Q = Σ (w · (model − measured))² with distances in ft and times in s, whatever the display units.</source>
        <translation>Ajusta a %1. Q = Σ (w · (modelo − medido))² con distancias en ft y tiempos en s, sean cuales sean las unidades de visualización.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="283"/>
        <source>The case asks for no fit: choose at least one free input.</source>
        <translation>El caso no pide ningún ajuste: elija al menos una entrada libre.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="311"/>
        <source>Fitting…</source>
        <translation>Ajustando…</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="328"/>
        <source>The case asks for no fit.</source>
        <translation>El caso no pide ningún ajuste.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="330"/>
        <source>The fit could not run: %1</source>
        <translation>No se pudo ejecutar el ajuste: %1</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="333"/>
        <source>Cancelled before the fit ran.</source>
        <translation>Cancelado antes de ejecutar el ajuste.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="363"/>
        <source>Fit complete</source>
        <translation>Ajuste completo</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="366"/>
        <source>Cancelled</source>
        <translation>Cancelado</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="369"/>
        <source>No feasible point</source>
        <translation>Ningún punto factible</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/panels/fitpanel.cpp" line="374"/>
        <source>%1: Q = %2 after %n evaluations; condition number %3.</source>
        <translation>
            <numerusform>%1: Q = %2 tras %n evaluación; número de condición %3.</numerusform>
            <numerusform>%1: Q = %2 tras %n evaluaciones; número de condición %3.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="384"/>
        <source>This result is of other free inputs than the case now has: run the fit again to apply it.</source>
        <translation>Este resultado corresponde a otras entradas libres distintas de las que tiene ahora el caso: vuelva a ejecutar el ajuste para aplicarlo.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="405"/>
        <source>%1 fitted at %2 lies outside its uncertainty range %3 – %4: review the range (the Monte Carlo and the tornado use it) or the fit&apos;s bounds.</source>
        <translation>%1 ajustado en %2 está fuera de su rango de incertidumbre %3 – %4: revise el rango (lo usan el Monte Carlo y el tornado) o los límites del ajuste.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="433"/>
        <source>The result is of other free inputs than the case has now.</source>
        <translation>El resultado corresponde a otras entradas libres distintas de las que tiene ahora el caso.</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="459"/>
        <source>The evidence does not fix this input (singular: no standard error).</source>
        <translation>La evidencia no fija esta entrada (singular: sin error estándar).</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="453"/>
        <source>singular</source>
        <translation>singular</translation>
    </message>
    <message>
        <location filename="../ui/panels/fitpanel.cpp" line="508"/>
        <source>Apply fit (Q = %1)</source>
        <translation>Aplicar ajuste (Q = %1)</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::HeatMapView</name>
    <message>
        <location filename="../ui/views/heatmapview.cpp" line="15"/>
        <source>Map of the off-axis correction over recorder positions</source>
        <translation>Mapa de la corrección fuera de eje sobre las posiciones del registrador</translation>
    </message>
    <message>
        <location filename="../ui/views/heatmapview.cpp" line="38"/>
        <source>recorder at x = %1, y = %2</source>
        <translation>registrador en x = %1, y = %2</translation>
    </message>
    <message>
        <location filename="../ui/views/heatmapview.cpp" line="42"/>
        <source>%1: on the R0 line, no estimate</source>
        <translation>%1: sobre la línea R0, sin estimación</translation>
    </message>
    <message>
        <location filename="../ui/views/heatmapview.cpp" line="45"/>
        <source>%1: |Δv_%2^CG| estimated %3</source>
        <translation>%1: |Δv_%2^CG| estimado %3</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::HistogramView</name>
    <message>
        <location filename="../ui/views/histogramview.cpp" line="13"/>
        <source>Monte Carlo histogram</source>
        <translation>Histograma de Monte Carlo</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/views/histogramview.cpp" line="35"/>
        <source>%1 from %2 to %3: %4 of %n samples</source>
        <translation>
            <numerusform>%1 de %2 a %3: %4 de %n muestra</numerusform>
            <numerusform>%1 de %2 a %3: %4 de %n muestras</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>trajecta::ui::InputDescription</name>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="46"/>
        <source>solved or from an EDR</source>
        <translation>resuelta o de un EDR</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="48"/>
        <source>Vehicle speed at first contact with the pedestrian (rider vault: the rider&apos;s launch speed).</source>
        <translation>Velocidad del vehículo en el primer contacto con el peatón (motorista proyectado: su velocidad de lanzamiento).</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="54"/>
        <source>vehicle weight / g</source>
        <translation>peso del vehículo / g</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="55"/>
        <source>Vehicle mass (with occupants). Only the vehicle mass enters the momentum exchange.</source>
        <translation>Masa del vehículo (con ocupantes). Solo la masa del vehículo interviene en el intercambio de cantidad de movimiento.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="61"/>
        <source>fitted; bounds 0.5-0.9</source>
        <translation>ajustado; límites 0,5–0,9</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="63"/>
        <source>Vehicle deceleration during contact (over s0), in g.</source>
        <translation>Deceleración del vehículo durante el contacto (a lo largo de s0), en g.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="67"/>
        <source>from video in the tests</source>
        <translation>del vídeo de los ensayos</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="69"/>
        <source>Vehicle travel while in contact with the pedestrian.</source>
        <translation>Recorrido del vehículo durante el contacto con el peatón.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="73"/>
        <source>wrap tests</source>
        <translation>ensayos de envolvimiento</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="74"/>
        <source>Pedestrian CG travel from first contact to launch (wrap: while the torso wraps onto the hood).</source>
        <translation>Recorrido del CG del peatón desde el primer contacto hasta el lanzamiento (envolvimiento: mientras el torso se envuelve sobre el capó).</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="80"/>
        <source>in the tests</source>
        <translation>en los ensayos</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="81"/>
        <source>Height of the pedestrian&apos;s centre of gravity at launch.</source>
        <translation>Altura del centro de gravedad del peatón en el lanzamiento.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="86"/>
        <source>wrap; forward projection 0 deg</source>
        <translation>envolvimiento; proyección frontal 0°</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="88"/>
        <source>Launch angle above the road at separation.</source>
        <translation>Ángulo de lanzamiento sobre la calzada en la separación.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="92"/>
        <source>wrap 1.0; forward projection 1.1-1.3</source>
        <translation>envolvimiento 1,0; proyección frontal 1,1–1,3</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="94"/>
        <source>Pedestrian launch speed divided by the vehicle speed after the momentum exchange, v_p0 / v&apos;&apos;_c0.</source>
        <translation>Velocidad de lanzamiento del peatón dividida por la velocidad del vehículo tras el intercambio de cantidad de movimiento, v_p0 / v&apos;&apos;_c0.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="100"/>
        <source>pedestrian weight / g</source>
        <translation>peso del peatón / g</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="102"/>
        <source>Pedestrian mass.</source>
        <translation>Masa del peatón.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="105"/>
        <source>bounds; mu/f_p 0.9-2.2, mean 1.5</source>
        <translation>límites; mu/f_p 0,9–2,2, media 1,5</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="107"/>
        <source>Impulse ratio of the pedestrian-ground impact: tangential over normal impulse (often set equal to f_p).</source>
        <translation>Relación de impulsos del impacto peatón-suelo: impulso tangencial entre normal (a menudo igual a f_p).</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="113"/>
        <source>fitted, mean 0.53, sd 0.09; literature 0.55-0.9</source>
        <translation>ajustado, media 0,53, desv. 0,09; bibliografía 0,55–0,9</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="115"/>
        <source>Pedestrian-road drag factor over the slide/tumble distance s, in g.</source>
        <translation>Factor de arrastre peatón-calzada en la distancia de deslizamiento/rodadura s, en g.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="120"/>
        <source>positive uphill</source>
        <translation>positiva cuesta arriba</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="121"/>
        <source>Road grade along the direction of travel, positive uphill; the same for vehicle and pedestrian.</source>
        <translation>Pendiente de la vía en el sentido de la marcha, positiva cuesta arriba; la misma para vehículo y peatón.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="127"/>
        <source>standard 9.80665 m/s^2</source>
        <translation>estándar 9,80665 m/s^2</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="129"/>
        <source>Acceleration of gravity.</source>
        <translation>Aceleración de la gravedad.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="133"/>
        <source>usually = a0</source>
        <translation>normalmente = a0</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="134"/>
        <source>Vehicle deceleration after separation (over s2), in g.</source>
        <translation>Deceleración del vehículo tras la separación (a lo largo de s2), en g.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="138"/>
        <source>0 when braking throughout</source>
        <translation>0 con frenada continua</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="140"/>
        <source>Vehicle travel at constant speed after separation, before braking.</source>
        <translation>Recorrido del vehículo a velocidad constante tras la separación, antes de frenar.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="161"/>
        <source>Ve&amp;hicle</source>
        <translation>&amp;Vehículo</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="163"/>
        <source>C&amp;ontact</source>
        <translation>C&amp;ontacto</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="165"/>
        <source>&amp;Launch</source>
        <translation>&amp;Lanzamiento</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="167"/>
        <source>G&amp;round</source>
        <translation>&amp;Suelo</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="169"/>
        <source>Roa&amp;d</source>
        <translation>Ví&amp;a</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="171"/>
        <source>After se&amp;paration</source>
        <translation>Tras la se&amp;paración</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="195"/>
        <source>Measured throw distance: first contact to the pedestrian&apos;s rest.</source>
        <translation>Distancia de proyección medida: del primer contacto a la posición final del peatón.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="200"/>
        <source>Measured vehicle travel: first contact to the vehicle&apos;s rest.</source>
        <translation>Recorrido medido del vehículo: del primer contacto a su posición final.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="205"/>
        <source>Time from first contact to the pedestrian at rest (video).</source>
        <translation>Tiempo desde el primer contacto hasta que el peatón se detiene (vídeo).</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="210"/>
        <source>Time from first contact to the vehicle at rest (video).</source>
        <translation>Tiempo desde el primer contacto hasta que el vehículo se detiene (vídeo).</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="215"/>
        <source>Measured flight range (first ground contact), e.g. from video.</source>
        <translation>Alcance de vuelo medido (primer contacto con el suelo), p. ej. del vídeo.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="220"/>
        <source>Measured slide/tumble distance from first ground contact to rest.</source>
        <translation>Distancia de deslizamiento/rodadura medida desde el primer contacto con el suelo hasta la posición final.</translation>
    </message>
    <message>
        <location filename="../ui/document/inputdescription.cpp" line="225"/>
        <source>Measured rest separation s_c - s_p (negative: pedestrian beyond the car).</source>
        <translation>Separación medida entre posiciones finales s_c - s_p (negativa: peatón más allá del vehículo).</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::MainWindow</name>
    <message>
        <source>Save as Exer&amp;cise…</source>
        <translation>Guardar como ejercici&amp;o…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="149"/>
        <source>Ready</source>
        <translation>Listo</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="186"/>
        <location filename="../ui/mainwindow.cpp" line="187"/>
        <source>Parameters</source>
        <translation>Parámetros</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="191"/>
        <source>Results</source>
        <translation>Resultados</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="193"/>
        <source>Fit</source>
        <translation>Ajuste</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="195"/>
        <source>Solve</source>
        <translation>Resolución</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="204"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="205"/>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="64"/>
        <source>File changed on disk</source>
        <translation>Archivo modificado en el disco</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="65"/>
        <source>%1 was changed on disk since it was opened or last saved.</source>
        <translation>%1 se modificó en el disco desde que se abrió o se guardó por última vez.</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="69"/>
        <source>Overwrite those changes with this case? The file on disk is kept as %1.</source>
        <translation>¿Sobrescribir esos cambios con este caso? El archivo del disco se conserva como %1.</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="73"/>
        <source>&amp;Overwrite</source>
        <translation>&amp;Sobrescribir</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="101"/>
        <source>Pedestrian</source>
        <translation>Peatón</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="103"/>
        <source>EDR</source>
        <translation>EDR</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="216"/>
        <source>&amp;New Pedestrian Case</source>
        <translation>&amp;Nuevo caso de peatón</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="219"/>
        <location filename="../ui/mainwindow.cpp" line="312"/>
        <source>New</source>
        <translation>Nuevo</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="222"/>
        <source>&amp;Open…</source>
        <translation>&amp;Abrir…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="223"/>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="224"/>
        <source>Save &amp;As…</source>
        <translation>Guardar &amp;como…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="233"/>
        <source>Re&amp;vert</source>
        <translation>&amp;Revertir</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="234"/>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="236"/>
        <source>&amp;Export Report as PDF…</source>
        <translation>&amp;Exportar informe como PDF…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="237"/>
        <source>&amp;Print…</source>
        <translation>&amp;Imprimir…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="249"/>
        <source>Open &amp;Recent</source>
        <translation>Abrir recien&amp;te</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="261"/>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="262"/>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="264"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="269"/>
        <source>Case &amp;Details…</source>
        <translation>Datos del ca&amp;so…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="273"/>
        <source>&amp;Settings…</source>
        <translation>&amp;Configuración…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="275"/>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="277"/>
        <source>&amp;Imperial units</source>
        <translation>Unidades a&amp;nglosajonas</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="278"/>
        <source>&amp;Metric units</source>
        <translation>Unidades &amp;métricas</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="217"/>
        <source>New E&amp;DR Case</source>
        <translation>Nuevo caso E&amp;DR</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="239"/>
        <source>Print Previe&amp;w…</source>
        <translation>&amp;Vista previa de impresión…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="243"/>
        <source>Open E&amp;xample</source>
        <translation>Abrir e&amp;jemplo</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="292"/>
        <source>&amp;Zoom In</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="294"/>
        <source>Zoom &amp;Out</source>
        <translation>A&amp;lejar</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="295"/>
        <source>&amp;Fit Scene to View</source>
        <translation>A&amp;justar escena a la vista</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="304"/>
        <source>&amp;Reset Layout</source>
        <translation>&amp;Restablecer disposición</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="306"/>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="307"/>
        <source>&amp;Manual</source>
        <translation>&amp;Manual</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="308"/>
        <source>&amp;Training Gallery...</source>
        <translation>&amp;Galería de ejercicios…</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="309"/>
        <source>&amp;About Trajecta</source>
        <translation>&amp;Acerca de Trajecta</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="355"/>
        <source>Example</source>
        <translation>Ejemplo</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="358"/>
        <source>Opened the bundled example %1</source>
        <translation>Abierto el ejemplo incluido %1</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="367"/>
        <location filename="../ui/mainwindow.cpp" line="472"/>
        <source>Open case</source>
        <translation>Abrir caso</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="374"/>
        <source>Opened %1</source>
        <translation>Abierto %1</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="380"/>
        <source>%1[*] — Trajecta</source>
        <translation>%1[*] — Trajecta</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="418"/>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="419"/>
        <source>%1 has unsaved changes. Save them?</source>
        <translation>%1 tiene cambios sin guardar. ¿Guardarlos?</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="434"/>
        <location filename="../ui/mainwindow.cpp" line="459"/>
        <source>Save case</source>
        <translation>Guardar caso</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="437"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="449"/>
        <source>Save case as</source>
        <translation>Guardar caso como</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="449"/>
        <location filename="../ui/mainwindow.cpp" line="473"/>
        <source>Trajecta cases (*.trajecta.json);;JSON (*.json)</source>
        <translation>Casos de Trajecta (*.trajecta.json);;JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="484"/>
        <location filename="../ui/mainwindow.cpp" line="490"/>
        <source>Revert</source>
        <translation>Revertir</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="485"/>
        <source>Discard every change since %1 was last saved?</source>
        <translation>¿Descartar todos los cambios desde la última vez que se guardó %1?</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="511"/>
        <source>The case has no pedestrian analysis.</source>
        <translation>El caso no tiene análisis de peatón.</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="512"/>
        <source>The case has no EDR analysis.</source>
        <translation>El caso no tiene análisis EDR.</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="577"/>
        <source>Export Report as PDF</source>
        <translation>Exportar informe como PDF</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="578"/>
        <source>PDF files (*.pdf)</source>
        <translation>Archivos PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="583"/>
        <source>Report written to %1</source>
        <translation>Informe escrito en %1</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="585"/>
        <source>Export Report</source>
        <translation>Exportar informe</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="594"/>
        <location filename="../ui/mainwindow.cpp" line="602"/>
        <source>Print Report</source>
        <translation>Imprimir informe</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="602"/>
        <source>The printer could not be started.</source>
        <translation>No se pudo iniciar la impresora.</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="622"/>
        <source>case</source>
        <translation>caso</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="644"/>
        <source>Case Details</source>
        <translation>Datos del caso</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="650"/>
        <source>YYYY-MM-DD</source>
        <translation>AAAA-MM-DD</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="653"/>
        <source>&amp;Title:</source>
        <translation>&amp;Título:</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="654"/>
        <source>&amp;Investigator:</source>
        <translation>&amp;Investigador:</translation>
    </message>
    <message>
        <source>&amp;Agency:</source>
        <translation>&amp;Organismo:</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="655"/>
        <source>&amp;Date:</source>
        <translation>&amp;Fecha:</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="656"/>
        <source>&amp;Notes:</source>
        <translation>&amp;Notas:</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="678"/>
        <source>Trajecta Manual</source>
        <translation>Manual de Trajecta</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="697"/>
        <source>Print Preview</source>
        <translation>Vista previa de impresión</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="740"/>
        <location filename="../ui/mainwindow.cpp" line="764"/>
        <source>Recover unsaved work</source>
        <translation>Recuperar el trabajo sin guardar</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="741"/>
        <source>Trajecta did not close normally. Unsaved changes to %1 were kept on %2.</source>
        <translation>Trajecta no se cerró correctamente. Los cambios sin guardar de %1 se conservaron el %2.</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="747"/>
        <source>Recover them, or discard them for good?</source>
        <translation>¿Recuperarlos o descartarlos definitivamente?</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="748"/>
        <source>&amp;Recover</source>
        <translation>&amp;Recuperar</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="750"/>
        <source>&amp;Discard</source>
        <translation>&amp;Descartar</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="752"/>
        <source>&amp;Later</source>
        <translation>&amp;Más tarde</translation>
    </message>
    <message>
        <location filename="../ui/mainwindow.cpp" line="773"/>
        <source>Recovered the unsaved changes to %1</source>
        <translation>Recuperados los cambios sin guardar de %1</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ParameterPanel</name>
    <message>
        <location filename="../ui/panels/parameterpanel.cpp" line="42"/>
        <source>Wrap</source>
        <translation>Envolvimiento (wrap)</translation>
    </message>
    <message>
        <location filename="../ui/panels/parameterpanel.cpp" line="43"/>
        <source>Forward projection</source>
        <translation>Proyección frontal</translation>
    </message>
    <message>
        <location filename="../ui/panels/parameterpanel.cpp" line="45"/>
        <source>Vaulted rider</source>
        <translation>Motorista proyectado por encima</translation>
    </message>
    <message>
        <location filename="../ui/panels/parameterpanel.cpp" line="46"/>
        <source>Impact type</source>
        <translation>Tipo de impacto</translation>
    </message>
    <message>
        <location filename="../ui/panels/parameterpanel.cpp" line="48"/>
        <source>Wrap: the torso wraps onto the hood before launch. Forward projection: a blunt or high front (or a child) launches the pedestrian about parallel to the road. Vaulted rider: a motorcycle rider vaulted over a car (x_L = 0, alpha = 1, mu = f_p, the car ignored); the speed found is a lower bound.</source>
        <translation>Envolvimiento: el torso se envuelve sobre el capó antes del lanzamiento. Proyección frontal: un frontal romo o alto (o un niño) lanza al peatón aproximadamente paralelo a la calzada. Motorista proyectado por encima: un motorista proyectado por encima de un turismo (x_L = 0, alpha = 1, mu = f_p, sin tener en cuenta el turismo); la velocidad hallada es un límite inferior.</translation>
    </message>
    <message>
        <location filename="../ui/panels/parameterpanel.cpp" line="52"/>
        <source>Impact &amp;type:</source>
        <translation>&amp;Tipo de impacto:</translation>
    </message>
    <message>
        <location filename="../ui/panels/parameterpanel.cpp" line="94"/>
        <source>&amp;Measured evidence</source>
        <translation>Evidencia &amp;medida</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::PedestrianSection</name>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="82"/>
        <source>converged</source>
        <translation>convergido</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="84"/>
        <source>cancelled (the best point found so far)</source>
        <translation>cancelado (el mejor punto hallado hasta ahora)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="86"/>
        <location filename="../ui/report/pedestriansection.cpp" line="102"/>
        <source>infeasible</source>
        <translation>no factible</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="96"/>
        <location filename="../ui/report/pedestriansection.cpp" line="122"/>
        <source>solved</source>
        <translation>resuelto</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="98"/>
        <source>no solution in the bracket</source>
        <translation>sin solución en el intervalo</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="100"/>
        <source>several solutions</source>
        <translation>varias soluciones</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="114"/>
        <source>default</source>
        <translation>predeterminado</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="116"/>
        <source>fixed by the impact type</source>
        <translation>fijado por el tipo de impacto</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="118"/>
        <source>not used for this impact type</source>
        <translation>no se usa con este tipo de impacto</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="120"/>
        <source>fitted</source>
        <translation>ajustado</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="124"/>
        <source>tied to a fitted or solved input</source>
        <translation>vinculado a una entrada ajustada o resuelta</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="201"/>
        <source>Not computed: %1</source>
        <translation>No calculado: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="202"/>
        <source>Not computed: the analysis shown is the forward stage only.</source>
        <translation>No calculado: el análisis mostrado es solo la etapa directa.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="223"/>
        <source>Pedestrian throw: method</source>
        <translation>Proyección del peatón: método</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="224"/>
        <source>Han-Brach vehicle-pedestrian impact mechanics model (a Type II, physics-based throw model), impact type: %1.</source>
        <translation>Modelo de mecánica del impacto vehículo-peatón de Han-Brach (un modelo de proyección físico de tipo II), tipo de impacto: %1.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="227"/>
        <source>I. Han and R. M. Brach, &quot;Throw Model for Frontal Pedestrian Collisions&quot;, SAE 2001-01-0898.</source>
        <translation>I. Han y R. M. Brach, &quot;Throw Model for Frontal Pedestrian Collisions&quot;, SAE 2001-01-0898.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="229"/>
        <source>R. M. Brach, D. Fortenbaugh, J. Van Poppel, &quot;Validation of the Han-Brach Vehicle-Pedestrian Impact Mechanics Model&quot;, on the ARC-CSI 2017 crash tests.</source>
        <translation>R. M. Brach, D. Fortenbaugh, J. Van Poppel, &quot;Validation of the Han-Brach Vehicle-Pedestrian Impact Mechanics Model&quot;, con los ensayos de choque ARC-CSI 2017.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="233"/>
        <source>Assumptions of the model</source>
        <translation>Hipótesis del modelo</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="234"/>
        <source>Planar motion: negligible lateral motion of pedestrian and vehicle.</source>
        <translation>Movimiento plano: movimiento lateral despreciable del peatón y del vehículo.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="235"/>
        <source>The pedestrian&apos;s own pre-impact speed is small enough for (1).</source>
        <translation>La velocidad propia del peatón antes del impacto es lo bastante pequeña para (1).</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="236"/>
        <source>Point-mass impact; vehicle and pedestrian interact once (no run-over, no carry).</source>
        <translation>Impacto de masas puntuales; vehículo y peatón interactúan una sola vez (sin atropello por encima ni arrastre).</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="238"/>
        <source>No rotational motion of the pedestrian in the ground impact.</source>
        <translation>Sin movimiento de rotación del peatón en el impacto contra el suelo.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="239"/>
        <source>Only the vehicle mass enters; the front shape decides wrap vs forward projection.</source>
        <translation>Solo interviene la masa del vehículo; la forma del frontal decide entre envolvimiento y proyección frontal.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="241"/>
        <source>One ground impact with a delta-V, then uniform deceleration.</source>
        <translation>Un impacto contra el suelo con un delta-V y después deceleración uniforme.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="242"/>
        <source>No impacts with curbs, poles, parked vehicles on the way to rest.</source>
        <translation>Sin impactos con bordillos, postes ni vehículos estacionados hasta la posición final.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="243"/>
        <source>No aerodynamic drag in flight.</source>
        <translation>Sin resistencia aerodinámica en vuelo.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="244"/>
        <source>Validated for wrap and forward projection. Roof vault and somersault can be computed but have no validation data; carry and fender vault are out of scope.</source>
        <translation>Validado para envolvimiento y proyección frontal. El salto sobre el techo y el salto mortal se pueden calcular pero no tienen datos de validación; el arrastre y el salto sobre la aleta quedan fuera del alcance.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="248"/>
        <source>Method notes</source>
        <translation>Notas sobre el método</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="252"/>
        <source>The fit quality Q is evaluated with distances in feet and times in seconds whatever the display units, so that a fit gives the same parameters and the same Q in a metric and an imperial view.</source>
        <translation>La calidad del ajuste Q se evalúa con distancias en pies y tiempos en segundos, sean cuales sean las unidades de visualización, para que un ajuste dé los mismos parámetros y el mismo Q en una vista métrica y en una anglosajona.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="263"/>
        <source>Inputs</source>
        <translation>Entradas</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="264"/>
        <location filename="../ui/report/pedestriansection.cpp" line="296"/>
        <source>Symbol</source>
        <translation>Símbolo</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="264"/>
        <location filename="../ui/report/pedestriansection.cpp" line="620"/>
        <source>Input</source>
        <translation>Entrada</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="264"/>
        <location filename="../ui/report/pedestriansection.cpp" line="512"/>
        <location filename="../ui/report/pedestriansection.cpp" line="546"/>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="264"/>
        <location filename="../ui/report/pedestriansection.cpp" line="564"/>
        <source>Uncertainty</source>
        <translation>Incertidumbre</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="264"/>
        <location filename="../ui/report/pedestriansection.cpp" line="378"/>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="271"/>
        <source>missing</source>
        <translation>falta</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="287"/>
        <source>Outputs</source>
        <translation>Salidas</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="290"/>
        <source>The best-estimate inputs cannot be evaluated: %1</source>
        <translation>Las entradas de la mejor estimación no se pueden evaluar: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="291"/>
        <source>an input is missing</source>
        <translation>falta una entrada</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="296"/>
        <location filename="../ui/report/pedestriansection.cpp" line="400"/>
        <source>Output</source>
        <translation>Salida</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="296"/>
        <source>Model</source>
        <translation>Modelo</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="296"/>
        <location filename="../ui/report/pedestriansection.cpp" line="400"/>
        <source>Measured</source>
        <translation>Medido</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="296"/>
        <location filename="../ui/report/pedestriansection.cpp" line="400"/>
        <source>Residual</source>
        <translation>Residuo</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="317"/>
        <source>Figures</source>
        <translation>Figuras</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="319"/>
        <source>No figures: the model cannot be evaluated at the best-estimate inputs.</source>
        <translation>Sin figuras: el modelo no se puede evaluar con las entradas de la mejor estimación.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="323"/>
        <source>Figure %1. The scene to scale: vehicle at first contact, separation and rest; the pedestrian&apos;s CG path through contact, flight and slide; measured rest positions and dimensions.</source>
        <translation>Figura %1. La escena a escala: vehículo en el primer contacto, la separación y la posición final; trayectoria del CG del peatón durante el contacto, el vuelo y el deslizamiento; posiciones finales y cotas medidas.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="328"/>
        <source>Figure %1. Throw distance against impact speed: the Han-Brach curve at the case&apos;s inputs with the 5-95 % band from their uncertainties, Type I (Wood, Searle) curves, the inputs&apos; point and the measured throw distance.</source>
        <translation>Figura %1. Distancia de proyección frente a velocidad de impacto: la curva de Han-Brach con las entradas del caso y la banda del 5–95 % debida a sus incertidumbres, las curvas de tipo I (Wood, Searle), el punto de las entradas y la distancia de proyección medida.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="334"/>
        <source>Figure %1. Pedestrian CG height and distance along the road against time, with the vehicle front&apos;s position and the measured times.</source>
        <translation>Figura %1. Altura del CG del peatón y distancia a lo largo de la vía frente al tiempo, con la posición del frontal del vehículo y los tiempos medidos.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="345"/>
        <source>Fit to the evidence</source>
        <translation>Ajuste a la evidencia</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="351"/>
        <source>Status: %1. Q = %2 (distances in feet, times in seconds).</source>
        <translation>Estado: %1. Q = %2 (distancias en pies, tiempos en segundos).</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="358"/>
        <source>Determination: profile: each parameter held on a grid over its bounds with the others re-fitted; its range is where Q &lt;= Qmin + %1. Std. error: linearised from the Jacobian of the weighted residuals (pseudo-inverse of J^T J).</source>
        <translation>Determinación: perfil: cada parámetro se fija en una malla sobre sus límites y los demás se reajustan; su rango es donde Q &lt;= Qmin + %1. Error est.: linealizado a partir del jacobiano de los residuos ponderados (pseudoinversa de J^T J).</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="362"/>
        <source>Condition number of the fit: %1</source>
        <translation>Número de condición del ajuste: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="365"/>
        <source>The output limits are not all satisfied.</source>
        <translation>No se cumplen todos los límites de las salidas.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="377"/>
        <source>Parameter</source>
        <translation>Parámetro</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="377"/>
        <location filename="../ui/report/pedestriansection.cpp" line="400"/>
        <source>Fitted</source>
        <translation>Ajustado</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="377"/>
        <source>Bounds</source>
        <translation>Límites</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="377"/>
        <source>Profile range</source>
        <translation>Rango del perfil</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="378"/>
        <source>Std. error</source>
        <translation>Error est.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="378"/>
        <source>Determined</source>
        <translation>Determinado</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="400"/>
        <source>Weight</source>
        <translation>Peso</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="401"/>
        <source>Contribution to Q</source>
        <translation>Contribución a Q</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="416"/>
        <source>Solve</source>
        <translation>Resolución</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="426"/>
        <source>Status: %1</source>
        <translation>Estado: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="427"/>
        <source>Target: %1 = %2</source>
        <translation>Objetivo: %1 = %2</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="431"/>
        <source>Solved %1 = %2</source>
        <translation>Resuelto %1 = %2</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="438"/>
        <source>All roots in the bracket: %1</source>
        <translation>Todas las raíces del intervalo: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="440"/>
        <source>Search bracket: %1 – %2</source>
        <translation>Intervalo de búsqueda: %1 – %2</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="468"/>
        <source>D. P. Wood, C. K. Simms, &quot;A hybrid model for pedestrian impact and projection&quot;, Int. J. Crashworthiness 5(4), 2000: V = c_W sqrt(s_p), c_W = %1 %5 per sqrt(%6) (minimum / mean / maximum; as published, s_p = %2 gives %3 %4)</source>
        <translation>D. P. Wood, C. K. Simms, &quot;A hybrid model for pedestrian impact and projection&quot;, Int. J. Crashworthiness 5(4), 2000: V = c_W sqrt(s_p), c_W = %1 %5 por sqrt(%6) (mínimo / media / máximo; según lo publicado, s_p = %2 da %3 %4)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="485"/>
        <source>Type I checks (empirical throw-distance formulas)</source>
        <translation>Comprobaciones de tipo I (fórmulas empíricas de distancia de proyección)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="486"/>
        <source>Throw distance s_p = %1 (%2), pedestrian-ground friction μ = %3, CG height change H = %4.</source>
        <translation>Distancia de proyección s_p = %1 (%2), rozamiento peatón-suelo μ = %3, cambio de altura del CG H = %4.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="490"/>
        <source>Formula</source>
        <translation>Fórmula</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="490"/>
        <source>Impact speed</source>
        <translation>Velocidad de impacto</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="490"/>
        <source>Source</source>
        <translation>Fuente</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="494"/>
        <source>Han-Brach (this case&apos;s v_c0)</source>
        <translation>Han-Brach (v_c0 de este caso)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="495"/>
        <source>I. Han and R. M. Brach, SAE 2001-01-0898</source>
        <translation>I. Han y R. M. Brach, SAE 2001-01-0898</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="505"/>
        <source>Point of impact from the recorded speed</source>
        <translation>Punto de impacto a partir de la velocidad registrada</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="512"/>
        <location filename="../ui/report/pedestriansection.cpp" line="546"/>
        <source>Quantity</source>
        <translation>Magnitud</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="514"/>
        <source>Impact speed v_c0 (from the %1)</source>
        <translation>Velocidad de impacto v_c0 (de %1)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="516"/>
        <source>Throw distance s_p at that speed</source>
        <translation>Distancia de proyección s_p a esa velocidad</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="517"/>
        <source>Pedestrian rest position</source>
        <translation>Posición final del peatón</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="518"/>
        <source>Impact position</source>
        <translation>Posición del impacto</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="520"/>
        <source>Vehicle travel to rest s_c</source>
        <translation>Recorrido del vehículo hasta la posición final s_c</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="521"/>
        <source>Vehicle rest position</source>
        <translation>Posición final del vehículo</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="524"/>
        <source>Vehicle delta-V by momentum</source>
        <translation>Delta-V del vehículo por cantidad de movimiento</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="526"/>
        <source>Recorded delta-V</source>
        <translation>Delta-V registrado</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="527"/>
        <source>Difference (momentum - recorded)</source>
        <translation>Diferencia (cantidad de movimiento - registrado)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="541"/>
        <source>Skid to impact</source>
        <translation>Huella de frenado hasta el impacto</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="547"/>
        <source>Skid length L</source>
        <translation>Longitud de la huella de frenado L</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="548"/>
        <source>Drag factor f</source>
        <translation>Factor de arrastre f</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="550"/>
        <source>Impact speed (from the %1)</source>
        <translation>Velocidad de impacto (de %1)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="552"/>
        <source>Speed at the start of the skid (a lower bound)</source>
        <translation>Velocidad al inicio de la huella de frenado (límite inferior)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="553"/>
        <location filename="../ui/report/pedestriansection.cpp" line="742"/>
        <source>Speed at the start of the skid</source>
        <translation>Velocidad al inicio de la huella de frenado</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="579"/>
        <source>Monte Carlo of %1</source>
        <translation>Monte Carlo de %1</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="586"/>
        <source>Best</source>
        <translation>Mejor</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="586"/>
        <source>Min</source>
        <translation>Mín</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="586"/>
        <source>p05</source>
        <translation>p05</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="586"/>
        <source>p50</source>
        <translation>p50</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="586"/>
        <source>p95</source>
        <translation>p95</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="586"/>
        <source>Max</source>
        <translation>Máx</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="586"/>
        <source>Mean</source>
        <translation>Media</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="586"/>
        <source>SD</source>
        <translation>Desv.</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/pedestriansection.cpp" line="596"/>
        <source>%n samples drawn (seed %1), %2 valid, %3 outside the model&apos;s domain. 95 % confidence of the percentiles: p05 %4 – %5, p95 %6 – %7.</source>
        <translation>
            <numerusform>%n muestra extraída (semilla %1), %2 válidas, %3 fuera del dominio del modelo. Confianza del 95 % de los percentiles: p05 %4 – %5, p95 %6 – %7.</numerusform>
            <numerusform>%n muestras extraídas (semilla %1), %2 válidas, %3 fuera del dominio del modelo. Confianza del 95 % de los percentiles: p05 %4 – %5, p95 %6 – %7.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="606"/>
        <source>Figure %1. Monte Carlo distribution of %2 with the best estimate, the 5th, 50th and 95th percentiles and the range.</source>
        <translation>Figura %1. Distribución de Monte Carlo de %2 con la mejor estimación, los percentiles 5, 50 y 95 y el rango.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="617"/>
        <source>Tornado: %1 at each input&apos;s low and high end, the others at their best estimates (best %2)</source>
        <translation>Tornado: %1 en los extremos inferior y superior de cada entrada, las demás en su mejor estimación (mejor %2)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="620"/>
        <source>Low</source>
        <translation>Inferior</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="620"/>
        <source>High</source>
        <translation>Superior</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="620"/>
        <source>%1 at low</source>
        <translation>%1 en el inferior</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="621"/>
        <source>%1 at high</source>
        <translation>%1 en el superior</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="621"/>
        <source>Swing</source>
        <translation>Variación</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="631"/>
        <source>Figure %1. Tornado diagram of %2: each bar spans %2 from the best estimate to its value at the input&apos;s low or high end; the line is the best estimate.</source>
        <translation>Figura %1. Diagrama de tornado de %2: cada barra abarca %2 desde la mejor estimación hasta su valor en el extremo inferior o superior de la entrada; la línea es la mejor estimación.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="658"/>
        <source>fit: </source>
        <translation>ajuste: </translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="669"/>
        <source>solve: </source>
        <translation>resolución: </translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="671"/>
        <source>uncertainty: </source>
        <translation>incertidumbre: </translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="693"/>
        <source>below the range of the Type I formulas</source>
        <translation>por debajo del rango de las fórmulas de tipo I</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="694"/>
        <source>above the range of the Type I formulas</source>
        <translation>por encima del rango de las fórmulas de tipo I</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="695"/>
        <source>inside the range of the Type I formulas</source>
        <translation>dentro del rango de las fórmulas de tipo I</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="696"/>
        <source>Type II against Type I: the Han-Brach impact speed %1 lies %2, %3 to %4, at the throw distance s_p = %5 (%6). The Type I formulas describe the scatter of test populations; the Han-Brach model is this case&apos;s.</source>
        <translation>Tipo II frente a tipo I: la velocidad de impacto de Han-Brach %1 está %2, de %3 a %4, con la distancia de proyección s_p = %5 (%6). Las fórmulas de tipo I describen la dispersión de series de ensayos; el modelo de Han-Brach es el de este caso.</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="706"/>
        <source>Pedestrian impact speed</source>
        <translation>Velocidad de impacto del peatón</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="707"/>
        <source>Method</source>
        <translation>Método</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="707"/>
        <source>Best estimate</source>
        <translation>Mejor estimación</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="707"/>
        <source>Range</source>
        <translation>Rango</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="707"/>
        <source>From</source>
        <translation>De</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="720"/>
        <source>%1: %2 – %3</source>
        <translation>%1: %2 – %3</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="727"/>
        <location filename="../ui/report/pedestriansection.cpp" line="738"/>
        <source>p05 – p95</source>
        <translation>p05 – p95</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="731"/>
        <source>profile</source>
        <translation>perfil</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="732"/>
        <source>Han-Brach (Type II) v_c0</source>
        <translation>Han-Brach (tipo II) v_c0</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="733"/>
        <source>the case&apos;s input</source>
        <translation>la entrada del caso</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="736"/>
        <source>Han-Brach Monte Carlo of %1</source>
        <translation>Monte Carlo de Han-Brach de %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/pedestriansection.cpp" line="739"/>
        <source>%n samples, seed %1</source>
        <translation>
            <numerusform>%n muestra, semilla %1</numerusform>
            <numerusform>%n muestras, semilla %1</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="741"/>
        <source>Speed at the start of the skid (lower bound)</source>
        <translation>Velocidad al inicio de la huella de frenado (límite inferior)</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="743"/>
        <source>skid to impact</source>
        <translation>huella de frenado hasta el impacto</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="747"/>
        <source>Type I: %1</source>
        <translation>Tipo I: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="748"/>
        <source>s_p = %1</source>
        <translation>s_p = %1</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="760"/>
        <source>Warnings</source>
        <translation>Advertencias</translation>
    </message>
    <message>
        <location filename="../ui/report/pedestriansection.cpp" line="763"/>
        <source>None: the inputs are inside the published validation ranges and no evidence breaks an assumption.</source>
        <translation>Ninguna: las entradas están dentro de los rangos de validación publicados y ninguna evidencia contradice una hipótesis.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/panels/plotspanel.cpp" line="17"/>
        <source>Move the cursor over a plot for a readout.</source>
        <translation>Mueva el cursor sobre un gráfico para leer sus valores.</translation>
    </message>
    <message>
        <location filename="../ui/panels/plotspanel.cpp" line="27"/>
        <source>Throw plot readout</source>
        <translation>Lectura del gráfico de proyección</translation>
    </message>
    <message>
        <location filename="../ui/panels/plotspanel.cpp" line="28"/>
        <source>Time plot readout</source>
        <translation>Lectura del gráfico temporal</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::PulseImportDialog</name>
    <message>
        <source>your choice</source>
        <translation>su elección</translation>
    </message>
    <message>
        <source>Exercise: the pulse warnings are shown with the results (Compute Results in the EDR results).</source>
        <translation>Ejercicio: las advertencias del pulso se muestran con los resultados (Calcular resultados en los resultados EDR).</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="196"/>
        <source>Import Pulse for %1</source>
        <translation>Importar pulso para %1</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="198"/>
        <source>Paste the pulse table of a CDR report here, or open a CSV file. Time, longitudinal and lateral delta-V columns.</source>
        <translation>Pegue aquí la tabla de pulso de un informe CDR o abra un archivo CSV. Columnas de tiempo y de delta-V longitudinal y lateral.</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="200"/>
        <source>Pulse table text</source>
        <translation>Texto de la tabla de pulso</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="201"/>
        <source>Open File…</source>
        <translation>Abrir archivo…</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="202"/>
        <source>Paste</source>
        <translation>Pegar</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="203"/>
        <source>Time column</source>
        <translation>Columna de tiempo</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="203"/>
        <source>Longitudinal column</source>
        <translation>Columna longitudinal</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="204"/>
        <source>Lateral column</source>
        <translation>Columna lateral</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="217"/>
        <source>Time unit</source>
        <translation>Unidad de tiempo</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="218"/>
        <source>Delta-V unit</source>
        <translation>Unidad de delta-V</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="232"/>
        <source>Use This Pulse</source>
        <translation>Usar este pulso</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="259"/>
        <source>Open pulse table</source>
        <translation>Abrir tabla de pulso</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="260"/>
        <source>Tables (*.csv *.txt *.tsv);;All files (*)</source>
        <translation>Tablas (*.csv *.txt *.tsv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="265"/>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="268"/>
        <source>pasted table</source>
        <translation>tabla pegada</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="291"/>
        <source>%1 cannot be read: %2</source>
        <translation>%1 no se puede leer: %2</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="403"/>
        <source>At %1 ms (%2): recorder axes (%3, %4); mounting yaw %5%6 gives vehicle axes (%7, %8).</source>
        <translation>A %1 ms (%2): ejes del registrador (%3, %4); la guiñada de montaje %5%6 da los ejes del vehículo (%7, %8).</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="405"/>
        <source>set by hand</source>
        <translation>fijado a mano</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="405"/>
        <source>the automatic end</source>
        <translation>el final automático</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="408"/>
        <source>, upside down</source>
        <translation>, invertido</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="413"/>
        <source>No pulse warnings at this end.</source>
        <translation>Sin advertencias del pulso con este final.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::PulsePlot</name>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="40"/>
        <source>Cumulative delta-V of the pulse with the end of the pulse</source>
        <translation>Delta-V acumulado del pulso con el final del pulso</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="113"/>
        <source>No pulse read yet.</source>
        <translation>Todavía no se ha leído ningún pulso.</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="139"/>
        <source>time (ms); cumulative Δv (%1): longitudinal blue, lateral red</source>
        <translation>tiempo (ms); Δv acumulado (%1): longitudinal en azul, lateral en rojo</translation>
    </message>
    <message>
        <location filename="../ui/edr/pulseimportdialog.cpp" line="156"/>
        <source>end %1 ms</source>
        <translation>final %1 ms</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::QuantityRow</name>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="239"/>
        <source>measured</source>
        <translation>medido</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="240"/>
        <source>%1 measured</source>
        <translation>%1 medido</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="250"/>
        <source>%1 slider</source>
        <translation>%1 control deslizante</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="261"/>
        <source>exact</source>
        <translation>exacto</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="261"/>
        <source>±</source>
        <translation>±</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="261"/>
        <source>range</source>
        <translation>rango</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="261"/>
        <source>relative</source>
        <translation>relativo</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="261"/>
        <source>sd</source>
        <translation>desv.</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="262"/>
        <source>Uncertainty: exact, uniform on value ± half-width, uniform on a range, uniform on value · (1 ± rel), or normal with a standard deviation.</source>
        <translation>Incertidumbre: exacta, uniforme en valor ± semiancho, uniforme en un rango, uniforme en valor · (1 ± rel) o normal con una desviación típica.</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="265"/>
        <source>%1 uncertainty</source>
        <translation>%1 incertidumbre</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="403"/>
        <source>published %1 – %2</source>
        <translation>publicado %1 – %2</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="438"/>
        <source>%1 half-width</source>
        <translation>%1 semiancho</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="444"/>
        <source>%1 range low</source>
        <translation>%1 rango inferior</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="445"/>
        <source>%1 range high</source>
        <translation>%1 rango superior</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="454"/>
        <source>%1 relative half-width in percent</source>
        <translation>%1 semiancho relativo en porcentaje</translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="457"/>
        <source>sd </source>
        <translation>desv. </translation>
    </message>
    <message>
        <location filename="../ui/panels/quantityrow.cpp" line="459"/>
        <source>%1 standard deviation</source>
        <translation>%1 desviación típica</translation>
    </message>
    <message>
        <source>hidden in this exercise</source>
        <translation>oculto en este ejercicio</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ReportAppendix</name>
    <message>
        <location filename="../ui/report/appendix.cpp" line="79"/>
        <source>The case has not been read from a file (%1): it is shown as Trajecta writes it.</source>
        <translation>El caso no se ha leído de un archivo (%1): se muestra tal como lo escribe Trajecta.</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="81"/>
        <source>no file name</source>
        <translation>sin nombre de archivo</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="96"/>
        <source>The file on disk no longer holds the case this report analysed (unsaved edits): the case is shown as Trajecta writes it. Save the case and write the report again to have the file&apos;s own bytes here.</source>
        <translation>El archivo del disco ya no contiene el caso que analizó este informe (cambios sin guardar): el caso se muestra tal como lo escribe Trajecta. Guarde el caso y vuelva a escribir el informe para tener aquí los bytes del propio archivo.</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="114"/>
        <source>pulse of recorder %1</source>
        <translation>pulso del registrador %1</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="169"/>
        <source>Appendix: reproducibility</source>
        <translation>Apéndice: reproducibilidad</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="170"/>
        <source>Everything needed to repeat this report and every number in it: the case file as read, its fingerprint, the program that read it and the options of the run.</source>
        <translation>Todo lo necesario para repetir este informe y cada número que contiene: el archivo del caso tal como se leyó, su huella, el programa que lo leyó y las opciones de la ejecución.</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="174"/>
        <source>Fingerprints (SHA-256)</source>
        <translation>Huellas (SHA-256)</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="175"/>
        <source>File</source>
        <translation>Archivo</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="175"/>
        <source>Role</source>
        <translation>Función</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="175"/>
        <source>SHA-256</source>
        <translation>SHA-256</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="176"/>
        <source>case file, as read</source>
        <translation>archivo del caso, tal como se leyó</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="177"/>
        <source>case, as Trajecta writes it</source>
        <translation>caso, tal como lo escribe Trajecta</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="181"/>
        <source>cannot be read: %1</source>
        <translation>no se puede leer: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="186"/>
        <source>Program and build</source>
        <translation>Programa y compilación</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="187"/>
        <source>Component</source>
        <translation>Componente</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="187"/>
        <source>Version</source>
        <translation>Versión</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="188"/>
        <source>Trajecta</source>
        <translation>Trajecta</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="189"/>
        <source>Compiler</source>
        <translation>Compilador</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="190"/>
        <source>Qt</source>
        <translation>Qt</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="190"/>
        <source>%1 (built against %2)</source>
        <translation>%1 (compilado con %2)</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="191"/>
        <source>NLopt</source>
        <translation>NLopt</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="192"/>
        <source>Eigen</source>
        <translation>Eigen</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="193"/>
        <source>Build type</source>
        <translation>Tipo de compilación</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="195"/>
        <source>Platform</source>
        <translation>Plataforma</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="198"/>
        <source>Options of the run</source>
        <translation>Opciones de la ejecución</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="199"/>
        <source>Option</source>
        <translation>Opción</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="199"/>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="200"/>
        <source>Units</source>
        <translation>Unidades</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="201"/>
        <source>Monte Carlo samples</source>
        <translation>Muestras de Monte Carlo</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="202"/>
        <source>Monte Carlo seed</source>
        <translation>Semilla de Monte Carlo</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="203"/>
        <source>Paper</source>
        <translation>Papel</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="206"/>
        <source>Commands</source>
        <translation>Órdenes</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="207"/>
        <source>In the case file&apos;s folder, the first command prints every number of this report (as JSON, in the same units); the second writes this report again.</source>
        <translation>En la carpeta del archivo del caso, la primera orden muestra cada número de este informe (en JSON, en las mismas unidades); la segunda vuelve a escribir este informe.</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="211"/>
        <source>Case file as read (verbatim)</source>
        <translation>Archivo del caso tal como se leyó (literal)</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="212"/>
        <source>The bytes of %1 (UTF-8; a line too long for the page continues on the next, marked ↪ in the margin).</source>
        <translation>Los bytes de %1 (UTF-8; una línea demasiado larga para la página continúa en la siguiente, marcada con ↪ en el margen).</translation>
    </message>
    <message>
        <location filename="../ui/report/appendix.cpp" line="215"/>
        <source>The case as Trajecta writes it (see above).</source>
        <translation>El caso tal como lo escribe Trajecta (véase arriba).</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ReportLayout</name>
    <message>
        <location filename="../ui/report/reportlayout.cpp" line="379"/>
        <source>Page %1 of %2</source>
        <translation>Página %1 de %2</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ReportText</name>
    <message>
        <location filename="../ui/report/reporttext.cpp" line="79"/>
        <source>exact</source>
        <translation>exacto</translation>
    </message>
    <message>
        <location filename="../ui/report/reporttext.cpp" line="81"/>
        <source>uniform ± %1</source>
        <translation>uniforme ± %1</translation>
    </message>
    <message>
        <location filename="../ui/report/reporttext.cpp" line="83"/>
        <source>uniform %1 to %2</source>
        <translation>uniforme de %1 a %2</translation>
    </message>
    <message>
        <location filename="../ui/report/reporttext.cpp" line="85"/>
        <source>uniform ± %1 %</source>
        <translation>uniforme ± %1 %</translation>
    </message>
    <message>
        <location filename="../ui/report/reporttext.cpp" line="87"/>
        <source>normal, sd %1</source>
        <translation>normal, desv. %1</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ReportWriter</name>
    <message>
        <source>Exercise</source>
        <translation>Ejercicio</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Tarea</translation>
    </message>
    <message>
        <source>Question</source>
        <translation>Pregunta</translation>
    </message>
    <message>
        <source>Answer</source>
        <translation>Respuesta</translation>
    </message>
    <message>
        <source>Grade</source>
        <translation>Calificación</translation>
    </message>
    <message>
        <source>Expected</source>
        <translation>Esperado</translation>
    </message>
    <message>
        <source>Measured truth</source>
        <translation>Valor medido</translation>
    </message>
    <message>
        <source>Score: %1</source>
        <translation>Puntuación: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="71"/>
        <source>Reconstruction report of %1, case file SHA-256 %2</source>
        <translation>Informe de reconstrucción de %1, SHA-256 del archivo del caso %2</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="135"/>
        <source>Reconstruction report</source>
        <translation>Informe de reconstrucción</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="138"/>
        <source>Investigator: %1</source>
        <translation>Investigador: %1</translation>
    </message>
    <message>
        <source>Agency: %1</source>
        <translation>Organismo: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="140"/>
        <source>Date: %1</source>
        <translation>Fecha: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="141"/>
        <source>Case file: %1</source>
        <translation>Archivo del caso: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="142"/>
        <source>Units: %1 (every value converted from the file through one unit module)</source>
        <translation>Unidades: %1 (cada valor convertido desde el archivo mediante un único módulo de unidades)</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="183"/>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="151"/>
        <source>Summary of conclusions</source>
        <translation>Resumen de conclusiones</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="157"/>
        <source>The case holds no analysis.</source>
        <translation>El caso no contiene ningún análisis.</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="158"/>
        <source>What limits these conclusions</source>
        <translation>Qué limita estas conclusiones</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="165"/>
        <source>No warning: the inputs are inside the published validation ranges and no evidence breaks an assumption of the methods.</source>
        <translation>Sin advertencias: las entradas están dentro de los rangos de validación publicados y ninguna evidencia contradice una hipótesis de los métodos.</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="169"/>
        <source>The body gives the method, the inputs and every stage behind these numbers; the appendix holds the case file as read, its SHA-256 %1 and the commands that reproduce them.</source>
        <translation>El cuerpo expone el método, las entradas y cada etapa detrás de estos números; el apéndice contiene el archivo del caso tal como se leyó, su SHA-256 %1 y las órdenes que los reproducen.</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="258"/>
        <source>Trajecta %1 · run %2</source>
        <translation>Trajecta %1 · ejecución %2</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="286"/>
        <location filename="../ui/report/reportwriter.cpp" line="314"/>
        <source>%1: cannot write: %2</source>
        <translation>%1: no se puede escribir: %2</translation>
    </message>
    <message>
        <location filename="../ui/report/reportwriter.cpp" line="309"/>
        <source>%1: the PDF could not be started</source>
        <translation>%1: no se pudo iniciar el PDF</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ResultsPanel</name>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="33"/>
        <source>Symbol</source>
        <translation>Símbolo</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="33"/>
        <source>Output</source>
        <translation>Salida</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="33"/>
        <source>Model</source>
        <translation>Modelo</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="33"/>
        <source>Measured</source>
        <translation>Medido</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="33"/>
        <source>Residual</source>
        <translation>Residuo</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="46"/>
        <source>Model outputs</source>
        <translation>Resultados del modelo</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="68"/>
        <source>&amp;Warnings</source>
        <translation>&amp;Advertencias</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="72"/>
        <source>Warnings</source>
        <translation>Advertencias</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="114"/>
        <source>The full analysis (fit, solve, checks), as trajecta-cli run computes it.</source>
        <translation>El análisis completo (ajuste, resolución, comprobaciones), tal como lo calcula trajecta-cli run.</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="116"/>
        <source>Live: the forward outputs and their checks. Run the fit or the solve for the full analysis.</source>
        <translation>En vivo: los resultados directos y sus comprobaciones. Ejecute el ajuste o la resolución para el análisis completo.</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="127"/>
        <source>%1 %2 at %3</source>
        <translation>%1 %2 en %3</translation>
    </message>
    <message>
        <location filename="../ui/panels/resultspanel.cpp" line="138"/>
        <source>No warnings: every input lies inside the validated ranges.</source>
        <translation>Sin advertencias: todas las entradas están dentro de los rangos validados.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::SceneView</name>
    <message>
        <location filename="../ui/views/sceneview.cpp" line="19"/>
        <source>Scene diagram</source>
        <translation>Croquis de la escena</translation>
    </message>
    <message>
        <location filename="../ui/views/sceneview.cpp" line="22"/>
        <source>Wheel or +/- to zoom, drag to pan, 0 to fit</source>
        <translation>Rueda o +/- para ampliar, arrastrar para desplazar, 0 para ajustar</translation>
    </message>
    <message>
        <location filename="../ui/views/sceneview.cpp" line="127"/>
        <source>%1 along the road from first contact, %2 above it</source>
        <translation>%1 a lo largo de la vía desde el primer contacto, %2 por encima</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::SettingsDialog</name>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="113"/>
        <source>Settings</source>
        <translation>Configuración</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="114"/>
        <source>&amp;Units of new cases:</source>
        <translation>&amp;Unidades de los casos nuevos:</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="115"/>
        <source>&amp;Language:</source>
        <translation>&amp;Idioma:</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="116"/>
        <source>Report &amp;paper size:</source>
        <translation>&amp;Tamaño de papel del informe:</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="117"/>
        <source>Monte Carlo &amp;samples:</source>
        <translation>&amp;Muestras de Monte Carlo:</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="118"/>
        <source>Monte Carlo s&amp;eed:</source>
        <translation>S&amp;emilla de Monte Carlo:</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="119"/>
        <source>&amp;Recent files listed:</source>
        <translation>Archivos &amp;recientes mostrados:</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="120"/>
        <source>&amp;Autosave every:</source>
        <translation>&amp;Guardado automático cada:</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="121"/>
        <source>Imperial (ft, mph, lb)</source>
        <translation>Anglosajón (ft, mph, lb)</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="122"/>
        <source>Metric (m, km/h, kg)</source>
        <translation>Métrico (m, km/h, kg)</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="123"/>
        <source>System default</source>
        <translation>Predeterminado del sistema</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="127"/>
        <source>&amp;Clear List</source>
        <translation>&amp;Vaciar lista</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="128"/>
        <source>Forget the recently opened files now.</source>
        <translation>Olvidar ahora los archivos abiertos recientemente.</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="129"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="130"/>
        <source>Off</source>
        <translation>Desactivado</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="131"/>
        <source>Unsaved changes are kept this often, so that they can be recovered after a crash. 0 switches autosave off.</source>
        <translation>Los cambios sin guardar se conservan con esta frecuencia para poder recuperarlos tras un fallo. 0 desactiva el guardado automático.</translation>
    </message>
    <message>
        <location filename="../ui/settings/settingsdialog.cpp" line="177"/>
        <source>Expected a whole number from 0 to %1.</source>
        <translation>Se esperaba un número entero de 0 a %1.</translation>
    </message>
    <message>
        <source>Paper of printed and exported reports. System default: US Letter where the locale uses it (the US, Canada, Mexico, ...), A4 elsewhere.</source>
        <translation>Papel de los informes impresos y exportados. Predeterminado del sistema: US Letter donde la configuración regional lo usa (EE. UU., Canadá, México, ...), A4 en el resto.</translation>
    </message>
    <message>
        <source>Monte Carlo samples of the analyses and reports when the case file does not set them: a case file&apos;s own value wins.</source>
        <translation>Muestras de Monte Carlo de los análisis e informes cuando el archivo del caso no las fija: prevalece el valor propio del archivo del caso.</translation>
    </message>
    <message>
        <source>Monte Carlo seed when the case file does not set one: a case file&apos;s own value wins. The same seed gives the same numbers.</source>
        <translation>Semilla de Monte Carlo cuando el archivo del caso no fija ninguna: prevalece el valor propio del archivo del caso. La misma semilla da los mismos números.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::SolvePanel</name>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="66"/>
        <source>Impact speed from the throw distance s_p</source>
        <translation>Velocidad de impacto a partir de la distancia de proyección s_p</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="67"/>
        <source>Impact speed from the rest separation d</source>
        <translation>Velocidad de impacto a partir de la separación entre posiciones finales d</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="68"/>
        <source>Point of impact from an EDR speed</source>
        <translation>Punto de impacto a partir de una velocidad del EDR</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="69"/>
        <source>Solve for</source>
        <translation>Despejar</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="70"/>
        <source>&amp;Solve:</source>
        <translation>&amp;Resolver:</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="78"/>
        <source>&amp;EDR speed at impact (v_c0):</source>
        <translation>Velocidad del &amp;EDR en el impacto (v_c0):</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="80"/>
        <source>EDR speed at impact</source>
        <translation>Velocidad del EDR en el impacto</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="81"/>
        <source>The case&apos;s impact speed v_c0: the point of impact is computed from it.</source>
        <translation>La velocidad de impacto v_c0 del caso: a partir de ella se calcula el punto de impacto.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="84"/>
        <source>Pedestrian &amp;rest position along the road:</source>
        <translation>&amp;Posición final del peatón a lo largo de la vía:</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="86"/>
        <source>Pedestrian rest position</source>
        <translation>Posición final del peatón</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="91"/>
        <source>S&amp;olve</source>
        <translation>Res&amp;olver</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="92"/>
        <source>Cance&amp;l</source>
        <translation>Cance&amp;lar</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="93"/>
        <source>Use this &amp;speed</source>
        <translation>Usar esta &amp;velocidad</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="99"/>
        <source>Solve progress</source>
        <translation>Progreso de la resolución</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="182"/>
        <source>Measured rest separation &amp;d:</source>
        <translation>Separación medida entre posiciones finales &amp;d:</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="183"/>
        <source>Measured throw distance s_&amp;p:</source>
        <translation>Distancia de proyección medida s_&amp;p:</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="254"/>
        <location filename="../ui/panels/solvepanel.cpp" line="318"/>
        <source>Cannot solve: %1</source>
        <translation>No se puede resolver: %1</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="278"/>
        <source>Solving…</source>
        <translation>Resolviendo…</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="316"/>
        <source>The case asks for no solve.</source>
        <translation>El caso no pide ninguna resolución.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="320"/>
        <location filename="../ui/panels/solvepanel.cpp" line="385"/>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="320"/>
        <source>The solve did not run.</source>
        <translation>La resolución no se ejecutó.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="325"/>
        <source>%1 = %2
with s_p = %3, d = %4, s_c = %5.</source>
        <translation>%1 = %2
con s_p = %3, d = %4, s_c = %5.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="340"/>
        <source>
Roots: %1</source>
        <translation>
Raíces: %1</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="353"/>
        <source>
No input is uncertain: give inputs an uncertainty for an interval.</source>
        <translation>
Ninguna entrada es incierta: asigne incertidumbre a las entradas para obtener un intervalo.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="356"/>
        <source>
No interval: %1</source>
        <translation>
Sin intervalo: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/panels/solvepanel.cpp" line="366"/>
        <source>
From the uncertain inputs (%n Monte Carlo samples, seed %1, %2 outside the model&apos;s domain): 5 % %3, median %4, 95 % %5.</source>
        <translation>
            <numerusform>
A partir de las entradas inciertas (%n muestra de Monte Carlo, semilla %1, %2 fuera del dominio del modelo): 5 % %3, mediana %4, 95 % %5.</numerusform>
            <numerusform>
A partir de las entradas inciertas (%n muestras de Monte Carlo, semilla %1, %2 fuera del dominio del modelo): 5 % %3, mediana %4, 95 % %5.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="380"/>
        <source>The case asks for no point of impact.</source>
        <translation>El caso no pide ningún punto de impacto.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="383"/>
        <source>Cannot place the impact: %1</source>
        <translation>No se puede situar el impacto: %1</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="385"/>
        <source>The point of impact was not computed.</source>
        <translation>No se calculó el punto de impacto.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="387"/>
        <source>the fit</source>
        <translation>el ajuste</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="388"/>
        <source>the solve</source>
        <translation>la resolución</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="389"/>
        <source>the inputs</source>
        <translation>las entradas</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="391"/>
        <source>At %1 (from %2) the throw distance is s_p = %3 and the vehicle travels s_c = %4.
Point of impact: %5 along the road (the pedestrian rests at %6); the vehicle comes to rest at %7.</source>
        <translation>A %1 (de %2) la distancia de proyección es s_p = %3 y el vehículo recorre s_c = %4.
Punto de impacto: %5 a lo largo de la vía (posición final del peatón en %6); el vehículo se detiene en %7.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="404"/>
        <source>
Momentum gives a vehicle delta-V of %1; the EDR recorded %2 (difference %3).</source>
        <translation>
La cantidad de movimiento da un delta-V del vehículo de %1; el EDR registró %2 (diferencia %3).</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="408"/>
        <source>
Momentum gives a vehicle delta-V of %1; compare it with the recorded delta-V.</source>
        <translation>
La cantidad de movimiento da un delta-V del vehículo de %1; compárelo con el delta-V registrado.</translation>
    </message>
    <message>
        <location filename="../ui/panels/solvepanel.cpp" line="417"/>
        <source>Use solved speed</source>
        <translation>Usar la velocidad resuelta</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::TaskPanel</name>
    <message>
        <source>Task %1: expected %2</source>
        <translation>Tarea %1: esperado %2</translation>
    </message>
    <message>
        <source>Task %1: measured %2</source>
        <translation>Tarea %1: medido %2</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="33"/>
        <source>Task %1</source>
        <translation>Tarea %1</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="42"/>
        <source>a number</source>
        <translation>un número</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="42"/>
        <source>answer in %1</source>
        <translation>respuesta en %1</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="47"/>
        <source>Check</source>
        <translation>Comprobar</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="47"/>
        <source>Hint</source>
        <translation>Pista</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="48"/>
        <source>Reveal</source>
        <translation>Mostrar</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="72"/>
        <source>Export Score...</source>
        <translation>Exportar puntuación…</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="129"/>
        <source>Type an answer first.</source>
        <translation>Escriba primero una respuesta.</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="130"/>
        <source>Cannot read the answer: %1</source>
        <translation>No se puede leer la respuesta: %1</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="135"/>
        <location filename="../ui/training/taskpanel.cpp" line="167"/>
        <source>This exercise cannot be graded here: %1</source>
        <translation>Este ejercicio no se puede calificar aquí: %1</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="142"/>
        <source>Correct.</source>
        <translation>Correcto.</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="143"/>
        <source>Not within the tolerance. Check your method, or ask for a hint.</source>
        <translation>Fuera de la tolerancia. Revise su método o pida una pista.</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="152"/>
        <source>This task has no hints.</source>
        <translation>Esta tarea no tiene pistas.</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="152"/>
        <source>No more hints.</source>
        <translation>No hay más pistas.</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="158"/>
        <source>Hint %1: %2</source>
        <translation>Pista %1: %2</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="172"/>
        <source>Expected (the model&apos;s answer): %1</source>
        <translation>Esperado (respuesta del modelo): %1</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="174"/>
        <source>Measured truth: %1 (%2)</source>
        <translation>Valor real medido: %1 (%2)</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/training/taskpanel.cpp" line="198"/>
        <source>%n task(s)</source>
        <translation>
            <numerusform>%n tarea</numerusform>
            <numerusform>%n tareas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="202"/>
        <source>Score: %1 of %2 correct</source>
        <translation>Puntuación: %1 de %2 correctas</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="229"/>
        <location filename="../ui/training/taskpanel.cpp" line="234"/>
        <source>Export Score</source>
        <translation>Exportar puntuación</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="229"/>
        <source>Score (*.json)</source>
        <translation>Puntuación (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/training/taskpanel.cpp" line="234"/>
        <source>Cannot write %1: %2</source>
        <translation>No se puede escribir %1: %2</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ThrowPlot</name>
    <message>
        <location filename="../ui/views/throwplot.cpp" line="17"/>
        <source>Throw distance against impact speed</source>
        <translation>Distancia de proyección frente a velocidad de impacto</translation>
    </message>
    <message>
        <location filename="../ui/views/throwplot.cpp" line="50"/>
        <source>v_c0 = %1, s_p = %2</source>
        <translation>v_c0 = %1, s_p = %2</translation>
    </message>
    <message>
        <location filename="../ui/views/throwplot.cpp" line="54"/>
        <source>  |  Han-Brach: s_p = %1</source>
        <translation>  |  Han-Brach: s_p = %1</translation>
    </message>
    <message>
        <location filename="../ui/views/throwplot.cpp" line="57"/>
        <source>  |  solved v_c0 = %1</source>
        <translation>  |  v_c0 resuelta = %1</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::TimePlot</name>
    <message>
        <location filename="../ui/views/timeplot.cpp" line="16"/>
        <source>Pedestrian height and distance against time</source>
        <translation>Altura y distancia del peatón frente al tiempo</translation>
    </message>
    <message>
        <location filename="../ui/views/timeplot.cpp" line="46"/>
        <source>contact</source>
        <translation>contacto</translation>
    </message>
    <message>
        <location filename="../ui/views/timeplot.cpp" line="46"/>
        <source>flight</source>
        <translation>vuelo</translation>
    </message>
    <message>
        <location filename="../ui/views/timeplot.cpp" line="47"/>
        <source>slide</source>
        <translation>deslizamiento</translation>
    </message>
    <message>
        <location filename="../ui/views/timeplot.cpp" line="47"/>
        <source>rest</source>
        <translation>posición final</translation>
    </message>
    <message>
        <location filename="../ui/views/timeplot.cpp" line="49"/>
        <source>t = %1 s: pedestrian at %2, CG height %3 (%4)</source>
        <translation>t = %1 s: peatón en %2, altura del CG %3 (%4)</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::TornadoView</name>
    <message>
        <location filename="../ui/views/tornadoview.cpp" line="13"/>
        <source>Tornado diagram</source>
        <translation>Diagrama de tornado</translation>
    </message>
    <message>
        <location filename="../ui/views/tornadoview.cpp" line="40"/>
        <source>%1 at %2: %3 = %4; at %5: %3 = %6</source>
        <translation>%1 en %2: %3 = %4; en %5: %3 = %6</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::TrainingGallery</name>
    <message>
        <location filename="../ui/training/traininggallery.cpp" line="61"/>
        <location filename="../ui/training/traininggallery.cpp" line="128"/>
        <location filename="../ui/training/traininggallery.cpp" line="133"/>
        <location filename="../ui/training/traininggallery.cpp" line="138"/>
        <source>Training Gallery</source>
        <translation>Galería de ejercicios</translation>
    </message>
    <message>
        <location filename="../ui/training/traininggallery.cpp" line="63"/>
        <source>Exercises on instrumented crash tests with published data. Opening one starts student mode: the hidden inputs are not in the case you work, and the task panel grades your answers against the model and shows the measured truth.</source>
        <translation>Ejercicios sobre ensayos de choque instrumentados con datos publicados. Al abrir uno se inicia el modo estudiante: las entradas ocultas no están en el caso con el que trabaja, y el panel de tareas califica sus respuestas frente al modelo y muestra el valor real medido.</translation>
    </message>
    <message>
        <location filename="../ui/training/traininggallery.cpp" line="75"/>
        <source>%1
%2 - %3</source>
        <translation>%1
%2 - %3</translation>
    </message>
    <message>
        <location filename="../ui/training/traininggallery.cpp" line="134"/>
        <source>Discard the unsaved changes of the open case?</source>
        <translation>¿Descartar los cambios sin guardar del caso abierto?</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::VehicleDiagramView</name>
    <message>
        <location filename="../ui/edr/vehiclediagramview.cpp" line="16"/>
        <source>Vehicle diagram with the recorders and the impulse centroid</source>
        <translation>Esquema del vehículo con los registradores y el centroide del impulso</translation>
    </message>
    <message>
        <location filename="../ui/edr/vehiclediagramview.cpp" line="49"/>
        <source>Vehicle %1</source>
        <translation>Vehículo %1</translation>
    </message>
    <message>
        <location filename="../ui/edr/vehiclediagramview.cpp" line="145"/>
        <source>x = %1, y = %2 from the CG</source>
        <translation>x = %1, y = %2 desde el CG</translation>
    </message>
    <message>
        <location filename="../ui/edr/vehiclediagramview.cpp" line="178"/>
        <source>Move %1</source>
        <translation>Mover %1</translation>
    </message>
    <message>
        <location filename="../ui/edr/vehiclediagramview.cpp" line="185"/>
        <source>Move the impulse centroid of vehicle %1</source>
        <translation>Mover el centroide del impulso del vehículo %1</translation>
    </message>
</context>
<context>
    <name>PulseFiles</name>
    <message>
        <source>Could not copy the pulse table %1 next to the case: %2</source>
        <translation>No se pudo copiar la tabla de pulso %1 junto al caso: %2</translation>
    </message>
    <message>
        <source>%1 already holds a different pulse table %2: the case names its table %3 by that name. Save the case in another folder.</source>
        <translation>%1 ya contiene otra tabla de pulso %2: el caso nombra su tabla %3 con ese nombre. Guarde el caso en otra carpeta.</translation>
    </message>
    <message>
        <source>The pulse table %1 lies outside the case&apos;s folder: copy it into the new folder yourself, or name it by its absolute path.</source>
        <translation>La tabla de pulso %1 está fuera de la carpeta del caso: cópiela usted mismo a la nueva carpeta o nómbrela con su ruta absoluta.</translation>
    </message>
    <message>
        <source>There is no bundled example %1.</source>
        <translation>No hay ningún ejemplo incluido %1.</translation>
    </message>
    <message>
        <source>Could not create the folder %1 for the bundled example.</source>
        <translation>No se pudo crear la carpeta %1 para el ejemplo incluido.</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::ExerciseTaskEditor</name>
    <message>
        <source>Task id:</source>
        <translation>Id. de la tarea:</translation>
    </message>
    <message>
        <source>The question as the student reads it</source>
        <translation>La pregunta tal como la lee el alumno</translation>
    </message>
    <message>
        <source>Question:</source>
        <translation>Pregunta:</translation>
    </message>
    <message>
        <source>Input (the fit&apos;s or solve&apos;s value)</source>
        <translation>Entrada (valor del ajuste o de la solución)</translation>
    </message>
    <message>
        <source>Pedestrian output</source>
        <translation>Resultado del peatón</translation>
    </message>
    <message>
        <source>Type I speed</source>
        <translation>Velocidad de tipo I</translation>
    </message>
    <message>
        <source>Speed at the start of the skid</source>
        <translation>Velocidad al inicio del derrape</translation>
    </message>
    <message>
        <source>Uncertainty percentile</source>
        <translation>Percentil de la incertidumbre</translation>
    </message>
    <message>
        <source>EDR recorder result</source>
        <translation>Resultado de un EDR</translation>
    </message>
    <message>
        <source>best estimate</source>
        <translation>mejor estimación</translation>
    </message>
    <message>
        <source>Quantity asked:</source>
        <translation>Magnitud pedida:</translation>
    </message>
    <message>
        <source>Recorder:</source>
        <translation>Registrador:</translation>
    </message>
    <message>
        <source>Answer unit:</source>
        <translation>Unidad de la respuesta:</translation>
    </message>
    <message>
        <source>relative (%)</source>
        <translation>relativa (%)</translation>
    </message>
    <message>
        <source>absolute</source>
        <translation>absoluta</translation>
    </message>
    <message>
        <source>Tolerance:</source>
        <translation>Tolerancia:</translation>
    </message>
    <message>
        <source>One hint a line, shown one at a time</source>
        <translation>Una pista por línea, mostradas de una en una</translation>
    </message>
    <message>
        <source>Hints:</source>
        <translation>Pistas:</translation>
    </message>
    <message>
        <source>Shown after the answer: why it is what it is, and why it differs from the truth</source>
        <translation>Se muestra tras la respuesta: por qué es así y por qué difiere del valor real</translation>
    </message>
    <message>
        <source>Explanation:</source>
        <translation>Explicación:</translation>
    </message>
    <message>
        <source>Measured truth</source>
        <translation>Valor real medido</translation>
    </message>
    <message>
        <source>Value:</source>
        <translation>Valor:</translation>
    </message>
    <message>
        <source>Where it was measured and published</source>
        <translation>Dónde se midió y publicó</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Fuente:</translation>
    </message>
    <message>
        <source>speed</source>
        <translation>velocidad</translation>
    </message>
    <message>
        <source>CG delta-V, x (dv_cg_x)</source>
        <translation>Delta-V en el CG, x (dv_cg_x)</translation>
    </message>
    <message>
        <source>CG delta-V, y (dv_cg_y)</source>
        <translation>Delta-V en el CG, y (dv_cg_y)</translation>
    </message>
    <message>
        <source>CG delta-V magnitude (dv_cg)</source>
        <translation>Módulo del delta-V en el CG (dv_cg)</translation>
    </message>
    <message>
        <source>PDOF (pdof)</source>
        <translation>PDOF (pdof)</translation>
    </message>
    <message>
        <source>closing speed (closing_speed)</source>
        <translation>velocidad de aproximación (closing_speed)</translation>
    </message>
    <message>
        <source>end of the pulse (pulse_end)</source>
        <translation>fin del pulso (pulse_end)</translation>
    </message>
</context>
<context>
    <name>trajecta::ui::SaveExerciseDialog</name>
    <message>
        <source>The student&apos;s copy would give secrets away:</source>
        <translation>La copia del alumno revelaría secretos:</translation>
    </message>
    <message>
        <source>(plain number)</source>
        <translation>(número sin unidad)</translation>
    </message>
    <message>
        <source>Save as Exercise</source>
        <translation>Guardar como ejercicio</translation>
    </message>
    <message>
        <source>(untitled: Edit &gt; Case Details)</source>
        <translation>(sin título: Editar &gt; Detalles del caso)</translation>
    </message>
    <message>
        <source>Title:</source>
        <translation>Título:</translation>
    </message>
    <message>
        <source>What happened, what the student must find, and where the data come from. Keep measured speeds out of it.</source>
        <translation>Qué ocurrió, qué debe hallar el alumno y de dónde proceden los datos. Sin velocidades medidas.</translation>
    </message>
    <message>
        <source>Brief:</source>
        <translation>Enunciado:</translation>
    </message>
    <message>
        <source>The student&apos;s copy keeps the case&apos;s notes as written: take the measured values and the answers out of them.</source>
        <translation>La copia del alumno conserva las notas del caso tal cual: quite de ellas los valores medidos y las respuestas.</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Notas:</translation>
    </message>
    <message>
        <source>Topic:</source>
        <translation>Tema:</translation>
    </message>
    <message>
        <source>Level:</source>
        <translation>Nivel:</translation>
    </message>
    <message>
        <source> (the solve&apos;s unknown)</source>
        <translation> (incógnita de la solución)</translation>
    </message>
    <message>
        <source> (free in the fit)</source>
        <translation> (libre en el ajuste)</translation>
    </message>
    <message>
        <source>Each hidden input must be the solve&apos;s unknown or free in the fit.</source>
        <translation>Cada entrada oculta debe ser la incógnita de la solución o estar libre en el ajuste.</translation>
    </message>
    <message>
        <source>Hidden inputs:</source>
        <translation>Entradas ocultas:</translation>
    </message>
    <message>
        <source>No pedestrian inputs to hide. The EDR section&apos;s known true values are left out of the student&apos;s copy.</source>
        <translation>No hay entradas de peatón que ocultar. Los valores reales conocidos de la sección EDR no pasan a la copia del alumno.</translation>
    </message>
    <message>
        <source>Add Task</source>
        <translation>Añadir tarea</translation>
    </message>
    <message>
        <source>Remove Task</source>
        <translation>Quitar tarea</translation>
    </message>
    <message>
        <source>Tasks:</source>
        <translation>Tareas:</translation>
    </message>
    <message>
        <source>Add a task: what the student must find.</source>
        <translation>Añada una tarea: qué debe hallar el alumno.</translation>
    </message>
    <message>
        <source>Also write the student&apos;s copy (NAME.student.trajecta.json)</source>
        <translation>Escribir también la copia del alumno (NAME.student.trajecta.json)</translation>
    </message>
    <message>
        <source>Leave the solve and fit to the student</source>
        <translation>Dejar la solución y el ajuste al alumno</translation>
    </message>
    <message>
        <source>Brief</source>
        <translation>Enunciado</translation>
    </message>
    <message>
        <source>Topic</source>
        <translation>Tema</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Nivel</translation>
    </message>
    <message>
        <source>Hidden input %1</source>
        <translation>Entrada oculta %1</translation>
    </message>
    <message>
        <source>Hidden inputs</source>
        <translation>Entradas ocultas</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>Tareas</translation>
    </message>
    <message>
        <source>Task %1 (%2)</source>
        <translation>Tarea %1 (%2)</translation>
    </message>
    <message>
        <source>id</source>
        <translation>id.</translation>
    </message>
    <message>
        <source>question</source>
        <translation>pregunta</translation>
    </message>
    <message>
        <source>quantity asked</source>
        <translation>magnitud pedida</translation>
    </message>
    <message>
        <source>answer unit</source>
        <translation>unidad de la respuesta</translation>
    </message>
    <message>
        <source>tolerance</source>
        <translation>tolerancia</translation>
    </message>
    <message>
        <source>hints</source>
        <translation>pistas</translation>
    </message>
    <message>
        <source>explanation</source>
        <translation>explicación</translation>
    </message>
    <message>
        <source>truth&apos;s source</source>
        <translation>fuente del valor real</translation>
    </message>
    <message>
        <source>measured truth</source>
        <translation>valor real medido</translation>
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
        <translation>No se pudo guardar %1: %2</translation>
    </message>
    <message>
        <source>Trajecta cases (*.trajecta.json)</source>
        <translation>Casos de Trajecta (*.trajecta.json)</translation>
    </message>
    <message>
        <source>This is a student&apos;s copy: it holds no hidden values. Open the trainer&apos;s copy or a case to make an exercise of it.</source>
        <translation>Es una copia del alumno: no contiene valores ocultos. Abra la copia del formador o un caso para hacer de él un ejercicio.</translation>
    </message>
</context>
</TS>
