// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// libFuzzer harness of the case reader (tests/README.md, "Fuzzing"): any bytes are read as a
// case file the way `trajecta-cli check` reads one. A refusal must be a CaseFileError that
// names at least one problem; any other exception, a crash, a hang or a sanitizer report is
// a finding. A case that reads is written as Save writes it and must read again.
#include "casefile/casefile.h"
#include "output/caserunner.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace trajecta::core;

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail)
{
    std::fprintf(stderr, "fuzz_casereader: %s: %s\n", what, detail.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    // Pulse files are found next to the bundled examples, as for the seed corpus.
    Case c;
    try {
        c = readCase(text, "fuzz.trajecta.json", TRAJECTA_EXAMPLES_DIR);
    } catch (const CaseFileError& e) {
        if (e.problems().empty())
            finding("a refusal without a problem", e.what());
        return 0;
    }
    // `check` goes on to the forward models of the best estimates.
    caseModelErrors(c);
    const std::string written = writeCase(c);
    try {
        readCase(written, "written.trajecta.json", TRAJECTA_EXAMPLES_DIR);
    } catch (const CaseFileError& e) {
        finding("a saved case does not read again", e.what() + ("\n" + written));
    }
    return 0;
}
