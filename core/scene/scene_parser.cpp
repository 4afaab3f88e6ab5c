// Scene files (core/scene/FORMAT.md): TOML read with toml++, then every key checked against the
// schema below. A returned Scene is always complete and in range (thickness resolved to r > 0,
// axes unit length, pins inside the grid, every number finite); anything else throws one
// InputError "FILE:LINE:COL: key 'a.b': expected ..., got ...".
#include "core/scene/effect_parser.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/toml_reader.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cerrno>
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

namespace fixdec {
namespace {

using namespace scene_detail;

// Implementation limits (FORMAT.md "Limits"): large enough for any case we run, small enough
// that frames * substeps and particle indices fit their integer types.
constexpr std::int64_t kMaxParticlesCeiling = 100'000'000;
constexpr std::int64_t kMaxFramesCeiling = 1'000'000'000;
constexpr std::int64_t kMaxSubstepsCeiling = 1'000'000;
constexpr std::size_t kMaxFileBytes = 16u << 20;
// |u x v| of the unit axes below this counts as parallel (angle below ~1e-6 rad).
constexpr double kParallelTolerance = 1e-6;

const std::vector<std::string_view> kTopKeys = {"name",          "description", "seed", "oracles",
                                                "export_meshes", "cloth",       "time", "limits",
                                                "pins",          "effects",     "gate", "judge_detections"};
const std::vector<std::string_view> kClothKeys = {"nx",     "ny",          "width",        "height",          "mass",
                                                  "origin", "axis_u",      "axis_v",       "k_structural",    "k_shear",
                                                  "k_bend", "thickness",   "strain_limit", "neighbour_rings", "jitter",
                                                  "shape",  "fold_layers", "fold_gap"};
const std::vector<std::string_view> kTimeKeys = {"dt", "substeps", "frames"};
const std::vector<std::string_view> kLimitKeys = {"max_particles", "max_frames", "max_substeps"};
const std::vector<std::string_view> kGateKeys = {"enabled", "max_penetrations", "max_missed_contacts", "max_crossings"};
const std::vector<std::string_view> kPinKeys = {"node", "corner", "path"};
const std::vector<std::string_view> kPathKeys = {"t", "offset"};
const std::vector<std::string_view> kCorners = {"top-left", "top-right", "bottom-left", "bottom-right"};
const std::vector<std::string_view> kOracles = {"cgal", "contacts", "proximity", "fcl", "libccd", "continuous", "none"};

// toml++ converts number literals with the C library, which raises the overflow flag on a
// literal like 1e999 before rejecting it. With trapping enabled (FIXDEC_TRAP_FPE) that flag
// would kill the process, so parsing runs in non-stop mode and the caller's floating-point
// environment (flags and traps) is restored afterwards.
class FloatingPointHold {
public:
    FloatingPointHold() { std::feholdexcept(&m_env); }
    ~FloatingPointHold() { std::fesetenv(&m_env); }
    FloatingPointHold(const FloatingPointHold&) = delete;
    FloatingPointHold& operator=(const FloatingPointHold&) = delete;

private:
    std::fenv_t m_env;
};

// toml++ builds (and destroys) the tables of a dotted key recursively, one stack frame per
// level, and has no limit for it: `a.b.b.b... = 1` with ~1e5 parts overflows the stack. Scene
// keys are at most 3 levels deep, so any run of more than kMaxKeyDots dots outside strings and
// comments is rejected before toml++ sees it. A run is cut by every character that cannot occur
// inside a dotted key (`=`, brackets, braces, commas, line ends), so floats (one dot) and
// separate keys never add up.
constexpr int kMaxKeyDots = 64;

void reject_deep_keys(const std::string& text, const ErrorContext& errors)
{
    std::uint32_t line = 1, column = 0;
    int dots = 0;
    std::size_t k = 0;
    const auto starts = [&](std::string_view s) { return text.compare(k, s.size(), s) == 0; };
    const auto advance = [&] {
        if (text[k] == '\n') {
            ++line;
            column = 0;
        } else if ((static_cast<unsigned char>(text[k]) & 0xC0) != 0x80) {
            ++column;  // columns count code points, as toml++ does
        }
        ++k;
    };
    while (k < text.size()) {
        const char c = text[k];
        if (c == '#') {
            while (k < text.size() && text[k] != '\n') advance();
        } else if (c == '"' || c == '\'') {
            const bool multi = starts(c == '"' ? "\"\"\"" : "'''");
            const std::string_view close = multi ? (c == '"' ? "\"\"\"" : "'''") : std::string_view(&text[k], 1);
            for (std::size_t n = 0; n < close.size(); ++n) advance();
            while (k < text.size() && !starts(close)) {
                if (!multi && text[k] == '\n') break;  // unterminated: toml++ reports it
                if (c == '"' && text[k] == '\\' && k + 1 < text.size()) advance();
                advance();
            }
            if (k < text.size() && starts(close))
                for (std::size_t n = 0; n < close.size(); ++n) advance();
        } else {
            if (c == '.') {
                if (++dots > kMaxKeyDots)
                    errors.fail({line, column + 1}, "key nested deeper than " + std::to_string(kMaxKeyDots) +
                                                        " levels (implementation limit; scene keys have at most 3)");
            } else if (std::strchr("=[]{},\n", c) != nullptr) {
                dots = 0;
            } else if (static_cast<unsigned char>(c) >= 0x80) {
                // TOML 1.0 allows non-ASCII text only inside strings and comments. toml++ 3.3.0
                // classifies such characters with a table that reaches an unreachable point for
                // many code points (U+00A1..U+0499 among them; found by libFuzzer), so they are
                // rejected here, with their position, before toml++ sees them.
                errors.fail({line, column + 1}, "non-ASCII character outside a string or comment");
            }
            advance();
        }
    }
}

// toml++ 3.3.0 reaches an unreachable point (undefined behaviour, found by the libFuzzer target)
// on some invalid input such as U+023A followed by NUL bytes. TOML 1.0 allows no control
// character but tab (and CR LF line ends) anywhere, and the text must be UTF-8, so both are
// checked here first, with the position, and toml++ only ever sees well-formed UTF-8 without
// control characters.
void reject_bad_characters(const std::string& text, const ErrorContext& errors)
{
    std::uint32_t line = 1, column = 1;
    for (std::size_t k = 0; k < text.size();) {
        const auto c = static_cast<unsigned char>(text[k]);
        std::size_t len = 1;
        std::uint32_t cp = c;
        if (c >= 0x80) {
            len = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c <= 0xDF ? 2 : 0;
            bool ok = len != 0 && k + len <= text.size();
            cp = len == 2 ? c & 0x1Fu : len == 3 ? c & 0x0Fu : c & 0x07u;
            for (std::size_t n = 1; ok && n < len; ++n) {
                const auto cc = static_cast<unsigned char>(text[k + n]);
                ok = (cc & 0xC0) == 0x80;
                cp = (cp << 6) | (cc & 0x3Fu);
            }
            // Overlong forms, surrogates and code points beyond U+10FFFF are not UTF-8.
            ok = ok && !(len == 3 && cp < 0x800) && !(len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) &&
                 !(cp >= 0xD800 && cp <= 0xDFFF);
            if (!ok) errors.fail({line, column}, "invalid UTF-8 byte sequence (a scene file must be UTF-8 text)");
        } else if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
            char code[8];
            std::snprintf(code, sizeof code, "U+%04X", c);
            errors.fail({line, column}, std::string("control character ") + code + " is not allowed in TOML");
        }
        if (c == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
        k += len;
    }
}

toml::table parse_toml(const std::string& text, const ErrorContext& errors)
{
    reject_bad_characters(text, errors);
    reject_deep_keys(text, errors);
    FloatingPointHold hold;
    try {
        return toml::parse(std::string_view(text), std::string_view(errors.file()));
    } catch (const toml::parse_error& e) {
        const auto& b = e.source().begin;
        errors.fail({b.line, b.column}, single_line(e.description()));
    }
}

std::string element_name(std::string_view array, std::size_t k)
{
    return std::string(array) + "[" + std::to_string(k) + "]";
}

// A name becomes part of output paths, so it may not leave its folder or break a line.
bool is_valid_name(const std::string& name)
{
    if (name.empty() || name.size() > 200 || name == "." || name == "..") return false;
    return std::none_of(name.begin(), name.end(), [](char ch) {
        const auto c = static_cast<unsigned char>(ch);
        return c < 0x20 || c == 0x7F || c == '/' || c == '\\';
    });
}

std::string default_name(const std::string& source_name)
{
    const std::string stem = std::filesystem::path(source_name).stem().string();
    return is_valid_name(stem) ? stem : "scene";
}

void read_header(const TableReader& top, Scene& s)
{
    if (const auto name = top.string("name")) {
        if (!is_valid_name(*name))
            top.fail_at("name", "expected a non-empty name of at most 200 bytes without '/', '\\' or control "
                                "characters (it names output files), got " +
                                    quote_string(*name));
        s.name = *name;
    }
    if (const auto d = top.string("description")) s.description = *d;
    if (const auto seed = top.integer("seed", int_at_least(0, std::numeric_limits<std::int64_t>::max())))
        s.seed = static_cast<std::uint64_t>(*seed);
    if (const auto b = top.boolean("export_meshes")) s.export_meshes = *b;
    if (const auto b = top.boolean("judge_detections")) s.judge_detections = *b;

    if (const toml::array* oracles = top.array("oracles")) {
        std::vector<std::string> list;
        const toml::node* none_node = nullptr;
        for (std::size_t k = 0; k < oracles->size(); ++k) {
            const toml::node& n = *oracles->get(k);
            const std::string key = element_name("oracles", k);
            std::string o = read_choice(n, key, kOracles, top.errors());
            if (std::find(list.begin(), list.end(), o) != list.end())
                top.errors().fail_key(position_of(n), key,
                                      "expected each oracle once, got " + quote_string(o) + " twice");
            if (o == "none") none_node = &n;
            list.push_back(std::move(o));
        }
        if (none_node && list.size() > 1)
            top.errors().fail_key(position_of(*none_node), "oracles",
                                  "expected \"none\" alone (it means no oracle), got it with other oracles");
        if (none_node) list.clear();
        s.oracles = std::move(list);
    }
}

void read_limits(const TableReader& top, Scene& s)
{
    const toml::table* t = top.subtable("limits");
    if (!t) return;
    TableReader r(*t, "limits", top.errors());
    r.reject_unknown_keys(kLimitKeys);
    if (const auto v = r.integer("max_particles", int_between(1, kMaxParticlesCeiling))) s.limits.max_particles = *v;
    if (const auto v = r.integer32("max_frames", int_between(1, kMaxFramesCeiling))) s.limits.max_frames = *v;
    if (const auto v = r.integer32("max_substeps", int_between(1, kMaxSubstepsCeiling))) s.limits.max_substeps = *v;
}

void read_cloth(const TableReader& top, Scene& s)
{
    ClothSpec& c = s.cloth;
    const toml::table* t = top.subtable("cloth");
    std::unique_ptr<TableReader> r;
    if (t) {
        r = std::make_unique<TableReader>(*t, "cloth", top.errors());
        r->reject_unknown_keys(kClothKeys);
        // A grid side above half the particle ceiling cannot satisfy nx * ny <= max_particles.
        const IntRange side = int_at_least(2, kMaxParticlesCeiling / 2);
        if (const auto v = r->integer32("nx", side)) c.nx = *v;
        if (const auto v = r->integer32("ny", side)) c.ny = *v;
    }

    const std::int64_t n = static_cast<std::int64_t>(c.nx) * c.ny;
    if (n > s.limits.max_particles) {
        const std::string got = std::to_string(c.nx) + " * " + std::to_string(c.ny) + " = " + std::to_string(n);
        if (r && (r->has("nx") || r->has("ny")))
            r->fail_at(r->has("nx") ? "nx" : "ny", "expected cloth.nx * cloth.ny <= limits.max_particles (" +
                                                       std::to_string(s.limits.max_particles) + "), got " + got);
        const TableReader limits(*top.subtable("limits"), "limits", top.errors());
        limits.fail_at("max_particles", "expected an integer >= cloth.nx * cloth.ny (default grid " + got + "), got " +
                                            std::to_string(s.limits.max_particles));
    }
    const auto resolve_distances = [&c] {
        // Resolved here so every consumer sees the contact distance r > 0 and the actual fold
        // gap. The spacings are >= 1e-12 / 5e7, so both are positive normal numbers.
        if (c.thickness == 0.0) c.thickness = 0.5 * std::min(c.width / (c.nx - 1), c.height / (c.ny - 1));
        if (c.shape == ClothShape::accordion && c.fold_gap == 0.0) c.fold_gap = 0.6 * c.thickness;
    };
    if (!r) {
        resolve_distances();
        return;
    }

    if (const auto v = r->real("width", real_positive())) c.width = *v;
    if (const auto v = r->real("height", real_positive())) c.height = *v;
    if (const auto v = r->real("mass", real_positive())) c.mass = *v;
    if (const auto v = r->vec3("origin")) c.origin = *v;
    if (const auto v = r->direction("axis_u")) c.axis_u = *v;
    if (const auto v = r->direction("axis_v")) c.axis_v = *v;
    if (c.axis_u.normalized().cross(c.axis_v.normalized()).norm() < kParallelTolerance) {
        const char* key = r->has("axis_v") ? "axis_v" : "axis_u";
        r->fail_at(key, "expected cloth.axis_u and cloth.axis_v not parallel, got u = [" + format_number(c.axis_u.x()) +
                            ", " + format_number(c.axis_u.y()) + ", " + format_number(c.axis_u.z()) + "], v = [" +
                            format_number(c.axis_v.x()) + ", " + format_number(c.axis_v.y()) + ", " +
                            format_number(c.axis_v.z()) + "]");
    }
    if (const auto v = r->real("k_structural", real_divisor())) c.k_structural = *v;
    if (const auto v = r->real("k_shear", real_divisor())) c.k_shear = *v;
    if (const auto v = r->real("k_bend", real_divisor())) c.k_bend = *v;
    if (const auto v = r->real("thickness", real_non_negative())) c.thickness = *v;
    RealRange strain = real_positive();
    strain.hi = 10.0;
    if (const auto v = r->real("strain_limit", strain)) c.strain_limit = *v;
    if (const auto v = r->integer32("neighbour_rings", int_between(1, 8))) c.neighbour_rings = *v;
    if (const auto v = r->real("jitter", real_non_negative())) c.jitter = *v;

    if (const auto v = read_enum<ClothShape>(*r, "shape")) c.shape = *v;
    // Fold settings without a fold would be silently ignored: most likely a forgotten shape.
    for (const char* key : {"fold_layers", "fold_gap"})
        if (c.shape != ClothShape::accordion && r->has(key))
            r->fail_at(key, "expected only with cloth.shape = \"accordion\", got cloth.shape = " +
                                quote_string(name_of(c.shape)));
    if (const auto v = r->integer32("fold_layers", int_between(1, c.nx, "(cloth.nx)"))) c.fold_layers = *v;
    if (c.shape == ClothShape::accordion && c.fold_layers > c.nx)
        r->fail_at("shape", "expected cloth.fold_layers <= cloth.nx (" + std::to_string(c.nx) + "), got the default " +
                                std::to_string(c.fold_layers) + " layers");
    if (const auto v = r->real("fold_gap", real_non_negative())) c.fold_gap = *v;
    resolve_distances();
}

void read_time(const TableReader& top, Scene& s)
{
    TimeSpec& tm = s.time;
    if (const toml::table* t = top.subtable("time")) {
        TableReader r(*t, "time", top.errors());
        r.reject_unknown_keys(kTimeKeys);
        RealRange dt = real_positive();
        dt.hi = 1.0;
        if (const auto v = r.real("dt", dt)) tm.dt = *v;
        if (const auto v = r.integer32("substeps", int_between(1, s.limits.max_substeps, "(limits.max_substeps)")))
            tm.substeps = *v;
        if (const auto v = r.integer32("frames", int_between(1, s.limits.max_frames, "(limits.max_frames)")))
            tm.frames = *v;
    }
    // A default that an explicit, smaller limit excludes is reported at the limit.
    if (tm.substeps > s.limits.max_substeps || tm.frames > s.limits.max_frames) {
        const TableReader limits(*top.subtable("limits"), "limits", top.errors());
        if (tm.substeps > s.limits.max_substeps)
            limits.fail_at("max_substeps", "expected an integer >= time.substeps (default " +
                                               std::to_string(tm.substeps) + "), got " +
                                               std::to_string(s.limits.max_substeps));
        limits.fail_at("max_frames", "expected an integer >= time.frames (default " + std::to_string(tm.frames) +
                                         "), got " + std::to_string(s.limits.max_frames));
    }
}

// [gate]: declared at all means a gate (enabled unless `enabled = false`); a maximum left out
// stays unset (app/gate.cpp gates it at 0 when its oracle is enabled).
void read_gate(const TableReader& top, Scene& s)
{
    const toml::table* t = top.subtable("gate");
    if (!t) return;
    TableReader r(*t, "gate", top.errors());
    r.reject_unknown_keys(kGateKeys);
    GateSpec g;
    if (const auto v = r.boolean("enabled")) g.enabled = *v;
    const IntRange count = int_at_least(0, std::numeric_limits<std::int64_t>::max());
    if (const auto v = r.integer("max_penetrations", count)) g.max_penetrations = *v;
    if (const auto v = r.integer("max_missed_contacts", count)) g.max_missed_contacts = *v;
    if (const auto v = r.integer("max_crossings", count)) g.max_crossings = *v;
    s.gate = g;
}

std::vector<PathKey> read_path(const TableReader& pin)
{
    std::vector<PathKey> path;
    const toml::array* a = pin.array("path");
    if (!a) return path;
    const std::string base = pin.qualified("path");
    for (std::size_t k = 0; k < a->size(); ++k) {
        const std::string name = element_name(base, k);
        const toml::table& t = read_table(*a->get(k), name, pin.errors());
        TableReader r(t, name, pin.errors());
        r.reject_unknown_keys(kPathKeys);
        if (!r.has("t")) r.fail_missing("t", "time of this path key, s");
        if (!r.has("offset")) r.fail_missing("offset", "displacement [x, y, z] from the rest position, m");
        RealRange tr = real_non_negative();
        if (!path.empty()) {
            tr.lo = path.back().t;
            tr.lo_open = true;
            tr.note = "(times must increase strictly along the path)";
        }
        PathKey key;
        key.t = *r.real("t", tr);
        key.offset = *r.vec3("offset");
        path.push_back(key);
    }
    return path;
}

void read_pins(const TableReader& top, Scene& s)
{
    const toml::array* pins = top.array("pins");
    if (!pins) return;
    const ClothSpec& c = s.cloth;
    std::map<std::pair<int, int>, std::size_t> pinned;  // node -> first pin holding it
    for (std::size_t k = 0; k < pins->size(); ++k) {
        const std::string name = element_name("pins", k);
        const toml::table& t = read_table(*pins->get(k), name, top.errors());
        TableReader r(t, name, top.errors());
        r.reject_unknown_keys(kPinKeys);
        const bool has_node = r.has("node"), has_corner = r.has("corner");
        if (has_node && has_corner) r.fail_at("corner", "expected exactly one of node and corner, got both");
        if (!has_node && !has_corner)
            r.fail_missing("node", "a pin needs node = [i, j] or corner = \"top-left\", \"top-right\", "
                                   "\"bottom-left\" or \"bottom-right\"");
        PinSpec pin;
        if (has_node) {
            const toml::node& n = *r.find("node");
            const std::string key = r.qualified("node");
            const toml::array* a = n.as_array();
            if (!a || a->size() != 2)
                top.errors().fail_key(
                    position_of(n), key,
                    "expected an array of 2 integers [i, j], got " +
                        (a ? "an array of " + std::to_string(a->size()) + " elements" : type_name(n)));
            pin.i = static_cast<int>(
                read_integer(*a->get(0), key + "[0]",
                             int_between(0, c.nx - 1, "(i < cloth.nx = " + std::to_string(c.nx) + ")"), top.errors()));
            pin.j = static_cast<int>(
                read_integer(*a->get(1), key + "[1]",
                             int_between(0, c.ny - 1, "(j < cloth.ny = " + std::to_string(c.ny) + ")"), top.errors()));
        } else {
            const std::string corner = *r.choice("corner", kCorners);
            pin.i = corner.ends_with("right") ? c.nx - 1 : 0;
            pin.j = corner.starts_with("bottom") ? c.ny - 1 : 0;
        }
        const auto [it, inserted] = pinned.emplace(std::make_pair(pin.i, pin.j), k);
        if (!inserted)
            r.fail_at(has_node ? "node" : "corner", "expected a node not pinned yet, got (" + std::to_string(pin.i) +
                                                        ", " + std::to_string(pin.j) + "), already pinned by " +
                                                        element_name("pins", it->second));
        pin.path = read_path(r);
        s.pins.push_back(std::move(pin));
    }
}

void read_effects(const TableReader& top, Scene& s)
{
    const toml::array* effects = top.array("effects");
    if (!effects) return;
    std::map<EffectType, std::size_t> first_of;  // singleton type -> its first index
    for (std::size_t k = 0; k < effects->size(); ++k) {
        const std::string name = element_name("effects", k);
        const toml::table& t = read_table(*effects->get(k), name, top.errors());
        TableReader r(t, name, top.errors());
        EffectSpec e = read_effect(r);
        if (effect_info(e.type).singleton) {
            const auto [it, inserted] = first_of.emplace(e.type, k);
            if (!inserted)
                r.fail_at("type", "expected at most one " + std::string(name_of(e.type)) +
                                      " effect, got a second one (the first is " + element_name("effects", it->second) +
                                      ")");
        }
        s.effects.push_back(std::move(e));
    }
}

// File problems have no line or column; 0:0 keeps the "FILE:LINE:COL:" shape callers match.
[[noreturn]] void fail_file(const std::string& path, const std::string& what)
{
    throw InputError(path + ":0:0: " + what);
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source_name)
{
    const ErrorContext errors(source_name.empty() ? std::string("<scene>") : source_name);
    const toml::table root = parse_toml(text, errors);
    const TableReader top(root, "", errors);
    top.reject_unknown_keys(kTopKeys);

    Scene s;
    s.source_path = source_name;
    s.name = default_name(source_name);
    read_header(top, s);
    read_limits(top, s);  // first: the ranges of cloth and time depend on it
    read_cloth(top, s);
    read_time(top, s);
    read_gate(top, s);
    read_pins(top, s);
    read_effects(top, s);
    return s;
}

Scene load_scene(const std::string& path)
{
    const auto fail = [&](const std::string& what) { fail_file(path, what); };
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail("cannot read file: it is a directory");

    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) fail(std::string("cannot open file: ") + std::strerror(errno));
    std::string text;
    char buf[65536];
    while (true) {
        const std::size_t got = std::fread(buf, 1, sizeof buf, f.get());
        text.append(buf, got);
        if (text.size() > kMaxFileBytes)
            fail("cannot read file: larger than " + std::to_string(kMaxFileBytes >> 20) +
                 " MiB, which no scene file is");
        if (got < sizeof buf) break;
    }
    if (std::ferror(f.get())) fail(std::string("cannot read file: ") + std::strerror(errno));
    return parse_scene(text, path);
}

}  // namespace fixdec
