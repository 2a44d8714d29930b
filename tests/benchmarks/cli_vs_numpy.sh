#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors
# Whole-process cost of the EDR Monte Carlo: `trajecta-cli run` on recorder A of the 2018
# IPTM crash test 3 (iptm2018-recorder-a.trajecta.json, 10^6 samples) against the numpy
# version of the same chain (edr_numpy.py), the two started in turn RUNS times (A B A B ...,
# so that a drift of the machine's speed reaches both), with the medians of each and of the
# pairs' ratios; then the peak
# memory of the four-recorder IPTM case at 10^7 samples, the cost from 10^4 to 10^7 samples,
# and `trajecta-cli --version`. Prints medians of wall time and of processor time (user +
# system, from /usr/bin/time): on a loaded machine quote the processor time, wall time
# then measures the other work too. /usr/bin/time counts in 10 ms steps: for the small
# runs use `perf stat -e task-clock -r N` (the README's table).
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

# one FILE CMD...: one run, its "wall cpu peak-kB" line appended to FILE.
one() {
    file=$1
    shift
    /usr/bin/time -f "%e %U %S %M" -o "$tmp/one" "$@" >/dev/null 2>"$tmp/err" ||
        echo "$*: exit status not 0: $(tail -1 "$tmp/err")" >&2
    grep -v '^Command' "$tmp/one" | tail -1 | awk '{ print $1, $2 + $3, $4 }' >>"$file"
}

# pair NAME_A NAME_B -- CMD_A... -- CMD_B...: RUNS pairs in turn; medians and ratios A/B.
pair() {
    name_a=$1 name_b=$2
    shift 3
    a=""
    while [ "$1" != "--" ]; do a="$a $1"; shift; done
    shift
    : >"$tmp/a"
    : >"$tmp/b"
    i=0
    while [ "$i" -lt "$runs" ]; do
        # shellcheck disable=SC2086 # the words of CMD_A
        one "$tmp/a" $a
        one "$tmp/b" "$@"
        i=$((i + 1))
    done
    paste -d ' ' "$tmp/a" "$tmp/b" | awk -v na="$name_a" -v nb="$name_b" '
        { wa[NR] = $1; ca[NR] = $2; ma[NR] = $3; wb[NR] = $4; cb[NR] = $5; mb[NR] = $6
          rw[NR] = $4 > 0 ? $1 / $4 : 0; rc[NR] = $5 > 0 ? $2 / $5 : 0 }
        function median(a, n,   i, j, t) {
            for (i = 2; i <= n; i++) for (j = i; j > 1 && a[j-1] > a[j]; j--) {
                t = a[j]; a[j] = a[j-1]; a[j-1] = t }
            return a[int((n + 1) / 2)] }
        END {
            printf "%-44s wall %7.3f s  cpu %7.3f s  peak %6.1f MiB\n", na,
                median(wa, NR), median(ca, NR), median(ma, NR) / 1024
            printf "%-44s wall %7.3f s  cpu %7.3f s  peak %6.1f MiB\n", nb,
                median(wb, NR), median(cb, NR), median(mb, NR) / 1024
            printf "%-44s wall %7.4f    cpu %7.4f    (medians of the %d pairs)\n",
                "ratio", median(rw, NR), median(rc, NR), NR }'
}

echo "machine: $(nproc) processors, $(uptime | sed 's/.*load/load/')"
measure "trajecta-cli --version" "$cli" --version
if "$py" -c "import numpy" 2>/dev/null; then
    pair "trajecta-cli run recorder A, 10^6 samples" "numpy recorder A, 10^6 samples" -- \
        "$cli" run "$case_a" -o "$tmp/a.json" -- "$py" "$here/edr_numpy.py" 1000000
else
    measure "trajecta-cli run recorder A, 10^6 samples" "$cli" run "$case_a" -o "$tmp/a.json"
    echo "numpy not found for $py (apt-get install python3-numpy): numpy rows skipped"
fi
for n in 10000 100000 1000000 10000000; do
    measure "trajecta-cli run recorder A, $n samples" "$cli" run "$case_a" --samples "$n" \
        -o "$tmp/a.json"
done
measure "trajecta-cli run IPTM (4 recorders), 10^7" "$cli" run "$iptm" --samples 10000000 \
    -o "$tmp/iptm.json"
echo "machine: $(uptime | sed 's/.*load/load/')"
