// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// libFuzzer harness of the pulse-table importer (tests/README.md, "Fuzzing"): any text is read
// as a CDR pulse table. A refusal is an EdrPulseError; a table that reads has finite samples
// in increasing time, an end of pulse inside the record, and warnings that can be written.
#include "diagnostics/text.h"
#include "edr/pulse.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace trajecta::core;

namespace {

[[noreturn]] void finding(const char* what)
{
    std::fprintf(stderr, "fuzz_pulse: %s\n", what);
    std::abort();
}

/// True when `word` appears in `text` as a whole word, in any case ("-nan", "inf").
bool hasWord(const std::string& text, const std::string& word)
{
    std::string lower = text;
    for (char& c : lower)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (std::size_t at = lower.find(word); at != std::string::npos;
         at = lower.find(word, at + 1)) {
        const bool before = at == 0 || !std::isalpha(static_cast<unsigned char>(lower[at - 1]));
        const std::size_t after = at + word.size();
        if (before &&
            (after == lower.size() || !std::isalpha(static_cast<unsigned char>(lower[after]))))
            return true;
    }
    return false;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    EdrPulse pulse;
    try {
        pulse = EdrPulse::parseCsv(text, "fuzz.csv");
    } catch (const EdrPulseError&) {
        return 0;
    }
    const auto& s = pulse.samples();
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!std::isfinite(s[i].time) || !std::isfinite(s[i].longitudinal) ||
            !std::isfinite(s[i].lateral))
            finding("a sample that is not finite");
        if (i > 0 && !(s[i].time > s[i - 1].time))
            finding("times that do not increase");
    }
    const std::size_t end = pulse.automaticEndIndex();
    if (end >= s.size())
        finding("an end of pulse outside the record");
    for (const Diagnostic& d : pulse.diagnostics(end, "/edr/recorders/0/pulse"))
        if (const std::string w = diagnosticEnglish(d, UnitSystem::Imperial);
            hasWord(w, "nan") || hasWord(w, "inf"))
            finding("a warning with a value that is not finite");
    // Every sample's own time is a time of the record.
    try {
        for (std::size_t i = 0; i < s.size(); i += 1 + s.size() / 8)
            if (pulse.indexAt(s[i].time) != i)
                finding("a sample time that finds another sample");
    } catch (const EdrPulseError&) {
        finding("a sample time refused as outside the record");
    }
    pulse.readingAt(end);
    return 0;
}
