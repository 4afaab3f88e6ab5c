#include "core/cloth/synthetic_configurations.hpp"

#include "core/broadphase/broadphase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace fixdec {
namespace {

std::vector<ParticlePair> brute_contacts(const SyntheticConfiguration& c)
{
    BroadphaseInput in;
    in.x = &c.x;
    in.grid = c.grid;
    in.thickness = c.thickness;
    in.neighbour_rings = c.neighbour_rings;
    in.max_spring_length = c.max_spring_length;
    BroadphaseConfig config;
    config.backend = BroadphaseBackend::brute;
    std::vector<ParticlePair> contacts;
    BroadphaseStats stats;
    make_broadphase(config)->find_contacts(in, contacts, stats);
    return contacts;
}

void expect_spring_bound_holds(const SyntheticConfiguration& c)
{
    EXPECT_GE(c.max_spring_length, (1.0 + kSyntheticStrainSlack) * std::numbers::sqrt2 * c.h);
    EXPECT_LE(max_structural_shear_spring(c.x, c.grid), c.max_spring_length);
    EXPECT_DOUBLE_EQ(c.thickness, 0.5 * c.h);
    EXPECT_EQ(c.neighbour_rings, 2);
    EXPECT_EQ(c.x.cols(), static_cast<Eigen::Index>(c.grid.size()));
    EXPECT_TRUE(c.x.allFinite());
}

TEST(SyntheticConfigurations, AccordionContactsAreTheParticlesStraightAboveEachOther)
{
    for (int n : {16, 24, 32}) {
        const int layers = 8;
        const SyntheticConfiguration c = accordion_fold(n, layers, 0.6);
        expect_spring_bound_holds(c);
        // Independent count: rows of adjacent layers at the same position along the fold are
        // 0.3 h apart (a contact unless within the rings), rows two layers apart 0.6 h (> r),
        // rows within a layer at least h apart.
        const int m = (n + layers - 1) / layers;
        auto along = [&](int row) {
            const int layer = row / m, t = row - layer * m;
            return layer % 2 == 0 ? t : m - 1 - t;
        };
        std::size_t expected = 0;
        for (int ja = 0; ja < n; ++ja)
            for (int jb = ja + 1; jb < n; ++jb)
                if (jb / m == ja / m + 1 && along(ja) == along(jb) && jb - ja > c.neighbour_rings) expected += n;
        const auto contacts = brute_contacts(c);
        EXPECT_EQ(contacts.size(), expected) << "n = " << n;
        EXPECT_GT(expected, 0u);
    }
}

TEST(SyntheticConfigurations, CrumpledBallHasAboutTwoContactsPerParticle)
{
    for (int n : {32, 48, 64}) {
        const SyntheticConfiguration c = crumpled_ball(n, 1);
        expect_spring_bound_holds(c);
        const auto contacts = brute_contacts(c);
        const double per_particle = static_cast<double>(contacts.size()) / c.x.cols();
        std::printf("[ report   ] crumpled_ball(%d): %zu true contact pairs, %.2f per particle\n", n, contacts.size(),
                    per_particle);
        ::testing::Test::RecordProperty("contacts_per_particle_n" + std::to_string(n), std::to_string(per_particle));
        // The boundary has fewer contacts; the interior density is reached from n = 48 on.
        if (n >= 48) {
            EXPECT_GT(per_particle, 1.5);
            EXPECT_LT(per_particle, 3.0);
        } else {
            EXPECT_GT(per_particle, 0.5);
        }
        // Compressed: the mean structural spring is well below the rest length.
        double sum = 0.0;
        int count = 0;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i + 1 < n; ++i, ++count)
                sum += (c.x.col(c.grid.index(i, j)) - c.x.col(c.grid.index(i + 1, j))).norm();
        EXPECT_LT(sum / count, 0.6 * c.h);
    }
}

TEST(SyntheticConfigurations, CrumpledBallIsDeterministicPerSeed)
{
    const SyntheticConfiguration a = crumpled_ball(24, 5);
    const SyntheticConfiguration b = crumpled_ball(24, 5);
    const SyntheticConfiguration other = crumpled_ball(24, 6);
    EXPECT_TRUE((a.x.array() == b.x.array()).all());
    EXPECT_FALSE((a.x.array() == other.x.array()).all());
    EXPECT_EQ(a.max_spring_length, b.max_spring_length);
}

TEST(SyntheticConfigurations, FlatSheetHasNoContacts)
{
    const SyntheticConfiguration c = flat_sheet(20);
    expect_spring_bound_holds(c);
    EXPECT_TRUE(brute_contacts(c).empty());
}

TEST(SyntheticConfigurations, MaxSpringMeasuresStructuralAndShearSprings)
{
    SyntheticConfiguration c = flat_sheet(4);
    EXPECT_DOUBLE_EQ(max_structural_shear_spring(c.x, c.grid), std::numbers::sqrt2 * c.h);
    c.x.col(c.grid.index(3, 3)) += Vec3(0.0, 0.0, 3.0 * c.h);  // corner lifted: its springs stretch
    EXPECT_NEAR(max_structural_shear_spring(c.x, c.grid), std::sqrt(11.0) * c.h, 1e-15);
}

TEST(SyntheticConfigurations, RejectsBadParameters)
{
    EXPECT_THROW(accordion_fold(1), InputError);
    EXPECT_THROW(accordion_fold(8, 0), InputError);
    EXPECT_THROW(accordion_fold(8, 8, 0.0), InputError);
    EXPECT_THROW(accordion_fold(8, 8, std::nan("")), InputError);
    EXPECT_THROW(crumpled_ball(1, 0), InputError);
    EXPECT_THROW(flat_sheet(0), InputError);
}

}  // namespace
}  // namespace fixdec
