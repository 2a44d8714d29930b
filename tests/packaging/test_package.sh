#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta developers
#
# The Debian packages as Debian and a user see them (CTest test test_package, label
# `package`). Builds them with cpack into a temporary directory from a complete build, then:
# lintian (no error, no warning, no hardening tag), desktop-file-validate, appstreamcli,
# the MIME type through update-mime-database, icons, changelog and metadata versions,
# stripped binaries with no unused library, and the unpacked programs run on the unpacked
# examples, including every command, option value and preset the bash completion offers.
#
# usage: test_package.sh CPACK BUILD_DIR VERSION GUI(ON|OFF)
# Without the tools it needs the test is skipped (exit 77), except under CI (CI=true),
# where it fails.
set -euo pipefail

if (($# != 4)); then
    echo "usage: $0 CPACK BUILD_DIR VERSION GUI" >&2
    exit 2
fi
cpack="$1" build="$2" version="$3" gui="$4"
app_id=org.trajecta.Trajecta
failures=0

step() { echo "== $*"; }
fail() {
    echo "FAIL: $*" >&2
    failures=$((failures + 1))
}
# A command that must succeed; its output is shown only when it does not.
must() {
    local what="$1" out
    shift
    if ! out="$("$@" 2>&1)"; then
        printf '%s\n' "$out" >&2
        fail "$what"
        return 1
    fi
}

# --- Tools -----------------------------------------------------------------------------
missing=()
for tool in lintian desktop-file-validate appstreamcli dpkg-shlibdeps update-mime-database \
    file readelf; do
    command -v "$tool" >/dev/null || missing+=("$tool")
done
if ((${#missing[@]})); then
    echo "missing ${missing[*]}: install lintian desktop-file-utils appstream dpkg-dev" \
        "shared-mime-info file binutils (packaging/bootstrap.sh does)" >&2
    [[ "${CI:-}" == true ]] && exit 1
    exit 77
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
arch="$(dpkg --print-architecture)"

# --- Build the packages ----------------------------------------------------------------
step "cpack -G DEB"
if ! "$cpack" --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/out" >"$tmp/cpack.log" 2>&1
then
    cat "$tmp/cpack.log" >&2
    echo "FAIL: cpack (build every target first: cmake --build $build)" >&2
    exit 1
fi
packages=(trajecta-cli)
[[ "$gui" == ON ]] && packages+=(trajecta)
expected="$(for p in "${packages[@]}"; do echo "${p}_${version}_${arch}.deb"; done | sort)"
built="$(find "$tmp/out" -maxdepth 1 -name '*.deb' -printf '%f\n' | sort)"
if [[ "$built" != "$expected" ]]; then
    fail "packages: expected ${expected//$'\n'/ }, cpack made ${built//$'\n'/ }"
fi
debs=()
for p in "${packages[@]}"; do
    debs+=("$tmp/out/${p}_${version}_${arch}.deb")
done

# --- lintian ---------------------------------------------------------------------------
step "lintian"
if ! lintian --display-info --fail-on error,warning "${debs[@]}" >"$tmp/lintian.log" 2>&1; then
    fail "lintian reports errors or warnings"
fi
grep -v "running with root privileges" "$tmp/lintian.log" || true
if grep -qE '^[EWI]: .* hardening-' "$tmp/lintian.log"; then
    fail "lintian: the programs are not hardened"
fi

# --- Contents --------------------------------------------------------------------------
root="$tmp/root"
for deb in "${debs[@]}"; do
    dpkg-deb -x "$deb" "$root"
done
cli_files=(
    usr/bin/trajecta-cli
    usr/share/doc/trajecta-cli/copyright
    usr/share/doc/trajecta-cli/changelog.gz
    usr/share/man/man1/trajecta-cli.1.gz
    usr/share/bash-completion/completions/trajecta-cli
    usr/share/trajecta/examples/arc-csi-2017-s8.trajecta.json
    usr/share/trajecta/examples/iptm2018-test3.trajecta.json
)
gui_files=(
    usr/bin/trajecta
    usr/bin/trajecta-report
    usr/share/man/man1/trajecta-report.1.gz
    usr/share/doc/trajecta/copyright
    usr/share/doc/trajecta/changelog.gz
    usr/share/man/man1/trajecta.1.gz
    "usr/share/applications/$app_id.desktop"
    "usr/share/metainfo/$app_id.metainfo.xml"
    "usr/share/mime/packages/$app_id.xml"
    "usr/share/icons/hicolor/scalable/apps/$app_id.svg"
)
files=("${cli_files[@]}")
[[ "$gui" == ON ]] && files+=("${gui_files[@]}")
for f in "${files[@]}"; do
    [[ -f "$root/$f" ]] || fail "missing /$f"
done

step "versions of the changelog and the metadata"
for p in "${packages[@]}"; do
    zcat "$root/usr/share/doc/$p/changelog.gz" >"$tmp/changelog"
    v="$(dpkg-parsechangelog -l "$tmp/changelog" -S Version)"
    [[ "$v" == "$version" ]] ||
        fail "packaging/debian/changelog: latest entry $v, the project is $version"
done

step "binaries: stripped, no RUNPATH, no unused library"
bins=(usr/bin/trajecta-cli)
[[ "$gui" == ON ]] && bins+=(usr/bin/trajecta usr/bin/trajecta-report)
for b in "${bins[@]}"; do
    file -b "$root/$b" | grep -q ', stripped' || fail "/$b is not stripped"
    if readelf -d "$root/$b" | grep -qE 'R(UN)?PATH'; then
        fail "/$b has a RUNPATH: $(readelf -d "$root/$b" | grep -E 'R(UN)?PATH')"
    fi
    unused="$(ldd -u -r "$root/$b" 2>/dev/null | grep '^[[:space:]]*/' || true)"
    [[ -z "$unused" ]] || fail "/$b links unused libraries:"$'\n'"$unused"
done

# --- The command-line package, run as a user would ---------------------------------------
step "trajecta-cli without the GUI stack"
cli="$root/usr/bin/trajecta-cli"
# It links the core only: no Qt library, so neither in its package's Depends.
if readelf -d "$cli" | grep -q 'NEEDED.*libQt'; then
    fail "/usr/bin/trajecta-cli links Qt: $(readelf -d "$cli" | grep -o 'libQt[^]]*' | xargs)"
fi
cli_depends="$(dpkg-deb -f "$tmp/out/trajecta-cli_${version}_${arch}.deb" Depends)"
grep -qi 'qt' <<<"$cli_depends" && fail "the trajecta-cli package depends on Qt: $cli_depends"

step "trajecta-cli from the package"
examples="$root/usr/share/trajecta/examples"
out="$("$cli" --version)" || fail "trajecta-cli --version exits $?"
[[ "$out" == "trajecta-cli $version "* ]] || fail "trajecta-cli --version printed '$out'"
if out="$("$cli" run "$examples/arc-csi-2017-s8.trajecta.json")"; then
    grep -q "\"version\": \"$version\"" <<<"$out" || fail "run S8: no version $version"
    grep -q '"pedestrian"' <<<"$out" || fail "run S8: no pedestrian section"
else
    fail "trajecta-cli run on the packaged S8 example exits $?"
fi
# The EDR example reads its recorders' pulses next to it: the installed layout must keep them.
if out="$("$cli" run "$examples/iptm2018-test3.trajecta.json")"; then
    grep -q '"edr"' <<<"$out" || fail "run IPTM: no edr section"
else
    fail "trajecta-cli run on the packaged IPTM example exits $?"
fi
for ex in "$examples"/*.trajecta.json; do
    must "trajecta-cli check $(basename "$ex")" "$cli" check "$ex"
done

step "bash completion"
completion="$root/usr/share/bash-completion/completions/trajecta-cli"
# Prints what the completion offers after the words given (the last one is completed).
complete_words() {
    bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1))
             _trajecta_cli; printf "%s\n" "${COMPREPLY[@]}"' _ "$completion" "$@"
}
commands="$(complete_words trajecta-cli '' | tr '\n' ' ')"
[[ "$commands" == "run map check report exercise help --help --version " ]] ||
    fail "completion offers the commands '$commands'"
case="$examples/iptm2018-test3.trajecta.json"
for preset in $(complete_words trajecta-cli map "$case" --preset ''); do
    must "map --preset $preset (offered by the completion)" \
        "$cli" map "$case" -o "$tmp/map.csv" --preset "$preset" --nx 8 --ny 4
done
for model in $(complete_words trajecta-cli map "$case" --modification ''); do
    must "map --modification $model (offered by the completion)" \
        "$cli" map "$case" -o "$tmp/map.csv" --modification "$model" --nx 8 --ny 4
done
for units in $(complete_words trajecta-cli run "$case" --units ''); do
    must "run --units $units (offered by the completion)" "$cli" run "$case" --units "$units"
done
for option in $(complete_words trajecta-cli map "$case" -); do
    grep -q -- "$option" <<<"$("$cli" --help)" || fail "completion offers unknown map $option"
done

# Without the desktop package, report says what it needs (exit 1), and writes nothing.
if [[ "$gui" != ON ]]; then
    if "$cli" report "$examples/arc-csi-2017-s8.trajecta.json" -o "$tmp/s8.pdf" 2>"$tmp/err"
    then
        fail "trajecta-cli report without trajecta-report exits 0"
    fi
    grep -q 'needs the trajecta package' "$tmp/err" || fail "report: $(cat "$tmp/err")"
fi

# --- The desktop package ---------------------------------------------------------------
if [[ "$gui" == ON ]]; then
    step "desktop entry, AppStream, MIME type, icons"
    must "desktop-file-validate" \
        desktop-file-validate "$root/usr/share/applications/$app_id.desktop"
    must "appstreamcli validate" appstreamcli validate --no-net --explain \
        "$root/usr/share/metainfo/$app_id.metainfo.xml"
    must "appstreamcli validate-tree" appstreamcli validate-tree --no-net "$root"
    v="$(grep -o '<release version="[^"]*"' "$root/usr/share/metainfo/$app_id.metainfo.xml" |
        head -1 | cut -d'"' -f2)"
    [[ "$v" == "$version" ]] ||
        fail "metainfo: latest release $v, the project is $version"

    mime="$tmp/mime"
    mkdir -p "$mime/packages"
    cp /usr/share/mime/packages/freedesktop.org.xml "$root/usr/share/mime/packages/$app_id.xml" \
        "$mime/packages/"
    must "update-mime-database" update-mime-database "$mime"
    grep -qx 'application/x-trajecta-case+json:\*\.trajecta\.json' <(cut -d: -f2- "$mime/globs2") ||
        fail "MIME: *.trajecta.json is not application/x-trajecta-case+json"
    grep -qx 'application/x-trajecta-case+json application/json' "$mime/subclasses" ||
        fail "MIME: application/x-trajecta-case+json is not a subclass of application/json"

    for size in 16 22 24 32 48 64 128 256; do
        png="$root/usr/share/icons/hicolor/${size}x${size}/apps/$app_id.png"
        file -b "$png" 2>/dev/null | grep -q "PNG image data, $size x $size" ||
            fail "icon ${size}x${size}: $(file -b "$png" 2>&1)"
    done

    step "trajecta from the package (offscreen)"
    # Offscreen, with its settings and runtime files in the temporary directory.
    export QT_QPA_PLATFORM=offscreen XDG_CONFIG_HOME="$tmp/config" XDG_RUNTIME_DIR="$tmp/run"
    mkdir -m 700 "$XDG_RUNTIME_DIR"
    out="$("$root/usr/bin/trajecta" --version)" || fail "trajecta --version exits $?"
    [[ "$out" == "Trajecta $version" ]] || fail "trajecta --version printed '$out'"
    # The packaged program opens the packaged S8 example and draws its window.
    must "trajecta --screenshot" "$root/usr/bin/trajecta" \
        "$examples/arc-csi-2017-s8.trajecta.json" --screenshot "$tmp/shot.png"
    file -b "$tmp/shot.png" 2>/dev/null | grep -q "^PNG image data" ||
        fail "trajecta --screenshot wrote no PNG: $(file -b "$tmp/shot.png" 2>&1)"
    # The unpacked trajecta-cli hands `report` over to the trajecta-report next to it.
    must "trajecta-cli report (trajecta-report from the package)" "$cli" report \
        "$examples/arc-csi-2017-s8.trajecta.json" -o "$tmp/s8.pdf" --samples 200
    [[ "$(head -c 5 "$tmp/s8.pdf" 2>/dev/null)" == "%PDF-" ]] || fail "report wrote no PDF"
fi

step "packages"
for deb in "${debs[@]}"; do
    dpkg-deb -f "$deb" Package Version Section Depends Recommends
done
if ((failures)); then
    echo "$failures check(s) failed" >&2
    exit 1
fi
echo "package test passed: ${packages[*]}"
