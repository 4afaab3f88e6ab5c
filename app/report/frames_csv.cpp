#include "app/report/frames_csv.hpp"

#include "core/types.hpp"
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fixdec::app::report {

std::optional<double> FramesTable::mean_if_measured(const std::string& column) const
{
    const auto it = sums.find(column);
    if (it == sums.end())
        throw InputError(name + ": no column '" + column + "' (frames.csv written by another fixdec version?)");
    const int n = measured.at(column);
    if (n == 0) return std::nullopt;
    return it->second / n;
}

double FramesTable::mean(const std::string& column) const
{
    const auto m = mean_if_measured(column);
    if (m) return *m;
    if (rows == 0) return 0.0;
    throw InputError(name + ": column '" + column + "' is not measured in any row");
}

std::vector<std::optional<double>> FramesTable::column(const std::string& name) const
{
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end())
        throw InputError(this->name + ": no column '" + name + "' (frames.csv written by another fixdec version?)");
    const auto k = static_cast<std::size_t>(it - columns.begin());
    std::vector<std::optional<double>> out;
    out.reserve(cells.size());
    for (const auto& row : cells) out.push_back(row[k]);
    return out;
}

std::optional<double> FramesTable::max_of(const std::string& name) const
{
    std::optional<double> m;
    for (const auto& v : column(name))
        if (v && (!m || *v > *m)) m = v;
    return m;
}

namespace {
std::vector<std::string> split_csv_line(const std::string& line)
{
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}
}  // namespace

FramesTable parse_frames_csv(const std::string& text, const std::string& name)
{
    FramesTable t;
    t.name = name;
    std::stringstream in(text);
    std::string line;
    if (!std::getline(in, line) || line.empty()) throw std::runtime_error(name + ": no header line");
    t.columns = split_csv_line(line);
    for (const auto& c : t.columns) {
        if (t.sums.count(c)) throw std::runtime_error(name + ":1: column '" + c + "' appears twice");
        t.sums[c] = 0.0;
        t.measured[c] = 0;
    }
    int line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        const auto cells = split_csv_line(line);
        if (cells.size() != t.columns.size())
            throw std::runtime_error(name + ":" + std::to_string(line_no) + ": expected " +
                                     std::to_string(t.columns.size()) + " cells, got " + std::to_string(cells.size()));
        auto& row = t.cells.emplace_back(cells.size());
        for (std::size_t c = 0; c < cells.size(); ++c) {
            if (cells[c].empty()) continue;  // not measured in this frame
            errno = 0;
            char* end = nullptr;
            const double v = std::strtod(cells[c].c_str(), &end);
            if (*end != '\0' || errno == ERANGE || !std::isfinite(v))
                throw std::runtime_error(name + ":" + std::to_string(line_no) + ": column '" + t.columns[c] +
                                         "': not a finite number: '" + cells[c] + "'");
            row[c] = v;
            t.sums[t.columns[c]] += v;
            ++t.measured[t.columns[c]];
        }
        ++t.rows;
    }
    return t;
}

FramesTable read_frames_csv(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error("cannot read " + path);
    std::stringstream ss;
    ss << f.rdbuf();
    return parse_frames_csv(ss.str(), path);
}

}  // namespace fixdec::app::report
