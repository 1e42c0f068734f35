// SPDX-License-Identifier: MIT
/// anneal_ladder: E_final(T*) and E_inherent(T*) from the leaves of edwards_anneal outputs, grouped
/// by T*, with the standard errors from the independent paths (seeds) of each group.
#include "core/io/h5_file.hpp"
#include "core/run/help_version.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    const char* usage = "anneal_ladder FILE.h5 [FILE.h5 ...]\n"
                        "  per T*: leaves, mean E_final/(N unit) and E_inherent/(N unit), each +- the standard error over\n"
                        "  the leaves, minima, quasi-stationary end states, max E_J/E, the smallest T_aux/unit below which a leaf's E stays within 1e-3";
    if (core::run::answersHelpOrVersion(argc, argv, "anneal_ladder", usage)) return 0;
    if (argc < 2) {
        std::cerr << "usage: " << usage << "\n";
        return 2;
    }
    struct Group {
        std::vector<double> energy;
        std::vector<double> inherent;
        int minima = 0;
        int quasiStationary = 0;
        double worstJammed = 0.0;
        double settled = 0.0; // the smallest T_aux at which a leaf's E settled to 1e-3 [unit]
    };
    std::map<double, Group> groups; // keyed by T*/unit, rounded to 6 digits
    try {
        for (int a = 1; a < argc; ++a) {
            const core::io::H5File f = core::io::H5File::openReadOnly(argv[a]);
            const double unit = f.doubleAttribute("/paths", "temperature_unit");
            const auto n = static_cast<double>(f.intAttribute("/prepared", "particles"));
            for (const std::string& name : f.childNames("/results/paths")) {
                const std::string r = "/results/paths/" + name + "/";
                if (f.intAttribute("/results/paths/" + name, "leaf") != 1) continue;
                const auto value = [&](const char* q) { return f.readDoubles(r + q).values.at(0); };
                const double t = value("T_star") / unit;
                const double key = std::stod([&] { std::ostringstream s; s << std::setprecision(6) << t; return s.str(); }());
                Group& g = groups[key];
                g.energy.push_back(value("E_final") / (n * unit));
                g.inherent.push_back(value("E_inherent") / (n * unit));
                g.minima += value("is_minimum") > 0.5 ? 1 : 0;
                g.quasiStationary += value("is_quasi_stationary") > 0.5 ? 1 : 0;
                if (f.hasObject(r + "T_aux_settled"))
                    g.settled = g.energy.size() == 1 ? value("T_aux_settled") / unit : std::min(g.settled, value("T_aux_settled") / unit);
                g.worstJammed = std::max(g.worstJammed, value("E_jammed_final") / value("E_final"));
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "anneal_ladder: error: " << e.what() << "\n";
        return 2;
    }
    // Mean and standard error over the leaves of one T*.
    const auto meanAndError = [](const std::vector<double>& v) {
        const double k = static_cast<double>(v.size());
        double m = 0.0, q = 0.0;
        for (double e : v) m += e / k;
        for (double e : v) q += (e - m) * (e - m);
        return std::pair{m, v.size() > 1 ? std::sqrt(q / (k - 1.0) / k) : NAN};
    };
    std::cout << "# T*/unit  leaves  E_final/(N unit)  std_err  E_inherent/(N unit)  std_err  minima  quasi-stationary  max(E_J/E)  T_aux_settled/unit\n";
    for (const auto& [t, g] : groups) {
        const auto [m, se] = meanAndError(g.energy);
        const auto [mi, sei] = meanAndError(g.inherent);
        std::cout << std::setprecision(4) << t << "  " << g.energy.size() << "  " << std::setprecision(8) << m << "  "
                  << std::setprecision(3) << se << "  " << std::setprecision(8) << mi << "  " << std::setprecision(3) << sei << "  "
                  << g.minima << "/" << g.energy.size() << "  " << g.quasiStationary << "/" << g.energy.size() << "  " << g.worstJammed << "  " << g.settled << "\n";
    }
    return 0;
}
