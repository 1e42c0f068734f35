# SPDX-License-Identifier: MIT
# The paper's study over a grid (included by workflow/Snakefile when the study has a `grid`):
# the sheared N = 1000 packings at every (friction, phi, rate, probe force), the linear-response
# scans, the ISF runs, the flow curves, the 200-particle emulsion with the paper's Makse-Kurchan
# annealing at every emulsion rate, and the study report with the claims table.
def texts(values, key):
    """The sweep values as the strings that go into paths (YAML 0.50 would become '0.5')."""
    if not isinstance(values, list) or not values:
        config_error(f"'{key}' must be a non-empty list of quoted values")
    for v in values:
        if not isinstance(v, str):
            config_error(f"'{key}' holds {v!r}; quote every value (\"{v}\")")
    return values


# Every key a grid study may hold, by section: a misspelt key would otherwise be ignored and the
# study run without it (its claims then resting on a default nobody chose).
GRID_KEYS = {
    "grid": {"friction", "phi", "rate", "force", "particles", "prepare_friction", "strain", "samples",
             "reference_pressure", "discard_strain", "max_lag_strain"},
    "scan": {"points", "forces", "realisations", "strain", "samples"},
    "isf": {"points", "switch_on_force", "isf_force", "realisations", "strain", "samples"},
    "emulsion": {"scene", "particles", "rate", "probe_force", "strain", "samples", "inherent_every"},
    "anneal": {"schedules"},
    "compare": {"anneal", "anneal_shorter", "target_strain", "target_seeds", "discard", "bootstrap"},
    "report": {"parametric"},
    "damping": {"points", "damping_ratio"},
    "relax": {"points", "strain", "samples", "seeds"},
}
# Sections a grid study may leave out: the claims they feed then say they were not run.
OPTIONAL_SECTIONS = {"damping", "relax"}
REQUIRED_KEYS = {"grid": {"friction", "phi", "rate", "force", "strain", "samples", "reference_pressure"},
                 "scan": {"forces", "realisations", "strain", "samples"},
                 "isf": {"switch_on_force", "isf_force", "realisations", "strain", "samples"},
                 "emulsion": {"scene", "rate", "probe_force", "strain", "samples"},
                 "anneal": {"schedules"}, "compare": {"anneal", "discard", "bootstrap"}, "report": {"parametric"},
                 "damping": {"points", "damping_ratio"}, "relax": {"points", "strain"}}
TOP_KEYS = set(GRID_KEYS) | {"study", "results", "build", "seeds", "cost", "group_below_minutes", "ergodicity"}
for key in set(config) - TOP_KEYS:
    config_error(f"unknown key '{key}'; allowed: {', '.join(sorted(TOP_KEYS))}")
for section, keys in GRID_KEYS.items():
    if section in OPTIONAL_SECTIONS and section not in config:
        continue
    if not isinstance(config.get(section), dict):
        config_error(f"a grid study needs the section '{section}' (keys: {', '.join(sorted(keys))})")
    unknown = set(config[section]) - keys
    if unknown:
        config_error(f"unknown key {section}.{sorted(unknown)[0]}; allowed in '{section}': {', '.join(sorted(keys))}")
    missing = REQUIRED_KEYS[section] - set(config[section])
    if missing:
        config_error(f"'{section}' lacks {', '.join(sorted(missing))}, which the claims need")
G, SCAN, ISF, EMU, ANN, CMP = (config[k] for k in ("grid", "scan", "isf", "emulsion", "anneal", "compare"))
FRICTION = texts(G["friction"], "grid.friction")
PHI = texts(G["phi"], "grid.phi")
RATE = texts(G["rate"], "grid.rate")
FORCE = ["0"] + texts(G["force"], "grid.force")        # F0: the unperturbed run (D_z, stress, T_K)
SEED = texts(config["seeds"], "seeds")
for f in FRICTION:
    if f not in ("frictional", "frictionless"):
        config_error(f"grid.friction holds '{f}'; allowed: frictional, frictionless")
if len(RATE) < 4:
    config_error("grid.rate needs at least 4 rates (the Herschel-Bulkley fit of flow_curves)")


