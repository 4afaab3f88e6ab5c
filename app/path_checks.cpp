#include "app/path_checks.hpp"

#include "core/types.hpp"

#include <unistd.h>

namespace fixdec::app {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& option, const fs::path& p, const std::string& reason)
{
    throw InputError(option + " " + p.string() + ": " + reason);
}

bool writable(const fs::path& dir) { return ::access(dir.c_str(), W_OK | X_OK) == 0; }

// Temporary names of a staged or atomic write (run_job.cpp, core/io/atomic_file.cpp).
const std::string kTemporary = "(\\.partial|\\.tmp\\.[0-9]+)?";

bool matches_any(const std::string& name, const std::vector<std::string>& patterns, const std::string& suffix)
{
    for (const auto& p : patterns)
        if (std::regex_match(name, std::regex(p + suffix))) return true;
    return false;
}

}  // namespace

void check_output_folder(const std::string& option, const fs::path& dir)
{
    std::error_code ec;
    const auto st = fs::status(dir, ec);
    if (fs::exists(st)) {
        if (!fs::is_directory(st)) refuse(option, dir, "names a file, not a folder");
        if (!writable(dir)) refuse(option, dir, "the folder is not writable");
        return;
    }
    fs::path up = fs::absolute(dir).parent_path();
    while (!up.empty() && !fs::exists(up, ec) && up != up.root_path()) up = up.parent_path();
    if (!fs::is_directory(up, ec)) refuse(option, dir, "cannot be created: " + up.string() + " is not a folder");
    if (!writable(up)) refuse(option, dir, "cannot be created: " + up.string() + " is not writable");
}

void check_output_file(const std::string& option, const fs::path& file)
{
    std::error_code ec;
    if (fs::is_directory(file, ec)) refuse(option, file, "names a folder, not a file");
    const fs::path parent = fs::absolute(file).parent_path();
    if (!fs::exists(parent, ec)) refuse(option, file, "the folder " + parent.string() + " does not exist");
    if (!fs::is_directory(parent, ec)) refuse(option, file, parent.string() + " is not a folder");
    if (!writable(parent)) refuse(option, file, "the folder " + parent.string() + " is not writable");
    if (fs::exists(file, ec) && ::access(file.c_str(), W_OK) != 0) refuse(option, file, "the file is not writable");
}

void check_input_file(const std::string& option, const fs::path& file)
{
    std::error_code ec;
    if (!fs::exists(file, ec)) refuse(option, file, "does not exist");
    if (fs::is_directory(file, ec)) refuse(option, file, "names a folder, not a file");
    if (::access(file.c_str(), R_OK) != 0) refuse(option, file, "cannot be read (permission denied)");
}

void check_input_folder(const std::string& option, const fs::path& dir)
{
    std::error_code ec;
    if (!fs::exists(dir, ec)) refuse(option, dir, "does not exist");
    if (!fs::is_directory(dir, ec)) refuse(option, dir, "names a file, not a folder");
}

const OutputLayout& run_output_layout()
{
    static const OutputLayout layout{{"summary\\.json", "frames\\.csv", "discrepancies\\.jsonl"},
                                     {"replay-frame-[0-9]+"},
                                     {"meshes"},
                                     {"frame_[0-9]+\\.obj"}};
    return layout;
}

const OutputLayout& fuzz_output_layout()
{
    static const OutputLayout layout{{"fuzz\\.json"}, {"failures"}, {}, {}};
    return layout;
}

void prepare_output_folder(const std::string& option, const fs::path& dir, const OutputLayout& layout, bool force,
                           const std::vector<fs::path>& also_written)
{
    check_output_folder(option, dir);
    std::error_code ec;
    if (!fs::exists(dir, ec)) return;
    std::vector<fs::path> outputs;
    std::vector<fs::path> foreign;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        bool written = false;
        for (const auto& w : also_written)
            if (fs::equivalent(w, e.path(), ec)) written = true;
        if (written) continue;  // overwritten by this run, not removed before it
        if (e.is_directory() && matches_any(name, layout.folders, "")) {
            outputs.push_back(e.path());
        } else if (e.is_directory() && matches_any(name, layout.listed_folders, "")) {
            bool all_outputs = true;
            for (const auto& inner : fs::directory_iterator(e.path()))
                if (!inner.is_regular_file() ||
                    !matches_any(inner.path().filename().string(), layout.files_inside, kTemporary))
                    all_outputs = false;
            (all_outputs ? outputs : foreign).push_back(e.path());
        } else if (e.is_regular_file() && matches_any(name, layout.files, kTemporary)) {
            outputs.push_back(e.path());
        } else {
            foreign.push_back(e.path());
        }
    }
    if (!foreign.empty() && !force)
        refuse(option, dir,
               "holds " + std::to_string(foreign.size()) + " entr" + (foreign.size() == 1 ? "y" : "ies") +
                   " that fixdec did not write (e.g. " + foreign.front().filename().string() +
                   "); choose another folder, or pass --force to write beside them (an earlier run's outputs are "
                   "removed either way)");
    for (const auto& p : outputs) {
        fs::remove_all(p, ec);
        if (ec) refuse(option, dir, "cannot remove the earlier run's " + p.filename().string() + ": " + ec.message());
    }
}

}  // namespace fixdec::app
