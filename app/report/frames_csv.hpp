// Column means of a `fixdec run` frames.csv (one row per frame, a header naming the columns):
// the per-stage times the report breaks a frame into.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fixdec::app::report {

struct FramesTable {
    std::vector<std::string> columns;     // in file order
    std::map<std::string, double> sums;   // column -> sum over the rows
    int rows = 0;

    bool has(const std::string& column) const { return sums.count(column) > 0; }
    // Mean over the rows; 0 for a missing column or an empty table.
    double mean(const std::string& column) const
    {
        const auto it = sums.find(column);
        return it == sums.end() || rows == 0 ? 0.0 : it->second / rows;
    }
};

namespace detail {
inline std::vector<std::string> split_csv_line(const std::string& line)
{
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}
} // namespace detail

// Throws std::runtime_error naming the file and line when a row has the wrong number of cells
// or a cell is not a finite number: frames.csv is written by run_scene, so this is a bug, not
// bad user input.
inline FramesTable parse_frames_csv(const std::string& text, const std::string& name)
{
    FramesTable t;
    std::stringstream in(text);
    std::string line;
    if (!std::getline(in, line) || line.empty()) throw std::runtime_error(name + ": no header line");
    t.columns = detail::split_csv_line(line);
    for (const auto& c : t.columns) t.sums[c] = 0.0;
    int line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        const auto cells = detail::split_csv_line(line);
        if (cells.size() != t.columns.size())
            throw std::runtime_error(name + ":" + std::to_string(line_no) + ": expected " + std::to_string(t.columns.size()) +
                                     " cells, got " + std::to_string(cells.size()));
        for (std::size_t c = 0; c < cells.size(); ++c) {
            errno = 0;
            char* end = nullptr;
            const double v = std::strtod(cells[c].c_str(), &end);
            if (cells[c].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
                throw std::runtime_error(name + ":" + std::to_string(line_no) + ": column '" + t.columns[c] +
                                         "': not a finite number: '" + cells[c] + "'");
            t.sums[t.columns[c]] += v;
        }
        ++t.rows;
    }
    return t;
}

inline FramesTable read_frames_csv(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error("cannot read " + path);
    std::stringstream ss;
    ss << f.rdbuf();
    return parse_frames_csv(ss.str(), path);
}

} // namespace fixdec::app::report
