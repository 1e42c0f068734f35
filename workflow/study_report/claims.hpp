// SPDX-License-Identifier: MIT
/// The paper's claims, each set against the study's numbers with a statistic and a verdict.
#pragma once

#include "study_data.hpp"

#include <string>
#include <vector>

namespace study {

/// One row of the claims table.
struct Claim {
    std::string claim;     ///< in the paper's words
    std::string paper;     ///< the paper's number or statement
    std::string ours;      ///< our number with its error
    std::string runs;      ///< the runs it comes from
    std::string verdict;   ///< reproduced / refuted / inconclusive
    std::string statistic; ///< the test behind the verdict, with its confidence
};

/// The claims the study can test. A claim whose runs are not in the study gets a row that says
/// so ("inconclusive: not in this study"), so that no claim is silently left out.
std::vector<Claim> evaluateClaims(const StudyData& study);

/// claims.md: the table, one row per claim, with the conventions above it.
void writeClaimsMarkdown(const std::vector<Claim>& claims, const std::string& studyName, const std::string& path);

} // namespace study
