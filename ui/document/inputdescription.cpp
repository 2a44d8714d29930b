// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/inputdescription.h"

#include "pedestrian/rules.h"
#include "units/units.h"

#include <QCoreApplication>

#include <limits>

namespace trajecta::ui {

namespace {

double ft(double v)
{
    return core::toSI(v, "ft");
}
double deg(double v)
{
    return core::toSI(v, "deg");
}

} // namespace

const std::vector<InputDescription>& inputDescriptions()
{
    using G = InputGroup;
    static const std::vector<InputDescription> table = [] {
        auto d = [](const char* name, G g, double slo, double shi, double rlo, double rhi,
                    QString note, QString def, double step) {
            InputDescription x;
            x.info = core::findPedestrianInput(name);
            x.group = g;
            x.sliderLo = slo;
            x.sliderHi = shi;
            x.rangeLo = rlo;
            x.rangeHi = rhi;
            x.rangeNote = std::move(note);
            x.definition = std::move(def);
            x.step = step;
            return x;
        };
        const double none = std::numeric_limits<double>::quiet_NaN();
        return std::vector<InputDescription>{
            d("vc0", G::Vehicle, ft(10), ft(130), none, none,
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "solved or from an EDR"),
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Vehicle speed at first contact with the pedestrian (rider vault: the rider's "
                  "launch speed)."),
              0.5),
            d("m", G::Vehicle, core::toSI(20, "slug"), core::toSI(250, "slug"), none, none,
              QCoreApplication::translate("trajecta::ui::InputDescription", "vehicle weight / g"),
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Vehicle mass (with occupants). Only the vehicle mass enters the momentum "
                  "exchange."),
              1.0),
            d("a0", G::Contact, 0.0, 1.2, 0.64, 0.75,
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "fitted; bounds 0.5-0.9"),
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "Vehicle deceleration during contact (over s0), in g."),
              0.01),
            d("s0", G::Contact, 0.0, ft(20), ft(5), ft(14),
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "from video in the tests"),
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "Vehicle travel while in contact with the pedestrian."),
              0.1),
            d("xL", G::Contact, 0.0, ft(15), ft(5), ft(10),
              QCoreApplication::translate("trajecta::ui::InputDescription", "wrap tests"),
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Pedestrian CG travel from first contact to launch (wrap: while the torso "
                  "wraps onto the hood)."),
              0.1),
            d("h", G::Launch, 0.0, ft(7), ft(2), ft(5),
              QCoreApplication::translate("trajecta::ui::InputDescription", "in the tests"),
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Height of the pedestrian's centre of gravity at launch."),
              0.1),
            d("theta", G::Launch, deg(-10), deg(45), deg(5), deg(25),
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "wrap; forward projection 0 deg"),
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "Launch angle above the road at separation."),
              0.5),
            d("alpha", G::Launch, 0.8, 1.5, 1.0, 1.3,
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "wrap 1.0; forward projection 1.1-1.3"),
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Pedestrian launch speed divided by the vehicle speed after the momentum "
                  "exchange, v_p0 / v''_c0."),
              0.01),
            d("mp", G::Launch, core::toSI(0.5, "slug"), core::toSI(10, "slug"), none, none,
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "pedestrian weight / g"),
              QCoreApplication::translate("trajecta::ui::InputDescription", "Pedestrian mass."),
              0.1),
            d("mu", G::Ground, 0.1, 1.5, 0.3, 1.0,
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "bounds; mu/f_p 0.9-2.2, mean 1.5"),
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Impulse ratio of the pedestrian-ground impact: tangential over normal impulse "
                  "(often set equal to f_p)."),
              0.01),
            d("fp", G::Ground, 0.1, 1.2, 0.38, 0.66,
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "fitted, mean 0.53, sd 0.09; literature 0.55-0.9"),
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Pedestrian-road drag factor over the slide/tumble distance s, in g."),
              0.01),
            d("phi", G::Road, deg(-10), deg(10), none, none,
              QCoreApplication::translate("trajecta::ui::InputDescription", "positive uphill"),
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Road grade along the direction of travel, positive uphill; the same for "
                  "vehicle and pedestrian."),
              0.5),
            d("g", G::Road, 9.7, 9.9, none, none,
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "standard 9.80665 m/s^2"),
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "Acceleration of gravity."),
              0.001),
            d("a2", G::AfterSeparation, 0.05, 1.2, none, none,
              QCoreApplication::translate("trajecta::ui::InputDescription", "usually = a0"),
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "Vehicle deceleration after separation (over s2), in g."),
              0.01),
            d("s1", G::AfterSeparation, 0.0, ft(30), none, none,
              QCoreApplication::translate("trajecta::ui::InputDescription",
                                          "0 when braking throughout"),
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Vehicle travel at constant speed after separation, before braking."),
              0.1),
        };
    }();
    return table;
}

const InputDescription* findInputDescription(const std::string& name)
{
    for (const auto& d : inputDescriptions())
        if (name == d.info->name)
            return &d;
    return nullptr;
}

QString inputGroupTitle(InputGroup g)
{
    switch (g) {
    case InputGroup::Vehicle:
        return QCoreApplication::translate("trajecta::ui::InputDescription", "Ve&hicle");
    case InputGroup::Contact:
        return QCoreApplication::translate("trajecta::ui::InputDescription", "C&ontact");
    case InputGroup::Launch:
        return QCoreApplication::translate("trajecta::ui::InputDescription", "&Launch");
    case InputGroup::Ground:
        return QCoreApplication::translate("trajecta::ui::InputDescription", "G&round");
    case InputGroup::Road:
        return QCoreApplication::translate("trajecta::ui::InputDescription", "Roa&d");
    case InputGroup::AfterSeparation:
        return QCoreApplication::translate("trajecta::ui::InputDescription", "After se&paration");
    }
    return {};
}

bool inputApplies(const std::string& name, core::ImpactType type)
{
    // The rule table says what the impact type does with the input: one it fixes (the rider
    // vault's x_L = 0, alpha = 1, mu = f_p, s0 = s1 = 0) or ignores (the car) has no field.
    const core::PedestrianInputRule* r = core::findPedestrianInputRule(name);
    if (!r)
        return true;
    const core::InputRole role = core::inputRole(*r, type);
    return role == core::InputRole::Required || role == core::InputRole::Optional;
}

const std::vector<MeasuredDescription>& measuredDescriptions()
{
    static const std::vector<MeasuredDescription> table = [] {
        auto m = [](const char* name, QString def, double step) {
            return MeasuredDescription{core::findPedestrianOutput(name), std::move(def), step};
        };
        return std::vector<MeasuredDescription>{
            m("sp",
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Measured throw distance: first contact to the pedestrian's rest."),
              0.1),
            m("sc",
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Measured vehicle travel: first contact to the vehicle's rest."),
              0.1),
            m("tp",
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Time from first contact to the pedestrian at rest (video)."),
              0.01),
            m("tc",
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Time from first contact to the vehicle at rest (video)."),
              0.01),
            m("R",
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Measured flight range (first ground contact), e.g. from video."),
              0.1),
            m("s",
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Measured slide/tumble distance from first ground contact to rest."),
              0.1),
            m("d",
              QCoreApplication::translate(
                  "trajecta::ui::InputDescription",
                  "Measured rest separation s_c - s_p (negative: pedestrian beyond the "
                  "car)."),
              0.1),
        };
    }();
    return table;
}

} // namespace trajecta::ui
