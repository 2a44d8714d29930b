// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The secrets a student's copy would still print in its free text (docs/exercises.md,
// "Secrets in the text").

#include "exercise/exercise.h"

#include "pedestrian/model.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace trajecta::core {

namespace {

struct Secret {
    ExerciseSecretKind kind;
    std::string name; ///< "vc0", the truth's task id, "closing_speed"
    double si;
    Dimension dimension;
};

std::vector<Secret> secretsOf(const Exercise& e)
{
    std::vector<Secret> out;
    if (e.c.pedestrian)
        for (const std::string& name : e.spec.hidden) {
            const auto it = e.c.pedestrian->inputs.find(name);
            const PedestrianInputInfo* info = findPedestrianInput(name);
            if (it != e.c.pedestrian->inputs.end() && info)
                out.push_back(
                    {ExerciseSecretKind::HiddenInput, name, it->second.si(), info->dimension});
        }
    for (const ExerciseTask& t : e.spec.tasks)
        if (t.truth)
            out.push_back({ExerciseSecretKind::Truth, t.id, t.truth->value.si, t.ask.dimension});
    if (e.c.edr) {
        const EdrKnownValues& k = e.c.edr->known;
        const std::pair<const std::optional<Quantity>*, const char*> known[] = {
            {&k.dvCgX, "dv1_cg_x"},
            {&k.dvCgY, "dv1_cg_y"},
            {&k.dvCg, "dv1_cg"},
            {&k.closingSpeed, "closing_speed"}};
        for (const auto& [q, key] : known)
            if (*q)
                out.push_back({ExerciseSecretKind::KnownValue, key, (*q)->si, Dimension::Speed});
    }
    return out;
}

/// A number printed in free text: its value, its digits after the point, the unit symbol
/// that follows it ("" when none the parser knows), and the whole text ("27 mph").
struct Printed {
    double value;
    int decimals;
    const UnitInfo* unit;
    std::string text;
};

bool isUnitChar(char c)
{
    return std::isalpha(static_cast<unsigned char>(c)) || c == '/' || c == '^' || c == '*' ||
           c == '2' || c == '3';
}

std::vector<Printed> numbersIn(const std::string& s)
{
    std::vector<Printed> out;
    std::size_t i = 0;
    while (i < s.size()) {
        const auto digit = [&](std::size_t k) {
            return k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]));
        };
        // A number starts at a digit that does not continue a word or another number
        // ("S8", "v1", "2.5" seen from its "5").
        if (!digit(i) || (i > 0 && (std::isalnum(static_cast<unsigned char>(s[i - 1])) ||
                                    s[i - 1] == '.' || s[i - 1] == '_'))) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (digit(j))
            ++j;
        int decimals = 0;
        if (j + 1 < s.size() && (s[j] == '.' || s[j] == ',') && digit(j + 1)) {
            ++j;
            while (digit(j)) {
                ++j;
                ++decimals;
            }
        }
        std::string number = s.substr(i, j - i);
        for (char& c : number)
            if (c == ',')
                c = '.';
        Printed p{std::strtod(number.c_str(), nullptr), decimals, nullptr, s.substr(i, j - i)};
        // The longest unit symbol after it, with or without a space ("27 mph", "8.3m/s").
        std::size_t u = j;
        if (u < s.size() && s[u] == ' ')
            ++u;
        std::size_t end = u;
        while (end < s.size() && isUnitChar(s[end]))
            ++end;
        for (std::size_t n = end; n > u; --n) {
            try {
                const UnitInfo& info = unitInfo(std::string_view(s).substr(u, n - u));
                if (!info.symbol.empty() && info.toSI > 0.0) {
                    p.unit = &info;
                    p.text = s.substr(i, n - i);
                    break;
                }
            } catch (const UnitError&) {
            }
        }
        out.push_back(p);
        i = j;
    }
    return out;
}

