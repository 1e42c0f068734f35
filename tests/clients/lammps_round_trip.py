# SPDX-License-Identifier: MIT
"""Both halves of the LAMMPS round trip's bookkeeping (lammps_round_trip.sh).

  lammps_round_trip.py deck ours.h5 tau rate nu
      the -var arguments of in.lammps_round_trip that repeat shear_md's run from the data file:
      its time step and step count, the shear rate in 1/tau, k_t = k_n 3(1 - nu)/(2 - nu).
  lammps_round_trip.py compare state.txt lammps.log ours.h5 writer.h5 d_L rho E* tau rate
      the comparisons, as a table; exit status 1 if any is outside its tolerance.

Everything is compared in the data file's reduced units (length d_L, mass rho d_L^3, time tau).
"""
import math
import sys

import h5py
import numpy as np

# Step 0, the stress of the positions alone. Both codes evaluate the same Hertz sum on positions
# that went through 17 significant digits and LAMMPS's remap into its triclinic cell; that and the
# summation order leave roundoff (measured: 7e-16 of P for P and for sigma_xy).
STEP0_STRESS_TOL = 1e-12
# Step 0, the kinetic energies of the file's velocities and spins against the writer's snapshot
# and our reader: 17-digit values, the unit conversion and the streaming profile subtracted by each
# code (measured: 1e-15).
STEP0_KINETIC_TOL = 1e-12
# The end: bench/run's tolerance for frictional states (5% of P, sigma_xy also on the scale of P):
# both runs start with zero tangential history, but the Mindlin algorithms differ in details
# (lever arm, the length of the turned spring) and LAMMPS's forces lag the tilt by one step.
END_TOL = 0.05


def observable(f, name):
    g = f["observables/" + name]
    return g["step"][()], g["time"][()], g["value"][()]


def deck(ours, tau, rate, nu):
    with h5py.File(ours, "r") as f:
        step, time, _ = observable(f, "pressure")
    if len(step) < 2 or np.any(np.diff(step) != 1):
        sys.exit(f"{ours}: pressure is not sampled every step (steps {step[:3]} ... {step[-3:]})")
    dts = np.diff(time) / np.diff(step)
    dt = float(np.mean(dts))
    if np.max(np.abs(dts - dt)) > 1e-9 * dt:
        sys.exit(f"{ours}: the time step changed during the run ({dts.min()} to {dts.max()} s)")
    steps = int(step[-1] - step[0] + 1)
    first = int(step[0])
    if first != 1:
        sys.exit(f"{ours}: the first sample is step {first}, not 1")
    kt = 1e4 * 3 * (1 - nu) / (2 - nu)
    print(f"-var dt {dt / tau:.17g} -var nsteps {steps} -var erate {rate * tau:.17g} -var kt {kt:.17g}")


def thermo_rows(log):
    """The thermo rows of lammps.log, one list of (step, P, sxy, kepec, erot, xy) per run."""
    runs, rows = [], None
    with open(log) as f:
        for line in f:
            words = line.split()
            if words[:2] == ["Step", "v_Pvir"]:
                rows = []
                runs.append(rows)
            elif rows is not None and line.startswith("Loop time"):
                rows = None
            elif rows is not None and words and words[0].isdigit():
                rows.append([int(words[0])] + [float(w) for w in words[1:6]])
    return runs


def compare(state, log, ours, writer, length, rho, estar, tau, rate):
    length, rho, estar, tau, rate = map(float, (length, rho, estar, tau, rate))
    mass = rho * length**3
    stress_unit = mass / (length * tau**2)
    energy_unit = mass * length**2 / tau**2
    words = open(state).read().split()
    ref = {words[i]: float(words[i + 1]) for i in range(0, len(words), 2)}
    runs = thermo_rows(log)
    if len(runs) != 2 or len(runs[0]) != 1 or len(runs[1]) != 2:
        sys.exit(f"{log}: expected one thermo row for run 0 and two for the shear run, got {[len(r) for r in runs]}")
    lmp0, lmp_start, lmp_end = runs[0][0], runs[1][0], runs[1][1]

    with h5py.File(writer, "r") as f:
        p = f["particles/all"]
        c = p["peculiar_velocity/value"][-1]
        w = p["angular_velocity/value"][-1]
        m = p["mass"][()]
        r = p["radius"][()]
    ke_writer = 0.5 * np.sum(m[:, None] * c**2) / energy_unit
    erot_writer = 0.5 * np.sum(0.4 * m * r**2 * np.sum(w**2, axis=1)) / energy_unit
    with h5py.File(ours, "r") as f:
        step, _, pressure = observable(f, "pressure")
        _, _, shear = observable(f, "shear_stress")
    n = int(step[-1])
    if lmp_end[0] != n:
        sys.exit(f"{log}: LAMMPS ended at step {lmp_end[0]}, shear_md at {n}")
    p_ours, s_ours = pressure[-1] / stress_unit, shear[-1] / stress_unit

    rows = []  # what, grantherm, LAMMPS, difference, scale, tolerance

    def check(what, ours_value, lammps_value, scale, tol):
        d = (ours_value - lammps_value) / scale
        rows.append((what, ours_value, lammps_value, d, tol, abs(d) <= tol))

    p0 = lmp0[1]
    check("step 0: P_vir (our reader)", ref["P_vir"], lmp0[1], p0, STEP0_STRESS_TOL)
    check("step 0: sigma_xy (our reader), /P", ref["sxy"], lmp0[2], p0, STEP0_STRESS_TOL)
    check("step 0: KE_pec (writer's state)", ke_writer, lmp0[3], lmp0[3], STEP0_KINETIC_TOL)
    check("step 0: KE_pec (our reader)", ref["ke_pec"], lmp0[3], lmp0[3], STEP0_KINETIC_TOL)
    check("step 0: E_rot (writer's state)", erot_writer, lmp0[4], lmp0[4], STEP0_KINETIC_TOL)
    check("step 0: E_rot (our reader)", ref["erot"], lmp0[4], lmp0[4], STEP0_KINETIC_TOL)
    check("shear start: KE_pec at rest", 0.0, lmp_start[3], max(lmp0[3], 1e-300), 1e-12)
    check(f"step {n}: P_vir", p_ours, lmp_end[1], lmp_end[1], END_TOL)
    check(f"step {n}: sigma_xy, /P", s_ours, lmp_end[2], lmp_end[1], END_TOL)
    print("| quantity (reduced units) | grantherm | LAMMPS | difference / scale | tolerance | ok |")
    print("|---|---|---|---|---|---|")
    for what, a, b, d, tol, ok in rows:
        print(f"| {what} | {a:.12g} | {b:.12g} | {d:+.2e} | {tol:g} | {'yes' if ok else 'NO'} |")
    print(f"sigma_xy at step {n} relative to itself: {(s_ours - lmp_end[2]) / lmp_end[2]:+.2e}; "
          f"P and sigma_xy moved from step 0 by {(lmp_end[1] - p0) / p0:+.2e} and {(lmp_end[2] - lmp0[2]) / lmp0[2]:+.2e} of themselves (LAMMPS)")
    if not all(row[-1] for row in rows):
        print("FAIL: grantherm and LAMMPS disagree beyond the tolerance")
        return 1
    return 0


def main(argv):
    if len(argv) >= 2 and argv[1] == "deck" and len(argv) == 6:
        deck(argv[2], float(argv[3]), float(argv[4]), float(argv[5]))
        return 0
    if len(argv) >= 2 and argv[1] == "compare" and len(argv) == 11:
        return compare(*argv[2:])
    sys.exit(__doc__)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
