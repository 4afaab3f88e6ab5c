// The command that reproduces a run up to one frame, as printed in discrepancies.jsonl, JUnit
// bodies and fuzz failures. It runs as printed (`sh -c LINE`): the binary by absolute path, the
// scene by absolute path, each option once, `--frames` set to the discrepancy's frame and its own
// output folder (`<out>/replay-frame-N`, never the folder being investigated); no `--junit` and no
// `--baseline`, so a replay overwrites nothing of the run it came from.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace fixdec::app {

// The binary a replay calls: $FIXDEC when set and not empty (for a build that is moved or
// installed elsewhere), else the running executable (/proc/self/exe). Always absolute.
std::filesystem::path fixdec_executable();

// POSIX shell quoting: the word as is when it holds only safe characters, else in single quotes.
std::string shell_quote(const std::string& word);

struct ReplayCommand {
    std::filesystem::path binary;   // empty: fixdec_executable()
    std::filesystem::path scene;    // made absolute
    std::filesystem::path out_dir;  // the run's --out; a replay writes into out_dir/replay-frame-N
    // Options that shape the simulation, the oracles or the gate, in command-line order, each once:
    // {"--broadphase", "grid"}; a flag has an empty value. Never --frames, --out, --junit, --baseline.
    std::vector<std::pair<std::string, std::string>> options;
};

// The replay folder of a frame: out_dir/replay-frame-N.
std::filesystem::path replay_dir(const std::filesystem::path& out_dir, int frame);

// `/abs/fixdec run /abs/scene.toml --frames N --out /abs/out/replay-frame-N [options...]`.
std::string replay_line(const ReplayCommand& command, int frame);

}  // namespace fixdec::app
