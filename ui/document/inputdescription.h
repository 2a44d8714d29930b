// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// What the parameter panel tells the user about each input: its group, the range the
// published validation tests found (docs/pedestrian-throw.md, "Parameters"), its definition and
// a slider span. Values are SI; the text is translatable.

#include "pedestrian/model.h"

#include <QString>

#include <vector>

namespace trajecta::ui {

enum class InputGroup { Vehicle, Contact, Launch, Ground, Road, AfterSeparation };

struct InputDescription {
    const core::PedestrianInputInfo* info = nullptr;
    InputGroup group = InputGroup::Vehicle;
    double sliderLo = 0.0, sliderHi = 1.0; ///< SI
    double rangeLo = 0.0, rangeHi = 0.0;   ///< published range, SI; lo > hi: none
    QString rangeNote;                     ///< where the range comes from
    QString definition;                    ///< tooltip text
    double step = 0.01;                    ///< spin-box step in the display unit
};

/// Every input, in panel order.
const std::vector<InputDescription>& inputDescriptions();
const InputDescription* findInputDescription(const std::string& name);
QString inputGroupTitle(InputGroup g); ///< with a mnemonic ("Ve&hicle")
/// Whether an input applies to an impact type (the rider vault ignores the vehicle).
bool inputApplies(const std::string& name, core::ImpactType type);

/// The measured outputs the panel offers (sp sc tp tc R s d) and their meaning.
struct MeasuredDescription {
    const core::PedestrianOutputInfo* info = nullptr;
    QString definition;
    double step = 0.1;
};
const std::vector<MeasuredDescription>& measuredDescriptions();

} // namespace trajecta::ui
