// SPDX-License-Identifier: MIT
/// FdrMeasurements<Law>: the fluctuation–dissipation measurements along z that a scene asks for —
/// Einstein (MSD, AD with a permanent probe), switch-on replicas, the ISF route — and their report.
#pragma once

#include "results.hpp"
#include "shear_md_config.hpp"

#include "core/io/h5_file.hpp"
#include "core/io/h5_state_archive.hpp"
#include "core/observe/einstein.hpp"
#include "core/observe/linear_fit.hpp"
#include "core/observe/self_scattering.hpp"
#include "core/probe_force.hpp"
#include "core/simulation.hpp"
#include "core/switch_on_response.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <string>

namespace shear_md {

/// Samples in the longest lag of the correlators: measure.max-lag, or a sixteenth of the run.
inline core::Index correlatorLags(const ShearMdConfig& config, core::Index steps, core::Index every, double timeStep)
{
    const double sampleTime = static_cast<double>(every) * timeStep;
    const double lagTime = config.maxLag > 0.0 ? config.maxLag : static_cast<double>(steps) * timeStep / 16.0;
    return std::max<core::Index>(4, static_cast<core::Index>(std::llround(lagTime / sampleTime)));
}

/// n of the ISF wavenumber k = 2πn/L_z (commensurate): measure.isf-n, or the S(k) peak of the
/// current state (n up to 2 L_z/d_S: k up to 4π/d_S, beyond the first peak near 2π/d).
template <class Law>
int isfMode(const ShearMdConfig& config, const core::Simulation<Law>& sim)
{
    if (config.isfMode > 0) return config.isfMode;
    const double lz = sim.box().length().z();
    const Eigen::MatrixXd z = sim.particles().position.row(2).transpose();
    const int nMax = static_cast<int>(std::ceil(lz / (config.packing.sizeRatio * config.packing.largeRadius)));
    return core::observe::structureFactorPeak(z, lz, nMax);
}

template <class Law>
class FdrMeasurements {
public:
    /// Sets up what `config` asks for on a run of `steps` steps observed every `every` steps; a
    /// permanent probe force is put on `sim` here. Asking for nothing builds nothing.
    FdrMeasurements(const ShearMdConfig& config, const Law& law, core::Simulation<Law>& sim, core::Index steps,
                    core::Index every)
        : config_(config), sampleTime_(static_cast<double>(every) * sim.timeStep())
    {
        using namespace core;
        if (!config.measuresMsd()) return;
        Eigen::VectorXd charge;
        if (config.probeForce > 0.0) {
            charge = balancedCharges(sim.particles().species, config.chargeSeed);
            sim.setProbeForce(ProbeForce{config.probeForce, charge});
        }
        const Index lags = correlatorLags(config, steps, every, sim.timeStep());
        // Up to 8 independent time blocks of at least two longest lags carry the errors, to within
        // 1%: the start-up discarded to a whole sample and the lag rounded to one leave a run
        // meant for exactly n such blocks a sample or two short of them (the third claims run:
        // 3555 samples for 4 blocks of 2 x 444, so 3 blocks and t at 2 dof instead of 3).
        const Index totalSamples = steps / every;
        const Index blockCount = std::min<Index>(8, (totalSamples + (2 * lags) / 100) / (2 * lags));
        const Index samplesPerBlock = blockCount >= 2 ? totalSamples / blockCount : 0;
        einstein_.emplace(sim.particles(), charge, config.probeForce, lags, std::max<Index>(1, lags / 20),
                         samplesPerBlock);
        if (config.switchOnForce > 0.0) {
            // Realisations spread evenly over the run, each `lags` samples long.
            const Index spacing = std::max<Index>(1, (totalSamples - lags) / config.switchOnRealisations);
            switchOn_.emplace(law, config.switchOnForce, lags, spacing, config.switchOnRealisations,
                             config.chargeSeed);
        }
        if (config.isfForce > 0.0) {
            isfN_ = isfMode(config, sim);
            const double k = observe::commensurateWavenumber(isfN_, sim.box().length().z());
            scattering_.emplace(k, lags, std::max<Index>(1, lags / 20), sim.particles().species);
            const Index spacing = std::max<Index>(1, (totalSamples - lags) / config.isfRealisations);
            isfResponse_.emplace(law, config.isfForce, lags, spacing, config.isfRealisations,
                                config.chargeSeed + 1000003, k);
        }
    }

