// Every kind of bad scene input gives one InputError "FILE:LINE:COL: key '...': ..." whose
// position is found independently here, by searching the document for the offending text
// (core/scene/scene_parser.cpp, core/scene/FORMAT.md "Rules").
#include "core/scene/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cstddef>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace fixdec {
namespace {

// Line and column of the `occurrence`-th `needle` in `doc`, counted independently of toml++.
std::string position_in(const std::string& doc, const std::string& needle, int occurrence)
{
    std::size_t pos = std::string::npos, from = 0;
    for (int k = 0; k < occurrence; ++k) {
        pos = doc.find(needle, from);
        if (pos == std::string::npos) return "needle not found: " + needle;
        from = pos + 1;
    }
    const std::size_t newline = pos == 0 ? std::string::npos : doc.rfind('\n', pos - 1);
    const std::size_t line_start = newline == std::string::npos ? 0 : newline + 1;
    const std::size_t column = pos - line_start + 1;
    const auto line = 1 + std::count(doc.begin(), doc.begin() + static_cast<std::ptrdiff_t>(pos), '\n');
    return std::to_string(line) + ":" + std::to_string(column);
}

struct ErrorCase {
    std::string doc;
    std::string needle;    // the text the error must point at
    std::string key;       // must appear quoted: 'key'
    std::string fragment;  // must appear in the message
    int occurrence = 1;
};

std::string error_of(const std::string& doc, const std::string& file)
{
    try {
        parse_scene(doc, file);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

void expect_errors(const std::vector<ErrorCase>& cases)
{
    for (const ErrorCase& c : cases) {
        SCOPED_TRACE("document:\n" + c.doc);
        const std::string m = error_of(c.doc, "case.toml");
        const std::string prefix = "case.toml:" + position_in(c.doc, c.needle, c.occurrence) + ": ";
        EXPECT_EQ(m.rfind(prefix, 0), 0u) << "expected prefix " << prefix << "\n     got " << m;
        EXPECT_NE(m.find("'" + c.key + "'"), std::string::npos) << m;
        EXPECT_NE(m.find(c.fragment), std::string::npos) << "expected fragment " << c.fragment << "\n     got " << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
}

TEST(SceneParserErrors, UnknownKeys)
{
    expect_errors({
        {"name = \"a\"\ncolour = 1\n", "colour", "colour", "unknown key 'colour' (valid keys: name, description"},
        {"[cloth]\nnx = 4\ncolour = \"red\"\n", "colour", "cloth.colour", "(valid keys: nx, ny, width"},
        {"[[effects]]\ntype = \"sphere\"\nradius = 1\ncolor = 2\n", "color", "effects[0].color",
         "(valid keys for type sphere: type, center, radius, friction)"},
        {"[[effects]]\ntype = \"gravity\"\n[[effects]]\ntype = \"damping\"\ng = [0, 0, 0]\n", "g =", "effects[1].g",
         "valid keys for type damping: type, coefficient"},
        {"[time]\nfps = 60\n", "fps", "time.fps", "valid keys: dt, substeps, frames"},
        {"[limits]\nmax_pairs = 60\n", "max_pairs", "limits.max_pairs", "valid keys: max_particles"},
        {"[[pins]]\ncorner = \"top-left\"\nspeed = 1\n", "speed", "pins[0].speed", "valid keys: node, corner, path"},
        {"[[pins]]\ncorner = \"top-left\"\npath = [{t = 0, offset = [0, 0, 0], v = 1}]\n", "v = 1", "pins[0].path[0].v",
         "valid keys: t, offset"},
        {"[sim]\nx = 1\n", "sim", "sim", "unknown key"},
        // the first unknown key in file order is the one reported
        {"[cloth]\nzeta = 1\nalpha = 2\n", "zeta", "cloth.zeta", "unknown key"},
    });
}

TEST(SceneParserErrors, WrongTypes)
{
    expect_errors({
        {"[cloth]\nnx = \"a\"\n", "\"a\"", "cloth.nx", "expected an integer, got string"},
        {"[cloth]\nnx = 3.0\n", "3.0", "cloth.nx", "expected an integer, got float"},
        {"[time]\nframes = 1e3\n", "1e3", "time.frames", "expected an integer, got float"},
        {"[cloth]\nwidth = \"1\"\n", "\"1\"", "cloth.width", "expected a number, got string"},
        {"[time]\ndt = true\n", "true", "time.dt", "expected a number, got boolean"},
        {"export_meshes = 1\n", "1", "export_meshes", "expected a boolean, got integer"},
        {"name = 5\n", "5", "name", "expected a string, got integer"},
        {"seed = 1979-05-27\n", "1979", "seed", "expected an integer, got date"},
        {"cloth = 5\n", "5", "cloth", "expected a table, got integer"},
        {"pins = 1\n", "1", "pins", "expected an array, got integer"},
        {"effects = [1]\n", "1]", "effects[0]", "expected a table, got integer"},
        {"oracles = \"cgal\"\n", "\"cgal\"", "oracles", "expected an array, got string"},
        {"oracles = [1]\n", "1", "oracles[0]", "expected a string, got integer"},
        {"[cloth]\norigin = \"x\"\n", "\"x\"", "cloth.origin", "expected an array of 3 numbers, got string"},
        {"[cloth]\norigin = [1, \"a\", 3]\n", "\"a\"", "cloth.origin[1]", "expected a number, got string"},
        {"[[effects]]\ntype = 3\n", "3", "effects[0].type", "expected a string, got integer"},
        {"[[pins]]\nnode = [1.5, 0]\n", "1.5", "pins[0].node[0]", "expected an integer, got float"},
    });
}

TEST(SceneParserErrors, OutOfRange)
{
    const std::string e = "[[effects]]\n";
    expect_errors({
        {"[cloth]\nnx = -3\n", "-3", "cloth.nx", "expected an integer >= 2, got -3"},
        {"[cloth]\nny = 1\n", "1", "cloth.ny", "expected an integer >= 2, got 1"},
        {"[cloth]\nnx = 3000000000\n", "3000000000", "cloth.nx", "expected an integer <= 50000000"},
        {"[cloth]\nwidth = 0\n", "0", "cloth.width", "expected a number > 0, got 0"},
        {"[cloth]\nheight = -1.5\n", "-1.5", "cloth.height", "expected a number > 0, got -1.5"},
        {"[cloth]\nmass = -0.0\n", "-0.0", "cloth.mass", "expected a number > 0"},
        {"[cloth]\nk_structural = -1\n", "-1", "cloth.k_structural", "expected a number >= 0, got -1"},
        {"[cloth]\nk_shear = -2\n", "-2", "cloth.k_shear", "expected a number >= 0"},
        {"[cloth]\nk_bend = -3\n", "-3", "cloth.k_bend", "expected a number >= 0"},
        {"[cloth]\nthickness = -0.1\n", "-0.1", "cloth.thickness", "expected a number >= 0, got -0.1"},
        {"[cloth]\nstrain_limit = 0\n", "0", "cloth.strain_limit", "expected a number in (0, 10], got 0"},
        {"[cloth]\nstrain_limit = 10.5\n", "10.5", "cloth.strain_limit", "in (0, 10], got 10.5"},
        {"[cloth]\nneighbour_rings = 0\n", "0", "cloth.neighbour_rings", "expected an integer in [1, 8], got 0"},
        {"[cloth]\nneighbour_rings = 9\n", "9", "cloth.neighbour_rings", "in [1, 8], got 9"},
        {"[cloth]\njitter = -1e-3\n", "-1e-3", "cloth.jitter", "expected a number >= 0"},
        {"[cloth]\nnx = 4\nshape = \"accordion\"\nfold_layers = 5\n", "5", "cloth.fold_layers", "in [1, 4] (cloth.nx)"},
        {"[cloth]\nshape = \"accordion\"\nfold_gap = -1\n", "-1", "cloth.fold_gap", ">= 0"},
        {"[cloth]\nwidth = 1e308\n", "1e308", "cloth.width", "(implementation limit), got 1e+308"},
        {"[cloth]\nmass = 1e-300\n", "1e-300", "cloth.mass", "expected a number >= 1e-12 (implementation limit)"},
        {"[time]\ndt = 1e-13\n", "1e-13", "time.dt", "expected a number >= 1e-12 (implementation limit)"},
        {"[cloth]\nk_bend = 1e-300\n", "1e-300", "cloth.k_bend", "expected 0 or a number >= 1e-12 (implementation"},
        {"[cloth]\norigin = [0, -2e20, 0]\n", "-2e20", "cloth.origin[1]", "(implementation limit)"},
        {"[time]\ndt = 0\n", "0", "time.dt", "expected a number in (0, 1], got 0"},
        {"[time]\ndt = 1.5\n", "1.5", "time.dt", "in (0, 1], got 1.5"},
        {"[time]\nsubsteps = 0\n", "0", "time.substeps", "expected an integer in [1, 10000] (limits.max_substeps)"},
        {"[time]\nframes = 0\n", "0", "time.frames", "expected an integer in [1, 1000000] (limits.max_frames)"},
        {"[limits]\nmax_particles = 0\n", "0", "limits.max_particles", "in [1, 100000000], got 0"},
        {"[limits]\nmax_particles = 100000001\n", "100000001", "limits.max_particles", "in [1, 100000000]"},
        {"[limits]\nmax_frames = 0\n", "0", "limits.max_frames", "in [1, 1000000000]"},
        {"[limits]\nmax_substeps = 1000001\n", "1000001", "limits.max_substeps", "in [1, 1000000]"},
        {"seed = -1\n", "-1", "seed", "expected an integer >= 0, got -1"},
        {e + "type = \"damping\"\ncoefficient = -0.5\n", "-0.5", "effects[0].coefficient", ">= 0, got -0.5"},
        {e + "type = \"springs\"\niterations = 0\n", "0", "effects[0].iterations", "in [1, 1000], got 0"},
        {e + "type = \"bending\"\niterations = 1001\n", "1001", "effects[0].iterations", "in [1, 1000]"},
        {e + "type = \"strain_limit\"\niterations = 10001\n", "10001", "effects[0].iterations", "in [1, 10000]"},
        {e + "type = \"wind\"\nstrength = -1\n", "-1", "effects[0].strength", ">= 0"},
        {e + "type = \"wind\"\nturbulence = -1\n", "-1", "effects[0].turbulence", ">= 0"},
        {e + "type = \"wind\"\nfrequency = 0\n", "0", "effects[0].frequency", "> 0"},
        {e + "type = \"sphere\"\nradius = -1\n", "-1", "effects[0].radius", "expected a number > 0, got -1"},
        {e + "type = \"sphere\"\nradius = 1\nfriction = 1.5\n", "1.5", "effects[0].friction", "in [0, 1], got 1.5"},
        {e + "type = \"plane\"\nfriction = -0.1\n", "-0.1", "effects[0].friction", "in [0, 1]"},
        {e + "type = \"push\"\nradius = 0\n", "0", "effects[0].radius", "> 0"},
        {e + "type = \"push\"\nradius = 1\nstart = -1\n", "-1", "effects[0].start", ">= 0"},
        {e + "type = \"push\"\nradius = 1\nstart = 2\nstop = 2\n", "2\n", "effects[0].stop",
         "expected a number > 2 (the effect's start), got 2", 2},
        {e + "type = \"twist\"\nstop = 0\n", "0", "effects[0].stop", "> 0"},
        {e + "type = \"squeeze\"\nedges = [\"top\", \"bottom\"]\nspeed = -1\n", "-1", "effects[0].speed", ">= 0"},
        {e + "type = \"squeeze\"\nedges = [\"top\", \"bottom\"]\nmin_gap = -1\n", "-1", "effects[0].min_gap", ">= 0"},
        {e + "type = \"self_collision\"\nk = 0\n", "0", "effects[0].k", "in [1, 64], got 0"},
        {e + "type = \"self_collision\"\nk = 65\n", "65", "effects[0].k", "in [1, 64], got 65"},
        {e + "type = \"self_collision\"\ndense_k = 17\n", "17", "effects[0].dense_k", "in [0, 16], got 17"},
        {e + "type = \"self_collision\"\ndense_k = -1\n", "-1", "effects[0].dense_k", "in [0, 16], got -1"},
        {e + "type = \"self_collision\"\nthreads = 257\n", "257", "effects[0].threads", "in [1, 256]"},
        {e + "type = \"self_collision\"\niterations = 0\n", "0", "effects[0].iterations", "in [1, 1000]"},
        {e + "type = \"self_collision\"\ncentroid_stride = -1\n", "-1", "effects[0].centroid_stride", ">= 0"},
        {e + "type = \"self_collision\"\ndbscan_eps = -1\n", "-1", "effects[0].dbscan_eps", ">= 0"},
        {e + "type = \"self_collision\"\ndbscan_min_points = 0\n", "0", "effects[0].dbscan_min_points", "in [1, 1000]"},
        {e + "type = \"self_collision\"\nrestitution = 2\n", "2", "effects[0].restitution", "in [0, 1], got 2"},
        {e + "type = \"self_collision\"\nskin = -0.5\n", "-0.5", "effects[0].skin", "in [0, 1], got -0.5"},
        {e + "type = \"self_collision\"\nskin = nan\n", "nan", "effects[0].skin", "nan"},
        {e + "type = \"self_collision\"\nfriction = 1.1\n", "1.1", "effects[0].friction", "in [0, 1], got 1.1"},
    });
}

TEST(SceneParserErrors, NonFiniteLiterals)
{
    expect_errors({
        {"[cloth]\nwidth = nan\n", "nan", "cloth.width", "expected a finite number, got nan"},
        {"[cloth]\nwidth = +nan\n", "+nan", "cloth.width", "expected a finite number, got nan"},
        {"[cloth]\nheight = inf\n", "inf", "cloth.height", "expected a finite number, got inf"},
        {"[cloth]\nk_bend = -inf\n", "-inf", "cloth.k_bend", "expected a finite number, got -inf"},
        {"[time]\ndt = -nan\n", "-nan", "time.dt", "expected a finite number"},
        {"[cloth]\norigin = [0, nan, 0]\n", "nan", "cloth.origin[1]", "expected a finite number, got nan"},
        {"[[effects]]\ntype = \"gravity\"\ng = [0, -inf, 0]\n", "-inf", "effects[0].g[1]", "expected a finite number"},
        {"[[effects]]\ntype = \"twist\"\nrate = inf\n", "inf", "effects[0].rate", "expected a finite number, got inf"},
        {"[[effects]]\ntype = \"push\"\nradius = 1\nstop = inf\n", "inf", "effects[0].stop",
         "expected a finite number"},
        {"[[pins]]\ncorner = \"top-left\"\npath = [{t = nan, offset = [0, 0, 0]}]\n", "nan", "pins[0].path[0].t",
         "expected a finite number"},
    });
}

TEST(SceneParserErrors, ArrayLengthsAndVectors)
{
    expect_errors({
        {"[cloth]\norigin = [1, 2]\n", "[1, 2]", "cloth.origin",
         "expected an array of 3 numbers, got an array of 2 elements"},
        {"[cloth]\naxis_u = [1, 0, 0, 0]\n", "[1, 0, 0, 0]", "cloth.axis_u", "got an array of 4 elements"},
        {"[cloth]\naxis_u = [0, 0, 0]\n", "[0, 0, 0]", "cloth.axis_u", "expected a non-zero vector"},
        {"[cloth]\naxis_u = [1, 0, 0]\naxis_v = [-2, 0, 0]\n", "[-2, 0, 0]", "cloth.axis_v", "not parallel"},
        {"[[effects]]\ntype = \"gravity\"\ng = [1]\n", "[1]", "effects[0].g", "got an array of 1 element"},
        {"[[effects]]\ntype = \"plane\"\nnormal = [0, 0, 0]\n", "[0, 0, 0]", "effects[0].normal", "non-zero"},
        {"[[effects]]\ntype = \"wind\"\ndirection = [0.0, 0, -0.0]\n", "[0.0", "effects[0].direction", "non-zero"},
        {"[[pins]]\nnode = [1]\n", "[1]", "pins[0].node", "expected an array of 2 integers [i, j], got an array of 1"},
        {"[[pins]]\nnode = 3\n", "3", "pins[0].node", "expected an array of 2 integers [i, j], got integer"},
        {"[[pins]]\ncorner = \"top-left\"\npath = [{t = 0, offset = []}]\n", "[]", "pins[0].path[0].offset",
         "got an array of 0 elements"},
        {"[[effects]]\ntype = \"squeeze\"\nedges = [\"top\"]\n", "[\"top\"]", "effects[0].edges",
         "expected an array of 2 edge names"},
    });
}

TEST(SceneParserErrors, NamesAndChoices)
{
    const std::string e = "[[effects]]\n";
    expect_errors({
        {e + "type = \"magnet\"\n", "\"magnet\"", "effects[0].type",
         "expected one of gravity, damping, springs, bending, wind, strain_limit, sphere, plane, push, twist, "
         "squeeze, self_collision, got \"magnet\""},
        {e + "type = \"self_collision\"\nbroadphase = \"octree\"\n", "\"octree\"", "effects[0].broadphase",
         "expected one of brute, fixdec-seed, fixdec, dbscan, spatial-hash, grid, fcl, kdtree, got \"octree\""},
        {e + "type = \"self_collision\"\nresponse = \"xyz\"\n", "\"xyz\"", "effects[0].response",
         "one of none, pcm, im"},
        {e + "type = \"self_collision\"\nradius_mode = \"loose\"\n", "\"loose\"", "effects[0].radius_mode",
         "one of fixed, tight"},
        {e + "type = \"strain_limit\"\nmethod = \"jacobi\"\n", "\"jacobi\"", "effects[0].method", "one of provot, pbd"},
        {e + "type = \"twist\"\nedge = \"middle\"\n", "\"middle\"", "effects[0].edge",
         "one of top, bottom, left, right"},
        {e + "type = \"squeeze\"\nedges = [\"top\", \"left\"]\n", "[\"top\"", "effects[0].edges",
         "expected two opposite edges"},
        {e + "type = \"squeeze\"\nedges = [\"top\", \"up\"]\n", "\"up\"", "effects[0].edges[1]", "one of top, bottom"},
        {"[[pins]]\ncorner = \"centre\"\n", "\"centre\"", "pins[0].corner", "one of top-left, top-right"},
        {"oracles = [\"cgal\", \"bullet\"]\n", "\"bullet\"", "oracles[1]",
         "one of cgal, contacts, proximity, fcl, libccd, continuous, none, got \"bullet\""},
        {"oracles = [\"cgal\", \"cgal\"]\n", "\"cgal\"", "oracles[1]", "expected each oracle once", 2},
        {"oracles = [\"cgal\", \"none\"]\n", "\"none\"", "oracles", "expected \"none\" alone"},
        {"[cloth]\nshape = \"sphere\"\n", "\"sphere\"", "cloth.shape", "one of flat, accordion"},
        {"[cloth]\nfold_layers = 3\n", "3", "cloth.fold_layers", "only with cloth.shape = \"accordion\""},
        {"[cloth]\nnx = 4\nshape = \"accordion\"\n", "\"accordion\"", "cloth.shape", "fold_layers <= cloth.nx (4)"},
        {"name = \"a/b\"\n", "\"a/b\"", "name", "expected a non-empty name"},
        {"name = \"\"\n", "\"\"", "name", "expected a non-empty name"},
        {"name = \"..\"\n", "\"..\"", "name", "expected a non-empty name"},
    });
    // A control character in a user string is escaped: the message stays one line.
    const std::string m = error_of("name = \"a\\nb\"\n", "case.toml");
    EXPECT_NE(m.find("got \"a\\nb\""), std::string::npos) << m;
}

TEST(SceneParserErrors, EffectsStructure)
{
    expect_errors({
        {"[[effects]]\ng = [0, 0, 0]\n", "[[effects]]", "effects[0].type", "missing required key"},
        {"[[effects]]\ntype = \"gravity\"\n\n[[effects]]\ncoefficient = 1\n", "[[effects]]", "effects[1].type",
         "missing required key (one of gravity", 2},
        {"effects = [{type = \"gravity\"}, {coefficient = 1}]\n", "{coefficient", "effects[1].type",
         "missing required key"},
        {"[[effects]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\n", "[[effects]]", "effects[0].radius",
         "missing required key (sphere needs radius > 0)"},
        {"[[effects]]\ntype = \"squeeze\"\n", "[[effects]]", "effects[0].edges", "missing required key"},
        {"[[effects]]\ntype = \"self_collision\"\n[[effects]]\ntype = \"self_collision\"\n", "\"self_collision\"",
         "effects[1].type", "expected at most one self_collision effect, got a second one (the first is effects[0])",
         2},
    });
    // Every other type may repeat, in declared order (strain limiting before and after the cull).
    const Scene s = parse_scene("[[effects]]\ntype = \"strain_limit\"\niterations = 7\n[[effects]]\n"
                                "type = \"sphere\"\nradius = 1\n[[effects]]\ntype = \"strain_limit\"\n",
                                "a.toml");
    ASSERT_EQ(s.effects.size(), 3u);
    EXPECT_EQ(s.effects[0].iterations, 7);
    EXPECT_EQ(s.effects[1].type, EffectType::sphere);
    EXPECT_EQ(s.effects[2].iterations, 50);
}

TEST(SceneParserErrors, Pins)
{
    const std::string grid = "[cloth]\nnx = 5\nny = 4\n";
    expect_errors({
        {"[[pins]]\nnode = [32, 0]\n", "32", "pins[0].node[0]",
         "expected an integer in [0, 31] (i < cloth.nx = 32), got 32"},
        {grid + "[[pins]]\nnode = [0, 4]\n", "4]", "pins[0].node[1]", "in [0, 3] (j < cloth.ny = 4), got 4"},
        {grid + "[[pins]]\nnode = [-1, 0]\n", "-1", "pins[0].node[0]", "in [0, 4]"},
        {"[[pins]]\nnode = [3, 0]\ncorner = \"top-left\"\n", "\"top-left\"", "pins[0].corner",
         "expected exactly one of node and corner, got both"},
        {"[[pins]]\npath = []\n", "[[pins]]", "pins[0].node",
         "missing required key (a pin needs node = [i, j] or corner"},
        {"[[pins]]\nnode = [0, 0]\n[[pins]]\ncorner = \"top-left\"\n", "\"top-left\"", "pins[1].corner",
         "expected a node not pinned yet, got (0, 0), already pinned by pins[0]"},
        {"[[pins]]\ncorner = \"top-left\"\npath = [{t = 1, offset = [0, 0, 0]}, {t = 0.5, offset = [0, 0, 0]}]\n",
         "0.5", "pins[0].path[1].t", "expected a number > 1 (times must increase strictly along the path), got 0.5"},
        {"[[pins]]\ncorner = \"top-left\"\npath = [{t = 1, offset = [0, 0, 0]}, {t = 1, offset = [0, 0, 0]}]\n", "1,",
         "pins[0].path[1].t", "expected a number > 1", 2},
        {"[[pins]]\ncorner = \"top-left\"\npath = [{t = -1, offset = [0, 0, 0]}]\n", "-1", "pins[0].path[0].t",
         "expected a number >= 0, got -1"},
        {"[[pins]]\ncorner = \"top-left\"\npath = [{offset = [0, 0, 0]}]\n", "{offset", "pins[0].path[0].t",
         "missing required key"},
        {"[[pins]]\ncorner = \"top-left\"\npath = [{t = 0}]\n", "{t", "pins[0].path[0].offset", "missing required key"},
        {"[[pins]]\ncorner = \"top-left\"\npath = [3]\n", "3", "pins[0].path[0]", "expected a table, got integer"},
    });
}

TEST(SceneParserErrors, Gate)
{
    const std::string g = "[gate]\n";
    expect_errors({
        {g + "max_penetration = 1\n", "max_penetration ", "gate.max_penetration",
         "unknown key 'gate.max_penetration' (valid keys: enabled, max_penetrations, max_missed_contacts, max_crossings)"},
        {g + "max_crossings = -1\n", "-1", "gate.max_crossings", "expected an integer >= 0, got -1"},
        {g + "enabled = 1\n", "1", "gate.enabled", "expected a boolean, got integer"},
        {g + "enabled = \"yes\"\n", "\"yes\"", "gate.enabled", "expected a boolean, got string"},
        {g + "max_penetrations = -1\n", "-1", "gate.max_penetrations", "expected an integer >= 0, got -1"},
        {g + "max_missed_contacts = -2\n", "-2", "gate.max_missed_contacts", "expected an integer >= 0, got -2"},
        {g + "max_penetrations = 1.5\n", "1.5", "gate.max_penetrations", "expected an integer, got float"},
        {g + "max_penetrations = 2.0\n", "2.0", "gate.max_penetrations", "expected an integer, got float"},
        {g + "max_missed_contacts = 1e3\n", "1e3", "gate.max_missed_contacts", "expected an integer, got float"},
        {g + "max_penetrations = nan\n", "nan", "gate.max_penetrations", "expected an integer, got float"},
        {g + "max_missed_contacts = inf\n", "inf", "gate.max_missed_contacts", "expected an integer, got float"},
        {g + "max_penetrations = -inf\n", "-inf", "gate.max_penetrations", "expected an integer, got float"},
        {g + "max_penetrations = \"3\"\n", "\"3\"", "gate.max_penetrations", "expected an integer, got string"},
        {g + "max_missed_contacts = true\n", "true", "gate.max_missed_contacts", "expected an integer, got boolean"},
        {g + "max_penetrations = [1]\n", "[1]", "gate.max_penetrations", "expected an integer, got array"},
        {"gate = 5\n", "5", "gate", "expected a table, got integer"},
        {"gate = true\n", "true", "gate", "expected a table, got boolean"},
        {"[[gate]]\nenabled = true\n", "[[gate]]", "gate", "expected a table, got array"},
        // the table's unknown keys before its values, and [gate] after [time] but before the pins
        {g + "enabled = 3\ncolour = 1\n", "colour", "gate.colour", "unknown key"},
        {"[time]\nframes = 0\n" + g + "enabled = 3\n", "0", "time.frames", "in [1, 1000000]"},
        {"[[pins]]\nnode = [99, 0]\n" + g + "enabled = 3\n", "3", "gate.enabled", "expected a boolean"},
    });
}

TEST(SceneParserErrors, LimitsAgainstParticlesAndTime)
{
    // exactly at the limit is fine
    EXPECT_EQ(parse_scene("[cloth]\nnx = 40\nny = 25\n[limits]\nmax_particles = 1000\n", "a.toml").cloth.nx, 40);
    expect_errors({
        {"[cloth]\nnx = 41\nny = 25\n[limits]\nmax_particles = 1000\n", "41", "cloth.nx",
         "expected cloth.nx * cloth.ny <= limits.max_particles (1000), got 41 * 25 = 1025"},
        {"[cloth]\nny = 1001\nnx = 1000\n", "1000\n", "cloth.nx", "<= limits.max_particles (1000000), got 1000 * 1001"},
        {"[cloth]\nny = 100\n[limits]\nmax_particles = 3000\n", "100\n", "cloth.ny", "got 32 * 100 = 3200"},
        {"[limits]\nmax_particles = 100\n", "100", "limits.max_particles",
         "expected an integer >= cloth.nx * cloth.ny (default grid 32 * 32 = 1024), got 100"},
        {"[limits]\nmax_substeps = 20\n[time]\nsubsteps = 30\n", "30", "time.substeps",
         "expected an integer in [1, 20] (limits.max_substeps), got 30"},
        {"[limits]\nmax_frames = 1000\n[time]\nframes = 2000\n", "2000", "time.frames",
         "in [1, 1000] (limits.max_frames)"},
        {"[limits]\nmax_substeps = 2\n", "2", "limits.max_substeps",
         "expected an integer >= time.substeps (default 4), got 2"},
        {"[limits]\nmax_frames = 50\n", "50", "limits.max_frames",
         "expected an integer >= time.frames (default 100), got 50"},
    });
}

TEST(SceneParserErrors, TomlSyntaxErrorsCarryLineAndColumn)
{
    // toml++'s own description, prefixed with the file and the line where it stopped.
    const std::vector<std::pair<std::string, int>> docs = {
        {"[cloth]\nnx = 3\nny 4\n", 3},
        {"[cloth\nnx = 3\n", 1},
        {"name = \"a\"\nname = \"b\"\n", 2},        // duplicate key
        {"[cloth]\nnx = 3\n[cloth]\nny = 4\n", 3},  // duplicate table
        {"seed = 1e999\n", 1},
        {"seed = 99999999999999999999\n", 1},
        {"description = \"unterminated\n", 1},
        {"[cloth]\n\nnx = [1, 2 3]\n", 3},  // missing comma
    };
    const std::regex shape(R"(^case\.toml:(\d+):(\d+): \S.*)");
    for (const auto& [doc, line] : docs) {
        const std::string m = error_of(doc, "case.toml");
        std::smatch match;
        ASSERT_TRUE(std::regex_match(m, match, shape)) << m;
        EXPECT_EQ(std::stoi(match[1]), line) << m;
        EXPECT_GE(std::stoi(match[2]), 1) << m;
        EXPECT_NE(m.find("Error while parsing"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
}

// toml++ recurses once per part of a dotted key; a key of 1e5 parts would overflow its stack, so
// the parser rejects absurdly deep keys first, pointing at the first dot beyond the limit (64).
TEST(SceneParserErrors, DeepDottedKeysAreRejectedNotCrashed)
{
    std::string parts;
    for (int k = 0; k < 100000; ++k) parts += ".b";
    const auto dot_column = [](const std::string& doc, int nth) {
        int seen = 0;
        for (std::size_t k = 0; k < doc.size(); ++k)
            if (doc[k] == '.' && ++seen == nth) return std::to_string(k + 1);
        return std::string("none");
    };
    for (const std::string& doc : {"a" + parts + " = 1\n", "[a" + parts + "]\n", "x = {a" + parts + " = 1}\n"}) {
        const std::string m = error_of(doc, "case.toml");
        EXPECT_EQ(m.rfind("case.toml:1:" + dot_column(doc, 65) + ": key nested deeper than 64 levels", 0), 0u)
            << m.substr(0, 200);
    }
    // Dots inside strings and comments do not count; ordinary dotted keys are fine.
    const std::string many(500, '.');
    const std::string name = "x" + many.substr(0, 150);
    const Scene s = parse_scene(
        "# " + many + "\ndescription = \"" + many + "\"\nname = '''" + name + "'''\ncloth.nx = 4\n", "a.toml");
    EXPECT_EQ(s.description, many);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.cloth.nx, 4);
}

// A literal that overflows a double must not kill a process that traps floating-point
// exceptions (the debug test run sets FIXDEC_TRAP_FPE=1); the trap state is left as it was.
TEST(SceneParserErrors, OverflowingLiteralsDoNotTrap)
{
    const int before = fegetexcept();
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    const std::string m1 = error_of("seed = 1\n[cloth]\nwidth = 1e999\n", "case.toml");
    const std::string m2 = error_of("[cloth]\nwidth = -1e400\n", "case.toml");
    const std::string m3 = error_of("[cloth]\nwidth = nan\n", "case.toml");
    const std::string m4 = error_of("[cloth]\nwidth = 1e308\n", "case.toml");
    const int during = fegetexcept();
    fedisableexcept(FE_ALL_EXCEPT);
    feenableexcept(before);
    EXPECT_EQ(during, FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW | before);
    EXPECT_EQ(m1.rfind("case.toml:3:", 0), 0u) << m1;
    EXPECT_EQ(m2.rfind("case.toml:2:", 0), 0u) << m2;
    EXPECT_EQ(m3.rfind("case.toml:2:9:", 0), 0u) << m3;
    EXPECT_EQ(m4.rfind("case.toml:2:9:", 0), 0u) << m4;
}

}  // namespace
}  // namespace fixdec