def scene(friction, phi):
    path = f"data/scenes/paper_{friction}_phi{phi}.ini"
    if not os.path.isfile(path):
        config_error(f"no scene {path} for friction={friction}, phi={phi}")
    return path


def inertial(rate):
    """The reading of the paper's rates (docs/engine.md): I = 10 r."""
    return 10.0 * float(rate)


def points(section, key):
    """(friction, phi, rate) triples of a section: every grid point, or an explicit list."""
    chosen = section.get(key, "grid")
    if chosen == "grid":
        return [(f, p, r) for f in FRICTION for p in PHI for r in RATE]
    return [(q["friction"], str(q["phi"]), str(q["rate"])) for q in chosen]


def by_friction(value, friction, key):
    """A grid value given per friction ({frictional: x, frictionless: y}) or for both."""
    if isinstance(value, dict) and set(value) & {"frictional", "frictionless"}:
        if friction not in value:
            config_error(f"'{key}' gives no value for {friction}")
        return value[friction]
    return value


def strain_of(section, rate, friction=None, key="strain"):
    """A section's strain (or another strain key): one number, a map rate -> strain, or either
    of those per friction."""
    s = section[key] if key in section else 0
    if friction is not None:
        s = by_friction(s, friction, key)
    return float(s[rate]) if isinstance(s, dict) else float(s)


# Run time [min] requested from a scheduler, from the measured cost of the shear MD
# (docs/workflow.md, bench/measurement_cost): steps = strain * steps_per_strain_at_I1 / I, each costing
# ns_per_particle_step * N, replicas (switch-on, ISF, scan) as extra strain of the same system;
# times the safety factor (the cost per step varies with phi and with the other jobs on a node).
def steps_per_strain(friction, phi, rate):
    table = COST["steps_per_strain_at_I1"]
    at_one = table["emulsion"] if phi == "emulsion" else table[friction].get(phi)
    if at_one is None:
        raise ValueError(f"cost.steps_per_strain_at_I1 has no entry for {friction} phi = {phi}; measure it (docs/workflow.md)")
    return at_one / inertial(rate)


def minutes(friction, phi, rate, strain, n, replica_strain=0.0):
    steps = (strain + replica_strain) * steps_per_strain(friction, phi, rate)
    seconds = n * steps * COST["ns_per_particle_step"][friction] * 1e-9 + COST["startup_s"]
    return max(1, ceil(COST["safety"] * seconds / 60.0))


N_GRID = int(G.get("particles") or 1000)                # the paper scenes hold N = 1000
# The preparation's Coulomb mu (shear_md prepare.friction): "contact" keeps the scene's friction
# while the packing is made (frictional states jam at the frictional phi_J); "0" makes it
# frictionless and switches friction on for the shear, so frictional states below jamming exist.
PREP_FRICTION = str(G.get("prepare_friction", "contact"))
N_EMU = int(EMU.get("particles") or 200)
COUNT = f"--particles.count {N_GRID}"
P_REF = G["reference_pressure"]
# The start-up transient every grid run discards (shear_md measure.discard-strain): the paper
# averages in the steady state only. Each rate's strain must leave a measured part after it.
DISCARD = float(G.get("discard_strain", 0))
for f in FRICTION:
    for r in RATE:
        if strain_of(G, r, f) <= DISCARD:
            config_error(f"grid.strain for {f} rate {r} is {strain_of(G, r, f)}, not above grid.discard_strain = {DISCARD}")


# The longest lag of the MSD and AD as a strain (grid.max_lag_strain, one number or one per
# friction; 0: a sixteenth of the measured run): the fit window must reach the diffusive regime at
# every rate, which a window proportional to the run cannot promise when the strains differ.
def max_lag_option(friction, rate):
    lag = strain_of(G, rate, friction, "max_lag_strain")
    return f"--measure.max-lag lagstrain:{lag}" if lag > 0 else ""


def charge_seed(seed, force):
    """Each probe force its own charges (independent runs, not one run seen twice): the seed's
    block of 100, offset by the force's place in grid.force."""
    return 100 * int(seed) + FORCE.index(force)