    /// Time between samples [s].
    double sampleTime() const { return sampleTime_; }

    /// D_z, χ_z, T_eff of all particles from the data so far, for the error-against-run-time
    /// table: χ_z from the permanent probe, or else from the switch-on realisations completed.
    /// @throws core::InputError while the run is shorter than the fit window
    core::observe::EinsteinEstimate estimateSoFar() const
    {
        auto est = einstein_->estimate(core::observe::kAll, sampleTime_, config_.fitFrom);
        if (!einstein_->hasProbe() && switchOn_ && switchOn_->completed() >= 2) {
            const auto s = switchOnEstimate(core::observe::kAll, est);
            est.mobility = s.mobility;
            est.mobilityError = s.mobilityError;
            est.temperature = s.temperature;
            est.temperatureError = s.temperatureError;
        }
        return est;
    }
    const core::observe::EinsteinMeasurement* einstein() const { return einstein_ ? &*einstein_ : nullptr; }

    /// n of the ISF wavenumber in use (0 without the ISF route), for the checkpoint.
    int isfN() const { return isfN_; }

    /// Checkpoints every correlator and replica under `group` of `file`.
    void save(core::io::H5File& file, const std::string& group) const
    {
        core::io::H5StateArchive archive(file, group);
        if (einstein_) einstein_->save(archive, "einstein/");
        if (switchOn_) switchOn_->save(archive, "switch_on/");
        if (scattering_) scattering_->save(archive, "scattering/");
        if (isfResponse_) isfResponse_->save(archive, "isf/");
    }

    /// Restores what save() wrote, into measurements set up with the same configuration.
    void load(const core::io::H5File& file, const std::string& group, int threads)
    {
        const core::io::H5StateArchive archive(file, group);
        if (einstein_) einstein_->load(archive, "einstein/");
        if (switchOn_) switchOn_->load(archive, "switch_on/", threads);
        if (scattering_) scattering_->load(archive, "scattering/");
        if (isfResponse_) isfResponse_->load(archive, "isf/", threads);
    }

    /// Advances the replicas by one step (after the main run's step).
    void step()
    {
        if (switchOn_) switchOn_->step();
        if (isfResponse_) isfResponse_->step();
    }

    /// Takes one sample of the main run.
    void sample(core::Simulation<Law>& sim)
    {
        if (einstein_) einstein_->add(sim.particles(), sim.box().length().z());
        if (switchOn_) switchOn_->sample(sim);
        if (isfResponse_) {
            const auto& ps = sim.particles();
            scattering_->add(ps.position.row(2).transpose() +
                             sim.box().length().z() * ps.image.row(2).transpose().template cast<double>());
            isfResponse_->sample(sim);
        }
    }

    /// Prints the estimates with the paper's dimensionless groups and writes /results and /curves.
    /// @param pressure mean contact pressure [Pa], for T_eff/(P d³) and f/(P d²)
    void report(core::io::H5File& file, double rate, double pressure) const
    {
        if (!einstein_) return;
        reportEinstein(file, *einstein_, sampleTime_, rate, pressure);
        if (switchOn_) reportSwitchOn(file, *switchOn_, *einstein_, sampleTime_);
        if (isfResponse_) reportIsf(file, *isfResponse_, *scattering_, *einstein_, sampleTime_);
    }

private:
    /// `unperturbed` (D_z of the main run) with χ_z and T_eff of the switch-on realisations: AD
    /// fitted on the same window as the MSD, errors from the spread of the slopes over realisations
    /// (the fit error of the mean curve would understate it several times: its lags are correlated).
    core::observe::EinsteinEstimate switchOnEstimate(int species, core::observe::EinsteinEstimate unperturbed) const
    {
        const auto c = einstein_->curves(species, sampleTime_);
        const double hi = c.lagTime[c.lagTime.size() - 1];
        const auto fitAd = core::observe::slopeOverRealisations(c.lagTime, switchOn_->realisations(species),
                                                                config_.fitFrom * hi, hi);
        auto& e = unperturbed;
        e.mobility = fitAd.slope / switchOn_->force();
        e.mobilityError = fitAd.slopeError / switchOn_->force();
        e.temperature = e.diffusion / e.mobility;
        e.temperatureError = std::abs(e.temperature) * std::hypot(e.diffusionError / e.diffusion, e.mobilityError / e.mobility);
        return e;
    }

