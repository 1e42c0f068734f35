// SPDX-License-Identifier: MIT
/// The study's numbers gathered from its result files: the grid of (friction, phi, rate) points
/// with D_z, chi_z, T_eff, T_K, sigma_xy; the flow-curve fits; the scans; the ISF runs; the
/// parametric MSD-AD run; the ergodicity comparisons; and the table of every fitted number.
#pragma once

#include "block_correlation.hpp"
#include "diffusive_regime.hpp"
#include "stationarity.hpp"
#include "linear_response.hpp"
#include "manifest.hpp"
#include "result_file.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace study {

/// One probe force at a grid point and whether it stays in linear response.
struct ProbeRun {
    std::string force, seed;  ///< f in P d_L^2 and the seed, as in the path
    Measured diffusionRatio;  ///< D_z(f)/D_z(0) [1]
    std::string status;       ///< "linear", "non-linear" or "not established"
    Measured temperatureLarge = {NAN, NAN, "J", ""}, temperatureSmall = {NAN, NAN, "J", ""}; ///< this run's T_eff per species [J]
    int errorBlocks = 8;      ///< time blocks behind this run's errors (error_blocks; 8 when not recorded)
};

/// One (friction, phi, rate) point of the grid.
struct GridPoint {
    std::string friction, phi, rate; ///< as in the paths; rate is the paper's r
    Measured shearRate;               ///< gamma-dot of the unperturbed run [1/s]
    Measured diffusion;               ///< D_z (all) of the unperturbed run [m^2/s]
    Measured stress;                  ///< <sigma_xy> of the unperturbed run [Pa]
    Measured kineticLarge, kineticSmall, kineticAll; ///< T_K per species [J]
    Measured inertialNumber;          ///< I measured with the sheared pressure, unperturbed run [1]
    Measured mobility;                ///< chi_z (all), inverse-variance mean over the linear probe runs [s/kg]
    Measured effective;               ///< T_eff (all), inverse-variance mean over the linear probe runs [J]
    Measured pressure;                ///< contact pressure under shear, unperturbed run [Pa]
    Measured diffusionLarge, diffusionSmall;  ///< D_z per species, unperturbed run [m^2/s]
    Measured mobilityLarge, mobilitySmall;    ///< chi_z per species, mean over the linear probe runs [s/kg]
    Measured effectiveLarge, effectiveSmall;  ///< T_eff per species, mean over the linear probe runs [J]
    double largeDiameter = 0.0;       ///< d_L of the runs [m]
    std::string regime = "not checked"; ///< of the unperturbed runs' D_z (diffusiveRegime; the worst seed)
    std::string stationarity = "not checked"; ///< of the unperturbed runs' σ_xy, P, E (stationarity; the worst seed)
    std::vector<ProbeRun> probes;     ///< every probe run, used or not
    int linearProbes = 0;             ///< how many of them entered chi_z and T_eff
    int errorBlocks = 8;              ///< the fewest time blocks behind the errors of its runs' D_z, chi_z (8 where not recorded)
    /// Where the block means behind stress, pressure or kineticAll were correlated (their errors
    /// above are then widened): "sigma_xy: r1 = … of n blocks, error x…"; empty where they were not.
    std::vector<std::string> correlatedBlocks;
    bool blocksChecked = false;       ///< the runs recorded the block means' autocorrelation
};

/// An unperturbed run with another damping ratio (a `damping` entry of the manifest).
struct DampingPoint {
    std::string friction, phi, rate, dampingRatio; ///< as in the manifest (ζ in its force column)
    Measured shearRate;                            ///< [1/s]
    Measured kineticAll;                           ///< T_K of all particles [J] (widened for correlated blocks)
};

/// The relaxation after the shear stops (a `relax` entry): the steady sheared state and the state
/// the packing relaxes to at fixed volume with the shear stopped.
struct Relaxation {
    std::string friction, phi, rate;
    Measured shearedStress, shearedPressure;   ///< block averages of the sheared steady state [Pa]
    Measured relaxedStress, relaxedPressure;   ///< of the relaxed state [Pa]
    bool unjammed = false;                     ///< the relaxed pressure vanished (P < 1e-9 E*)
    bool converged = false;                    ///< the relaxation reached a stationary state
    double time = 0.0;                         ///< simulated time it took [s]
    std::string seed = "1";                    ///< the packing (its preparation's seed)
};

/// flow_curves' fits of one (friction, phi).
struct FlowFit {
    std::string friction, phi;
    Measured yieldStress, consistency, exponent; ///< Herschel-Bulkley sigma_0 + A rate^n
    Measured viscosityExponent;                  ///< of eta/T_K^(1/2) against the rate (-alpha)
    Measured kineticExponent;                    ///< of T_K against the rate
};

/// A linear-response scan: R(t)/f per force against the lag, and R(t*)/f at the longest lag.
struct Scan {
    std::string friction, phi, rate, path;
    std::vector<double> force, response, responseError, accepted; ///< per force [N], [s/kg]
    std::vector<std::vector<double>> curves;                      ///< per force, lags 0..t*
};

/// An ISF run: F_s and chi_k of all particles, with the ISF and the switch-on Einstein T_eff.
struct IsfRun {
    std::string friction, phi, rate, path;
    std::vector<double> selfScattering, chiK, chiKError;
    Measured isfTemperature, einsteinTemperature; ///< T_eff_isf, T_eff_switch_on (all) [J]
    Measured switchOnMobility;                    ///< chi_z_switch_on (all) [s/kg]; NaN where not recorded
    int errorBlocks = 8;                          ///< time blocks behind its D_z (error_blocks; 8 when not recorded)
};

/// The parametric MSD-AD curves of one forced run, per species.
struct Parametric {
    std::string path;
    double force = 0.0; ///< the probe force f [N]
    std::vector<double> msdLarge, adLarge, msdSmall, adSmall;
    Measured parametricLarge, parametricSmall; ///< T_eff_parametric per species [J]
};

/// One ergodicity comparison (compare's summary.json) and its shear run's error against time.
struct Ergodicity {
    std::string rate, directory, shearPath, verdict;
    std::string convergence; ///< compare's verdict on the annealing's convergence ("" when not checked)
    Measured compactivity, effective, ratio; ///< X_E, T_eff [J], X_E/T_eff
    std::vector<double> teffTime, teffRelativeError, xeTime, xeRelativeError;
};

/// One row of the table of fitted numbers.
struct Fitted {
    std::string quantity, friction, phi, rate, species;
    Measured number;
};

struct StudyData {
    int errorBlocks = 8;              ///< the fewest time blocks behind a grid run's errors (8 where runs predate error_blocks)
    std::vector<GridPoint> grid;
    /// Grid points whose unperturbed run is not stationary: kept for claims.md's list with the
    /// reason, and out of `grid`, so that they enter no verdict.
    std::vector<GridPoint> notStationary;
    std::vector<FlowFit> flows;
    std::vector<Scan> scans;
    std::vector<IsfRun> isf;
    std::vector<DampingPoint> damping;
    std::vector<Relaxation> relaxations;
    std::vector<Ergodicity> ergodicity;
    Parametric parametric;
    std::vector<Fitted> table;
};

/// Reads every file of the manifest; the parametric figure uses the forced run `parametricPath`.
/// With `summary`, the numbers come from it instead of the files (no curves: no scans, no
/// parametric run, no error-against-time series; enough for the claims table).
/// @throws core::InputError naming the file and dataset when a result is missing
StudyData gatherStudy(const std::vector<ManifestEntry>& manifest, const std::string& parametricPath,
                      const Summary* summary = nullptr);

} // namespace study