localrules: flow_curves, compare, report

PREP = expand(f"{R}/prep/{{friction}}_phi{{phi}}_s{{seed}}.h5", friction=FRICTION, phi=PHI, seed=SEED)
SHEAR = expand(f"{R}/shear/{{friction}}/phi{{phi}}/r{{rate}}/F{{force}}_s{{seed}}.h5",
               friction=FRICTION, phi=PHI, rate=RATE, force=FORCE, seed=SEED)
SCANS = [f"{R}/scan/{f}/phi{p}/r{r}_s{s}.h5" for (f, p, r) in points(SCAN, "points") for s in SEED]
ISFS = [f"{R}/isf/{f}/phi{p}/r{r}_s{s}.h5" for (f, p, r) in points(ISF, "points") for s in SEED]
FLOWS = expand(f"{R}/flow/{{friction}}_phi{{phi}}_s{{seed}}.h5", friction=FRICTION, phi=PHI, seed=SEED)
EMU_RATE = texts(EMU["rate"], "emulsion.rate")
EMU_SHEAR = expand(f"{R}/emulsion/shear_r{{rate}}_s{{seed}}.h5", rate=EMU_RATE, seed=SEED)
SCHEDULES = ANN["schedules"]                            # name -> schedule file (data/schedules/)
ANNEALS = expand(f"{R}/emulsion/anneal_{{schedule}}_s{{seed}}.h5", schedule=list(SCHEDULES), seed=SEED)
COMPARES = expand(f"{R}/emulsion/compare_r{{rate}}_s{{seed}}", rate=EMU_RATE, seed=SEED)
# every run is a target, not only the report: Snakemake 7 does not rebuild a deleted
# intermediate while the final target exists and is newer
TARGETS += [*PREP, *SHEAR, *SCANS, *ISFS, *FLOWS, *EMU_SHEAR, *ANNEALS, *COMPARES, f"{R}/report"]

rule prepare:
    # the packing every run at this (friction, phi, seed) starts from
    output: f"{R}/prep/{{friction}}_phi{{phi}}_s{{seed}}.h5"
    log: f"{R}/logs/prep/{{friction}}_phi{{phi}}_s{{seed}}.log"
    params: exe=SHEAR_MD, scene=lambda w: scene(w.friction, w.phi), particles=COUNT, prep_friction=PREP_FRICTION
    threads: 1
    resources: runtime=lambda w: max(1, ceil(COST["safety"] * COST["prepare_s"] * N_GRID / 1000 / 60)),
               mem_mb=memory(N_GRID)
    shell: "{RUN_POINT} {output} - 0 -- {params.exe} --scene {params.scene} {params.particles} "
           "--packing.seed {wildcards.seed} --prepare.friction {params.prep_friction} --run.stages prepare > {log} 2>&1"

def unperturbed(w):
    """A probe run's unperturbed twin (F0, same rate and seed): its sheared pressure scales the force."""
    return [] if float(w.force) == 0 else [f"{R}/shear/{w.friction}/phi{w.phi}/r{w.rate}/F0_s{w.seed}.h5"]

