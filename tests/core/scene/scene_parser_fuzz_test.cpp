// Mutated scenes: each variant of the full scene (full_scene.hpp) parses to a scene that keeps
// every guarantee of core/scene/FORMAT.md, or throws an InputError located FILE:LINE:COL.
#include "core/scene/scene.hpp"
#include "full_scene.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fixdec {
namespace {

using test::kFullScene;

bool finite(const Vec3& v) { return v.allFinite(); }

// What every returned Scene guarantees (FORMAT.md "Guarantees"), checked independently.
void expect_valid_scene(const Scene& s, const std::string& variant)
{
    SCOPED_TRACE(variant);
    const ClothSpec& c = s.cloth;
    EXPECT_FALSE(s.name.empty());
    EXPECT_GE(c.nx, 2);
    EXPECT_GE(c.ny, 2);
    EXPECT_LE(static_cast<std::int64_t>(c.nx) * c.ny, s.limits.max_particles);
    for (const double x : {c.width, c.height, c.mass, c.thickness, c.strain_limit}) {
        EXPECT_TRUE(std::isfinite(x));
        EXPECT_GT(x, 0.0);
    }
    for (const double x : {c.k_structural, c.k_shear, c.k_bend, c.jitter, c.fold_gap}) {
        EXPECT_TRUE(std::isfinite(x));
        EXPECT_GE(x, 0.0);
    }
    EXPECT_TRUE(finite(c.origin));
    EXPECT_TRUE(finite(c.axis_u) && c.axis_u.norm() > 0.0);
    EXPECT_TRUE(finite(c.axis_v) && c.axis_v.norm() > 0.0);
    EXPECT_GT(c.axis_u.normalized().cross(c.axis_v.normalized()).norm(), 0.0);
    EXPECT_TRUE(std::isfinite(s.time.dt) && s.time.dt > 0.0 && s.time.dt <= 1.0);
    EXPECT_TRUE(s.time.substeps >= 1 && s.time.substeps <= s.limits.max_substeps);
    EXPECT_TRUE(s.time.frames >= 1 && s.time.frames <= s.limits.max_frames);
    std::set<std::pair<int, int>> nodes;
    for (const PinSpec& p : s.pins) {
        EXPECT_TRUE(p.i >= 0 && p.i < c.nx && p.j >= 0 && p.j < c.ny);
        EXPECT_TRUE(nodes.insert({p.i, p.j}).second);
        for (std::size_t k = 0; k < p.path.size(); ++k) {
            EXPECT_TRUE(std::isfinite(p.path[k].t) && p.path[k].t >= 0.0);
            EXPECT_TRUE(finite(p.path[k].offset));
            if (k > 0) {
                EXPECT_GT(p.path[k].t, p.path[k - 1].t);
            }
        }
    }
    const std::set<std::string> types = {"gravity", "damping", "springs", "bending", "wind",    "strain_limit",
                                         "sphere",  "plane",   "push",    "twist",   "squeeze", "self_collision"};
    for (const EffectSpec& e : s.effects) {
        EXPECT_TRUE(types.count(std::string(name_of(e.type)))) << name_of(e.type);
        for (const Vec3& v : {e.g, e.direction, e.center, e.normal, e.point, e.velocity}) EXPECT_TRUE(finite(v));
        for (const double x :
             {e.coefficient, e.strength, e.turbulence, e.frequency, e.radius, e.friction, e.start, e.stop, e.rate,
              e.speed, e.min_gap, e.restitution, e.pcm_friction, e.broadphase.dbscan_eps})
            EXPECT_TRUE(std::isfinite(x));
        EXPECT_LT(e.start, e.stop);
        EXPECT_TRUE(e.friction >= 0.0 && e.friction <= 1.0);
        if (e.type == EffectType::springs || e.type == EffectType::bending || e.type == EffectType::strain_limit ||
            e.type == EffectType::self_collision) {
            EXPECT_GE(e.iterations, 1);
        }
        if (e.type == EffectType::sphere || e.type == EffectType::push) {
            EXPECT_GT(e.radius, 0.0);
        }
    }
    const std::set<std::string> oracles = {"cgal", "contacts", "proximity", "fcl", "libccd", "continuous"};
    for (const std::string& o : s.oracles) EXPECT_TRUE(oracles.count(o)) << o;
}

// Start offsets of number literals in `doc` (a digit not inside a word, with a leading sign).
std::vector<std::pair<std::size_t, std::size_t>> number_spans(const std::string& doc)
{
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    const auto word = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'; };
    for (std::size_t k = 0; k < doc.size(); ++k) {
        const bool signed_start = (doc[k] == '-' || doc[k] == '+') && k + 1 < doc.size() &&
                                  std::isdigit(static_cast<unsigned char>(doc[k + 1]));
        if (!signed_start && !std::isdigit(static_cast<unsigned char>(doc[k]))) continue;
        if (k > 0 && word(doc[k - 1])) continue;
        std::size_t end = k + 1;
        while (end < doc.size() && std::strchr("0123456789.eE+-_", doc[end]) != nullptr) ++end;
        spans.emplace_back(k, end - k);
        k = end;
    }
    return spans;
}

std::string mutate(const std::string& base, int kind, std::mt19937_64& rng)
{
    std::string doc = base;
    const auto pick = [&rng](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    switch (kind) {
    case 0:  // truncation at a random byte offset
        doc.resize(pick(doc.size() + 1));
        break;
    case 1:  // random byte garbage written over a few bytes
        for (std::size_t n = 1 + pick(8); n > 0; --n) doc[pick(doc.size())] = static_cast<char>(pick(256));
        break;
    case 2: {  // a number replaced by an extreme or invalid literal
        static const std::vector<std::string> tokens = {"nan",
                                                        "inf",
                                                        "-inf",
                                                        "+nan",
                                                        "-1",
                                                        "0",
                                                        "-0.0",
                                                        "1e308",
                                                        "-1e308",
                                                        "1e-320",
                                                        "1e999",
                                                        "99999999999999999999",
                                                        "9223372036854775807",
                                                        "-9223372036854775808",
                                                        "2147483648",
                                                        "0x7fffffff",
                                                        "1.5",
                                                        "1e12",
                                                        "1e-12",
                                                        "3"};
        for (std::size_t n = 1 + pick(3); n > 0; --n) {
            const auto spans_now = number_spans(doc);
            const auto [at, len] = spans_now[pick(spans_now.size())];
            doc.replace(at, len, tokens[pick(tokens.size())]);
        }
        break;
    }
    case 3: {  // an '=' or ']' deleted
        std::vector<std::size_t> where;
        for (std::size_t k = 0; k < doc.size(); ++k)
            if (doc[k] == '=' || doc[k] == ']') where.push_back(k);
        doc.erase(where[pick(where.size())], 1);
        break;
    }
    case 4: {  // a line duplicated, here or elsewhere (duplicate keys and tables)
        std::vector<std::size_t> starts = {0};
        for (std::size_t k = 0; k + 1 < doc.size(); ++k)
            if (doc[k] == '\n') starts.push_back(k + 1);
        const std::size_t from = starts[pick(starts.size())];
        const std::size_t to = doc.find('\n', from);
        const std::string line = doc.substr(from, to == std::string::npos ? std::string::npos : to - from + 1);
        doc.insert(starts[pick(starts.size())], line);
        break;
    }
    default: {  // random bytes inserted
        std::string junk;
        for (std::size_t n = 1 + pick(16); n > 0; --n) junk += static_cast<char>(pick(256));
        doc.insert(pick(doc.size() + 1), junk);
        break;
    }
    }
    return doc;
}

TEST(SceneParserFuzz, MutatedScenesParseOrThrowInputError)
{
    constexpr int kKinds = 6, kPerKind = 50;
    std::mt19937_64 rng(20240611);
    const std::regex located(R"(^fuzz\.toml:\d+:\d+: .+)");
    int parsed = 0, rejected = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int n = 0; n < kKinds * kPerKind; ++n) {
        const int kind = n % kKinds;
        const std::string doc = mutate(kFullScene, kind, rng);
        const std::string label = "variant " + std::to_string(n) + " (kind " + std::to_string(kind) + ")";
        try {
            expect_valid_scene(parse_scene(doc, "fuzz.toml"), label);
            ++parsed;
        } catch (const InputError& e) {
            ++rejected;
            EXPECT_TRUE(std::regex_match(std::string(e.what()), located)) << label << ": " << e.what();
        } catch (const std::exception& e) {
            ADD_FAILURE() << label << ": not an InputError: " << e.what();
        } catch (...) {
            ADD_FAILURE() << label << ": unknown exception";
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Both outcomes occur, so neither branch is vacuous.
    EXPECT_GT(parsed, 10);
    EXPECT_GT(rejected, 100);
    EXPECT_LT(seconds, 10.0) << "300 small documents should take well under a second";
    RecordProperty("parsed", parsed);
    RecordProperty("rejected", rejected);
    RecordProperty("milliseconds", static_cast<int>(seconds * 1000));
}

}  // namespace
}  // namespace fixdec