/// True when `p` prints `secret` to its own digits: in its unit, or, for a plain number
/// (a drag factor), bare with at least two decimals, which a coincidence rarely has.
bool prints(const Printed& p, const Secret& secret)
{
    double v;
    if (p.unit) {
        if (p.unit->dimension != secret.dimension)
            return false;
        v = std::abs(secret.si) / p.unit->toSI;
    } else {
        if (secret.dimension != Dimension::None || p.decimals < 2)
            return false;
        v = std::abs(secret.si);
    }
    const double half = 0.5 * std::pow(10.0, -p.decimals);
    return std::abs(v - p.value) <= half * (1.0 + 1e-9) + 1e-12 * v;
}

/// A text the student's copy keeps, and where it is.
struct Field {
    ExerciseTextField kind;
    std::string task;
    std::size_t hint; ///< from 1
    std::string pointer;
    const std::string* text;
};

/// The catalogue code of a leak: "exercise.leak.<field>.<secret>".
std::string leakCode(ExerciseTextField field, ExerciseSecretKind secret)
{
    std::string code = "exercise.leak.";
    switch (field) {
    case ExerciseTextField::Title:
        code += "title";
        break;
    case ExerciseTextField::Notes:
        code += "notes";
        break;
    case ExerciseTextField::Brief:
        code += "brief";
        break;
    case ExerciseTextField::Question:
        code += "question";
        break;
    case ExerciseTextField::Hint:
        code += "hint";
        break;
    }
    switch (secret) {
    case ExerciseSecretKind::HiddenInput:
        return code + ".hidden_input";
    case ExerciseSecretKind::Truth:
        return code + ".truth";
    case ExerciseSecretKind::KnownValue:
        return code + ".known";
    }
    return code;
}

ExerciseLeak leak(const Field& f, const Printed& p, const Secret& s)
{
    ExerciseLeak l;
    l.field = f.kind;
    l.task = f.task;
    l.hint = f.hint;
    l.printed = p.text;
    l.secret = s.kind;
    l.name = s.name;
    l.note = Diagnostic{leakCode(f.kind, s.kind), Severity::Warning, f.pointer, {}};
    l.note.args.push_back(DiagnosticArg::textArg("printed", p.text));
    if (f.kind == ExerciseTextField::Question || f.kind == ExerciseTextField::Hint)
        l.note.args.push_back(DiagnosticArg::textArg("task", f.task));
    if (f.kind == ExerciseTextField::Hint)
        l.note.args.push_back(DiagnosticArg::count("hint", f.hint));
    const char* secretArg = s.kind == ExerciseSecretKind::HiddenInput ? "input"
                            : s.kind == ExerciseSecretKind::Truth     ? "truthTask"
                                                                      : "known";
    l.note.args.push_back(DiagnosticArg::textArg(secretArg, s.name));
    return l;
}

} // namespace

std::vector<ExerciseLeak> exerciseSecretsInText(const Exercise& e)
{
    std::vector<Field> fields{{ExerciseTextField::Title, {}, 0, "/title", &e.c.title},
                              {ExerciseTextField::Notes, {}, 0, "/notes", &e.c.notes},
                              {ExerciseTextField::Brief, {}, 0, "/exercise/brief", &e.spec.brief}};
    for (std::size_t t = 0; t < e.spec.tasks.size(); ++t) {
        const ExerciseTask& task = e.spec.tasks[t];
        const std::string at = "/exercise/tasks/" + std::to_string(t);
        fields.push_back(
            {ExerciseTextField::Question, task.id, 0, at + "/question", &task.question});
        for (std::size_t h = 0; h < task.hints.size(); ++h)
            fields.push_back({ExerciseTextField::Hint, task.id, h + 1,
                              at + "/hints/" + std::to_string(h), &task.hints[h]});
    }
    const std::vector<Secret> secrets = secretsOf(e);
    std::vector<ExerciseLeak> out;
    for (const Field& f : fields)
        for (const Printed& p : numbersIn(*f.text))
            for (const Secret& s : secrets)
                if (prints(p, s))
                    out.push_back(leak(f, p, s));
    return out;
}

} // namespace trajecta::core