rule shear:
    # F0: the unperturbed run; F = x: the permanent probe force x P_shear d_L^2 (Einstein route),
    # P_shear the pressure of F0 (study_report checks D_z(f)/D_z(0) for linear response)
    input: prep=rules.prepare.output, unperturbed=unperturbed
    output: f"{R}/shear/{{friction}}/phi{{phi}}/r{{rate}}/F{{force}}_s{{seed}}.h5"
    log: f"{R}/logs/shear/{{friction}}_phi{{phi}}_r{{rate}}_F{{force}}_s{{seed}}.log"
    params: exe=SHEAR_MD, scene=lambda w: scene(w.friction, w.phi), particles=COUNT, pref=P_REF,
            strain=lambda w: strain_of(G, w.rate, w.friction), samples=G["samples"],
            inertial=lambda w: inertial(w.rate), discard=DISCARD,
            max_lag=lambda w: max_lag_option(w.friction, w.rate),
            sheared=lambda w, input: f"--sheared {input.unperturbed}" if input.unperturbed else "",
            probe=lambda w: "" if float(w.force) == 0 else
                f"--measure.probe-force Pd2:{w.force} --measure.charge-seed {charge_seed(w.seed, w.force)}"
    threads: 1
    resources: runtime=lambda w: minutes(w.friction, w.phi, w.rate, strain_of(G, w.rate, w.friction), N_GRID),
               mem_mb=memory(N_GRID)
    group: lambda w: short(minutes(w.friction, w.phi, w.rate, strain_of(G, w.rate, w.friction), N_GRID))
    shell: "{RUN_POINT} {params.sheared} {output} {input.prep} {params.pref} -- {params.exe} --scene {params.scene} {params.particles} "
           "--run.stages shear --packing.from {input.prep} rate:{params.inertial} --shear.strain {params.strain} "
           "--output.samples {params.samples} --measure.msd 1 --measure.discard-strain {params.discard} {params.max_lag} "
           "{params.probe} > {log} 2>&1"

def in_grid(section, name):
    """A scan, ISF or relaxation point scales its forces by the sheared pressure of the grid's
    unperturbed run at that point, so the point must be one of the grid's."""
    for (f, p, r) in points(section, "points"):
        if f not in FRICTION or p not in PHI or r not in RATE:
            config_error(f"{name}.points holds friction={f}, phi={p}, rate={r}, which is not a point of the grid "
                         f"(its forces are scaled by the grid's unperturbed run there)")
in_grid(SCAN, "scan")
in_grid(ISF, "isf")


def grid_unperturbed(w):
    """The grid's unperturbed run at a point: its sheared pressure scales a scan's or ISF run's forces."""
    return f"{R}/shear/{w.friction}/phi{w.phi}/r{w.rate}/F0_s{w.seed}.h5"

def scan_replica_strain(rate):
    # each force runs its realisations over the scan lag (a sixteenth of the run by default)
    return len(SCAN["forces"]) * SCAN["realisations"] * strain_of(SCAN, rate) / 16.0

rule scan:
    # the linear-response scan: R(t)/f = AD/f for several forces from the same origins, the forces
    # in units of the sheared pressure P_shear d_L^2 (P_shear from the grid's unperturbed run)
    input: prep=rules.prepare.output, unperturbed=grid_unperturbed
    output: f"{R}/scan/{{friction}}/phi{{phi}}/r{{rate}}_s{{seed}}.h5"
    log: f"{R}/logs/scan/{{friction}}_phi{{phi}}_r{{rate}}_s{{seed}}.log"
    params: exe=SHEAR_MD, scene=lambda w: scene(w.friction, w.phi), particles=COUNT, pref=P_REF,
            strain=lambda w: strain_of(SCAN, w.rate), samples=SCAN["samples"],
            inertial=lambda w: inertial(w.rate),
            forces="Pd2:" + ",".join(texts(SCAN["forces"], "scan.forces")), realisations=SCAN["realisations"]
    threads: 1
    resources: runtime=lambda w: minutes(w.friction, w.phi, w.rate, strain_of(SCAN, w.rate), N_GRID, scan_replica_strain(w.rate)),
               mem_mb=memory(N_GRID, len(SCAN["forces"]) * SCAN["realisations"])
    group: lambda w: short(minutes(w.friction, w.phi, w.rate, strain_of(SCAN, w.rate), N_GRID, scan_replica_strain(w.rate)))
    shell: "{RUN_POINT} --sheared {input.unperturbed} {output} {input.prep} {params.pref} -- {params.exe} --scene {params.scene} {params.particles} "
           "--run.stages shear --packing.from {input.prep} rate:{params.inertial} --shear.strain {params.strain} "
           "--output.samples {params.samples} --measure.msd 1 --measure.charge-seed {wildcards.seed} "
           "--measure.scan-forces {params.forces} --measure.scan-realisations {params.realisations} > {log} 2>&1"