    /// χ_z and T_eff of the switch-on protocol: AD(t) from the replicas against the MSD of the
    /// unperturbed run, both fitted on the same window; written beside the Einstein results.
    void reportSwitchOn(core::io::H5File& file, const core::SwitchOnResponse<Law>& r,
                        const core::observe::EinsteinMeasurement& e, double sampleTime) const
    {
        using namespace core;
        const char* names[] = {"all", "large", "small"};
        const int species[] = {observe::kAll, kLarge, kSmall};
        std::cout << "switch-on protocol (" << r.completed() << " realisations, f = " << r.force() << " N):\n";
        if (r.completed() < 2) {
            // Asked for and not measured: said on stderr and in the file, never a silent NaN.
            const std::string reason = std::to_string(r.completed()) +
                                       " completed realisation(s), at least 2 are needed; lengthen the run (shear.strain)";
            std::cerr << "shear_md: warning: no switch-on estimate of T_eff: " << reason << "\n";
            const double nan = std::numeric_limits<double>::quiet_NaN();
            for (const char* name : names) {
                writeResult(file, std::string(name) + "/T_eff_switch_on", nan, nan, "J", "D_z of the unperturbed run over the switch-on mobility");
                file.setAttribute(std::string("/results/") + name + "/T_eff_switch_on", "not_measured_because", reason);
            }
            return;
        }
        for (int k = 0; k < 3; ++k) {
            const auto est = switchOnEstimate(species[k], e.estimate(species[k], sampleTime, config_.fitFrom));
            const double chi = est.mobility, chiErr = est.mobilityError;
            const double teff = est.temperature, teffErr = est.temperatureError;
            const Eigen::VectorXd ad = r.mean(species[k]);
            const Eigen::VectorXd adErr = r.standardError(species[k]);
            writeResult(file, std::string(names[k]) + "/chi_z_switch_on", chi, chiErr, "s kg-1",
                        "mobility from the switch-on response (error from realisations, fit)");
            writeResult(file, std::string(names[k]) + "/T_eff_switch_on", teff, teffErr, "J",
                        "D_z of the unperturbed run over the switch-on mobility");
            // The parametric slope d AD/d MSD = f/(2 T_eff) of each realisation against the common MSD.
            const auto c = e.curves(species[k], sampleTime);
            const auto first = static_cast<Index>(std::ceil(config_.fitFrom * static_cast<double>(c.msd.size() - 1)));
            const Index count = c.msd.size() - first;
            const Eigen::VectorXd x = c.msd.segment(first, count);
            const auto slope = observe::slopeOverRealisations(x, r.realisations(species[k]).middleCols(first, count),
                                                              x.minCoeff(), x.maxCoeff());
            const double parametric = 0.5 * r.force() / slope.slope;
            const double parametricErr = std::abs(parametric) * slope.slopeError / std::abs(slope.slope);
            writeResult(file, std::string(names[k]) + "/T_eff_parametric_switch_on", parametric, parametricErr, "J",
                        "T_eff = f / (2 d AD/d MSD) on the fit window, switch-on AD (parametric plot)");
            const std::string curves = std::string("/curves/") + names[k];
            const io::Shape shape{static_cast<Index>(ad.size())};
            file.writeDataset(curves + "/ad_z_switch_on", std::span<const double>(ad.data(), static_cast<std::size_t>(ad.size())),
                                shape, "m", "switch-on average displacement <eps dz>, force on at lag 0");
            file.writeDataset(curves + "/ad_z_switch_on_err", std::span<const double>(adErr.data(), static_cast<std::size_t>(adErr.size())),
                                shape, "m", "standard error over realisations");
            std::cout << "  " << std::left << std::setw(6) << names[k] << std::right << "chi_z = " << std::setprecision(4)
                      << chi << " +- " << std::setprecision(2) << chiErr << " s/kg  T_eff = " << std::setprecision(4) << teff
                      << " +- " << std::setprecision(2) << teffErr << " J (parametric " << std::setprecision(4) << parametric
                      << " +- " << std::setprecision(2) << parametricErr << ")\n";
        }
    }

