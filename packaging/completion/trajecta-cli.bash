# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta developers
#
# Bash completion for trajecta-cli, installed as
# /usr/share/bash-completion/completions/trajecta-cli (loaded on demand by bash-completion).
# The commands and options follow `trajecta-cli --help`; tests/packaging/test_completion.sh
# checks that every command and option of the help is offered, and the package test
# (tests/packaging/test_package.sh) runs every command and preset offered here.

# The commands, in the order `trajecta-cli --help` lists them.
_trajecta_cli_commands="run map check report exercise help"

_trajecta_cli()
{
    local cur prev command subcommand i
    COMPREPLY=()
    cur="${COMP_WORDS[COMP_CWORD]}"
    prev="${COMP_WORDS[COMP_CWORD - 1]}"

    # The command is the first word after the program name.
    command=""
    for ((i = 1; i < COMP_CWORD; i++)); do
        if [[ " $_trajecta_cli_commands " == *" ${COMP_WORDS[i]} "* ]]; then
            command="${COMP_WORDS[i]}"
            break
        fi
    done

    if [[ -z "$command" ]]; then
        mapfile -t COMPREPLY < <(compgen -W "$_trajecta_cli_commands --help --version" -- "$cur")
        return
    fi

    # help COMMAND: the commands, once.
    if [[ "$command" == help ]]; then
        ((COMP_CWORD == i + 1)) &&
            mapfile -t COMPREPLY < <(compgen -W "${_trajecta_cli_commands% help}" -- "$cur")
        return
    fi

    # exercise show|grade|strip FILE.
    if [[ "$command" == exercise ]]; then
        subcommand="${COMP_WORDS[i + 1]}"
        if ((COMP_CWORD == i + 1)); then
            mapfile -t COMPREPLY < <(compgen -W "show grade strip --help" -- "$cur")
            return
        fi
    fi

    # Option values.
    case "$prev" in
    --units)
        mapfile -t COMPREPLY < <(compgen -W "imperial metric si" -- "$cur")
        return
        ;;
    --modification)
        mapfile -t COMPREPLY < <(compgen -W \
            "none threshold-offset corridor-upper longitudinal-only" -- "$cur")
        return
        ;;
    --preset)
        mapfile -t COMPREPLY < <(compgen -W "iptm-test3 pdof-90 pdof-135 pdof-45" -- "$cur")
        return
        ;;
    --paper)
        mapfile -t COMPREPLY < <(compgen -W "a4 letter" -- "$cur")
        return
        ;;
    -o | --output)
        local ext=csv
        [[ "$command" == report ]] && ext=pdf
        [[ "$command" == run ]] && ext=json
        [[ "$command" == exercise ]] && ext=trajecta.json
        mapfile -t COMPREPLY < <(compgen -f -X "!*.$ext" -- "$cur"; compgen -d -- "$cur")
        compopt -o filenames 2>/dev/null
        return
        ;;
    --class)
        mapfile -t COMPREPLY < <(compgen -f -X "!*.csv" -- "$cur"; compgen -d -- "$cur")
        compopt -o filenames 2>/dev/null
        return
        ;;
    --samples | --seed | --threads | --nx | --ny | --recorder | --answer)
        # A number, a recorder name of the case or an answer: nothing to offer.
        return
        ;;
    esac

    if [[ "$cur" == -* ]]; then
        local options
        case "$command" in
        run) options="-o --units --samples --seed --threads --help" ;;
        check) options="--help" ;;
        map) options="-o --recorder --preset --nx --ny --modification --corrections --units --help" ;;
        report) options="-o --units --samples --seed --threads --paper --help" ;;
        exercise)
            case "$subcommand" in
            show) options="--units" ;;
            grade) options="--answer --class --units --samples --seed" ;;
            strip) options="-o --no-requests" ;;
            esac
            ;;
        esac
        mapfile -t COMPREPLY < <(compgen -W "$options" -- "$cur")
        return
    fi

    # The case (or exercise) file.
    mapfile -t COMPREPLY < <(compgen -f -X "!*.trajecta.json" -- "$cur"; compgen -d -- "$cur")
    compopt -o filenames 2>/dev/null
}
complete -F _trajecta_cli trajecta-cli
