#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta developers
#
# Runs the whole command line over a folder of case files, typically the corpus a fuzzing
# campaign of fuzz_casereader grew from the examples (tests/fuzz/README.md), to check what
# the harness cannot: that every analysis `run` computes is written without a NaN, an
# infinity or an internal error.
#   tests/fuzz/replay_cli.sh TRAJECTA_CLI CORPUS_DIR [SAMPLES]
# For each file: `check` and `run --samples SAMPLES` (default 200) must exit 0, 2 or 3 within
# 20 s, with no sanitizer report, no "internal error" (the output guard's internal_errors
# included) and no NaN or Infinity in the document. Prints one line per failure and a summary;
# exit status 1 when any file failed. The pulse files of the examples are found next to the
# corpus files when copied there (the fuzzer's inputs name them relative to the case).
set -uo pipefail

cli="${1:?usage: $0 TRAJECTA_CLI CORPUS_DIR [SAMPLES]}"
corpus="${2:?usage: $0 TRAJECTA_CLI CORPUS_DIR [SAMPLES]}"
samples="${3:-200}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
files=0 failed=0
declare -A exits=()
fail() {
    echo "FAIL $1: $2" >&2
    failed=$((failed + 1))
}
for f in "$corpus"/*; do
    [[ -f "$f" ]] || continue
    files=$((files + 1))
    bad=""
    for command in check run; do
        args=("$command" "$f")
        [[ "$command" == run ]] && args+=(--samples "$samples")
        timeout 20 "$cli" "${args[@]}" >"$tmp/out" 2>"$tmp/err"
        status=$?
        exits[$command:$status]=$((${exits[$command:$status]:-0} + 1))
        case "$status" in
        0 | 2 | 3) ;;
        124) bad="$command: over 20 s" ;;
        *) bad="$command: exit $status" ;;
        esac
        if grep -qE 'ERROR: AddressSanitizer|runtime error:|internal error' "$tmp/err"; then
            bad="$command: $(grep -m1 -E 'ERROR: AddressSanitizer|runtime error:|internal error' "$tmp/err")"
        fi
        if [[ "$command" == run ]] && grep -qE '\b(NaN|-?Infinity|nan|-?inf)\b[,}\]]?$' "$tmp/out"
        then
            bad="run: a non-finite number in the document"
        fi
        [[ -n "$bad" ]] && break
    done
    [[ -n "$bad" ]] && fail "$(basename "$f")" "$bad"
done
summary=""
for k in $(printf '%s\n' "${!exits[@]}" | sort); do
    summary+=" $k=${exits[$k]}"
done
echo "replay: $files files, $failed failed; exit statuses (command:status=count):$summary"
((failed == 0))
