// SPDX-License-Identifier: MIT
/// flow_curves: fits across shear_md result files — Herschel–Bulkley σ_xy(γ̇), power laws of D_z,
/// χ_z and T_K against γ̇, and the apparent viscosity η = σ_xy/γ̇ with η/T_K^½ ∝ γ̇^(−α).
///   flow_curves --out fits.h5 run1.h5 run2.h5 ...   (at least 4 files with distinct rates)
#include "core/io/h5_file.hpp"
#include "core/io/provenance.hpp"
#include "core/observe/herschel_bulkley.hpp"
#include "core/observe/linear_fit.hpp"
#include "core/run/help_version.hpp"
#include "core/run/options.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Point {
    double rate, sigma, sigmaErr, kineticT, kineticTErr;
    double diffusion = NAN, diffusionErr = NAN, mobility = NAN, mobilityErr = NAN;
};

double scalar(const core::io::H5File& f, const std::string& path)
{
    return f.readDoubles(path).values.at(0);
}

/// Power law y = c x^p by a weighted straight-line fit of log y on log x (σ_log y = σ_y/y).
core::observe::LinearFit powerLaw(const std::vector<Point>& points, double Point::*x, double Point::*y, double Point::*err)
{
    std::vector<double> lx, ly, ls;
    for (const auto& p : points) {
        if (!(p.*y > 0.0) || !std::isfinite(p.*err)) continue;
        lx.push_back(std::log(p.*x));
        ly.push_back(std::log(p.*y));
        ls.push_back(p.*err / p.*y);
    }
    const Eigen::Map<const Eigen::VectorXd> vx(lx.data(), static_cast<Eigen::Index>(lx.size()));
    const Eigen::Map<const Eigen::VectorXd> vy(ly.data(), static_cast<Eigen::Index>(ly.size()));
    const Eigen::Map<const Eigen::VectorXd> vs(ls.data(), static_cast<Eigen::Index>(ls.size()));
    return core::observe::fitLine(vx, vy, vs, -1e300, 1e300);
}

void writeFit(core::io::H5File& out, const std::string& name, const core::observe::LinearFit& fit, const char* what)
{
    const double slope = fit.slope, error = fit.slopeError, chi2 = fit.reducedChiSquare;
    out.writeDataset("/fits/" + name + "/exponent", std::span<const double>(&slope, 1), {}, "1", what);
    out.writeDataset("/fits/" + name + "/exponent_err", std::span<const double>(&error, 1), {}, "1", "standard error");
    out.writeDataset("/fits/" + name + "/reduced_chi2", std::span<const double>(&chi2, 1), {}, "1", "reduced chi^2");
}

} // namespace

