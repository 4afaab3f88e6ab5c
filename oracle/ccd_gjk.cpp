#include "oracle/ccd_gjk.hpp"

#include "oracle/cross_check_pairs.hpp"
#include "oracle/fp_traps_suspended.hpp"

#include <ccd/ccd.h>

namespace fixdec::oracle {

namespace {

struct CcdTriangle {
    ccd_vec3_t v[3];
};

CcdTriangle to_ccd(const Vec3 t[3])
{
    CcdTriangle c;
    for (int k = 0; k < 3; ++k) ccdVec3Set(&c.v[k], t[k][0], t[k][1], t[k][2]);
    return c;
}

// The support point of a triangle: its vertex farthest along `dir` (first one on ties).
void triangle_support(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out)
{
    const auto* t = static_cast<const CcdTriangle*>(obj);
    int best = 0;
    ccd_real_t best_dot = ccdVec3Dot(&t->v[0], dir);
    for (int k = 1; k < 3; ++k) {
        const ccd_real_t d = ccdVec3Dot(&t->v[k], dir);
        if (d > best_dot) {
            best_dot = d;
            best = k;
        }
    }
    ccdVec3Copy(out, &t->v[best]);
}

void triangle_center(const void* obj, ccd_vec3_t* center)
{
    const auto* t = static_cast<const CcdTriangle*>(obj);
    ccdVec3Set(center, (t->v[0].v[0] + t->v[1].v[0] + t->v[2].v[0]) / 3.0,
               (t->v[0].v[1] + t->v[1].v[1] + t->v[2].v[1]) / 3.0, (t->v[0].v[2] + t->v[1].v[2] + t->v[2].v[2]) / 3.0);
}

ccd_t make_ccd()
{
    ccd_t ccd;
    CCD_INIT(&ccd);
    ccd.support1 = triangle_support;
    ccd.support2 = triangle_support;
    ccd.center1 = triangle_center;
    ccd.center2 = triangle_center;
    // libccd's default is unbounded; a bound keeps a degenerate configuration from hanging.
    ccd.max_iterations = 1000;
    return ccd;
}

class CcdOracle final : public Oracle {
public:
    std::string_view name() const override { return "libccd"; }
    std::vector<Metric> measures() const override { return {Metric::oracle_disagreements}; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        if (!in.x || !in.triangles) throw InputError("oracle libccd: the frame has no positions or no triangles");
        const Positions& V = *in.x;
        const std::vector<Triangle>& F = *in.triangles;
        for (const CcdComparison& c : compare_ccd_with_cgal(V, F)) {
            for (const auto& [method, hit] : {std::pair<const char*, bool>{"gjk", c.gjk_intersect},
                                              std::pair<const char*, bool>{"mpr", c.mpr_intersect}}) {
                if (hit == c.cgal_intersect) continue;
                ++verdict.oracle_disagreements;
                Discrepancy d;
                d.frame = in.frame;
                d.kind = DiscrepancyKind::oracle_disagreement;
                d.oracle = "libccd";
                d.ids = {c.a, c.b};
                for (std::uint32_t t : {c.a, c.b})
                    for (int k = 0; k < 3; ++k) d.coordinates.push_back(V.col(F[t][k]));
                d.detail = std::string(method) + (c.cgal_intersect ? " miss" : " false hit");
                verdict.discrepancies.push_back(std::move(d));
            }
        }
    }
};

}  // namespace

bool ccd_gjk_intersect(const Vec3 ta[3], const Vec3 tb[3])
{
    const CcdTriangle a = to_ccd(ta), b = to_ccd(tb);
    const ccd_t ccd = make_ccd();
    const FpTrapsSuspended ccd_arithmetic;
    return ccdGJKIntersect(&a, &b, &ccd) == 1;
}

bool ccd_mpr_intersect(const Vec3 ta[3], const Vec3 tb[3])
{
    const CcdTriangle a = to_ccd(ta), b = to_ccd(tb);
    const ccd_t ccd = make_ccd();
    const FpTrapsSuspended ccd_arithmetic;
    return ccdMPRIntersect(&a, &b, &ccd) == 1;
}

std::vector<CcdComparison> compare_ccd_with_cgal(const Positions& V, const std::vector<Triangle>& F)
{
    std::vector<CcdComparison> out;
    for (const CrossCheckPair& p : cross_check_pairs(V, F)) {
        const Vec3 ta[3] = {V.col(F[p.a][0]), V.col(F[p.a][1]), V.col(F[p.a][2])};
        const Vec3 tb[3] = {V.col(F[p.b][0]), V.col(F[p.b][1]), V.col(F[p.b][2])};
        out.push_back(CcdComparison{p.a, p.b, p.cgal_intersect, ccd_gjk_intersect(ta, tb), ccd_mpr_intersect(ta, tb)});
    }
    return out;
}

std::unique_ptr<Oracle> make_ccd_oracle() { return std::make_unique<CcdOracle>(); }

}  // namespace fixdec::oracle
