#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors
#
# The bash completion of trajecta-cli (packaging/completion/trajecta-cli.bash) against the
# program's own help: it registers for trajecta-cli, offers every command of
# `trajecta-cli --help` (help included) and, after a command, every option of that command's
# usage. Usage: test_completion.sh COMPLETION_FILE TRAJECTA_CLI
set -u
completion="$1"
cli="$2"
failures=0
fail() {
    echo "FAIL: $*" >&2
    failures=$((failures + 1))
}

# What the completion offers after the words given (the last one is being completed).
offers() {
    bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1))
             _trajecta_cli; printf "%s\n" "${COMPREPLY[@]}"' _ "$completion" "$@" | sort | tr '\n' ' '
}

registered="$(bash -c 'source "$1"; complete -p trajecta-cli' _ "$completion")"
[[ "$registered" == "complete -F _trajecta_cli trajecta-cli" ]] ||
    fail "complete -p trajecta-cli: '$registered'"

help="$("$cli" --help)" || fail "trajecta-cli --help exits $?"
# The commands are the words after "trajecta-cli " at the start of a usage line.
commands="$(grep -oE '^  trajecta-cli [a-z]+' <<<"$help" | awk '{print $2}' | sort -u | tr '\n' ' ')"
[[ "$commands" == *help* && "$commands" == *run* ]] || fail "no commands in --help: '$commands'"
expected="$(printf '%s\n' $commands --help --version | sort | tr '\n' ' ')"
[[ "$(offers trajecta-cli '')" == "$expected" ]] ||
    fail "trajecta-cli <TAB> offers '$(offers trajecta-cli '')', expected '$expected'"
[[ "$(offers trajecta-cli h)" == "help " ]] ||
    fail "trajecta-cli h<TAB> offers '$(offers trajecta-cli h)', expected 'help'"
[[ "$(offers trajecta-cli e)" == "exercise " ]] ||
    fail "trajecta-cli e<TAB> offers '$(offers trajecta-cli e)'"
# help COMMAND: every command but help itself, and each one's usage exits 0.
expected="$(printf '%s\n' $commands | grep -vx help | sort | tr '\n' ' ')"
[[ "$(offers trajecta-cli help '')" == "$expected" ]] ||
    fail "trajecta-cli help <TAB> offers '$(offers trajecta-cli help '')', expected '$expected'"
for c in $(offers trajecta-cli help ''); do
    "$cli" help "$c" >/dev/null || fail "trajecta-cli help $c (offered) exits $?"
done

# After a command, '-' offers each option of its usage (as `help COMMAND` prints it).
for c in run map check report; do
    usage="$("$cli" help "$c")"
    offered="$(offers trajecta-cli "$c" case.trajecta.json -)"
    for option in $(grep -oE -- '(^|[[ ])--?[a-z][a-z-]*' <<<"$usage" | tr -d '[ ' | sort -u); do
        [[ " $offered " == *" $option "* ]] || fail "$c -<TAB> does not offer $option ($offered)"
    done
    for option in $offered; do
        [[ "$option" == --help ]] && continue
        grep -q -- "$option" <<<"$usage" || fail "$c -<TAB> offers $option, not in its usage"
    done
done
# exercise: its subcommands, then each one's options.
[[ "$(offers trajecta-cli exercise '')" == "--help grade show strip " ]] ||
    fail "trajecta-cli exercise <TAB> offers '$(offers trajecta-cli exercise '')'"
usage="$("$cli" help exercise)"
for sub in show grade strip; do
    for option in $(offers trajecta-cli exercise "$sub" x.trajecta.json -); do
        grep -q -- "$option" <<<"$usage" || fail "exercise $sub offers $option, not in its usage"
    done
done
[[ "$(offers trajecta-cli exercise strip x.trajecta.json -)" == "--no-requests -o " ]] ||
    fail "exercise strip -<TAB>: '$(offers trajecta-cli exercise strip x.trajecta.json -)'"

if ((failures)); then
    echo "$failures failure(s)" >&2
    exit 1
fi
echo "bash completion: every command and option of the help offered"