def isf_minutes(w):
    # switch-on and ISF realisations, each over the longest lag (the grid's, or a sixteenth of the run)
    strain = strain_of(ISF, w.rate, w.friction)
    lag = strain_of(G, w.rate, w.friction, "max_lag_strain") or strain / 16.0
    return minutes(w.friction, w.phi, w.rate, strain, N_GRID, 2 * ISF["realisations"] * lag)

rule isf:
    # an unperturbed main run with switch-on mobility replicas (Einstein T_eff at all lags) and
    # ISF replicas (F_s, chi_k): the ISF parametric plot against the Einstein T_eff; forces in units
    # of the sheared pressure (the grid's unperturbed run at this point), the grid's start-up
    # discarded and its lag window, so that F_s decays as far as the grid's MSD window reaches
    input: prep=rules.prepare.output, unperturbed=grid_unperturbed
    output: f"{R}/isf/{{friction}}/phi{{phi}}/r{{rate}}_s{{seed}}.h5"
    log: f"{R}/logs/isf/{{friction}}_phi{{phi}}_r{{rate}}_s{{seed}}.log"
    params: exe=SHEAR_MD, scene=lambda w: scene(w.friction, w.phi), particles=COUNT, pref=P_REF,
            strain=lambda w: strain_of(ISF, w.rate, w.friction), samples=ISF["samples"],
            inertial=lambda w: inertial(w.rate), switch_on=f"Pd2:{ISF['switch_on_force']}",
            isf=f"Pd2:{ISF['isf_force']}", realisations=ISF["realisations"], discard=DISCARD,
            max_lag=lambda w: max_lag_option(w.friction, w.rate)
    threads: 1
    resources: runtime=lambda w: isf_minutes(w), mem_mb=memory(N_GRID, 2 * ISF["realisations"])
    group: lambda w: short(isf_minutes(w))
    shell: "{RUN_POINT} --sheared {input.unperturbed} {output} {input.prep} {params.pref} -- {params.exe} --scene {params.scene} {params.particles} "
           "--run.stages shear --packing.from {input.prep} rate:{params.inertial} --shear.strain {params.strain} "
           "--output.samples {params.samples} --measure.msd 1 --measure.charge-seed {wildcards.seed} "
           "--measure.discard-strain {params.discard} {params.max_lag} --measure.switch-on-force {params.switch_on} --measure.switch-on-realisations {params.realisations} "
           "--measure.isf-force {params.isf} --measure.isf-realisations {params.realisations} > {log} 2>&1"

# A second damping model (section `damping`, optional): the unperturbed run at every grid rate with
# another damping ratio, for the T_K exponents' sensitivity to the damping the paper leaves open.
DAMP = config.get("damping", {})
DAMP_POINTS = [(q["friction"], str(q["phi"])) for q in DAMP.get("points", [])]
DAMP_ZETA = str(DAMP.get("damping_ratio", ""))
for (f, p) in DAMP_POINTS:
    if f not in FRICTION or p not in PHI:
        config_error(f"damping.points holds friction={f}, phi={p}, which is not a (friction, phi) of the grid")
if DAMP_POINTS and not (0 <= float(DAMP_ZETA) < 1):
    config_error(f"damping.damping_ratio = {DAMP_ZETA}; allowed: a number in [0, 1) (the normal damping ratio zeta)")
DAMPING = [f"{R}/damping/{f}/phi{p}/r{r}/zeta{DAMP_ZETA}_s{s}.h5" for (f, p) in DAMP_POINTS for r in RATE for s in SEED]

