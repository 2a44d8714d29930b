#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors
# Runs every libFuzzer harness for a while (tests/fuzz/README.md):
#   tests/fuzz/run.sh BUILD_DIR [SECONDS_EACH]      (default 20 s each, as in CI)
# BUILD_DIR is a tree configured with TRAJECTA_BUILD_FUZZERS=ON and the harnesses built. Each
# harness starts from its committed seed corpus (tests/fuzz/corpus/<harness>/, not changed:
# new inputs go to a temporary corpus) with its dictionary. A crash, a sanitizer report, a
# leak, a hang over 10 s or memory over 2 GB fails the run; the input that did it is kept
# as BUILD_DIR/fuzz-artifacts/<harness>/crash-... (or timeout-, oom-, leak-) and printed.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:?usage: $0 BUILD_DIR [SECONDS_EACH]}"
seconds="${2:-20}"
harnesses=(casereader quantity pulse)
declare -A max_len=([casereader]=16384 [quantity]=256 [pulse]=8192)

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

status=0
for h in "${harnesses[@]}"; do
    bin="$build/tests/fuzz/fuzz_$h"
    if [[ ! -x "$bin" ]]; then
        echo "fuzz: $bin is not built (TRAJECTA_BUILD_FUZZERS=ON, target fuzz_$h)" >&2
        exit 2
    fi
    artifacts="$build/fuzz-artifacts/$h"
    mkdir -p "$work/$h" "$artifacts"
    log="$work/$h.log"
    if "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -max_len="${max_len[$h]}" -dict="$here/$h.dict" -artifact_prefix="$artifacts/" \
        -print_final_stats=1 "$work/$h" "$here/corpus/$h" >"$log" 2>&1; then
        result=ok
    else
        result=FAILED
        status=1
    fi
    runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
    corpus="$(find "$work/$h" "$here/corpus/$h" -type f | wc -l)"
    echo "fuzz $h: $result, ${runs:-?} runs in ${seconds} s, corpus $corpus inputs"
    if [[ "$result" != ok ]]; then
        grep -E "ERROR|runtime error|fuzz_$h:|SUMMARY|Test unit written" "$log" | head -20 >&2
        for a in "$artifacts"/*; do
            [[ -f "$a" ]] || continue
            echo "--- $a:" >&2
            head -c 2000 "$a" | cat -v >&2
            echo >&2
        done
    fi
done
exit $status
