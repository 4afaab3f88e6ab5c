#include "oracle/certify.hpp"

#include "oracle/continuous/crossings.hpp"
#include "oracle/mesh_io/mesh.hpp"
#include "oracle/oracle.hpp"
#include "oracle/proximity.hpp"
#include "oracle/sha256.hpp"
#include "oracle/triangle_intersections.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

namespace fixdec::oracle {

namespace {

// Oracles whose results the certificate already holds in its own fields.
bool built_in(const std::string& name) { return name == "cgal" || name == "proximity"; }

constexpr std::size_t k_max_records = 100;

nlohmann::json frame_entry(const std::filesystem::path& path, const std::string& bytes, const Mesh& mesh,
                           double thickness, int frame, std::vector<std::unique_ptr<Oracle>>& extra,
                           std::uint64_t& intersecting)
{
    const TriTriResult tri = find_intersecting_triangles(mesh.V, mesh.F);
    const ProximityResult prox = find_proximity_pairs(mesh.V, mesh.F, thickness, 0);
    intersecting += tri.pairs.size();

    nlohmann::json pairs = nlohmann::json::array();
    for (const auto& [a, b] : tri.pairs) pairs.push_back({a, b});
    nlohmann::json f = {
        {"file", path.string()},
        {"sha256", sha256_hex(bytes)},
        {"vertices", mesh.V.cols()},
        {"triangles", mesh.F.size()},
        {"degenerate_triangles", tri.degenerate_triangles},
        {"degenerate_triangle_ids", tri.degenerate},
        {"intersecting_pairs", tri.pairs.size()},
        {"by_adjacency",
         {{"disjoint", tri.by_adjacency.disjoint},
          {"shared_vertex", tri.by_adjacency.shared_vertex},
          {"shared_edge", tri.by_adjacency.shared_edge}}},
        {"proximity_pairs", prox.total()},
        {"proximity", {{"vertex_triangle", prox.vertex_triangle}, {"edge_edge", prox.edge_edge}}},
        {"pairs", std::move(pairs)},
    };

    FrameInput in;
    in.frame = frame;
    in.x = &mesh.V;
    in.triangles = &mesh.F;
    in.thickness = thickness;
    for (auto& oracle : extra) {
        FrameVerdict v;
        oracle->check(in, v);
        const std::string name(oracle->name());
        if (name == "contacts") {
            f["contacts"] = v.contacts;
            continue;
        }
        nlohmann::json records = nlohmann::json::array();
        for (const Discrepancy& d : v.discrepancies) {
            if (d.kind != DiscrepancyKind::oracle_disagreement) continue;
            if (records.size() >= k_max_records) break;
            records.push_back({{"ids", d.ids}, {"detail", d.detail}, {"distance", d.distance}});
        }
        f["cross_checks"][name] = {{"disagreements", v.oracle_disagreements}, {"first", std::move(records)}};
    }
    return f;
}

}  // namespace

double parse_thickness(std::string_view text)
{
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range)
        throw InputError("--thickness: '" + std::string(text) + "' is out of the range of a double");
    if (text.empty() || ec != std::errc{} || ptr != text.data() + text.size())
        throw InputError("--thickness: expected a number, got '" + std::string(text) + "'");
    if (!std::isfinite(value) || value < 0.0)
        throw InputError("--thickness: must be finite and >= 0, got '" + std::string(text) + "'");
    return value;
}

CertifyResult certify(const CertifyOptions& options)
{
    if (options.meshes.empty()) throw InputError("certify: no mesh given");
    if (!std::isfinite(options.thickness) || options.thickness < 0.0)
        throw InputError("--thickness: must be finite and >= 0");
    std::vector<std::unique_ptr<Oracle>> extra;
    std::vector<std::string> oracle_list{"cgal", "proximity"};
    for (const std::string& name : options.oracles) {
        auto oracle = make_oracle(name);  // throws InputError for an unknown name
        if (built_in(name) || std::find(oracle_list.begin(), oracle_list.end(), name) != oracle_list.end()) continue;
        oracle_list.push_back(name);
        extra.push_back(std::move(oracle));
    }

    CertifyResult result;
    nlohmann::json frames = nlohmann::json::array();
    nlohmann::json crossings = nlohmann::json::array();
    std::uint64_t intersecting = 0;
    // Frames are processed one after the other; only the previous one is kept, for the crossings.
    std::optional<Mesh> previous;
    std::filesystem::path first_path;
    for (std::size_t k = 0; k < options.meshes.size(); ++k) {
        const std::filesystem::path& path = options.meshes[k];
        const MeshFormat format = mesh_format_from_path(path);
        const std::string bytes = read_file_bytes(path);
        Mesh mesh = parse_mesh(bytes, path.string(), format);
        if (previous) {
            if (mesh.V.cols() != previous->V.cols() || mesh.F != previous->F)
                throw InputError(path.string() + ": topology differs from " + first_path.string() + " (" +
                                 std::to_string(mesh.V.cols()) + " vertices, " + std::to_string(mesh.F.size()) +
                                 " triangles vs " + std::to_string(previous->V.cols()) + " and " +
                                 std::to_string(previous->F.size()) +
                                 "): a sequence must be one mesh moving, with the same triangles");
            for (const Crossing& c : find_crossings(previous->V, mesh.V, mesh.F))
                crossings.push_back({{"from", k - 1}, {"to", k}, {"kind", c.kind}, {"ids", c.ids}, {"t", c.t}});
        } else {
            first_path = path;
        }
        frames.push_back(frame_entry(path, bytes, mesh, options.thickness, static_cast<int>(k), extra, intersecting));
        previous = std::move(mesh);
    }

    result.violations = intersecting > 0 || !crossings.empty();
    nlohmann::json& c = result.certificate;
    c["version"] = FIXDEC_VERSION;
    c["command"] = "certify";
    c["invocation"] = options.invocation;
    c["thickness"] = options.thickness;
    c["oracles"] = oracle_list;
    c["frames"] = std::move(frames);
    if (options.meshes.size() > 1) c["crossings"] = std::move(crossings);
    c["violations"] = {{"intersecting_pairs", intersecting},
                       {"crossings", c.contains("crossings") ? c["crossings"].size() : 0}};
    c["verdict"] = result.violations ? "violations" : "clean";
    return result;
}

}  // namespace fixdec::oracle
