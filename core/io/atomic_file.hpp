// Output files are written atomically: the content goes to a temporary file beside the target,
// which is then renamed over it, so an interrupted run never leaves a corrupt summary.
#pragma once

#include <filesystem>
#include <string_view>

namespace fixdec {

// Throws std::runtime_error (with the path and the OS reason) when the file cannot be written.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace fixdec
