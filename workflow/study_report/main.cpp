// SPDX-License-Identifier: MIT
/// study_report: the paper's figures and the table of fitted numbers from the workflow's result
/// files (listed by the manifest the report rule writes), into one directory with index.html.
///   study_report --study NAME --manifest manifest.tsv --parametric RUN.h5 --out DIR
///   study_report --study NAME --manifest manifest.tsv --summary runs.tsv --out DIR   (claims.md alone,
///   from the per-run summary of workflow/scripts/summarize, without the result files)
#include "figures.hpp"
#include "manifest.hpp"
#include "study_data.hpp"
#include "study_page.hpp"

#include "core/run/options.hpp"
#include "core/types.hpp"
#include "core/version.hpp"

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
    std::string studyName, manifestPath, parametricPath, summaryPath, outDir;
    const char* usage = "usage: study_report --study NAME --manifest manifest.tsv --parametric RUN.h5 --out DIR [--help] [--version]\n"
                        "       study_report --study NAME --manifest manifest.tsv --summary runs.tsv --out DIR\n"
                        "         (claims.md alone, from workflow/scripts/summarize's per-run summary, without the result files)\n";
    try {
        for (int a = 1; a < argc; ++a) {
            const std::string arg = argv[a];
            if (arg == "--help" || arg == "-h") {
                std::cout << usage;
                return 0;
            }
            if (arg == "--version") {
                std::cout << "study_report " << core::codeVersion() << "\n";
                return 0;
            }
            if (a + 1 >= argc) throw core::InputError("option '" + arg + "' needs a value (" + usage + ")");
            const std::string value = argv[++a];
            if (arg == "--study") studyName = value;
            else if (arg == "--manifest") manifestPath = value;
            else if (arg == "--parametric") parametricPath = value;
            else if (arg == "--summary") summaryPath = value;
            else if (arg == "--out") outDir = value;
            else throw core::InputError("unknown option '" + arg + "'");
        }
        if (studyName.empty() || manifestPath.empty() || (parametricPath.empty() == summaryPath.empty()) || outDir.empty())
            throw core::InputError(std::string("--study, --manifest, --out and one of --parametric, --summary are needed; ") + usage);
        while (outDir.size() > 1 && outDir.back() == '/') outDir.pop_back();
        core::run::requireOutputDirectory(outDir, "study_report", {"claims.md", "index.html"});

        const auto manifest = study::readManifest(manifestPath);
        if (!summaryPath.empty()) {
            const study::Summary summary(summaryPath);
            const study::StudyData data = study::gatherStudy(manifest, "", &summary);
            const auto claims = study::evaluateClaims(data);
            std::filesystem::create_directories(outDir);
            core::run::markReportDirectory(outDir, "study_report");
            study::writeClaimsMarkdown(claims, data, studyName, outDir + "/claims.md");
            std::cout << "study_report: " << claims.size() << " claims from the summary " << summaryPath << "\n"
                      << "report: " << outDir << "/claims.md\n";
            return 0;
        }
        const study::StudyData data = study::gatherStudy(manifest, parametricPath);
        // Written to DIR.tmp and renamed when complete, so a half-written report never looks done.
        const std::string tmp = outDir + ".tmp";
        std::filesystem::remove_all(tmp);
        std::filesystem::create_directories(tmp);
        core::run::markReportDirectory(tmp, "study_report");
        const auto figures = study::drawFigures(data, tmp);
        const auto claims = study::evaluateClaims(data);
        study::writeClaimsMarkdown(claims, data, studyName, tmp + "/claims.md");
        study::writeStudyPage(data, claims, figures, studyName, tmp, outDir);
        std::filesystem::remove_all(outDir);
        std::filesystem::rename(tmp, outDir);
        std::cout << "study_report: " << figures.size() << " figures, " << data.table.size() << " fitted numbers, "
                  << claims.size() << " claims (claims.md)\n"
                  << "report: " << outDir << "/index.html (table.tsv)\n";
        return 0;
    } catch (const core::InputError& e) {
        std::cerr << "study_report: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "study_report: error: " << e.what() << "\n";
        return 2;
    }
}
