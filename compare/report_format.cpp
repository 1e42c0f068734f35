// SPDX-License-Identifier: MIT
/// The report's number formats and tables.
#include "report_format.hpp"

#include "core/types.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace compare {

std::ofstream openOut(const std::string& path)
{
    std::ofstream out(path);
    if (!out) throw core::InputError("cannot write " + path);
    out << std::setprecision(10);
    return out;
}

// JSON has no NaN: a non-finite number is written as null.
std::string number(double x)
{
    if (!std::isfinite(x)) return "null";
    std::ostringstream s;
    s << std::setprecision(12) << x;
    return s.str();
}

std::string quoted(const std::string& s)
{
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}

std::string withError(double x, double e)
{
    std::ostringstream s;
    s << std::setprecision(4) << x << " ± " << std::setprecision(2) << e;
    return s.str();
}

std::string Table::text(bool html) const
{
    std::ostringstream t;
    if (html) {
        t << "<table>\n<tr>";
        for (const auto& h : header_) t << "<th>" << h << "</th>";
        t << "</tr>\n";
        for (const auto& r : rows_) {
            t << "<tr>";
            for (const auto& cell : r) t << "<td>" << cell << "</td>";
            t << "</tr>\n";
        }
        t << "</table>\n";
        return t.str();
    }
    t << "|";
    for (const auto& h : header_) t << " " << h << " |";
    t << "\n|";
    for (std::size_t k = 0; k < header_.size(); ++k) t << "---|";
    t << "\n";
    for (const auto& r : rows_) {
        t << "|";
        for (const auto& cell : r) t << " " << cell << " |";
        t << "\n";
    }
    return t.str() + "\n";
}

std::string show(double x, int digits)
{
    if (!std::isfinite(x)) return "—";
    std::ostringstream s;
    s << std::setprecision(digits) << x;
    return s.str();
}

std::string interval(double lo, double hi)
{
    std::ostringstream s;
    s << "[" << show(lo) << ", " << show(hi) << "]";
    return s.str();
}

} // namespace compare
