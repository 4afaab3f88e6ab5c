// Strings become types once, at the boundary (scene file, command line, report JSON). An enum's
// one table is its `name_of(E)`: a `switch` without a default, so -Werror=switch names every
// function a new enumerator must be added to. The helpers below derive everything else from
// that switch (the value list, the name lookup, the valid-value lists of error messages and
// --help), so no second list of names can drift from it.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace fixdec {

// An enum with a fixed std::uint8_t underlying type (so every value 0..255 is a value of the
// type and may be passed to name_of) whose name_of returns "" for non-enumerators.
template <class E>
concept NamedEnum = std::is_enum_v<E> && std::same_as<std::underlying_type_t<E>, std::uint8_t> && requires(E e)
{
    {
        name_of(e)
        } -> std::convertible_to<std::string_view>;
};

// Enumerators are 0, 1, ..., n - 1: checked at compile time by enum_values.
template <NamedEnum E>
constexpr std::size_t enum_count()
{
    std::size_t n = 0;
    while (n < 256 && !std::string_view(name_of(static_cast<E>(n))).empty()) ++n;
    return n;
}

template <NamedEnum E>
constexpr bool enum_is_contiguous()
{
    for (std::size_t k = enum_count<E>(); k < 256; ++k)
        if (!std::string_view(name_of(static_cast<E>(k))).empty()) return false;
    return true;
}

template <NamedEnum E>
constexpr std::array<E, enum_count<E>()> enum_values()
{
    static_assert(enum_count<E>() > 0, "name_of must name the enumerator 0");
    static_assert(enum_is_contiguous<E>(), "enumerators must be 0, 1, ..., n - 1, each with a non-empty name");
    std::array<E, enum_count<E>()> values{};
    for (std::size_t k = 0; k < values.size(); ++k) values[k] = static_cast<E>(k);
    return values;
}

template <NamedEnum E>
constexpr std::optional<E> enum_from_name(std::string_view name)
{
    for (const E e : enum_values<E>())
        if (std::string_view(name_of(e)) == name) return e;
    return std::nullopt;
}

// The names in enumerator order: the valid values of a scene key or an option.
template <NamedEnum E>
std::vector<std::string_view> enum_names()
{
    std::vector<std::string_view> names;
    for (const E e : enum_values<E>()) names.push_back(name_of(e));
    return names;
}

// "none, pcm or im": the valid values in an error message or --help text.
template <NamedEnum E>
std::string enum_names_text(std::string_view last_separator = " or ")
{
    std::string out;
    const auto names = enum_names<E>();
    for (std::size_t k = 0; k < names.size(); ++k) {
        if (k > 0) out += k + 1 == names.size() ? last_separator : std::string_view(", ");
        out += names[k];
    }
    return out;
}

}  // namespace fixdec
