#include "oracle/details/libccd_backend.hpp"

#include <ccd/ccd.h>

namespace fixdec::oracle::details {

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

}  // namespace

bool libccd_intersect(CcdMethod method, const Vec3 ta[3], const Vec3 tb[3])
{
    const CcdTriangle a = to_ccd(ta), b = to_ccd(tb);
    const ccd_t ccd = make_ccd();
    switch (method) {
    case CcdMethod::gjk: return ccdGJKIntersect(&a, &b, &ccd) == 1;
    case CcdMethod::mpr: return ccdMPRIntersect(&a, &b, &ccd) == 1;
    }
    return false;
}

void LibccdBackend::compare(const Positions& V, const std::vector<Triangle>& F, const CrossCheckPair& p,
                            std::vector<CrossCheckComparison>& out)
{
    const Vec3 ta[3] = {V.col(F[p.a][0]), V.col(F[p.a][1]), V.col(F[p.a][2])};
    const Vec3 tb[3] = {V.col(F[p.b][0]), V.col(F[p.b][1]), V.col(F[p.b][2])};
    for (const auto& [method, name] : {std::pair<CcdMethod, std::string_view>{CcdMethod::gjk, "gjk"},
                                       std::pair<CcdMethod, std::string_view>{CcdMethod::mpr, "mpr"}}) {
        CrossCheckComparison& c = out.emplace_back();
        c.a = p.a;
        c.b = p.b;
        c.cgal_intersect = p.cgal_intersect;
        c.method = name;
        c.library_intersect = libccd_intersect(method, ta, tb);
    }
}

std::string LibccdBackend::detail(const CrossCheckComparison& c) const
{
    return std::string(c.method) + (c.cgal_intersect ? " miss" : " false hit");
}

}  // namespace fixdec::oracle::details