rule damping:
    # as the grid's unperturbed run (same packing, rate, strain, discard, window), another zeta
    input: prep=rules.prepare.output
    output: f"{R}/damping/{{friction}}/phi{{phi}}/r{{rate}}/zeta{{zeta}}_s{{seed}}.h5"
    log: f"{R}/logs/damping/{{friction}}_phi{{phi}}_r{{rate}}_zeta{{zeta}}_s{{seed}}.log"
    params: exe=SHEAR_MD, scene=lambda w: scene(w.friction, w.phi), particles=COUNT, pref=P_REF,
            strain=lambda w: strain_of(G, w.rate, w.friction), samples=G["samples"],
            inertial=lambda w: inertial(w.rate), discard=DISCARD, max_lag=lambda w: max_lag_option(w.friction, w.rate)
    threads: 1
    resources: runtime=lambda w: minutes(w.friction, w.phi, w.rate, strain_of(G, w.rate, w.friction), N_GRID),
               mem_mb=memory(N_GRID)
    group: lambda w: short(minutes(w.friction, w.phi, w.rate, strain_of(G, w.rate, w.friction), N_GRID))
    shell: "{RUN_POINT} {output} {input.prep} {params.pref} -- {params.exe} --scene {params.scene} {params.particles} "
           "--run.stages shear --packing.from {input.prep} rate:{params.inertial} --shear.strain {params.strain} "
           "--output.samples {params.samples} --measure.msd 1 --measure.discard-strain {params.discard} {params.max_lag} "
           "--contact.damping-ratio {wildcards.zeta} > {log} 2>&1"

# The relaxation after the shear stops (section `relax`, optional): sheared into its steady state
# (past grid.discard_strain), then the shear is stopped and the packing relaxed at fixed volume
# (shear_md shear.relax-after): a packing without a yield stress loses its shear stress.
RELAX = config.get("relax", {})
if RELAX:
    in_grid(RELAX, "relax")
    for (f, p, r) in points(RELAX, "points"):
        if strain_of(RELAX, r, f) <= DISCARD:
            config_error(f"relax.strain is {strain_of(RELAX, r, f)}, not above grid.discard_strain = {DISCARD}")
# relax.seeds: one packing per seed (its own preparation), the share of packings that keep a
# residual stress being the statistic; the grid's seeds where not given
RELAX_SEED = texts(RELAX["seeds"], "relax.seeds") if "seeds" in RELAX else SEED
RELAXES = [f"{R}/relax/{f}/phi{p}/r{r}_s{s}.h5" for (f, p, r) in (points(RELAX, "points") if RELAX else []) for s in RELAX_SEED]
TARGETS += [*DAMPING, *RELAXES]

def relax_minutes(w):
    # the shear, then the relaxation, which costs at most what a preparation's does
    return (minutes(w.friction, w.phi, w.rate, strain_of(RELAX, w.rate, w.friction), N_GRID)
            + max(1, ceil(COST["safety"] * COST["prepare_s"] * N_GRID / 1000 / 60)))

rule relax:
    input: prep=rules.prepare.output
    output: f"{R}/relax/{{friction}}/phi{{phi}}/r{{rate}}_s{{seed}}.h5"
    log: f"{R}/logs/relax/{{friction}}_phi{{phi}}_r{{rate}}_s{{seed}}.log"
    params: exe=SHEAR_MD, scene=lambda w: scene(w.friction, w.phi), particles=COUNT, pref=P_REF,
            strain=lambda w: strain_of(RELAX, w.rate, w.friction), samples=RELAX.get("samples", 1000),
            inertial=lambda w: inertial(w.rate), discard=DISCARD
    threads: 1
    # the relaxation itself costs at most prepare.max-relaxation-time, as a preparation's does
    resources: runtime=lambda w: relax_minutes(w), mem_mb=memory(N_GRID)
    shell: "{RUN_POINT} {output} {input.prep} {params.pref} -- {params.exe} --scene {params.scene} {params.particles} "
           "--run.stages shear --packing.from {input.prep} rate:{params.inertial} --shear.strain {params.strain} "
           "--output.samples {params.samples} --measure.discard-strain {params.discard} --shear.relax-after 1 > {log} 2>&1"

rule flow_curves:
    # Herschel-Bulkley and the power laws over the unperturbed runs of one (friction, phi)
    input: expand(f"{R}/shear/{{{{friction}}}}/phi{{{{phi}}}}/r{{rate}}/F0_s{{{{seed}}}}.h5", rate=RATE)
    output: f"{R}/flow/{{friction}}_phi{{phi}}_s{{seed}}.h5"
    log: f"{R}/logs/flow/{{friction}}_phi{{phi}}_s{{seed}}.log"
    params: exe=FLOW_CURVES
    shell: "{params.exe} --out {output} {input} > {log} 2>&1"

