// SPDX-License-Identifier: MIT
/// The paper's claims, each set against the study's numbers with a statistic and a verdict.
#pragma once

#include "study_data.hpp"

#include <cmath>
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
    double pValue = NAN;   ///< of the test that would refute the claim; NaN when nothing was tested
    std::string adjusted;  ///< the verdict after Holm's correction over every tested row
};

/// The claims the study can test. A claim whose runs are not in the study gets a row that says
/// so ("inconclusive: not in this study"), so that no claim is silently left out.
std::vector<Claim> evaluateClaims(const StudyData& study);

/// Holm's step-down correction over every row with a test (a finite pValue): the k-th smallest of
/// m p-values is compared with 0.05/(m − k + 1) until the first that fails. A refutation that does
/// not survive it is "not refuted after Holm"; every other row keeps its verdict in `adjusted`.
void adjustForMultipleTests(std::vector<Claim>& claims);

/// claims.md: the table, one row per claim, with the conventions above it, and below it every probe
/// run of the grid with its linear-response check.
void writeClaimsMarkdown(const std::vector<Claim>& claims, const StudyData& study, const std::string& studyName, const std::string& path);

} // namespace study
