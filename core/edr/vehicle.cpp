// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/vehicle.h"

namespace trajecta::core {

double EdrVehicle::yawInertiaSI() const
{
    if (yawInertia)
        return yawInertia->si();
    return kMacInnisCoefficient * mass.si() * length.si() * wheelbase.si();
}

double EdrVehicle::radiusOfGyrationSquared() const
{
    if (!yawInertia)
        return kMacInnisCoefficient * length.si() * wheelbase.si();
    return yawInertia->si() / mass.si();
}

UncertainQuantity EdrVehicle::yawInertiaUncertain() const
{
    if (yawInertia)
        return *yawInertia;
    UncertainQuantity u;
    u.value = Quantity::fromSI(yawInertiaSI(), Dimension::MomentOfInertia, "kg*m^2");
    u.distribution = Distribution::Relative;
    u.rel = kMacInnisScatter;
    return u;
}

EdrOutline EdrVehicle::outline() const
{
    EdrOutline o;
    const double L = length.si(), WB = wheelbase.si();
    const double overhang = 0.5 * (L - WB);
    // CG behind the front axle by WB * rear / total (static moment balance).
    double cgBehindFrontAxle = 0.5 * WB;
    if (frontAxleWeight && rearAxleWeight && frontAxleWeight->si + rearAxleWeight->si > 0.0)
        cgBehindFrontAxle = WB * rearAxleWeight->si / (frontAxleWeight->si + rearAxleWeight->si);
    if (frontToCg) {
        o.front = frontToCg->si;
        o.frontAxle = cgBehindFrontAxle;
    } else if (frontAxleWeight && rearAxleWeight) {
        o.front = overhang + cgBehindFrontAxle;
        o.frontAxle = cgBehindFrontAxle;
    } else {
        o.front = 0.5 * L;
        o.frontAxle = 0.5 * WB;
    }
    o.rear = L - o.front;
    o.rearAxle = o.frontAxle - WB;
    o.halfWidth = width ? 0.5 * width->si() : 0.0;
    return o;
}

} // namespace trajecta::core
