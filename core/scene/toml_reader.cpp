#include "core/scene/toml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace fixdec::scene_detail {

SourcePos position_of(const toml::node& node)
{
    const auto& b = node.source().begin;
    return {b.line, b.column};
}

SourcePos position_of(const toml::key& key)
{
    const auto& b = key.source().begin;
    return {b.line, b.column};
}

void ErrorContext::fail(SourcePos pos, const std::string& message) const
{
    throw InputError(m_file + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": " + message);
}

void ErrorContext::fail_key(SourcePos pos, std::string_view key, const std::string& message) const
{
    fail(pos, "key '" + printable_key(key) + "': " + message);
}

IntRange int_between(std::int64_t lo, std::int64_t hi, std::string note)
{
    IntRange r;
    r.lo = lo;
    r.hi = hi;
    r.note = std::move(note);
    return r;
}

IntRange int_at_least(std::int64_t lo, std::int64_t representable_max)
{
    IntRange r;
    r.lo = lo;
    r.hi = representable_max;
    r.soft_hi = true;
    return r;
}

RealRange real_any() { return {}; }

RealRange real_positive()
{
    RealRange r;
    r.lo = 0.0;
    r.lo_open = true;
    r.min_magnitude = kMinMagnitude;
    return r;
}

RealRange real_divisor()
{
    RealRange r;
    r.lo = 0.0;
    r.min_magnitude = kMinMagnitude;
    return r;
}

RealRange real_non_negative()
{
    RealRange r;
    r.lo = 0.0;
    return r;
}

RealRange real_unit_interval()
{
    RealRange r;
    r.lo = 0.0;
    r.hi = 1.0;
    return r;
}

std::string format_number(double x)
{
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, res.ptr);
}

namespace {

// Escapes so that a message stays on one line and shows exactly which bytes the user wrote;
// shortens to about `max_bytes` without splitting a UTF-8 sequence.
std::string escape(std::string_view s, std::size_t max_bytes)
{
    std::string out;
    std::size_t taken = 0;
    for (; taken < s.size(); ++taken) {
        const auto c = static_cast<unsigned char>(s[taken]);
        if (out.size() >= max_bytes && (c & 0xC0) != 0x80) break;
        if (c == '"')
            out += "\\\"";
        else if (c == '\\')
            out += "\\\\";
        else if (c == '\n')
            out += "\\n";
        else if (c == '\t')
            out += "\\t";
        else if (c == '\r')
            out += "\\r";
        else if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(c));
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    if (taken < s.size()) out += "...";
    return out;
}

std::string describe(const IntRange& r, std::int64_t value)
{
    std::string s;
    if (r.soft_hi)
        s = value > r.hi ? "<= " + std::to_string(r.hi) : ">= " + std::to_string(r.lo);
    else if (r.lo == std::numeric_limits<std::int64_t>::min())
        s = "<= " + std::to_string(r.hi);
    else
        s = "in [" + std::to_string(r.lo) + ", " + std::to_string(r.hi) + "]";
    if (!r.note.empty()) s += " " + r.note;
    return s;
}

std::string describe(const RealRange& r)
{
    std::string s;
    if (r.lo && r.hi)
        s = std::string("in ") + (r.lo_open ? "(" : "[") + format_number(*r.lo) + ", " + format_number(*r.hi) +
            (r.hi_open ? ")" : "]");
    else if (r.lo)
        s = (r.lo_open ? "> " : ">= ") + format_number(*r.lo);
    else if (r.hi)
        s = (r.hi_open ? "< " : "<= ") + format_number(*r.hi);
    if (!r.note.empty()) s += (s.empty() ? "" : " ") + r.note;
    return s;
}

bool in_range(const RealRange& r, double x)
{
    if (r.lo && (r.lo_open ? !(x > *r.lo) : !(x >= *r.lo))) return false;
    if (r.hi && (r.hi_open ? !(x < *r.hi) : !(x <= *r.hi))) return false;
    return true;
}

}  // namespace

std::string quote_string(std::string_view s)
{
    std::string out(1, '"');
    out += escape(s, 60);
    out += '"';
    return out;
}

std::string printable_key(std::string_view key) { return escape(key, 100); }

std::string single_line(std::string_view s)
{
    std::string out;
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(c));
            out += buf;
        } else {
            out += ch;
        }
    }
    return out;
}

