// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "casefile/jsonlimits.h"

#include <algorithm>
#include <optional>
#include <string_view>
#include <utility>

namespace trajecta::core {

using nlohmann::json;

namespace {

/// Duplicate-key problems listed in full up to this many bytes of pointers and messages;
/// beyond it they are counted. A hostile file could otherwise repeat one key under 64 long
/// keys a million times and make the report quadratic in its size.
constexpr std::size_t kDuplicateReportBytes = 64 * 1024;
/// Characters of an out-of-range number quoted in its message.
constexpr std::size_t kQuotedNumberChars = 40;

/// "line 3, column 7" of byte `at` of `text` (1-based; columns count bytes).
std::string lineColumn(const std::string& text, std::size_t at)
{
    at = std::min(at, text.size());
    std::size_t line = 1, lineStart = 0;
    for (std::size_t i = 0; i < at; ++i)
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    return "line " + std::to_string(line) + ", column " + std::to_string(at - lineStart + 1);
}

/// The offset of the first '[' or '{' outside strings that opens level kMaxJsonDepth + 1,
/// or npos. One pass, no allocation: it runs before the parser does any per-level work.
std::size_t firstTooDeep(std::string_view text)
{
    std::size_t depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth)
                return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::string_view::npos;
}

/// The parser's own explanation without its "[json.exception...] parse error at ..." prefix.
std::string parserReason(const std::string& what)
{
    const std::size_t col = what.find("column ");
    const std::size_t start = what.find(": ", col == std::string::npos ? 0 : col);
    if (start == std::string::npos)
        return what;
    return what.substr(start + 2);
}

void appendPointerKey(std::string& pointer, std::string_view key)
{
    pointer += '/';
    for (char c : key) {
        if (c == '~')
            pointer += "~0";
        else if (c == '/')
            pointer += "~1";
        else
            pointer += c;
    }
}

/// Builds the document from nlohmann's SAX events (its parser is iterative), refusing a
/// level deeper than kMaxJsonDepth and noting keys written twice. The JSON pointer of a
/// place is built only when a problem is reported there, from the stack of open levels.
class LimitedDomBuilder {
public:
    explicit LimitedDomBuilder(json& root) : m_root(root) {}

