// SPDX-License-Identifier: MIT
/// The scene keys every program shares, described once: the grains (particles.*), their material
/// (material.*) and the preparation of a packing (packing.insertion-phi, packing.seed, prepare.*).
/// Each program's key table is its own keys plus these, so a range or a unit cannot differ
/// between shear_md, edwards_anneal and replica_exchange.
#pragma once

#include "core/contact/material.hpp"
#include "core/prepare/packing.hpp"
#include "core/run/options.hpp"

#include <vector>

namespace core::run {

/// Adds `name` bound to `target`, its help from `table` (unit, allowed range).
template <class T>
void addKey(boost::program_options::options_description& d, const std::vector<KeySpec>& table, const char* name, T* target,
            const char* what)
{
    d.add_options()(name, defaulted(target), helpText(table, name, what).c_str());
}

/// material.*: the elastic constants and density of the grains.
inline const std::vector<KeySpec>& materialKeys()
{
    static const std::vector<KeySpec> keys{
        {"material.shear-modulus", "Pa", "> 0"},
        {"material.poisson-ratio", "", "-1 < nu < 0.5"},
        {"material.density", "kg/m^3", "> 0"},
    };
    return keys;
}

/// particles.*, packing.insertion-phi, packing.seed and prepare.*: the assembly and how a packing
/// of it is made.
inline const std::vector<KeySpec>& packingKeys()
{
    static const std::vector<KeySpec> keys{
        {"particles.count", "", ">= 2"},
        {"particles.large-radius", "m", "> 0"},
        {"particles.size-ratio", "", "0 < R_S/R_L <= 1"},
        {"particles.large-fraction", "", "0 <= fraction <= 1"},
        {"packing.insertion-phi", "", "0 < phi <= 0.35"},
        {"packing.seed", "", "any unsigned integer"},
        {"prepare.compression-time", "tau", "> 0"},
        {"prepare.damping-time", "tau", "> 0"},
        {"prepare.max-relaxation-time", "tau", ">= prepare.min-relaxation-time"},
        {"prepare.min-relaxation-time", "tau", ">= 0"},
    };
    return keys;
}

/// A program's own keys followed by the shared tables it uses.
inline std::vector<KeySpec> withShared(std::vector<KeySpec> own, std::initializer_list<const std::vector<KeySpec>*> shared)
{
    for (const std::vector<KeySpec>* table : shared) own.insert(own.end(), table->begin(), table->end());
    return own;
}

inline void describeMaterialKeys(boost::program_options::options_description& d, contact::Material& m)
{
    addKey(d, materialKeys(), "material.shear-modulus", &m.shearModulus, "shear modulus G");
    addKey(d, materialKeys(), "material.poisson-ratio", &m.poissonRatio, "Poisson ratio nu");
    addKey(d, materialKeys(), "material.density", &m.density, "grain density rho");
}

/// particles.*: the bidisperse assembly.
inline void describeParticleKeys(boost::program_options::options_description& d, prepare::PackingSpec& p)
{
    addKey(d, packingKeys(), "particles.count", &p.count, "number of spheres N");
    addKey(d, packingKeys(), "particles.large-radius", &p.largeRadius, "radius R_L of the large spheres");
    addKey(d, packingKeys(), "particles.size-ratio", &p.sizeRatio, "R_S/R_L");
    addKey(d, packingKeys(), "particles.large-fraction", &p.largeFraction, "fraction of large spheres");
}

/// packing.insertion-phi and packing.seed: the random start of a preparation.
inline void describeInsertionKeys(boost::program_options::options_description& d, prepare::PackingSpec& p)
{
    addKey(d, packingKeys(), "packing.insertion-phi", &p.insertionPhi, "volume fraction of the random insertion");
    addKey(d, packingKeys(), "packing.seed", &p.seed, "seed of the random insertion");
}

/// prepare.*: the compression and relaxation of a preparation.
inline void describePreparationKeys(boost::program_options::options_description& d, prepare::Protocol& protocol)
{
    addKey(d, packingKeys(), "prepare.compression-time", &protocol.compressionTime, "duration of the isotropic compression");
    addKey(d, packingKeys(), "prepare.damping-time", &protocol.dampingTime, "m_L/b of the preparation drag");
    addKey(d, packingKeys(), "prepare.max-relaxation-time", &protocol.maxRelaxationTime, "longest relaxation");
    addKey(d, packingKeys(), "prepare.min-relaxation-time", &protocol.minRelaxationTime, "shortest relaxation");
}

} // namespace core::run
