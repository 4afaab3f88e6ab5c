// `fixdec fuzz`: fuzzed crumpling campaigns (app/fuzz_campaign.hpp).
#include "app/commands.hpp"
#include "app/fuzz_campaign.hpp"
#include "app/path_checks.hpp"
#include "oracle/discrepancy.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace fixdec::app {

namespace {
struct FuzzArgs {
    std::uint64_t seed = 1;
    std::uint64_t cases = 100;
    std::string out;
    int jobs = 1;
    double time_budget = 0.0;
    std::string shard = "0/1";
    std::vector<std::string> merge;
    std::string junit;
    int shrink = 24;
    std::string profile = std::string(name_of(FuzzProfile::standard));
    std::string responses;  // empty: every registered response
    std::string fail_on = "penetration,missed_contact,crossing,non_finite,internal_error";
    bool force = false;
};

// The kinds --fail-on accepts: every discrepancy kind, plus internal_error (a case that threw).
std::vector<std::string> fail_on_kinds()
{
    std::vector<std::string> v;
    for (const std::string_view name : enum_names<oracle::DiscrepancyKind>()) v.emplace_back(name);
    v.emplace_back("internal_error");
    return v;
}

std::string fail_on_text()
{
    std::string t;
    for (const auto& v : fail_on_kinds()) t += (t.empty() ? "" : ", ") + v;
    return t;
}

// Exact names only (no case folding): a misspelt kind is exit 2, never a gate that is off. `none`
// alone: no kind fails the campaign (exit 0 whatever it finds).
std::vector<std::string> parse_fail_on(const std::string& list)
{
    if (list == "none") return {};
    const std::vector<std::string> valid = fail_on_kinds();
    const std::string valid_text = fail_on_text() + "; or none alone";
    if (!list.empty() && list.back() == ',')
        throw InputError("--fail-on: empty kind after the last ',' (valid: " + valid_text + ")");
    std::vector<std::string> out;
    std::stringstream kinds(list);
    std::string k;
    while (std::getline(kinds, k, ',')) {
        if (std::find(valid.begin(), valid.end(), k) == valid.end())
            throw InputError("--fail-on: unknown kind '" + k + "' (valid: " + valid_text + ")");
        out.push_back(k);
    }
    if (out.empty()) throw InputError("--fail-on: expected at least one kind (valid: " + valid_text + ")");
    return out;
}

int run(const FuzzArgs& a)
{
    const std::vector<std::string> fail_kinds = parse_fail_on(a.fail_on);
    FuzzGenerator generator;
    const auto profile = enum_from_name<FuzzProfile>(a.profile);
    if (!profile)
        throw InputError("--profile: expected " + enum_names_text<FuzzProfile>() + ", got '" + a.profile + "'");
    generator.profile = *profile;
    if (!a.responses.empty()) generator.responses = parse_fuzz_responses(a.responses);
    for (const auto& d : a.merge) check_input_folder("--merge", d);
    if (!a.junit.empty()) check_output_file("--junit", a.junit);
    prepare_output_folder("--out", a.out, fuzz_output_layout(), a.force,
                          a.junit.empty() ? std::vector<std::filesystem::path>{}
                                          : std::vector<std::filesystem::path>{a.junit});
    FuzzSummary s;
    if (!a.merge.empty()) {
        std::vector<std::filesystem::path> dirs(a.merge.begin(), a.merge.end());
        s = merge_fuzz_results(dirs, a.out);
    } else {
        FuzzOptions o;
        o.seed = a.seed;
        o.cases = a.cases;
        o.jobs = a.jobs;
        o.time_budget_s = a.time_budget;
        o.out_dir = a.out;
        o.junit = a.junit;
        o.max_shrink_trials = a.shrink;
        o.generator = generator;
        o.progress = ::isatty(STDERR_FILENO);
        unsigned long long i = 0, n = 0;
        char tail = 0;
        if (std::sscanf(a.shard.c_str(), "%llu/%llu%c", &i, &n, &tail) != 2 || n == 0 || i >= n)
            throw InputError("--shard: expected i/n with 0 <= i < n, got '" + a.shard + "'");
        o.shard = i;
        o.shards = n;
        s = run_fuzz_campaign(o);
    }
    std::printf("fixdec fuzz: %llu cases in %.1f s (%.1f cases/min), %llu failures\n",
                static_cast<unsigned long long>(s.cases_run), s.wall_s,
                s.wall_s > 0 ? 60.0 * s.cases_run / s.wall_s : 0.0, static_cast<unsigned long long>(s.failures));
    bool fail = false;
    for (const auto& [kind, count] : s.failures_by_kind) {
        std::printf("  %s: %llu\n", kind.c_str(), static_cast<unsigned long long>(count));
        if (std::find(fail_kinds.begin(), fail_kinds.end(), kind) != fail_kinds.end()) fail = true;
    }
    for (const auto& [response, count] : s.failures_by_response)
        std::printf("  response %s: %llu failures in %llu cases\n", response.c_str(),
                    static_cast<unsigned long long>(count),
                    static_cast<unsigned long long>(
                        s.cases_by_response.count(response) ? s.cases_by_response.at(response) : 0));
    std::printf("  summary: %s/fuzz.json\n", a.out.c_str());
    return fail ? 1 : 0;
}
}  // namespace

