// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Reference marks: values marked across a figure's plot as vertical lines with a label, such
// as a training task's expected answer and the crash test's measured truth once the student
// has revealed them (docs/exercises.md). A figure that can place a value on its horizontal
// axis says where (Figure::referenceX); the drawing is the same for every figure.

#include "render/figurestyle.h"

#include <QRectF>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

class QPainter;

namespace trajecta::render {

struct ReferenceMark {
    enum class Kind {
        Expected, ///< the model's answer: a solid line in the text colour
        Truth,    ///< what was measured: a dashed line in the truth's colour
    };
    Kind kind = Kind::Expected;
    double si = 0.0; ///< the value, SI, of the quantity on the figure's horizontal axis
    QString label;   ///< drawn at the top of the line ("expected 31.5 mph")

    bool operator==(const ReferenceMark&) const = default;
};

/// Draws `marks` across `plot` (figure coordinates) at the x that `xAt` gives for a value;
/// a value off the plot is drawn as an arrow at the plot's edge with its label, so that a
/// truth beyond the figure's range is still shown. `unitsPerPoint` as Figure's.
void drawReferenceMarks(QPainter* p, const FigureStyle& style, double unitsPerPoint,
                        const QRectF& plot, const std::function<double(double)>& xAt,
                        const std::vector<ReferenceMark>& marks);

} // namespace trajecta::render
