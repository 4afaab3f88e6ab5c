#include "core/scene/scene_writer.hpp"

#include <cstdio>
#include <sstream>

namespace fixdec {

namespace {
std::string num(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    std::string s(b);
    // A TOML float needs a '.' or an exponent; "1" would still parse (integers are accepted
    // where floats are expected) but keeping floats floats reads better.
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}
std::string vec(const Vec3& v)
{
    std::string out(1, '[');
    out += num(v.x());
    out += ", ";
    out += num(v.y());
    out += ", ";
    out += num(v.z());
    out += ']';
    return out;
}
std::string str(std::string_view s)
{
    std::string out(1, '"');
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20 || c == 0x7f) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);  // control characters: TOML unicode escape
            out += b;
        } else {
            out += static_cast<char>(c);
        }
    }
    out += '"';
    return out;
}

void write_interval(std::ostringstream& o, const EffectSpec& e)
{
    o << "start = " << num(e.start) << "\nstop = " << num(e.stop) << "\n";
}

// Keys in the order the files of cases/ write them. No default: a new EffectType does not
// compile until it is written here.
void write_effect(std::ostringstream& o, const EffectSpec& e)
{
    o << "\n[[effects]]\ntype = " << str(name_of(e.type)) << "\n";
    if (effect_info(e.type).default_iterations > 0) o << "iterations = " << e.iterations << "\n";
    switch (e.type) {
    case EffectType::gravity: o << "g = " << vec(e.g) << "\n"; break;
    case EffectType::damping: o << "coefficient = " << num(e.coefficient) << "\n"; break;
    case EffectType::springs:
    case EffectType::bending: break;
    case EffectType::strain_limit: o << "method = " << str(name_of(e.method)) << "\n"; break;
    case EffectType::wind:
        o << "direction = " << vec(e.direction) << "\nstrength = " << num(e.strength)
          << "\nturbulence = " << num(e.turbulence) << "\nfrequency = " << num(e.frequency) << "\n";
        break;
    case EffectType::sphere:
        o << "center = " << vec(e.center) << "\nradius = " << num(e.radius) << "\nfriction = " << num(e.friction)
          << "\n";
        break;
    case EffectType::plane:
        o << "point = " << vec(e.point) << "\nnormal = " << vec(e.normal) << "\nfriction = " << num(e.friction) << "\n";
        break;
    case EffectType::push:
        o << "center = " << vec(e.center) << "\nradius = " << num(e.radius) << "\nfriction = " << num(e.friction)
          << "\nvelocity = " << vec(e.velocity) << "\n";
        write_interval(o, e);
        break;
    case EffectType::twist:
        o << "edge = " << str(e.edge) << "\nrate = " << num(e.rate) << "\n";
        write_interval(o, e);
        break;
    case EffectType::squeeze:
        o << "edges = [";
        for (std::size_t k = 0; k < e.edges.size(); ++k) o << (k ? ", " : "") << str(e.edges[k]);
        o << "]\nspeed = " << num(e.speed) << "\nmin_gap = " << num(e.min_gap) << "\n";
        write_interval(o, e);
        break;
    case EffectType::self_collision: {
        const auto& b = e.broadphase;
        o << "broadphase = " << str(name_of(b.backend)) << "\nresponse = " << str(name_of(e.response))
          << "\nk = " << b.k << "\ndense_k = " << b.dense_k << "\ncentroid_stride = " << b.centroid_stride
          << "\nradius_mode = " << str(name_of(b.radius_mode)) << "\nthreads = " << b.threads
          << "\nskin = " << num(b.skin) << "\ndbscan_eps = " << num(b.dbscan_eps)
          << "\ndbscan_min_points = " << b.dbscan_min_points << "\nrestitution = " << num(e.restitution)
          << "\nfriction = " << num(e.pcm_friction) << "\n";
        break;
    }
    }
}
}  // namespace

std::string scene_to_toml(const Scene& s)
{
    std::ostringstream o;
    o << "name = " << str(s.name) << "\n";
    if (!s.description.empty()) o << "description = " << str(s.description) << "\n";
    o << "seed = " << s.seed << "\n";
    o << "oracles = [";
    if (s.oracles.empty()) o << "\"none\"";
    for (std::size_t k = 0; k < s.oracles.size(); ++k) o << (k ? ", " : "") << str(s.oracles[k]);
    o << "]\nexport_meshes = " << (s.export_meshes ? "true" : "false") << "\n";
    if (s.judge_detections) o << "judge_detections = true\n";
    const auto& c = s.cloth;
    o << "\n[cloth]\nnx = " << c.nx << "\nny = " << c.ny << "\nwidth = " << num(c.width)
      << "\nheight = " << num(c.height) << "\nmass = " << num(c.mass) << "\norigin = " << vec(c.origin)
      << "\naxis_u = " << vec(c.axis_u) << "\naxis_v = " << vec(c.axis_v) << "\nk_structural = " << num(c.k_structural)
      << "\nk_shear = " << num(c.k_shear) << "\nk_bend = " << num(c.k_bend) << "\nthickness = " << num(c.thickness)
      << "\nstrain_limit = " << num(c.strain_limit) << "\nneighbour_rings = " << c.neighbour_rings
      << "\njitter = " << num(c.jitter) << "\nshape = " << str(name_of(c.shape)) << "\n";
    switch (c.shape) {
    case ClothShape::flat: break;
    case ClothShape::accordion:
        o << "fold_layers = " << c.fold_layers << "\nfold_gap = " << num(c.fold_gap) << "\n";
        break;
    }
    o << "\n[time]\ndt = " << num(s.time.dt) << "\nsubsteps = " << s.time.substeps << "\nframes = " << s.time.frames
      << "\n";
    o << "\n[limits]\nmax_particles = " << s.limits.max_particles << "\nmax_frames = " << s.limits.max_frames
      << "\nmax_substeps = " << s.limits.max_substeps << "\n";
    if (s.gate) {
        o << "\n[gate]\nenabled = " << (s.gate->enabled ? "true" : "false") << "\n";
        if (s.gate->max_penetrations) o << "max_penetrations = " << *s.gate->max_penetrations << "\n";
        if (s.gate->max_missed_contacts) o << "max_missed_contacts = " << *s.gate->max_missed_contacts << "\n";
        if (s.gate->max_crossings) o << "max_crossings = " << *s.gate->max_crossings << "\n";
    }
    for (const auto& p : s.pins) {
        o << "\n[[pins]]\nnode = [" << p.i << ", " << p.j << "]\n";
        if (!p.path.empty()) {
            o << "path = [";
            for (std::size_t k = 0; k < p.path.size(); ++k)
                o << (k ? ", " : "") << "{t = " << num(p.path[k].t) << ", offset = " << vec(p.path[k].offset) << "}";
            o << "]\n";
        }
    }
    for (const auto& e : s.effects) write_effect(o, e);
    return o.str();
}

}  // namespace fixdec