void register_fuzz(CLI::App& root, CommandAction& action)
{
    auto a = std::make_shared<FuzzArgs>();
    auto* cmd =
        root.add_subcommand("fuzz", "Fuzzed crumpling campaign: random scenes under the oracles; failing cases are\n"
                                    "minimised into DIR/failures/case-N/ with a replay script. Exit 1 on failures.");
    cmd->add_option("--seed", a->seed, "Campaign seed (same seed, same cases on any machine)")->capture_default_str();
    cmd->add_option("--cases", a->cases, "Number of cases in the whole campaign")
        ->check(CLI::Range(1ull, 100000000ull))
        ->capture_default_str();
    cmd->add_option("--out", a->out,
                    "Output folder (created if missing). An earlier campaign's fuzz.json and failures/ in it are "
                    "removed first; a folder holding other files is refused unless --force")
        ->required();
    cmd->add_flag("--force", a->force, "Write into an --out folder that holds files fixdec did not write");
    cmd->add_option("--jobs", a->jobs, "Parallel workers")->check(CLI::Range(1, 256))->capture_default_str();
    cmd->add_option("--time-budget", a->time_budget, "Stop starting new cases after SEC seconds (0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--shard", a->shard, "Run the cases c with c % n == i (i/n), for job arrays")
        ->capture_default_str();
    cmd->add_option("--merge", a->merge, "Join the fuzz.json of these shard folders into --out")->expected(1, -1);
    cmd->add_option("--junit", a->junit, "Write JUnit XML to FILE (its folder must exist): a testcase per fuzz case");
    cmd->add_option("--max-shrink-trials", a->shrink, "Runs allowed for minimising one failure")
        ->check(CLI::Range(0, 10000))
        ->capture_default_str();
    cmd->add_option("--profile", a->profile,
                    "Scene ranges: standard (grid 6..18 a side, 10..40 frames) or deep (grid 16..64 a side, "
                    "40..300 frames); one of " +
                        enum_names_text<FuzzProfile>())
        ->capture_default_str();
    cmd->add_option("--responses", a->responses,
                    "Self-collision responses the cases pick from (comma-separated, from " +
                        enum_names_text<Response>(", ") +
                        "; default: all). ccd and proximity cases are judged by the continuous oracle too")
        ->capture_default_str();
    cmd->add_option("--fail-on", a->fail_on,
                    "Failure kinds that make the exit code 1 (comma-separated exact names, from " + fail_on_text() +
                        "; none alone: never; an unknown one is exit 2)")
        ->capture_default_str();
    cmd->callback([a, &action] { action = [a] { return run(*a); }; });
}

}  // namespace fixdec::app
