// The Sample-Queries CSV files the project carries (tests/data/ccd_sample_queries), each with the
// kind its folder names, sorted by path: the one list every Sample-Queries test runs over.
#pragma once

#include "oracle/continuous/sample_queries.hpp"
#include "support/data_dir.hpp"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fixdec::test {

struct SampleQueryFile {
    std::filesystem::path path;
    oracle::QueryKind kind;
};

inline std::vector<SampleQueryFile> sample_query_files()
{
    std::vector<SampleQueryFile> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(data_dir() / "ccd_sample_queries")) {
        if (!entry.is_regular_file() || entry.path().extension() != ".csv") continue;
        const std::string dir = entry.path().parent_path().filename().string();
        if (dir == "vertex-face") files.push_back({entry.path(), oracle::QueryKind::vertex_face});
        if (dir == "edge-edge") files.push_back({entry.path(), oracle::QueryKind::edge_edge});
    }
    std::sort(files.begin(), files.end(),
              [](const SampleQueryFile& a, const SampleQueryFile& b) { return a.path < b.path; });
    return files;
}

}  // namespace fixdec::test
