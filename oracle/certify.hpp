// `fixdec certify`: judges one mesh, or a sequence of meshes (frames of one moving mesh), with
// the exact oracles and produces the certificate (JSON). Per frame: the SHA-256 of the file, the
// intersecting triangle pairs under the adjacency rule (exact_triangle_test.hpp) with their
// adjacency classes, the zero-area triangles, and the exact proximity pairs closer than the
// thickness (proximity.hpp). For a sequence, also the continuous crossings between consecutive
// frames (oracle/continuous/crossings.hpp), which need one topology throughout.
//
// Verdict: "violations" when any frame has an intersecting pair or any step has a crossing,
// "clean" otherwise. Proximity pairs (closer than the thickness, not touching) and degenerate
// triangles are reported but are not violations: the thickness is a modelling margin, an
// intersection is a fault. Cross-check oracles (--oracle fcl|libccd) add their disagreements with
// the exact answer to the certificate; they never change the verdict.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::oracle {

struct CertifyOptions {
    std::vector<std::filesystem::path> meshes;  // one frame each, in order
    double thickness = 0.0;                     // finite, >= 0
    std::vector<std::string> oracles;           // extra oracles by name (cgal and proximity always run)
    std::string invocation;                     // the command line, recorded in the certificate
};

struct CertifyResult {
    nlohmann::json certificate;
    bool violations = false;
};

// Throws InputError on any bad input (unreadable or malformed mesh, topology differing between
// frames, bad thickness, unknown oracle) before any result exists.
CertifyResult certify(const CertifyOptions& options);

// The text of --thickness as a finite, non-negative number (InputError otherwise).
double parse_thickness(std::string_view text);

}  // namespace fixdec::oracle
