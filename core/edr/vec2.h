// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// A planar vector for the EDR engine: vehicle-frame positions (m) and delta-Vs (m/s) in SAE
// axes (x forward, y right). Plain and inline so that the Monte Carlo and map inner loops
// stay allocation-free and vectorisable.

#include <cmath>

namespace trajecta::core {

/// Planar vector (x forward, y right in a vehicle frame).
struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
    friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
    friend constexpr Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
    friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
};

constexpr double dot(Vec2 a, Vec2 b)
{
    return a.x * b.x + a.y * b.y;
}
/// z component of the planar cross product a x b.
constexpr double cross(Vec2 a, Vec2 b)
{
    return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a)
{
    return std::hypot(a.x, a.y);
}
/// Components of `v` in a frame turned by `angle` (rad, positive from +x towards +y):
/// (cos a x + sin a y, -sin a x + cos a y), the spec's transformation into vehicle 2's frame.
inline Vec2 intoFrame(Vec2 v, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x + s * v.y, -s * v.x + c * v.y};
}
/// The inverse of intoFrame: components in the outer frame of a vector given in the turned one.
inline Vec2 outOfFrame(Vec2 v, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

} // namespace trajecta::core