    /// The ISF route (physics.md §5.2): F_s(k, t) of the unperturbed run, χ_k = (k/f_k)·response of
    /// the replicas, and T_eff from the parametric slope dχ_k/dF_s = −1/(2T_eff) on the late-time
    /// branch (lags in the fit window), beside the Einstein T_eff.
    void reportIsf(core::io::H5File& file, const core::SwitchOnResponse<Law>& r, const core::observe::SelfScattering& fs,
                   const core::observe::EinsteinMeasurement& e, double sampleTime) const
    {
        using namespace core;
        const double k = fs.wavenumber();
        std::cout << "ISF route (k = 2 pi " << isfN_ << "/L_z = " << std::setprecision(4) << k << " 1/m, k d_L = "
                  << k * 2.0 * config_.packing.largeRadius << ", f_k = " << r.force() << " N, " << r.completed()
                  << " realisations):\n";
        if (r.completed() < 2) {
            // Asked for and not measured: said on stderr and in the file, never a silent NaN.
            const std::string reason = std::to_string(r.completed()) +
                                       " completed realisation(s), at least 2 are needed; lengthen the run (shear.strain)";
            std::cerr << "shear_md: warning: no ISF estimate of T_eff: " << reason << "\n";
            const double nan = std::numeric_limits<double>::quiet_NaN();
            for (const char* name : {"all", "large", "small"}) {
                writeResult(file, std::string(name) + "/T_eff_isf", nan, nan, "J", "T_eff from d chi_k / d F_s = -1/(2 T_eff), late branch");
                file.setAttribute(std::string("/results/") + name + "/T_eff_isf", "not_measured_because", reason);
            }
            return;
        }
        const char* names[] = {"all", "large", "small"};
        const int species[] = {observe::kAll, kLarge, kSmall};
        const auto lagTime = e.curves(observe::kAll, sampleTime).lagTime;
        const Index last = lagTime.size() - 1;
        const auto first = static_cast<Index>(std::floor(config_.fitFrom * static_cast<double>(last)));
        const Index count = last - first + 1;
        for (int s = 0; s < 3; ++s) {
            const Eigen::VectorXd f = fs.mean(species[s]);
            const Eigen::VectorXd chi = (k / r.force()) * r.mean(species[s]);
            const Eigen::VectorXd chiErr = (k / r.force()) * r.standardError(species[s]);
            const Eigen::VectorXd x = f.segment(first, count);
            double teff = std::numeric_limits<double>::quiet_NaN();
            double teffErr = teff;
            std::string failure;
            try {
                // The slope of each realisation against the common F_s; the error from their spread.
                const Eigen::MatrixXd rows = (k / r.force()) * r.realisations(species[s]).middleCols(first, count);
                const auto fit = observe::slopeOverRealisations(x, rows, x.minCoeff(), x.maxCoeff());
                teff = -0.5 / fit.slope;
                teffErr = std::abs(teff) * fit.slopeError / std::abs(fit.slope);
            } catch (const InputError& error) {
                // Too few points on the late branch: the reason goes to stderr and the file.
                failure = error.what();
                std::cerr << "shear_md: warning: no ISF estimate of T_eff (" << names[s] << "): " << failure << "\n";
            }
            std::cout << "  " << std::left << std::setw(6) << names[s] << std::right << "T_eff (ISF, parametric slope) = "
                      << std::setprecision(4) << teff << " +- " << std::setprecision(2) << teffErr
                      << " J   (F_s(k, t_max) = " << std::setprecision(3) << f[last] << ")\n";
            writeResult(file, std::string(names[s]) + "/T_eff_isf", teff, teffErr, "J",
                        "T_eff from d chi_k / d F_s = -1/(2 T_eff), late branch");
            if (!failure.empty())
                file.setAttribute(std::string("/results/") + names[s] + "/T_eff_isf", "not_measured_because", failure);
            const std::string curves = std::string("/curves/") + names[s];
            const io::Shape shape{static_cast<Index>(f.size())};
            const auto span = [](const Eigen::VectorXd& v) { return std::span<const double>(v.data(), static_cast<std::size_t>(v.size())); };
            file.writeDataset(curves + "/fs_k", span(f), shape, "1", "self-intermediate scattering function F_s(k, t) along z");
            file.writeDataset(curves + "/chi_k", span(chi), shape, "J-1", "ISF response chi_k(t) per unit energy amplitude f_k/k");
            file.writeDataset(curves + "/chi_k_err", span(chiErr), shape, "J-1", "standard error over realisations");
            file.setAttribute(curves + "/fs_k", "wavenumber", k);
            file.setAttribute(curves + "/fs_k", "n", static_cast<std::int64_t>(isfN_));
        }
    }

