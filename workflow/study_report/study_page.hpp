// SPDX-License-Identifier: MIT
/// The study report: index.html linking every figure and ergodicity report, and table.tsv with
/// every fitted number, its error, unit and the file:dataset it was read from.
#pragma once

#include "claims.hpp"
#include "figures.hpp"
#include "study_data.hpp"

#include <string>
#include <vector>

namespace study {

/// Writes `dir`/index.html (the claims table first) and `dir`/table.tsv; `finalDir` is where
/// `dir` will be renamed to (for relative links to the compare reports).
void writeStudyPage(const StudyData& study, const std::vector<Claim>& claims, const std::vector<Figure>& figures,
                    const std::string& studyName, const std::string& dir, const std::string& finalDir);

} // namespace study