int main(int argc, char** argv)
{
    if (core::run::answersHelpOrVersion(argc, argv, "flow_curves",
                                        "flow_curves --out fits.h5 run1.h5 run2.h5 ... (shear_md outputs, >= 4 rates)"))
        return 0;
    std::string outPath;
    std::vector<std::string> inputs;
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "--out") == 0 && a + 1 < argc)
            outPath = argv[++a];
        else
            inputs.emplace_back(argv[a]);
    }
    try {
        if (outPath.empty()) throw core::InputError("--out is missing: give the HDF5 file for the fits");
        core::run::requireOutput(outPath, false);
        if (inputs.size() < 4)
            throw core::InputError("flow_curves needs at least 4 shear_md result files; got " + std::to_string(inputs.size()));
        std::vector<Point> points;
        for (const auto& path : inputs) {
            const auto f = core::io::H5File::openReadOnly(path);
            if (!f.hasObject("/results/sigma_xy") || !f.hasObject("/results/shear_rate"))
                throw core::InputError("'" + path + "' holds no shear_md results (/results/sigma_xy, /results/shear_rate)");
            Point p{scalar(f, "/results/shear_rate"), scalar(f, "/results/sigma_xy"), scalar(f, "/results/sigma_xy_err"),
                    scalar(f, "/results/all/T_K"), scalar(f, "/results/all/T_K_err")};
            if (f.hasObject("/results/large/D_z")) {
                p.diffusion = scalar(f, "/results/large/D_z");
                p.diffusionErr = scalar(f, "/results/large/D_z_err");
            }
            if (f.hasObject("/results/large/chi_z")) {
                p.mobility = scalar(f, "/results/large/chi_z");
                p.mobilityErr = scalar(f, "/results/large/chi_z_err");
            }
            if (!(p.rate > 0.0)) throw core::InputError("'" + path + "' was run without shear (shear_rate = 0)");
            points.push_back(p);
        }
        std::vector<double> rate, sigma, sigmaErr;
        for (const auto& p : points) rate.push_back(p.rate), sigma.push_back(p.sigma), sigmaErr.push_back(p.sigmaErr);
        auto out = core::io::H5File::create(outPath);
        core::io::writeProvenance(out, "flow_curves", 1);
        const auto hb = core::observe::fitHerschelBulkley(rate, sigma, sigmaErr);
        if (hb.failure.empty())
            std::cout << std::setprecision(4) << "Herschel-Bulkley sigma_xy = sigma_0 + A rate^n over " << hb.points << " rates:\n"
                      << "  sigma_0 = " << hb.yieldStress << " +- " << hb.yieldStressError << " Pa, A = " << hb.consistency
                      << " +- " << hb.consistencyError << ", n = " << hb.exponent << " +- " << hb.exponentError
                      << ", chi2_red = " << hb.reducedChiSquare << "\n";
        else
            std::cerr << "flow_curves: Herschel-Bulkley over " << hb.points << " rates: NaN, " << hb.failure << "\n";
        const auto put = [&](const char* name, double v, const char* unit, const char* what) {
            out.writeDataset(std::string("/fits/herschel_bulkley/") + name, std::span<const double>(&v, 1), {}, unit, what);
        };
        put("sigma_0", hb.yieldStress, "Pa", "yield stress");
        put("sigma_0_err", hb.yieldStressError, "Pa", "standard error");
        put("A", hb.consistency, "Pa s^n", "consistency");
        put("A_err", hb.consistencyError, "Pa s^n", "standard error");
        put("n", hb.exponent, "1", "flow exponent");
        put("n_err", hb.exponentError, "1", "standard error");
        put("reduced_chi2", hb.reducedChiSquare, "1", "reduced chi^2");
        if (!hb.failure.empty()) out.setAttribute("/fits/herschel_bulkley/sigma_0", "not_measured_because", hb.failure);
        // Apparent viscosity η = σ/γ̇ and η/T_K^½, whose exponent −α the paper plots.
        std::vector<Point> viscosity = points;
        for (auto& p : viscosity) {
            const double eta = p.sigma / p.rate;
            const double scaled = eta / std::sqrt(p.kineticT);
            const double relative = std::hypot(p.sigmaErr / p.sigma, 0.5 * p.kineticTErr / p.kineticT);
            p.sigma = scaled;
            p.sigmaErr = scaled * relative;
        }
        const auto alpha = powerLaw(viscosity, &Point::rate, &Point::sigma, &Point::sigmaErr);
        const auto tk = powerLaw(points, &Point::rate, &Point::kineticT, &Point::kineticTErr);
        writeFit(out, "eta_over_sqrt_TK", alpha, "exponent of eta/T_K^(1/2) against the shear rate (-alpha)");
        writeFit(out, "T_K", tk, "exponent of T_K against the shear rate");
        std::cout << "  eta/T_K^(1/2) ~ rate^" << alpha.slope << " +- " << alpha.slopeError << "   T_K ~ rate^" << tk.slope
                  << " +- " << tk.slopeError << "\n";
        int withD = 0, withChi = 0;
        for (const auto& p : points) withD += std::isfinite(p.diffusion), withChi += std::isfinite(p.mobility);
        if (withD >= 3) {
            const auto d = powerLaw(points, &Point::rate, &Point::diffusion, &Point::diffusionErr);
            writeFit(out, "D_z", d, "exponent of D_z (large) against the shear rate");
            std::cout << "  D_z ~ rate^" << d.slope << " +- " << d.slopeError;
        }
        if (withChi >= 3) {
            const auto c = powerLaw(points, &Point::rate, &Point::mobility, &Point::mobilityErr);
            writeFit(out, "chi_z", c, "exponent of chi_z (large) against the shear rate");
            std::cout << "  chi_z ~ rate^" << c.slope << " +- " << c.slopeError;
        }
        if (withD >= 3 || withChi >= 3) std::cout << "\n";
        std::vector<std::string> names(inputs.begin(), inputs.end());
        out.writeStrings("/fits/inputs", names, "", "the result files fitted");
        out.setAttribute("/", "complete", static_cast<std::int64_t>(1));
        out.commit();
        std::cout << "output: " << outPath << "\n";
        return 0;
    } catch (const core::InputError& e) {
        std::cerr << "flow_curves: error: " << e.what() << "\n";
        return 2;
    }
}