    /// D_z, χ_z and T_eff per species: printed with the paper's dimensionless groups and written
    /// to /results/<species>/ and /curves/<species>/.
    void reportEinstein(core::io::H5File& file, const core::observe::EinsteinMeasurement& e, double sampleTime, double rate,
                        double pressure) const
    {
        using namespace core;
        const double diameter = 2.0 * config_.packing.largeRadius;
        const char* names[] = {"all", "large", "small"};
        const int species[] = {observe::kAll, kLarge, kSmall};
        observe::EinsteinEstimate est[3];
        for (int k = 0; k < 3; ++k) est[k] = e.estimate(species[k], sampleTime, config_.fitFrom);
        std::cout << "Einstein relation along z (lags " << std::setprecision(3) << config_.fitFrom << " to 1 of "
                  << sampleTime * static_cast<double>(e.curves(observe::kAll, sampleTime).lagTime.size() - 1)
                  << " s fitted; errors from "
                  << (est[0].blocks > 0 ? std::to_string(est[0].blocks) + " independent time blocks"
                                        : std::string("the fit only (run too short for blocks): a lower bound"))
                  << "):\n";
        for (int k = 0; k < 3; ++k) {
            const auto c = e.curves(species[k], sampleTime);
            writeResult(file, std::string(names[k]) + "/D_z", est[k].diffusion, est[k].diffusionError, "m2 s-1",
                        "diffusion coefficient along z, slope/2 of the MSD");
            std::cout << "  " << std::left << std::setw(6) << names[k] << std::right << "D_z = " << std::setprecision(4)
                      << est[k].diffusion << " +- " << std::setprecision(2) << est[k].diffusionError << " m^2/s";
            if (rate > 0.0) std::cout << " (D/(rate d^2) = " << std::setprecision(3) << est[k].diffusion / (rate * diameter * diameter) << ")";
            const std::string curves = std::string("/curves/") + names[k];
            const auto span = [](const Eigen::VectorXd& v) { return std::span<const double>(v.data(), static_cast<std::size_t>(v.size())); };
            const io::Shape shape{static_cast<Index>(c.lagTime.size())};
            file.writeDataset(curves + "/lag_time", span(c.lagTime), shape, "s", "lag time of the correlators");
            file.writeDataset(curves + "/msd_z", span(c.msd), shape, "m2", "mean-square displacement along z (within charge groups)");
            file.writeDataset(curves + "/msd_z_err", span(c.msdError), shape, "m2", "standard error from origin blocks");
            writeDiffusiveCheck(file, e, names[k], species[k], sampleTime, est[k], c);
            if (e.hasProbe()) {
                writeResult(file, std::string(names[k]) + "/chi_z", est[k].mobility, est[k].mobilityError, "s kg-1",
                            "mobility along z, slope of AD/f");
                writeResult(file, std::string(names[k]) + "/T_eff", est[k].temperature, est[k].temperatureError, "J",
                            "effective temperature D_z/chi_z");
                const auto [parametric, parametricErr] = e.parametricTemperature(species[k], sampleTime, config_.fitFrom);
                writeResult(file, std::string(names[k]) + "/T_eff_parametric", parametric, parametricErr, "J",
                            "T_eff = (f/2) d MSD / d AD on the fit window (parametric plot)");
                file.writeDataset(curves + "/ad_z", span(c.ad), shape, "m", "average displacement <eps dz> along z");
                file.writeDataset(curves + "/ad_z_err", span(c.adError), shape, "m", "standard error from origin blocks");
                std::cout << "  chi_z = " << std::setprecision(4) << est[k].mobility << " +- " << std::setprecision(2)
                          << est[k].mobilityError << " s/kg  T_eff = " << std::setprecision(4) << est[k].temperature
                          << " +- " << std::setprecision(2) << est[k].temperatureError << " J (parametric "
                          << std::setprecision(4) << parametric << " +- " << std::setprecision(2) << parametricErr << ")";
                if (pressure > 0.0) std::cout << " (T_eff/(P d^3) = " << std::setprecision(3) << est[k].temperature / (pressure * diameter * diameter * diameter) << ")";
            }
            std::cout << "\n";
        }
        std::cout << "  D_s/D_l = " << std::setprecision(4) << est[2].diffusion / est[1].diffusion;
        if (e.hasProbe())
            std::cout << "  chi_s/chi_l = " << est[2].mobility / est[1].mobility << "  f/(P d^2) = "
                      << config_.probeForce / (pressure * diameter * diameter);
        std::cout << "  (d_l/d_s = " << 1.0 / config_.packing.sizeRatio << ")\n";
        file.setAttribute("/curves", "fit_from", est[0].fitFrom);
        file.setAttribute("/curves", "fit_to", est[0].fitTo);
    }

