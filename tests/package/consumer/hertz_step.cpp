// SPDX-License-Identifier: MIT
// Two glass spheres pressed together by 1% of their diameter, one velocity-Verlet step with the
// frictionless Hertz law: they must be pushed apart, symmetrically (Newton III).
#include "core/contact/contact_law.hpp"
#include "core/simulation.hpp"
#include <cstdio>

int main()
{
    using namespace core;
    ParticleSystem p(2);
    p.setSpheres(Eigen::VectorXd::Constant(2, 5e-5), Eigen::VectorXi::Zero(2), 2500.0);
    p.position.col(0) = Vec3(4e-4, 5e-4, 5e-4);
    p.position.col(1) = Vec3(4e-4 + 0.99e-4, 5e-4, 5e-4);
    const contact::Material glass;
    const contact::FrictionlessHertz law{{{glass.effectiveModulus(), 0.0}}, {}};
    Simulation<contact::FrictionlessHertz> sim(p, Box(Vec3::Constant(1e-3)), law, 1e-5, 1e-9);
    sim.step();
    const double v0 = sim.particles().velocity(0, 0), v1 = sim.particles().velocity(0, 1);
    std::printf("v0 = %g m/s, v1 = %g m/s\n", v0, v1);
    return v0 < 0.0 && v1 > 0.0 && std::abs(v0 + v1) <= 1e-12 * std::abs(v1) ? 0 : 1;
}
