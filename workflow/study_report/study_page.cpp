// SPDX-License-Identifier: MIT
/// The study's HTML page and its table of fitted numbers.
#include "study_page.hpp"

#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace study {

namespace {

std::string escape(const std::string& text)
{
    std::string out;
    for (char c : text) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else out += c;
    }
    return out;
}

/// Numbers as in the HDF5 files, to 10 significant digits (NaN stays "nan": a test looks for it).
std::string number(double x)
{
    std::ostringstream s;
    s << std::setprecision(10) << x;
    return s.str();
}

/// The verdicts of `claims` (each up to its first ':', "inconclusive: not in this study" counting as
/// "inconclusive") with their counts, in the order they first appear.
std::vector<std::pair<std::string, int>> tallyVerdicts(const std::vector<Claim>& claims)
{
    std::vector<std::pair<std::string, int>> tally;
    for (const Claim& c : claims) {
        const std::string verdict = c.verdict.substr(0, c.verdict.find(':'));
        const auto it = std::find_if(tally.begin(), tally.end(), [&](const auto& t) { return t.first == verdict; });
        if (it == tally.end()) tally.emplace_back(verdict, 1);
        else ++it->second;
    }
    return tally;
}

} // namespace

void writeStudyPage(const StudyData& s, const std::vector<Claim>& claims, const std::vector<Figure>& figures,
                    const std::string& studyName, const std::string& dir, const std::string& finalDir)
{
    std::ofstream tsv(dir + "/table.tsv");
    if (!tsv) throw core::InputError("cannot write '" + dir + "/table.tsv'");
    tsv << "quantity\tfriction\tphi\trate\tspecies\tvalue\terror\tunit\tsource\n";
    for (const Fitted& row : s.table)
        tsv << row.quantity << "\t" << row.friction << "\t" << row.phi << "\t" << row.rate << "\t" << row.species << "\t"
            << number(row.number.value) << "\t" << number(row.number.error) << "\t" << row.number.unit << "\t" << row.number.source << "\n";

    std::ofstream html(dir + "/index.html");
    if (!html) throw core::InputError("cannot write '" + dir + "/index.html'");
    html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>grantherm study " << escape(studyName)
         << "</title>\n<style>body{font-family:sans-serif;max-width:1000px;margin:auto} img{max-width:100%} "
            "table{border-collapse:collapse;font-size:90%} td,th{border:1px solid #ccc;padding:2px 6px} td.n{text-align:right} "
            "figure.lead{margin:0.5em 0} figure.lead img{max-height:55vh}</style>"
            "</head><body>\n<h1>grantherm study <code>" << escape(studyName) << "</code></h1>\n"
         << "<p>Every figure and number below is read from the study's result files (workflow/Snakefile); "
            "rates are the paper's r (I = 10 r) and probe forces are in units of P d<sub>L</sub><sup>2</sup>. "
            "Errors are standard errors as the programs report them. The table is also <a href=\"table.tsv\">table.tsv</a>; "
            "the figures' data and script are beside them (<code>gnuplot figures.gp</code>).</p>\n";
    // The first screen (1280x800 px, clients.report_in_browser): the verdicts and the first
    // figure, then the claims table that gives each verdict with its test.
    html << "<p class=\"verdict\" id=\"verdict\">";
    if (claims.empty()) {
        html << "This study tests none of the paper's claims.";
    } else {
        html << "The paper's " << claims.size() << " claims, as this study finds them:";
        const char* separator = " ";
        for (const auto& [verdict, count] : tallyVerdicts(claims)) {
            html << separator << "<b>" << count << " " << escape(verdict) << "</b>";
            separator = ", ";
        }
        html << " (each with its test in <a href=\"#claims\">the table below</a>).";
    }
    html << "</p>\n";
    if (!figures.empty()) {
        const Figure& f = figures.front();
        html << "<figure class=\"lead\"><img src=\"" << f.name << ".png\" alt=\"" << escape(f.name) << "\"><figcaption>"
             << escape(f.caption) << " (<a href=\"#" << f.name << "\">with the other figures</a>)</figcaption></figure>\n";
    }
    html << "<h2 id=\"claims\">What the paper claims and what we find</h2>\n<p>Each verdict is a test at 95% confidence, named in its row; "
            "a number with a relative error above 50% decides nothing. Also <a href=\"claims.md\">claims.md</a>.</p>\n<table>\n"
            "<tr><th>claim</th><th>paper</th><th>ours</th><th>runs</th><th>verdict</th><th>statistic</th></tr>\n";
    for (const Claim& c : claims)
        html << "<tr><td>" << escape(c.claim) << "</td><td>" << escape(c.paper) << "</td><td>" << escape(c.ours) << "</td><td>"
             << escape(c.runs) << "</td><td class=\"verdict\"><b>" << escape(c.verdict) << "</b></td><td>" << escape(c.statistic) << "</td></tr>\n";
    html << "</table>\n<h2>Figures</h2>\n<ul>\n";
    for (const Figure& f : figures) html << "<li><a href=\"#" << f.name << "\">" << f.name << "</a></li>\n";
    html << "</ul>\n";
    for (const Figure& f : figures)
        html << "<h3 id=\"" << f.name << "\">" << f.name << "</h3>\n<p><img src=\"" << f.name << ".png\" alt=\"" << escape(f.name)
             << "\"></p>\n<p>" << escape(f.caption) << " (<a href=\"" << f.name << ".svg\">SVG</a>)</p>\n";
    html << "<h2>Ergodicity test (compare)</h2>\n<ul>\n";
    for (const Ergodicity& e : s.ergodicity) {
        const std::string link =
            std::filesystem::relative(std::filesystem::absolute(e.directory), std::filesystem::absolute(finalDir)).string();
        html << "<li>emulsion r = " << e.rate << ": <a href=\"" << link << "/index.html\">ergodicity report</a> — X_E = "
             << number(e.compactivity.value) << " ± " << number(e.compactivity.error) << " J, T_eff = " << number(e.effective.value)
             << " ± " << number(e.effective.error) << " J, X_E/T_eff = " << number(e.ratio.value) << " ± " << number(e.ratio.error)
             << ", verdict <b>" << escape(e.verdict) << "</b></li>\n";
    }
    html << "</ul>\n<h2>Fitted numbers</h2>\n<table>\n<tr><th>quantity</th><th>friction</th><th>φ</th><th>r</th><th>species</th>"
            "<th>value</th><th>error</th><th>unit</th><th>source</th></tr>\n";
    for (const Fitted& row : s.table)
        html << "<tr><td>" << escape(row.quantity) << "</td><td>" << row.friction << "</td><td>" << row.phi << "</td><td>" << row.rate
             << "</td><td>" << row.species << "</td><td class=\"n\">" << number(row.number.value) << "</td><td class=\"n\">"
             << number(row.number.error) << "</td><td>" << escape(row.number.unit) << "</td><td><code>" << escape(row.number.source)
             << "</code></td></tr>\n";
    html << "</table>\n</body></html>\n";
}

} // namespace study