    /// What a reader needs to tell whether D_z is a long-time slope: the MSD where the fit window
    /// starts (to set against d_L²), D_z from a window reaching back to half that start (equal to
    /// D_z once the MSD is diffusive), and the number of time blocks behind the errors.
    void writeDiffusiveCheck(core::io::H5File& file, const core::observe::EinsteinMeasurement& e, const std::string& name,
                             int species, double sampleTime, const core::observe::EinsteinEstimate& est,
                             const core::observe::EinsteinCurves& c) const
    {
        using namespace core;
        const observe::EinsteinEstimate wide = e.estimate(species, sampleTime, config_.fitFrom / 2.0);
        writeResult(file, name + "/D_z_wide_window", wide.diffusion, wide.diffusionError, "m2 s-1",
                    "D_z fitted from half the fit window's start to max-lag: equal to D_z where the MSD is diffusive");
        Index start = 0;
        while (start + 1 < c.lagTime.size() && c.lagTime[start] < est.fitFrom) ++start;
        writeResult(file, name + "/msd_z_fit_start", c.lagTime.size() > 0 ? c.msd[start] : NAN,
                    c.lagTime.size() > 0 ? c.msdError[start] : NAN, "m2", "MSD_z at the start of the fit window of D_z and chi_z");
        const double blocks = static_cast<double>(est.blocks);
        file.writeDataset("/results/" + name + "/error_blocks", std::span<const double>(&blocks, 1), {}, "1",
                          "independent time blocks behind the errors of D_z and chi_z (0: fit errors only, a lower bound)");
    }

    const ShearMdConfig& config_;
    double sampleTime_;
    std::optional<core::observe::EinsteinMeasurement> einstein_;
    std::optional<core::SwitchOnResponse<Law>> switchOn_;
    std::optional<core::observe::SelfScattering> scattering_;
    std::optional<core::SwitchOnResponse<Law>> isfResponse_;
    int isfN_ = 0; ///< n of the ISF wavenumber actually used
};

} // namespace shear_md
