// Column means of a `fixdec run` frames.csv (one row per frame, a header naming the columns):
// the per-stage times the report breaks a frame into. An empty cell is "not measured" (never 0);
// asking for a column the file does not have is an InputError naming the file and the column, so a
// renamed column cannot turn into a column of zeros.
#pragma once

#include "core/types.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fixdec::app::report {

struct FramesTable {
    std::string name;                     // the file, for errors
    std::vector<std::string> columns;     // in file order
    std::map<std::string, double> sums;   // column -> sum over its measured (non-empty) cells
    std::map<std::string, int> measured;  // column -> number of non-empty cells
    int rows = 0;
    // Every cell by row, in column order; nullopt where not measured.
    std::vector<std::vector<std::optional<double>>> cells;

    bool has(const std::string& column) const { return sums.count(column) > 0; }
    // Mean over the measured cells; nullopt when no cell is measured. InputError for a column the
    // file does not have.
    std::optional<double> mean_if_measured(const std::string& column) const;
    // Mean over the measured cells; 0 for a table without rows. InputError for a missing column
    // and for a column whose every cell is "not measured".
    double mean(const std::string& column) const;
    // One column's cells, frame by frame. InputError for a column the file does not have.
    std::vector<std::optional<double>> column(const std::string& name) const;
    // The largest measured cell of a column; nullopt when none is measured.
    std::optional<double> max_of(const std::string& name) const;
};

// Throws std::runtime_error naming the file and line when a row has the wrong number of cells
// or a non-empty cell is not a finite number: frames.csv is written by run_scene, so this is a
// bug, not bad user input.
FramesTable parse_frames_csv(const std::string& text, const std::string& name);

FramesTable read_frames_csv(const std::string& path);

}  // namespace fixdec::app::report