# The paper's method of the ergodicity test at every emulsion rate, as four thin rules: prepare the 200-particle emulsion, shear it,
# anneal from the same packing along each schedule file of the config, compare.
rule emulsion_prepare:
    output: f"{R}/emulsion/prep_s{{seed}}.h5"
    log: f"{R}/logs/emulsion/prep_s{{seed}}.log"
    params: exe=SHEAR_MD, scene=EMU["scene"], particles=f"--particles.count {N_EMU}"
    threads: 1
    resources: runtime=lambda w: max(1, ceil(COST["safety"] * COST["prepare_s"] * N_EMU / 1000 / 60)), mem_mb=memory(N_EMU)
    shell: "{RUN_POINT} {output} - 0 -- {params.exe} --scene {params.scene} {params.particles} "
           "--packing.seed {wildcards.seed} --run.stages prepare > {log} 2>&1"

rule emulsion_shear:
    input: prep=rules.emulsion_prepare.output
    output: f"{R}/emulsion/shear_r{{rate}}_s{{seed}}.h5"
    log: f"{R}/logs/emulsion/shear_r{{rate}}_s{{seed}}.log"
    params: exe=SHEAR_MD, scene=EMU["scene"], particles=f"--particles.count {N_EMU}", pref=P_REF,
            strain=lambda w: strain_of(EMU, w.rate), samples=EMU["samples"], inertial=lambda w: inertial(w.rate),
            probe=f"Pd2:{EMU['probe_force']}",
            inherent=f"--measure.inherent-every {EMU['inherent_every']}" if EMU.get("inherent_every") else ""
    threads: 1
    resources: runtime=lambda w: minutes("frictionless", "emulsion", w.rate, strain_of(EMU, w.rate), N_EMU), mem_mb=memory(N_EMU)
    group: lambda w: short(minutes("frictionless", "emulsion", w.rate, strain_of(EMU, w.rate), N_EMU))
    shell: "{RUN_POINT} {output} {input.prep} {params.pref} -- {params.exe} --scene {params.scene} {params.particles} "
           "--run.stages shear --packing.from {input.prep} rate:{params.inertial} --shear.strain {params.strain} "
           "--output.samples {params.samples} --measure.msd 1 --measure.charge-seed {wildcards.seed} "
           "--measure.probe-force {params.probe} {params.inherent} > {log} 2>&1"

rule anneal:
    # the schedule file is an input: editing it (or pointing the config at another) reruns
    input: prep=rules.emulsion_prepare.output, schedule=lambda w: SCHEDULES[w.schedule]
    output: f"{R}/emulsion/anneal_{{schedule}}_s{{seed}}.h5"
    log: f"{R}/logs/emulsion/anneal_{{schedule}}_s{{seed}}.log"
    params: exe=ANNEAL, seed=lambda w: w.seed
    threads: 1
    resources: runtime=lambda w: anneal_minutes(SCHEDULES[w.schedule], N_EMU), mem_mb=memory(N_EMU)
    group: lambda w: short(anneal_minutes(SCHEDULES[w.schedule], N_EMU))
    shell: "{RUN_POINT} {output} - 0 -- {params.exe} --schedule {input.schedule} --packing.from {input.prep} "
           "--sampler.seed {params.seed} > {log} 2>&1"

