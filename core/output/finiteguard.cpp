// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "output/finiteguard.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

namespace trajecta::core {

namespace {

std::atomic<std::size_t> g_fired{0};

[[noreturn]] void refuse(std::string location)
{
    g_fired.fetch_add(1, std::memory_order_relaxed);
    throw NonFiniteOutputError(std::move(location));
}

// An escaped JSON pointer token (RFC 6901: '~' as "~0", '/' as "~1").
std::string pointerToken(const std::string& key)
{
    std::string t;
    for (const char ch : key) {
        if (ch == '~')
            t += "~0";
        else if (ch == '/')
            t += "~1";
        else
            t += ch;
    }
    return t;
}

// Depth-first with an explicit stack: the document's depth is bounded by the analyses, but a
// guard must not be the place that overflows the stack.
struct Frame {
    const nlohmann::ordered_json* node;
    std::string location;
};

bool isNonFiniteField(std::string_view field)
{
    while (!field.empty() && std::isspace(static_cast<unsigned char>(field.front())))
        field.remove_prefix(1);
    while (!field.empty() && std::isspace(static_cast<unsigned char>(field.back())))
        field.remove_suffix(1);
    if (!field.empty() && (field.front() == '-' || field.front() == '+'))
        field.remove_prefix(1);
    std::string lower;
    for (const char ch : field.substr(0, 8))
        lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return lower == "nan" || lower == "inf" || lower == "infinity" || lower.rfind("nan(", 0) == 0;
}

} // namespace

NonFiniteOutputError::NonFiniteOutputError(std::string location)
    : std::logic_error("a non-finite number at " + location +
                       " was about to be written; nothing was written"),
      m_location(std::move(location))
{
}

namespace {

// The pointer tokens to the first non-finite number under `node`, empty when there is none.
bool findNonFinite(const nlohmann::ordered_json& node, std::vector<std::string>& path)
{
    std::vector<Frame> stack{{&node, ""}};
    while (!stack.empty()) {
        Frame f = std::move(stack.back());
        stack.pop_back();
        const nlohmann::ordered_json& n = *f.node;
        if (n.is_number_float() && !std::isfinite(n.get<double>())) {
            path.clear();
            for (std::size_t at = 1; at <= f.location.size();) {
                const std::size_t next = std::min(f.location.find('/', at), f.location.size());
                path.push_back(f.location.substr(at, next - at));
                at = next + 1;
            }
            return true;
        }
        if (n.is_object()) {
            for (auto it = n.begin(); it != n.end(); ++it)
                stack.push_back({&it.value(), f.location + "/" + pointerToken(it.key())});
        } else if (n.is_array()) {
            for (std::size_t i = 0; i < n.size(); ++i)
                stack.push_back({&n[i], f.location + "/" + std::to_string(i)});
        }
    }
    return false;
}

} // namespace

std::vector<std::string> removeNonFinite(nlohmann::ordered_json& document)
{
    std::vector<std::string> removed;
    std::vector<std::string> path;
    while (findNonFinite(document, path)) {
        // Climb from the number: out of its quantity object, out of any array, to a member.
        std::size_t keep = path.size(); // the member removed is path[keep - 1]
        auto nodeAt = [&](std::size_t depth) {
            std::string p;
            for (std::size_t i = 0; i < depth; ++i)
                p += "/" + path[i];
            return nlohmann::ordered_json::json_pointer(p);
        };
        if (keep > 1 && path[keep - 1] == "value")
            --keep;
        while (keep > 1 && document.at(nodeAt(keep - 1)).is_array())
            --keep;
        if (keep == 0 || !document.is_object()) {
            g_fired.fetch_add(1, std::memory_order_relaxed);
            removed.push_back("/");
            document = nlohmann::ordered_json::object();
            break;
        }
        const nlohmann::ordered_json::json_pointer member = nodeAt(keep);
        document.at(member.parent_pointer()).erase(member.back());
        g_fired.fetch_add(1, std::memory_order_relaxed);
        removed.push_back(member.to_string());
    }
    return removed;
}

void requireFiniteOutput(const nlohmann::ordered_json& document)
{
    std::vector<Frame> stack{{&document, ""}};
    while (!stack.empty()) {
        Frame f = std::move(stack.back());
        stack.pop_back();
        const nlohmann::ordered_json& n = *f.node;
        if (n.is_number_float() && !std::isfinite(n.get<double>()))
            refuse(f.location.empty() ? "/" : f.location);
        if (n.is_object()) {
            for (auto it = n.begin(); it != n.end(); ++it)
                stack.push_back({&it.value(), f.location + "/" + pointerToken(it.key())});
        } else if (n.is_array()) {
            for (std::size_t i = 0; i < n.size(); ++i)
                stack.push_back({&n[i], f.location + "/" + std::to_string(i)});
        }
    }
}

void requireFiniteCsv(std::string_view csv)
{
    std::size_t line = 0;
    while (!csv.empty()) {
        ++line;
        const std::size_t end = csv.find('\n');
        std::string_view row = csv.substr(0, end);
        csv = end == std::string_view::npos ? std::string_view{} : csv.substr(end + 1);
        if (!row.empty() && row.front() == '#')
            continue;
        std::size_t column = 0;
        while (true) {
            ++column;
            const std::size_t comma = row.find(',');
            if (isNonFiniteField(row.substr(0, comma)))
                refuse("line " + std::to_string(line) + ", column " + std::to_string(column));
            if (comma == std::string_view::npos)
                break;
            row.remove_prefix(comma + 1);
        }
    }
}

std::size_t nonFiniteOutputCount()
{
    return g_fired.load(std::memory_order_relaxed);
}

} // namespace trajecta::core
