// CrossingFinder against find_crossings on real simulated substeps: cases/crumple-squeeze.toml as
// shipped (32 x 32) folds into layers pressed on the floor and, from about frame 130 on, crosses
// itself. Every substep of frames 125 to 134 is judged by both (the finder keeping its candidate
// list from one substep to the next, as the continuous oracle does): the same crossings, in the
// same order, with the same times (a certified one within kCertifiedTimeError + 2^-53 of the exact
// check's), with crossings present.
#include "core/engine/engine.hpp"
#include "core/engine/step_observer.hpp"
#include "core/scene/scene.hpp"
#include "oracle/continuous/certified_filter.hpp"
#include "oracle/continuous/crossing_finder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fixdec::oracle {
namespace {

class Judge final : public StepObserver {
public:
    explicit Judge(const std::vector<Triangle>& F) : m_F(F) {}
    void on_substep(const SubstepEvent& e) override
    {
        if (e.frame < 125) return;
        m_finder.find(*e.x_start, *e.x_end, m_F, m_got);
        const std::vector<Crossing> want = find_crossings(*e.x_start, *e.x_end, m_F);
        const std::string what = "frame " + std::to_string(e.frame) + " substep " + std::to_string(e.substep);
        ASSERT_EQ(m_got.size(), want.size()) << what;
        for (std::size_t k = 0; k < want.size(); ++k) {
            EXPECT_EQ(m_got[k].kind, want[k].kind) << what;
            EXPECT_EQ(m_got[k].ids, want[k].ids) << what;
            EXPECT_NEAR(m_got[k].t, want[k].t, kCertifiedTimeError + 0x1p-52) << what;
            EXPECT_EQ(m_got[k].t == 0.0, want[k].t == 0.0) << what;
            exact_times += m_got[k].t == want[k].t;
        }
        crossings += want.size();
    }
    const CrossingFinderStats& stats() const { return m_finder.stats(); }
    std::size_t crossings = 0, exact_times = 0;

private:
    const std::vector<Triangle>& m_F;
    CrossingFinder m_finder;
    std::vector<Crossing> m_got;
};

TEST(SimulatedCrossings, FinderAgreesWithFindCrossingsOnCrumpleSqueeze)
{
    const std::filesystem::path file = std::filesystem::path(FIXDEC_SOURCE_DIR) / "cases" / "crumple-squeeze.toml";
    Scene scene = load_scene(file.string());
    scene.oracles.clear();
    Engine engine(scene);
    Judge judge(engine.cloth().triangles);
    engine.set_observer(&judge);
    for (int f = 1; f <= 134 && !testing::Test::HasFailure(); ++f) engine.step_frame();
    const CrossingFinderStats& st = judge.stats();
    std::printf("crossings %zu (times bit for bit %zu); certified %llu, timed exactly %llu, exact %llu, at the end "
                "%llu, at the start %llu; rebuilds %llu of %llu calls\n",
                judge.crossings, judge.exact_times, static_cast<unsigned long long>(st.certified_crossings),
                static_cast<unsigned long long>(st.exact_time_crossings),
                static_cast<unsigned long long>(st.exact_checks), static_cast<unsigned long long>(st.contact_at_end),
                static_cast<unsigned long long>(st.touching_at_start), static_cast<unsigned long long>(st.rebuilds),
                static_cast<unsigned long long>(st.calls));
    EXPECT_GT(judge.crossings, 100u);
    // The crossings of this case are floor contacts (touching at t = 0, landing at t = 1) and
    // crossings within the floor plane or on a floor edge of a face with one corner lifted, which
    // the filter certifies and the exact bisection times (root_time.hpp, the exact check's time).
    EXPECT_GT(st.touching_at_start, 0u);
    EXPECT_GT(st.contact_at_end, 0u);
    EXPECT_GT(st.exact_time_crossings, 0u);
    EXPECT_GT(st.rebuilds, 1u);
    EXPECT_LT(st.rebuilds, st.calls);
}

}  // namespace
}  // namespace fixdec::oracle