rule compare:
    # compare.anneal: the ladders whose leaves give E_final(T*); compare.anneal_shorter (optional):
    # the same ladders annealed for a shorter time, the report's convergence check;
    # compare.target_strain/target_seeds (optional): the length the error bars are extrapolated to.
    input: shear=f"{R}/emulsion/shear_r{{rate}}_s{{seed}}.h5",
           anneal=lambda w: [f"{R}/emulsion/anneal_{name}_s{w.seed}.h5" for name in CMP["anneal"]],
           shorter=lambda w: [f"{R}/emulsion/anneal_{name}_s{w.seed}.h5" for name in CMP.get("anneal_shorter", [])]
    output: directory(f"{R}/emulsion/compare_r{{rate}}_s{{seed}}")
    log: f"{R}/logs/emulsion/compare_r{{rate}}_s{{seed}}.log"
    params: exe=COMPARE, discard=CMP["discard"], bootstrap=CMP["bootstrap"],
            anneal=lambda w, input: " ".join(f"--anneal {a}" for a in input.anneal),
            shorter=lambda w, input: " ".join(f"--anneal-shorter {a}" for a in input.shorter),
            target=(f"--target-strain {CMP['target_strain']} --target-seeds {CMP.get('target_seeds', 0)}"
                    if CMP.get("target_strain") else "")
    shell: "{params.exe} --shear {input.shear} {params.anneal} {params.shorter} {params.target} --out {output} "
           "--discard {params.discard} --bootstrap {params.bootstrap} > {log} 2>&1"

def manifest_lines():
    """One line per result file: kind, friction, phi, rate (paper r), force (P d_L^2), seed, path."""
    rows = []
    for f in FRICTION:
        for p in PHI:
            for s in SEED:
                rows.append(("flow", f, p, "-", "-", s, f"{R}/flow/{f}_phi{p}_s{s}.h5"))
                for r in RATE:
                    for F in FORCE:
                        rows.append(("shear", f, p, r, F, s, f"{R}/shear/{f}/phi{p}/r{r}/F{F}_s{s}.h5"))
    for (f, p, r) in points(SCAN, "points"):
        for s in SEED:
            rows.append(("scan", f, p, r, "-", s, f"{R}/scan/{f}/phi{p}/r{r}_s{s}.h5"))
    for (f, p, r) in points(ISF, "points"):
        for s in SEED:
            rows.append(("isf", f, p, r, "-", s, f"{R}/isf/{f}/phi{p}/r{r}_s{s}.h5"))
    for (f, p) in DAMP_POINTS:  # the damping ratio in the force column
        for r in RATE:
            for s in SEED:
                rows.append(("damping", f, p, r, DAMP_ZETA, s, f"{R}/damping/{f}/phi{p}/r{r}/zeta{DAMP_ZETA}_s{s}.h5"))
    for (f, p, r) in (points(RELAX, "points") if RELAX else []):
        for s in RELAX_SEED:
            rows.append(("relax", f, p, r, "-", s, f"{R}/relax/{f}/phi{p}/r{r}_s{s}.h5"))
    for r in EMU_RATE:
        for s in SEED:
            rows.append(("emulsion", "frictionless", "-", r, EMU["probe_force"], s, f"{R}/emulsion/shear_r{r}_s{s}.h5"))
            rows.append(("compare", "frictionless", "-", r, "-", s, f"{R}/emulsion/compare_r{r}_s{s}"))
    return ["\t".join(row) for row in rows]

rule report:
    # every figure and the table of fitted numbers, from the result files only
    input: SHEAR, SCANS, ISFS, FLOWS, EMU_SHEAR, COMPARES, DAMPING, RELAXES
    output: directory(f"{R}/report")
    log: f"{R}/logs/report.log"
    params: exe=STUDY_REPORT, study=config["study"], manifest=manifest_lines(),
            parametric=lambda w: "{R}/shear/{friction}/phi{phi}/r{rate}/F{force}_s{seed}.h5".format(
                R=R, seed=SEED[0], **config["report"]["parametric"])
    run:
        os.makedirs(f"{R}/logs", exist_ok=True)
        manifest = f"{R}/manifest.tsv"
        with open(manifest, "w") as out:
            out.write("kind\tfriction\tphi\trate\tforce\tseed\tpath\n")
            out.write("\n".join(params.manifest) + "\n")
        shell("{params.exe} --study {params.study} --manifest {manifest} --parametric {params.parametric} "
              "--out {output} > {log} 2>&1")
        # every run's numbers in one small file for git, from which study_report --summary rebuilds
        # the claims table without the HDF5 files
        shell("workflow/scripts/summarize {R} {output}/runs.tsv >> {log} 2>&1 && cp {manifest} {output}/manifest.tsv")
