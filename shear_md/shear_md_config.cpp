// SPDX-License-Identifier: MIT
/// ShearMdConfig: option description, parsing and validation.
#include "shear_md_config.hpp"

#include <cmath>
#include <sstream>

namespace po = boost::program_options;

namespace shear_md {

po::options_description describe(ShearMdConfig& c)
{
    po::options_description d("shear_md options (SI units)");
    d.add_options()
        ("help,h", po::bool_switch(&c.help), "print this help")
        ("particles.count", po::value(&c.packing.count)->default_value(c.packing.count), "N spheres, >= 2")
        ("particles.large-radius", po::value(&c.packing.largeRadius)->default_value(c.packing.largeRadius), "R_L [m], > 0")
        ("particles.size-ratio", po::value(&c.packing.sizeRatio)->default_value(c.packing.sizeRatio), "R_S/R_L, in (0, 1]")
        ("particles.large-fraction", po::value(&c.packing.largeFraction)->default_value(c.packing.largeFraction), "fraction of large spheres, in [0, 1]")
        ("material.shear-modulus", po::value(&c.material.shearModulus)->default_value(c.material.shearModulus), "G [Pa], > 0")
        ("material.poisson-ratio", po::value(&c.material.poissonRatio)->default_value(c.material.poissonRatio), "nu, in (-1, 0.5)")
        ("material.density", po::value(&c.material.density)->default_value(c.material.density), "rho [kg/m^3], > 0")
        ("contact.friction", po::value(&c.material.friction)->default_value(c.material.friction), "Coulomb mu, >= 0; 0 selects the frictionless law")
        ("contact.damping-ratio", po::value(&c.material.dampingRatio)->default_value(c.material.dampingRatio), "normal damping ratio zeta, in [0, 1)")
        ("packing.phi", po::value(&c.phi)->default_value(c.phi), "target volume fraction, in (insertion-phi, 0.80]")
        ("packing.expand-from", po::value(&c.expandFrom)->default_value(c.expandFrom), "states with phi below this are made by expanding a packing compressed to it")
        ("packing.insertion-phi", po::value(&c.packing.insertionPhi)->default_value(c.packing.insertionPhi), "phi of the random insertion, in (0, 0.35]")
        ("packing.seed", po::value(&c.packing.seed)->default_value(c.packing.seed), "seed of the random insertion")
        ("prepare.compression-time", po::value(&c.protocol.compressionTime)->default_value(c.protocol.compressionTime), "compression duration [tau], > 0")
        ("prepare.damping-time", po::value(&c.protocol.dampingTime)->default_value(c.protocol.dampingTime), "m_L/b of the preparation drag [tau], > 0")
        ("prepare.max-relaxation-time", po::value(&c.protocol.maxRelaxationTime)->default_value(c.protocol.maxRelaxationTime), "longest relaxation [tau], > 0")
        ("shear.inertial-number", po::value(&c.inertialNumber)->default_value(c.inertialNumber), "I = rate d_L sqrt(rho/P), > 0; used when shear.rate = 0")
        ("shear.rate", po::value(&c.shearRate)->default_value(c.shearRate), "shear rate [1/s], >= 0; 0 = from the inertial number")
        ("shear.strain", po::value(&c.strain)->default_value(c.strain), "strain to shear, >= 0")
        ("shear.drag", po::value(&c.drag)->default_value(c.drag), "drag coefficient b [kg/s] of -b(v - rate y x), >= 0")
        ("neighbor.skin", po::value(&c.skin)->default_value(c.skin), "Verlet skin [m], > 0")
        ("output.samples", po::value(&c.samples)->default_value(c.samples), "observations during the shear, >= 10");
    return d;
}

namespace {
void require(bool ok, const char* key, double value, const char* allowed)
{
    if (ok) return;
    std::ostringstream msg;
    msg << key << " = " << value << " is out of range; allowed: " << allowed;
    throw core::InputError(msg.str());
}
} // namespace

void validate(const ShearMdConfig& c)
{
    core::prepare::validate(c.packing);
    core::contact::validate(c.material);
    require(c.phi > c.packing.insertionPhi && c.phi <= 0.80, "packing.phi", c.phi, "insertion-phi < phi <= 0.80");
    require(c.expandFrom > 0.0 && c.expandFrom <= 0.80, "packing.expand-from", c.expandFrom, "0 < phi <= 0.80");
    require(c.protocol.compressionTime > 0.0, "prepare.compression-time", c.protocol.compressionTime, "> 0");
    require(c.protocol.dampingTime > 0.0, "prepare.damping-time", c.protocol.dampingTime, "> 0");
    require(c.protocol.maxRelaxationTime > 0.0, "prepare.max-relaxation-time", c.protocol.maxRelaxationTime, "> 0");
    require(c.inertialNumber > 0.0 && std::isfinite(c.inertialNumber), "shear.inertial-number", c.inertialNumber, "a finite I > 0");
    require(c.shearRate >= 0.0 && std::isfinite(c.shearRate), "shear.rate", c.shearRate, "a finite rate >= 0");
    require(c.strain >= 0.0 && std::isfinite(c.strain), "shear.strain", c.strain, "a finite strain >= 0");
    require(c.drag >= 0.0 && std::isfinite(c.drag), "shear.drag", c.drag, "a finite b >= 0");
    require(c.skin > 0.0 && std::isfinite(c.skin), "neighbor.skin", c.skin, "a finite skin > 0");
    require(c.samples >= 10, "output.samples", c.samples, ">= 10");
}

ShearMdConfig parse(int argc, const char* const argv[])
{
    ShearMdConfig config;
    const po::options_description description = describe(config);
    po::variables_map vm;
    try {
        po::store(po::parse_command_line(argc, argv, description), vm);
        po::notify(vm);
    } catch (const po::error& e) {
        throw core::InputError(std::string(e.what()) + " (see --help for the keys)");
    }
    if (!config.help) validate(config);
    return config;
}

} // namespace shear_md
