// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/recorder.h"

namespace trajecta::core {

size_t EdrRecorder::pulseEndIndex() const
{
    if (!pulse)
        return 0;
    if (pulseEnd)
        return pulse->indexAt(pulseEnd->si);
    return pulse->automaticEndIndex();
}

double EdrRecorder::pulseEndTime() const
{
    return pulse ? pulse->samples()[pulseEndIndex()].time : 0.0;
}

Vec2 EdrRecorder::readingRecorderAxes() const
{
    if (pulse)
        return pulse->readingAt(pulseEndIndex());
    return {dvLongitudinal ? dvLongitudinal->si() : 0.0, dvLateral ? dvLateral->si() : 0.0};
}

Diagnostics EdrRecorder::pulseDiagnostics(const std::string& location) const
{
    if (!pulse)
        return {};
    return pulse->diagnostics(pulseEndIndex(), location);
}

} // namespace trajecta::core
