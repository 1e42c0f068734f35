// SPDX-License-Identifier: MIT
/// The study's figures: gnuplot data files and one script, run for PNG and SVG (as compare does).
#pragma once

#include "study_data.hpp"

#include <string>
#include <vector>

namespace study {

/// A drawn figure: `name`.png and `name`.svg in the report directory, with what it shows.
struct Figure {
    std::string name, caption;
};

/// Writes the data files and figures.gp into `dir` and runs gnuplot there.
/// @throws core::InputError when gnuplot fails (its log quoted)
std::vector<Figure> drawFigures(const StudyData& study, const std::string& dir);

} // namespace study
