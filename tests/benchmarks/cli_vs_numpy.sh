#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors
# Whole-process cost of the EDR Monte Carlo: `trajecta-cli run` on recorder A of the 2018
# IPTM crash test 3 (iptm2018-recorder-a.trajecta.json, 10^6 samples) against the numpy
# version of the same chain (edr_numpy.py), each started RUNS times in turn; then the peak
# memory of the four-recorder IPTM case at 10^7 samples, the cost from 10^4 to 10^7 samples,
# and `trajecta-cli --version`. Prints medians of wall time and of processor time (user +
# system, from /usr/bin/time): on a loaded machine quote the processor time, wall time
# then measures the other work too. /usr/bin/time counts in 10 ms steps: for the small
# runs use `perf stat -e task-clock -r N` (the README's table) or farm-bench.
#
# Usage: tests/benchmarks/cli_vs_numpy.sh [BUILD_DIR] [RUNS]     (default build, 5)
# Needs /usr/bin/time (Debian: apt-get install time) and numpy for python3
# (apt-get install python3-numpy); without numpy the numpy rows are skipped.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build=${1:-$src/build}
runs=${2:-5}
cli=$build/app/trajecta-cli
py=${PYTHON:-python3}
case_a=$here/iptm2018-recorder-a.trajecta.json
iptm=$src/resources/examples/iptm2018-test3.trajecta.json
[ -x "$cli" ] || { echo "no $cli: build trajecta-cli first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# measure NAME CMD...: RUNS runs; prints the medians of wall s, cpu s and peak MiB.
measure() {
    name=$1
    shift
    : >"$tmp/t"
    i=0
    while [ "$i" -lt "$runs" ]; do
        /usr/bin/time -f "%e %U %S %M" -o "$tmp/one" "$@" >/dev/null 2>"$tmp/err" ||
            echo "$name: exit status not 0: $(tail -1 "$tmp/err")" >&2
        grep -v '^Command' "$tmp/one" | tail -1 >"$tmp/one.last"
        mv "$tmp/one.last" "$tmp/one"
        cat "$tmp/one" >>"$tmp/t"
        i=$((i + 1))
    done
    awk -v name="$name" '
        { w[NR] = $1; c[NR] = $2 + $3; m[NR] = $4 }
        function median(a, n,   i, j, t) {
            for (i = 2; i <= n; i++) for (j = i; j > 1 && a[j-1] > a[j]; j--) {
                t = a[j]; a[j] = a[j-1]; a[j-1] = t }
            return a[int((n + 1) / 2)] }
        END { printf "%-44s wall %7.3f s  cpu %7.3f s  peak %6.1f MiB\n", name,
              median(w, NR), median(c, NR), median(m, NR) / 1024 }' "$tmp/t"
}

echo "machine: $(nproc) processors, $(uptime | sed 's/.*load/load/')"
measure "trajecta-cli --version" "$cli" --version
measure "trajecta-cli run recorder A, 10^6 samples" "$cli" run "$case_a" -o "$tmp/a.json"
if "$py" -c "import numpy" 2>/dev/null; then
    measure "numpy recorder A, 10^6 samples" "$py" "$here/edr_numpy.py" 1000000
else
    echo "numpy not found for $py (apt-get install python3-numpy): numpy rows skipped"
fi
for n in 10000 100000 1000000 10000000; do
    measure "trajecta-cli run recorder A, $n samples" "$cli" run "$case_a" --samples "$n" \
        -o "$tmp/a.json"
done
measure "trajecta-cli run IPTM (4 recorders), 10^7" "$cli" run "$iptm" --samples 10000000 \
    -o "$tmp/iptm.json"
echo "machine: $(uptime | sed 's/.*load/load/')"
