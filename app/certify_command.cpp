// `fixdec certify MESH... --thickness T --out DIR [--oracle NAME]...`: writes DIR/certificate.json
// (oracle/certify.hpp). Exit 0 clean, 1 violations (intersecting triangle pairs, or crossings
// between consecutive frames), 2 bad input; on bad input nothing is written.
#include "app/commands.hpp"
#include "app/path_checks.hpp"
#include "core/io/atomic_file.hpp"
#include "core/types.hpp"
#include "oracle/certify.hpp"
#include "oracle/oracle.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace fixdec::app {

namespace {

struct CertifyArgs {
    std::vector<std::string> meshes;
    std::string thickness;
    std::string out;
    std::vector<std::string> oracles;
};

int run_certify(const CertifyArgs& args)
{
    check_output_folder("--out", args.out);
    oracle::CertifyOptions options;
    for (const std::string& m : args.meshes) options.meshes.emplace_back(m);
    options.thickness = oracle::parse_thickness(args.thickness);
    options.oracles = args.oracles;
    options.invocation = invocation();
    const oracle::CertifyResult result = oracle::certify(options);

    const std::filesystem::path dir(args.out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw InputError("--out " + args.out + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));
    const std::filesystem::path file = dir / "certificate.json";
    try {
        write_file_atomic(file, result.certificate.dump(2) + "\n");
    } catch (const std::exception& e) {
        throw InputError(std::string("--out: ") + e.what());
    }

    const auto& frames = result.certificate["frames"];
    std::cout << "certify: " << frames.size() << (frames.size() == 1 ? " frame" : " frames") << ", "
              << result.certificate["violations"]["intersecting_pairs"].get<std::uint64_t>()
              << " intersecting triangle pairs";
    if (result.certificate.contains("crossings"))
        std::cout << ", " << result.certificate["crossings"].size() << " crossings";
    std::cout << ": " << result.certificate["verdict"].get<std::string>() << "\n"
              << "certificate: " << file.string() << "\n";
    return result.violations ? 1 : 0;
}

}  // namespace

void register_certify(CLI::App& root, CommandAction& action)
{
    auto args = std::make_shared<CertifyArgs>();
    auto* cmd = root.add_subcommand(
        "certify", "Certify triangle meshes with the exact oracles and write DIR/certificate.json.\n"
                   "Each MESH (.obj, .ply ascii/binary, .off) is one frame; several meshes are a sequence of\n"
                   "one moving mesh (same vertices and triangles) and are also checked for continuous\n"
                   "crossings between consecutive frames.\n"
                   "Per frame: SHA-256, intersecting triangle pairs (exact CGAL predicates; pairs sharing an\n"
                   "edge count only when coplanar and overlapping, pairs sharing a vertex only when they\n"
                   "meet beyond it), zero-area triangles, and vertex-triangle / edge-edge pairs closer than\n"
                   "the thickness (exact). Verdict 'violations' = any intersecting pair or crossing;\n"
                   "proximity pairs and degenerate triangles are reported but are not violations.\n"
                   "Exit codes: 0 clean, 1 violations, 2 bad input (nothing is written then).");
    cmd->add_option("meshes", args->meshes, "Mesh files, one frame each, in order (.obj, .ply, .off)")
        ->required()
        ->type_name("MESH...");
    cmd->add_option("--thickness", args->thickness,
                    "Cloth thickness T (finite, >= 0): pairs of non-adjacent primitives closer than T are "
                    "reported as proximity pairs")
        ->required()
        ->type_name("T");
    cmd->add_option("--out", args->out, "Output folder (created if missing); receives certificate.json")
        ->required()
        ->type_name("DIR");
    std::string names;
    for (const std::string& n : oracle::oracle_names()) names += (names.empty() ? "" : ", ") + n;
    cmd->add_option("--oracle", args->oracles,
                    "Extra oracle to run on every frame (repeatable): " + names +
                        ". cgal and proximity always run; contacts adds the ground-truth contact count "
                        "(vertices sharing no triangle closer than T); fcl and libccd add their "
                        "disagreements with the exact answer (never a violation)")
        ->type_name("NAME");
    cmd->callback([&action, args] { action = [args] { return run_certify(*args); }; });
}

}  // namespace fixdec::app
