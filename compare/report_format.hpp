// SPDX-License-Identifier: MIT
/// The formatting the report's pages share: numbers for JSON and text, and tables as Markdown or HTML.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace compare {

/// An output file, or InputError naming it.
std::ofstream openOut(const std::string& path);
/// A JSON number; a non-finite one as null (JSON has no NaN).
std::string number(double x);
/// A JSON string.
std::string quoted(const std::string& s);
/// "x ± e" with 4 and 2 significant digits.
std::string withError(double x, double e);
/// x with `digits` significant digits; "—" when not finite.
std::string show(double x, int digits = 4);
/// "[lo, hi]".
std::string interval(double lo, double hi);

/// A table written as Markdown or as an HTML <table>.
class Table {
public:
    explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
    void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    std::string text(bool html) const;

private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

} // namespace compare
