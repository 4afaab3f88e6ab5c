// Every path option is checked before any work: a bad path is an InputError (exit 2) naming the
// option, the path and the reason, never an internal error after the run. An output folder that
// holds an earlier run's outputs is cleared of them first, so two runs never mix; one that holds
// anything else is refused unless --force.
#pragma once

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

namespace fixdec::app {

// The folder will be created: it is not a file, and its nearest existing ancestor is a writable folder.
void check_output_folder(const std::string& option, const std::filesystem::path& dir);
// The file will be written: it is not a folder, and its folder exists and is writable.
void check_output_file(const std::string& option, const std::filesystem::path& file);
// An existing, readable regular file.
void check_input_file(const std::string& option, const std::filesystem::path& file);
// An existing folder.
void check_input_folder(const std::string& option, const std::filesystem::path& dir);

// What a command writes into its output folder (file names as ECMAScript regexes).
struct OutputLayout {
    std::vector<std::string> files;    // removed: e.g. "summary\\.json"
    std::vector<std::string> folders;  // removed with everything in them: e.g. "replay-frame-[0-9]+"
    // Folders whose entries must all match `files_inside` to count as outputs (e.g. meshes/).
    std::vector<std::string> listed_folders;
    std::vector<std::string> files_inside;
};
// `fixdec run`: summary.json, frames.csv, discrepancies.jsonl, meshes/frame_*.obj, replay-frame-N/.
const OutputLayout& run_output_layout();
// `fixdec fuzz`: fuzz.json and failures/.
const OutputLayout& fuzz_output_layout();

// Checks `dir` as an output folder and removes the outputs of an earlier run in it (temporary
// files of an interrupted write included). Throws InputError, removing nothing, when the folder
// holds anything else and `force` is false; with `force` the other files stay.
// `also_written`: other files of this command that may sit in `dir` (a --junit file), counted as
// its outputs.
void prepare_output_folder(const std::string& option, const std::filesystem::path& dir, const OutputLayout& layout,
                           bool force, const std::vector<std::filesystem::path>& also_written = {});

}  // namespace fixdec::app
