// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// libFuzzer harness of the quantity parser (tests/README.md, "Fuzzing"): any text is read as
// a quantity of every dimension, alone and as a case-file value with its uncertainty. A
// quantity that parses has a finite SI value and reads back from its own text to the same
// value; a refusal is a UnitError or a problem of the JsonReader, nothing else.
#include "casefile/jsonreader.h"
#include "units/quantity.h"
#include "units/units.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace trajecta::core;

namespace {

constexpr Dimension kDimensions[] = {
    Dimension::None,         Dimension::Length,         Dimension::Time,  Dimension::Speed,
    Dimension::Acceleration, Dimension::Mass,           Dimension::Force, Dimension::Angle,
    Dimension::AngularRate,  Dimension::MomentOfInertia};

[[noreturn]] void finding(const char* what, const std::string& detail)
{
    std::fprintf(stderr, "fuzz_quantity: %s: %s\n", what, detail.c_str());
    std::abort();
}

void checkQuantity(const std::string& text, Dimension d)
{
    Quantity q;
    try {
        q = Quantity::fromText(text, d);
    } catch (const UnitError&) {
        return;
    }
    if (!std::isfinite(q.si))
        finding("a quantity with a value that is not finite", text);
    // Written as the program writes a changed value (the shortest exact number), read again.
    Quantity changed = q;
    changed.text.clear();
    const std::string written = changed.toText();
    double back = 0.0;
    try {
        back = Quantity::fromText(written, d).si;
    } catch (const UnitError& e) {
        finding("a written quantity does not read again",
                text + " -> " + written + ": " + e.what());
    }
    if (!(std::abs(back - q.si) <= 1e-12 * std::abs(q.si)))
        finding("a written quantity reads back to another value", text + " -> " + written);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    for (Dimension d : kDimensions)
        checkQuantity(text, d);
    // As a case-file value: a string, or JSON (an uncertainty object, a number, anything).
    nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
    if (value.is_discarded())
        value = text;
    for (Dimension d : kDimensions) {
        JsonReader r("fuzz");
        const auto u = r.uncertainValue(value, "/q", d);
        if (u && !(std::isfinite(u->lowerSI()) && std::isfinite(u->upperSI())))
            finding("an uncertain quantity with bounds that are not finite", text);
        if (!u && r.ok())
            finding("a refused value without a problem", text);
    }
    return 0;
}
