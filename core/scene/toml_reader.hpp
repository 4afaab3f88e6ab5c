// Typed, range-checked reading of TOML values for the scene parser (core/scene/scene_parser.cpp).
// Every failure throws InputError with one message "FILE:LINE:COL: key 'a.b': expected ..., got
// ..." located at the offending node, so a user can jump straight to the bad value. Only the
// scene parser includes this header (toml++ is a private dependency of fixdec_core).
#pragma once

#include "core/types.hpp"

#include <toml++/toml.h>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::scene_detail {

struct SourcePos {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

SourcePos position_of(const toml::node& node);
SourcePos position_of(const toml::key& key);

// Formats and throws the located messages. `file` is the name the caller gave (path or label).
class ErrorContext {
public:
    explicit ErrorContext(std::string file) : m_file(std::move(file)) {}
    const std::string& file() const { return m_file; }
    // "FILE:LINE:COL: message"
    [[noreturn]] void fail(SourcePos pos, const std::string& message) const;
    // "FILE:LINE:COL: key 'KEY': message"
    [[noreturn]] void fail_key(SourcePos pos, std::string_view key, const std::string& message) const;

private:
    std::string m_file;
};

// Implementation limits on magnitudes (FORMAT.md "Rules"): every number is at most kMaxMagnitude
// in absolute value, and a quantity that is divided by (sizes, masses, time step, stiffnesses)
// is 0 or at least kMinMagnitude. Products and quotients of a few dozen such numbers stay far
// inside the double range, so no derived quantity (inverse masses, squared distances,
// compliances) can overflow. Other numbers may be arbitrarily small: a computed axis component
// such as cos(pi / 2) = 6e-17 is harmless.
inline constexpr double kMinMagnitude = 1e-12;
inline constexpr double kMaxMagnitude = 1e12;

// Inclusive integer range. With `soft_hi` the upper bound is only the representable limit of
// the field, so messages read ">= lo" unless the value is actually above `hi`.
struct IntRange {
    std::int64_t lo = std::numeric_limits<std::int64_t>::min();
    std::int64_t hi = std::numeric_limits<std::int64_t>::max();
    bool soft_hi = false;
    std::string note;  // appended to the expectation, e.g. "(cloth.nx - 1)"
};

IntRange int_between(std::int64_t lo, std::int64_t hi, std::string note = {});
IntRange int_at_least(std::int64_t lo, std::int64_t representable_max = std::numeric_limits<int>::max());

// Real range; an absent bound is unbounded. Checked after finiteness, before the magnitude rule.
struct RealRange {
    std::optional<double> lo;
    bool lo_open = false;
    std::optional<double> hi;
    bool hi_open = false;
    double max_magnitude = kMaxMagnitude;
    double min_magnitude = 0.0;  // of a non-zero value
    std::string note;
};

RealRange real_any();
RealRange real_positive();       // > 0, and >= kMinMagnitude
RealRange real_non_negative();   // >= 0
RealRange real_divisor();        // >= 0, and 0 or >= kMinMagnitude (a stiffness)
RealRange real_unit_interval();  // [0, 1]

// Text helpers for messages. `format_number` gives the shortest text that reads back exactly;
// `quote_string` renders a user string TOML-style in double quotes with control characters
// escaped (so a message is always one line) and long strings shortened.
std::string format_number(double x);
std::string quote_string(std::string_view s);
std::string printable_key(std::string_view key);
// Escapes only control characters, for text that is not user data (toml++'s descriptions).
std::string single_line(std::string_view s);
std::string type_name(const toml::node& node);
std::string join(const std::vector<std::string_view>& items, std::string_view separator = ", ");

// Readers for one node; `key` is the fully qualified name used in messages ("cloth.nx").
std::int64_t read_integer(const toml::node& node, const std::string& key, const IntRange& range,
                          const ErrorContext& errors);
double read_real(const toml::node& node, const std::string& key, const RealRange& range, const ErrorContext& errors);
bool read_boolean(const toml::node& node, const std::string& key, const ErrorContext& errors);
std::string read_string(const toml::node& node, const std::string& key, const ErrorContext& errors);
std::string read_choice(const toml::node& node, const std::string& key, const std::vector<std::string_view>& options,
                        const ErrorContext& errors);
// Exactly 3 finite numbers, each checked against `range`.
Vec3 read_vec3(const toml::node& node, const std::string& key, const RealRange& range, const ErrorContext& errors);
// A non-zero vec3 scaled to unit length (scaled by its largest component first, so neither
// tiny nor huge components can underflow or overflow the norm).
Vec3 read_direction(const toml::node& node, const std::string& key, const ErrorContext& errors);
const toml::table& read_table(const toml::node& node, const std::string& key, const ErrorContext& errors);
const toml::array& read_array(const toml::node& node, const std::string& key, const ErrorContext& errors);

// One table of the file, named by its qualified path ("" for the root, "cloth", "effects[2]").
// Getters return nullopt when the key is absent and throw on any present but invalid value.
class TableReader {
public:
    TableReader(const toml::table& table, std::string path, const ErrorContext& errors);

    const toml::table& table() const { return m_table; }
    const std::string& path() const { return m_path; }
    const ErrorContext& errors() const { return m_errors; }
    SourcePos position() const { return position_of(m_table); }
    std::string qualified(std::string_view key) const;

    const toml::node* find(std::string_view key) const;
    bool has(std::string_view key) const { return find(key) != nullptr; }
    // Position of the key's value; the table's own position when absent.
    SourcePos position_of_key(std::string_view key) const;

    // Throws for the first key (in file order) that is not in `valid`, listing the valid keys.
    // `what` qualifies the list, e.g. "for type sphere".
    void reject_unknown_keys(const std::vector<std::string_view>& valid, std::string_view what = {}) const;

    std::optional<std::int64_t> integer(std::string_view key, const IntRange& range) const;
    std::optional<int> integer32(std::string_view key, const IntRange& range) const;
    std::optional<double> real(std::string_view key, const RealRange& range) const;
    std::optional<bool> boolean(std::string_view key) const;
    std::optional<std::string> string(std::string_view key) const;
    std::optional<std::string> choice(std::string_view key, const std::vector<std::string_view>& options) const;
    std::optional<Vec3> vec3(std::string_view key, const RealRange& range = real_any()) const;
    std::optional<Vec3> direction(std::string_view key) const;
    const toml::table* subtable(std::string_view key) const;
    const toml::array* array(std::string_view key) const;

    // "key 'PATH.KEY': missing required key (why)" at the table's position.
    [[noreturn]] void fail_missing(std::string_view key, std::string_view why) const;
    // "key 'PATH.KEY': message" at the key's value (or the table when absent).
    [[noreturn]] void fail_at(std::string_view key, const std::string& message) const;

private:
    const toml::table& m_table;
    std::string m_path;
    const ErrorContext& m_errors;
};

}  // namespace fixdec::scene_detail