std::string type_name(const toml::node& node)
{
    switch (node.type()) {
    case toml::node_type::table: return "table";
    case toml::node_type::array: return "array";
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "float";
    case toml::node_type::boolean: return "boolean";
    case toml::node_type::date: return "date";
    case toml::node_type::time: return "time";
    case toml::node_type::date_time: return "date-time";
    case toml::node_type::none: break;
    }
    return "nothing";
}

std::string join(const std::vector<std::string_view>& items, std::string_view separator)
{
    std::string out;
    for (std::size_t k = 0; k < items.size(); ++k) {
        if (k) out += separator;
        out += items[k];
    }
    return out;
}

std::int64_t read_integer(const toml::node& node, const std::string& key, const IntRange& range,
                          const ErrorContext& errors)
{
    const auto* v = node.as_integer();
    if (!v) errors.fail_key(position_of(node), key, "expected an integer, got " + type_name(node));
    const std::int64_t x = v->get();
    if (x < range.lo || x > range.hi)
        errors.fail_key(position_of(node), key,
                        "expected an integer " + describe(range, x) + ", got " + std::to_string(x));
    return x;
}

double read_real(const toml::node& node, const std::string& key, const RealRange& range, const ErrorContext& errors)
{
    double x = 0.0;
    if (const auto* i = node.as_integer())
        x = static_cast<double>(i->get());
    else if (const auto* f = node.as_floating_point())
        x = f->get();
    else
        errors.fail_key(position_of(node), key, "expected a number, got " + type_name(node));
    // Finiteness first: every ordered comparison below would be invalid on NaN.
    if (!std::isfinite(x)) errors.fail_key(position_of(node), key, "expected a finite number, got " + format_number(x));
    if (!in_range(range, x))
        errors.fail_key(position_of(node), key, "expected a number " + describe(range) + ", got " + format_number(x));
    const double m = std::fabs(x);
    if (m > range.max_magnitude)
        errors.fail_key(position_of(node), key,
                        "expected a number of magnitude <= " + format_number(range.max_magnitude) +
                            " (implementation limit), got " + format_number(x));
    if (x != 0.0 && m < range.min_magnitude)
        errors.fail_key(position_of(node), key,
                        std::string(range.lo_open ? "expected a number" : "expected 0 or a number") + " >= " +
                            format_number(range.min_magnitude) + " (implementation limit), got " + format_number(x));
    return x;
}

bool read_boolean(const toml::node& node, const std::string& key, const ErrorContext& errors)
{
    const auto* v = node.as_boolean();
    if (!v) errors.fail_key(position_of(node), key, "expected a boolean, got " + type_name(node));
    return v->get();
}

std::string read_string(const toml::node& node, const std::string& key, const ErrorContext& errors)
{
    const auto* v = node.as_string();
    if (!v) errors.fail_key(position_of(node), key, "expected a string, got " + type_name(node));
    return v->get();
}

std::string read_choice(const toml::node& node, const std::string& key, const std::vector<std::string_view>& options,
                        const ErrorContext& errors)
{
    std::string s = read_string(node, key, errors);
    if (std::find(options.begin(), options.end(), s) == options.end())
        errors.fail_key(position_of(node), key, "expected one of " + join(options) + ", got " + quote_string(s));
    return s;
}

Vec3 read_vec3(const toml::node& node, const std::string& key, const RealRange& range, const ErrorContext& errors)
{
    const auto* a = node.as_array();
    if (!a) errors.fail_key(position_of(node), key, "expected an array of 3 numbers, got " + type_name(node));
    if (a->size() != 3)
        errors.fail_key(position_of(node), key,
                        "expected an array of 3 numbers, got an array of " + std::to_string(a->size()) +
                            (a->size() == 1 ? " element" : " elements"));
    Vec3 v;
    for (int k = 0; k < 3; ++k)
        v[k] = read_real(*a->get(static_cast<std::size_t>(k)), key + "[" + std::to_string(k) + "]", range, errors);
    return v;
}

Vec3 read_direction(const toml::node& node, const std::string& key, const ErrorContext& errors)
{
    const Vec3 v = read_vec3(node, key, real_any(), errors);
    const double m = v.cwiseAbs().maxCoeff();
    if (m == 0.0) errors.fail_key(position_of(node), key, "expected a non-zero vector, got [0, 0, 0]");
    // Kept as written: the engine normalises where it uses a direction, so a scene written back
    // (scene_writer) and read again is bit-identical (normalising twice is not idempotent).
    return v;
}

