// SPDX-License-Identifier: MIT
/// E_final(T*) from ladder leaves (mean ± SE over seeds), its GSL interpolant and its inversion.
#include "compactivity.hpp"

#include "core/types.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace compare {

std::vector<LadderPoint> groupByTemperature(std::span<const Leaf> leaves)
{
    std::vector<Leaf> sorted(leaves.begin(), leaves.end());
    std::sort(sorted.begin(), sorted.end(), [](const Leaf& a, const Leaf& b) { return a.tStar < b.tStar; });
    std::vector<LadderPoint> ladder;
    for (const Leaf& l : sorted) {
        if (ladder.empty() || std::abs(l.tStar - ladder.back().tStar) > 1e-6 * ladder.back().tStar)
            ladder.push_back({l.tStar, 0.0, 0.0, {}});
        ladder.back().energies.push_back(l.energyFinal);
    }
    for (LadderPoint& p : ladder) {
        const auto k = static_cast<double>(p.energies.size());
        double m = 0.0;
        for (double e : p.energies) m += e / k;
        double q = 0.0;
        for (double e : p.energies) q += (e - m) * (e - m);
        p.energyMean = m;
        p.energyError = p.energies.size() > 1 ? std::sqrt(q / (k - 1.0) / k) : std::nan("");
    }
    return ladder;
}

namespace {

bool strictlyMonotonic(const std::vector<double>& y)
{
    bool up = true, down = true;
    for (std::size_t i = 1; i < y.size(); ++i) {
        up = up && y[i] > y[i - 1];
        down = down && y[i] < y[i - 1];
    }
    return up || down;
}

// GSL objects are short-lived here: one evaluation context per call keeps the class copyable.
struct InterpDeleter {
    void operator()(gsl_interp* p) const { gsl_interp_free(p); }
};

} // namespace

EnergyCurve::EnergyCurve(std::vector<double> tStar, std::vector<double> energy)
    : tStar_(std::move(tStar)), energy_(std::move(energy))
{
    if (tStar_.size() != energy_.size() || tStar_.size() < 2)
        throw core::InputError("E_final(T*) needs at least 2 distinct T* values, got " + std::to_string(tStar_.size()));
    for (std::size_t i = 0; i < tStar_.size(); ++i) {
        if (!(tStar_[i] > 0.0) || (i > 0 && !(tStar_[i] > tStar_[i - 1])))
            throw core::InputError("E_final(T*): T* must be positive and strictly increasing");
        if (!std::isfinite(energy_[i])) throw core::InputError("E_final(T*): a non-finite E_final");
        logTStar_.push_back(std::log(tStar_[i]));
    }
    steffen_ = tStar_.size() >= 3 && strictlyMonotonic(energy_);
}

double EnergyCurve::operator()(double tStar) const
{
    const double x = std::clamp(std::log(tStar), logTStar_.front(), logTStar_.back());
    const gsl_interp_type* type = steffen_ ? gsl_interp_steffen : gsl_interp_linear;
    std::unique_ptr<gsl_interp, InterpDeleter> interp(gsl_interp_alloc(type, logTStar_.size()));
    gsl_interp_init(interp.get(), logTStar_.data(), energy_.data(), logTStar_.size());
    return gsl_interp_eval(interp.get(), logTStar_.data(), energy_.data(), x, nullptr);
}

std::optional<double> EnergyCurve::inverse(double energy) const
{
    // A node equal to the target is an exact root; otherwise the first node interval whose ends
    // bracket the target (Steffen is monotonic between nodes, linear trivially).
    for (std::size_t i = 0; i < energy_.size(); ++i) {
        if (energy_[i] == energy) return tStar_[i];
        if (i + 1 == energy_.size()) break;
        const double a = energy_[i] - energy, b = energy_[i + 1] - energy;
        if (a * b > 0.0) continue;
        if (b == 0.0) return tStar_[i + 1];

        struct Context {
            const EnergyCurve* curve;
            double target;
        } context{this, energy};
        gsl_function f;
        f.function = [](double x, void* p) {
            const auto* c = static_cast<const Context*>(p);
            return (*c->curve)(std::exp(x)) - c->target;
        };
        f.params = &context;
        std::unique_ptr<gsl_root_fsolver, void (*)(gsl_root_fsolver*)> solver(
            gsl_root_fsolver_alloc(gsl_root_fsolver_brent), gsl_root_fsolver_free);
        gsl_root_fsolver_set(solver.get(), &f, logTStar_[i], logTStar_[i + 1]);
        double root = 0.5 * (logTStar_[i] + logTStar_[i + 1]);
        // ln T* to 1e-13 absolute: relative 1e-13 in T*, far below any statistical error.
        for (int iteration = 0; iteration < 200; ++iteration) {
            gsl_root_fsolver_iterate(solver.get());
            root = gsl_root_fsolver_root(solver.get());
            if (gsl_root_test_interval(gsl_root_fsolver_x_lower(solver.get()), gsl_root_fsolver_x_upper(solver.get()),
                                       1e-13, 0.0) == GSL_SUCCESS)
                break;
        }
        return std::exp(root);
    }
    return std::nullopt;
}

EnergyCurve energyCurve(std::span<const LadderPoint> ladder)
{
    std::vector<double> t, e;
    for (const LadderPoint& p : ladder) {
        t.push_back(p.tStar);
        e.push_back(p.energyMean);
    }
    return EnergyCurve(std::move(t), std::move(e));
}

} // namespace compare
