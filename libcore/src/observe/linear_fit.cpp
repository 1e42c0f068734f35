// SPDX-License-Identifier: MIT
/// Weighted straight-line fit with GSL.
#include "core/observe/linear_fit.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <sstream>
#include <vector>

namespace core::observe {

LinearFit fitLine(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& sigma, double lo,
                  double hi)
{
    std::vector<double> xs, ys, ws;
    for (Index k = 0; k < x.size(); ++k) {
        if (x[k] < lo || x[k] > hi || !std::isfinite(y[k])) continue;
        const double s = sigma[k];
        xs.push_back(x[k]);
        ys.push_back(y[k]);
        ws.push_back(s > 0.0 && std::isfinite(s) ? 1.0 / (s * s) : 0.0);
    }
    if (xs.size() < 3) {
        // %g, not std::to_string's %f: lag times are ~1e-7 s and printed as 0.000000 otherwise.
        std::ostringstream msg;
        msg << "fit window [" << lo << ", " << hi << "] (in the units of x) holds " << xs.size()
            << " points; at least 3 are needed (a longer run or a smaller measure.fit-from)";
        throw InputError(msg.str());
    }
    // Points without an error estimate get the mean weight rather than none.
    double mean = 0.0;
    int counted = 0;
    for (const double w : ws)
        if (w > 0.0) {
            mean += w;
            ++counted;
        }
    for (double& w : ws)
        if (w == 0.0) w = counted > 0 ? mean / counted : 1.0;
    double c0, c1, cov00, cov01, cov11, chisq;
    gsl_fit_wlinear(xs.data(), 1, ws.data(), 1, ys.data(), 1, xs.size(), &c0, &c1, &cov00, &cov01, &cov11, &chisq);
    LinearFit fit;
    fit.intercept = c0;
    fit.slope = c1;
    fit.points = static_cast<Index>(xs.size());
    fit.reducedChiSquare = chisq / static_cast<double>(xs.size() - 2);
    fit.slopeError = std::sqrt(cov11) * std::sqrt(std::max(1.0, fit.reducedChiSquare));
    return fit;
}

SlopeEstimate slopeOverRealisations(const Eigen::VectorXd& x, const Eigen::MatrixXd& rows, double lo, double hi)
{
    if (rows.rows() < 2) throw InputError("a slope over realisations needs at least 2 realisations");
    const Eigen::VectorXd unit = Eigen::VectorXd::Ones(x.size());
    Eigen::VectorXd slopes(rows.rows());
    for (Index r = 0; r < rows.rows(); ++r) slopes[r] = fitLine(x, rows.row(r).transpose(), unit, lo, hi).slope;
    SlopeEstimate out;
    out.realisations = rows.rows();
    out.slope = slopes.mean();
    const double n = static_cast<double>(rows.rows());
    out.slopeError = std::sqrt((slopes.array() - out.slope).square().sum() / (n - 1.0) / n);
    return out;
}

} // namespace core::observe