const toml::table& read_table(const toml::node& node, const std::string& key, const ErrorContext& errors)
{
    const auto* t = node.as_table();
    if (!t) errors.fail_key(position_of(node), key, "expected a table, got " + type_name(node));
    return *t;
}

const toml::array& read_array(const toml::node& node, const std::string& key, const ErrorContext& errors)
{
    const auto* a = node.as_array();
    if (!a) errors.fail_key(position_of(node), key, "expected an array, got " + type_name(node));
    return *a;
}

TableReader::TableReader(const toml::table& table, std::string path, const ErrorContext& errors)
    : m_table(table), m_path(std::move(path)), m_errors(errors)
{}

std::string TableReader::qualified(std::string_view key) const
{
    return m_path.empty() ? std::string(key) : m_path + "." + std::string(key);
}

const toml::node* TableReader::find(std::string_view key) const { return m_table.get(key); }

SourcePos TableReader::position_of_key(std::string_view key) const
{
    const toml::node* n = find(key);
    return n ? position_of(*n) : position();
}

void TableReader::reject_unknown_keys(const std::vector<std::string_view>& valid, std::string_view what) const
{
    const toml::key* first = nullptr;
    for (const auto& [k, v] : m_table) {
        if (std::find(valid.begin(), valid.end(), k.str()) != valid.end()) continue;
        const SourcePos p = position_of(k);
        if (!first) {
            first = &k;
            continue;
        }
        const SourcePos q = position_of(*first);
        if (p.line < q.line || (p.line == q.line && p.column < q.column)) first = &k;
    }
    if (!first) return;
    std::string message = "unknown key '";
    message += printable_key(qualified(first->str()));
    message += "' (valid keys";
    if (!what.empty()) message.append(" ").append(what);
    message.append(": ").append(join(valid)).append(")");
    m_errors.fail(position_of(*first), message);
}

std::optional<std::int64_t> TableReader::integer(std::string_view key, const IntRange& range) const
{
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    return read_integer(*n, qualified(key), range, m_errors);
}

std::optional<int> TableReader::integer32(std::string_view key, const IntRange& range) const
{
    IntRange clamped = range;
    clamped.lo = std::max<std::int64_t>(range.lo, std::numeric_limits<int>::min());
    clamped.hi = std::min<std::int64_t>(range.hi, std::numeric_limits<int>::max());
    const auto v = integer(key, clamped);
    if (!v) return std::nullopt;
    return static_cast<int>(*v);
}

std::optional<double> TableReader::real(std::string_view key, const RealRange& range) const
{
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    return read_real(*n, qualified(key), range, m_errors);
}

std::optional<bool> TableReader::boolean(std::string_view key) const
{
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    return read_boolean(*n, qualified(key), m_errors);
}

std::optional<std::string> TableReader::string(std::string_view key) const
{
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    return read_string(*n, qualified(key), m_errors);
}

std::optional<std::string> TableReader::choice(std::string_view key, const std::vector<std::string_view>& options) const
{
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    return read_choice(*n, qualified(key), options, m_errors);
}

std::optional<Vec3> TableReader::vec3(std::string_view key, const RealRange& range) const
{
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    return read_vec3(*n, qualified(key), range, m_errors);
}

std::optional<Vec3> TableReader::direction(std::string_view key) const
{
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    return read_direction(*n, qualified(key), m_errors);
}

const toml::table* TableReader::subtable(std::string_view key) const
{
    const toml::node* n = find(key);
    if (!n) return nullptr;
    return &read_table(*n, qualified(key), m_errors);
}

const toml::array* TableReader::array(std::string_view key) const
{
    const toml::node* n = find(key);
    if (!n) return nullptr;
    return &read_array(*n, qualified(key), m_errors);
}

void TableReader::fail_missing(std::string_view key, std::string_view why) const
{
    std::string msg = "missing required key";
    if (!why.empty()) msg += " (" + std::string(why) + ")";
    m_errors.fail_key(position(), qualified(key), msg);
}

void TableReader::fail_at(std::string_view key, const std::string& message) const
{
    m_errors.fail_key(position_of_key(key), qualified(key), message);
}

}  // namespace fixdec::scene_detail
