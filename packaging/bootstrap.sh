#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors
# One command from a fresh Debian 12 machine to a running Trajecta (README, "Quick start"):
#   packaging/bootstrap.sh demo   install the packages, build, open the GUI on the S8 example
#                                 (no display: run trajecta-cli on it instead)
#   packaging/bootstrap.sh test   install the packages, build, run the whole test suite
# Idempotent: apt is skipped when every package is installed already. Runs as root, or as a
# user with sudo. Environment: BUILD_DIR (default build), TRAJECTA_BUILD_GUI (default ON),
# JOBS (default: all cores); for `test`, SANITIZE (default ON: the sanitizer and fuzz steps,
# in BUILD_DIR-asan) and FUZZ_SECONDS (default 20, per harness).
set -euo pipefail

mode="${1:-}"
if [[ "$mode" != demo && "$mode" != test ]]; then
    echo "usage: $0 demo|test" >&2
    exit 2
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
jobs="${JOBS:-$(nproc)}"

packages=(
    qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-svg-dev qt6-tools-dev
    qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n libeigen3-dev libnlopt-cxx-dev
    nlohmann-json3-dev cmake ninja-build g++ libgtest-dev libbenchmark-dev xvfb xauth
    poppler-utils
    # The icon's PNG sizes (rsvg-convert), and the package test (tests/packaging/).
    librsvg2-bin dpkg-dev file lintian desktop-file-utils appstream shared-mime-info
    # The sanitizer and fuzz steps of `test` (tests/fuzz/README.md): clang and its libFuzzer.
    clang libclang-rt-14-dev
)

install_packages() {
    local missing=() p
    for p in "${packages[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$p")
        fi
    done
    if ((${#missing[@]} == 0)); then
        echo "bootstrap: all packages installed"
        return
    fi
    local sudo=()
    if [[ "$(id -u)" -ne 0 ]]; then
        sudo=(sudo)
    fi
    echo "bootstrap: installing ${missing[*]}"
    "${sudo[@]}" apt-get update
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
        apt-get install -y --no-install-recommends "${missing[@]}"
}

configure() {
    cmake -S "$root" -B "$build" -G Ninja \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DTRAJECTA_BUILD_GUI="${TRAJECTA_BUILD_GUI:-ON}"
}

# The core and its command-line tests again with AddressSanitizer and UBSan (no GUI), built
# with clang and the fuzz harnesses in the same tree: any finding fails (tests/fuzz/README.md).
sanitizer_tests() {
    local flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
    cmake -S "$root" -B "$build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_COMPILER=clang++ -DTRAJECTA_BUILD_GUI=OFF -DTRAJECTA_BUILD_BENCHMARKS=OFF \
        -DTRAJECTA_BUILD_FUZZERS=ON -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags"
    cmake --build "$build-asan" -j "$jobs"
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
        ctest --test-dir "$build-asan" --output-on-failure -LE 'benchmark|package' -j "$jobs"
}

# Each libFuzzer harness for FUZZ_SECONDS (default 20) from its seed corpus (tests/fuzz/run.sh).
fuzz_tests() {
    "$root/tests/fuzz/run.sh" "$build-asan" "${FUZZ_SECONDS:-20}"
}

install_packages
configure
case "$mode" in
demo)
    # With a display and the desktop application, the demo opens it on the bundled S8
    # example; without a display (a server, CI) it prints the command-line result instead.
    if [[ "${TRAJECTA_BUILD_GUI:-ON}" == ON &&
        (-n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}") ]]; then
        cmake --build "$build" -j "$jobs" --target trajecta trajecta-cli
        exec "$build/app/trajecta"
    fi
    cmake --build "$build" -j "$jobs" --target trajecta-cli
    "$build/app/trajecta-cli" run "$root/resources/examples/arc-csi-2017-s8.trajecta.json"
    ;;
test)
    cmake --build "$build" -j "$jobs"
    cd "$build"
    ctest --output-on-failure -LE benchmark -j "$jobs"
    if [[ "${SANITIZE:-ON}" == ON ]]; then
        sanitizer_tests
        fuzz_tests
    fi
    ;;
esac