    bool null() { return value(nullptr); }
    bool boolean(bool v) { return value(v); }
    bool number_integer(json::number_integer_t v) { return value(v); }
    bool number_unsigned(json::number_unsigned_t v) { return value(v); }
    bool number_float(json::number_float_t v, const std::string& /*text*/) { return value(v); }
    bool string(std::string& v) { return value(std::move(v)); }
    bool binary(json::binary_t& /*v*/) { return false; } // JSON text has no binary values
    bool start_object(std::size_t /*elements*/) { return open(json::value_t::object); }
    bool start_array(std::size_t /*elements*/) { return open(json::value_t::array); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool key(std::string& k)
    {
        Level& top = m_levels.back();
        top.key = k;
        if (top.node->contains(k))
            duplicate();
        return true;
    }
    bool parse_error(std::size_t position, const std::string& lastToken, const json::exception& e)
    {
        m_error = Error{position, lastToken, e.what(), e.id, pointer()};
        return false;
    }

    struct Error {
        std::size_t position = 0; ///< bytes read when the parser stopped
        std::string token;        ///< the last token read
        std::string what;         ///< the parser's message
        int id = 0;               ///< nlohmann's exception id (406: number overflow)
        std::string pointer;      ///< where the value being read would have gone
    };
    const std::optional<Error>& error() const { return m_error; }
    const std::optional<std::string>& tooDeep() const { return m_tooDeep; }
    const std::optional<std::string>& tooMany() const { return m_tooMany; }
    std::vector<CaseProblem> takeDuplicates()
    {
        if (m_unlisted > 0)
            m_duplicates.push_back({"", "and " + std::to_string(m_unlisted) +
                                            " more keys written twice in one object (not "
                                            "listed); expected each key once"});
        return std::move(m_duplicates);
    }

private:
    struct Level {
        json* node;
        std::string key; ///< objects: the key of the value being read
    };

    /// Stores `v` where the parser is: the root, the end of an array or the current key.
    json* place(json&& v)
    {
        if (m_levels.empty()) {
            m_root = std::move(v);
            return &m_root;
        }
        Level& top = m_levels.back();
        if (top.node->is_array()) {
            top.node->push_back(std::move(v));
            return &top.node->back();
        }
        auto& object = top.node->get_ref<json::object_t&>();
        return &object.insert_or_assign(top.key, std::move(v)).first->second;
    }
    /// Counts a value; false (stop) beyond kMaxJsonValues.
    bool count()
    {
        if (++m_values <= kMaxJsonValues)
            return true;
        m_tooMany = pointer();
        return false;
    }
    template <typename T> bool value(T&& v)
    {
        if (!count())
            return false;
        place(json(std::forward<T>(v)));
        return true;
    }
    bool open(json::value_t type)
    {
        if (m_levels.size() >= kMaxJsonDepth) {
            m_tooDeep = pointer();
            return false;
        }
        if (!count())
            return false;
        json* node = place(json(type));
        m_levels.push_back({node, {}});
        return true;
    }
    bool close()
    {
        m_levels.pop_back();
        return true;
    }
    /// The pointer of the value being read: open levels hold their child already (an
    /// array's last element), the innermost one not yet.
    std::string pointer() const
    {
        std::string p;
        for (std::size_t i = 0; i < m_levels.size(); ++i) {
            const Level& l = m_levels[i];
            if (l.node->is_array())
                p += '/' + std::to_string(l.node->size() - (i + 1 < m_levels.size() ? 1 : 0));
            else
                appendPointerKey(p, l.key);
        }
        return p;
    }
    std::size_t pointerBytes() const
    {
        std::size_t n = 0;
        for (const Level& l : m_levels)
            n += 1 + (l.node->is_array() ? 20 : l.key.size());
        return n;
    }
    /// Notes the current key (the later of the two): its pointer is the current place.
    void duplicate()
    {
        const std::string& k = m_levels.back().key;
        const std::size_t bytes = pointerBytes() + k.size() + 128;
        if (m_reportedBytes + bytes > kDuplicateReportBytes) {
            ++m_unlisted;
            return;
        }
        m_reportedBytes += bytes;
        m_duplicates.push_back({pointer(), "the key '" + k +
                                               "' appears twice in this object; expected each "
                                               "key once (the later value would silently "
                                               "replace the earlier one)"});
    }

    json& m_root;
    std::vector<Level> m_levels;
    std::optional<Error> m_error;
    std::optional<std::string> m_tooDeep;
    std::optional<std::string> m_tooMany;
    std::size_t m_values = 0;
    std::vector<CaseProblem> m_duplicates;
    std::size_t m_reportedBytes = 0;
    std::size_t m_unlisted = 0;
};

[[noreturn]] void throwParseError(const std::string& text, const std::string& fileName,
                                  const LimitedDomBuilder::Error& e)
{
    if (e.id == 406) {
        // The lexer stops just after the number; its first character is the location.
        const std::size_t start = e.position >= e.token.size() ? e.position - e.token.size() : 0;
        std::string quoted = e.token.substr(0, kQuotedNumberChars);
        if (quoted.size() < e.token.size())
            quoted += "...";
        throw CaseFileError(fileName,
                            {{e.pointer, "the number " + quoted + " at " + lineColumn(text, start) +
                                             " is out of range (beyond about "
                                             "1.8e308); expected a finite number"}});
    }
    // The parser counts the bytes read: the offending character is the last one.
    throw CaseFileError(fileName, {{"", "not valid JSON at " +
                                            lineColumn(text, e.position > 0 ? e.position - 1 : 0) +
                                            ": " + parserReason(e.what) +
                                            " (a case file is one JSON object, "
                                            "{\"trajecta\": 1, ...})"}});
}

} // namespace

LimitedJson parseLimitedJson(const std::string& text, const std::string& fileName)
{
    if (text.size() > kMaxCaseFileBytes)
        throw CaseFileError(fileName,
                            {{"", "the text is larger than " + byteSizeText(kMaxCaseFileBytes) +
                                      ", the largest case file read"}});
    const std::size_t deepAt = firstTooDeep(text);
    LimitedJson out;
    LimitedDomBuilder builder(out.document);
    json::sax_parse(text, &builder);
    if (builder.error())
        throwParseError(text, fileName, *builder.error());
    if (builder.tooDeep()) {
        const std::string at =
            deepAt == std::string_view::npos ? std::string() : " at " + lineColumn(text, deepAt);
        throw CaseFileError(
            fileName, {{*builder.tooDeep(),
                        "objects and arrays nested more than " + std::to_string(kMaxJsonDepth) +
                            " levels deep" + at + "; expected at most " +
                            std::to_string(kMaxJsonDepth) + " (the case format needs 6)"}});
    }
    if (builder.tooMany())
        throw CaseFileError(
            fileName, {{*builder.tooMany(), "more than " + std::to_string(kMaxJsonValues) +
                                                " values (objects, arrays, strings, numbers) in "
                                                "the file; expected at most " +
                                                std::to_string(kMaxJsonValues)}});
    out.duplicateKeys = builder.takeDuplicates();
    return out;
}

} // namespace trajecta::core
