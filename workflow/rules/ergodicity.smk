# SPDX-License-Identifier: MIT
# The ergodicity test (included by workflow/Snakefile when the study has an `ergodicity` section;
# data/studies/ergodicity.yaml, ergodicity_paper.yaml; run by scripts/run-study).
#   prepare: the 200-particle emulsion packing every run starts from;
#   shear: T_eff by the Einstein probe, the energy series and its inherent structures;
#   ensemble: the inherent-structure ensemble at a ladder of T* by replica exchange, the measure
#     the test uses: runs from a hot start (the estimate), the same runs 4x shorter (the
#     convergence test) and runs from the cold packing (the hysteresis test);
#   paper_method: the Makse-Kurchan cooling ladder of T* (the paper's method), the same 4x shorter
#     and its heating twin;
#   compare: the verdict on the ensemble (report/), the paper's method beside it (report/paper-method/).
# The target rules ergodicity_packing and ergodicity_runs let scripts/run-study time the stages.
import configparser

E = config["ergodicity"]
E_SHEAR, E_ENSEMBLE, E_COMPARE = E["shear"], E["ensemble"], E["compare"]
E_SCENE = E["scene"]
E_N = int(E.get("particles", 200))                     # the scene's N, for the resource requests
# Beside a grid the test has its own directory (the grid's report is {R}/report); alone, it is the study.
ER = f"{R}/ergodicity" if "grid" in config else R
if not os.path.isfile(E_SCENE):
    raise ValueError(f"study config: ergodicity.scene {E_SCENE} does not exist")
# The paper's method is optional (scripts/run-study --skip-paper-method: --config paper_method=False)
E_PAPER = E.get("paper_method") if config.get("paper_method", True) else None
E_LADDERS = {}                                          # output name -> schedule file
if E_PAPER:
    E_LADDERS["anneal"] = E_PAPER["schedule"]
    if E_PAPER.get("shorter_schedule"):                 # the same ladder 4x shorter: the convergence test
        E_LADDERS["anneal_shorter"] = E_PAPER["shorter_schedule"]
    if E_PAPER.get("heating_schedule"):                 # the same T* reached by heating: the hysteresis test
        E_LADDERS["anneal_heating"] = E_PAPER["heating_schedule"]
for name, path in E_LADDERS.items():
    if not os.path.isfile(path):
        raise ValueError(f"study config: ergodicity.paper_method names {path}, which does not exist")


def seeds(key):
    """The replica-exchange seeds of one start, as strings (they become paths)."""
    values = E_ENSEMBLE[key]
    if not isinstance(values, list) or not all(isinstance(v, int) and v >= 0 for v in values):
        raise ValueError(f"study config: ergodicity.ensemble.{key} must be a list of integers >= 0")
    return [str(v) for v in values]


# Every ensemble run: (start, seed). A hot run and its 4x shorter twin share the seed of the
# config; the twin's sampler seed is that + 100 (independent noise, the same protocol).
# The same shear at other rates (the paper's claim is for gentle shear, rate -> 0): each entry an
# inertial number with its strain and samples; the lag window keeps its strain (max_lag scales as
# 1/I), the quenches their number.
E_RATES = E.get("rates") or []
for entry in E_RATES:
    if not all(k in entry for k in ("inertial_number", "strain", "samples")):
        raise ValueError("study config: every ergodicity.rates entry needs inertial_number, strain and samples")
E_RATE_FILES = [f"{ER}/shear_I{entry['inertial_number']}.h5" for entry in E_RATES]


def scene_inertial_number():
    scene = configparser.ConfigParser(inline_comment_prefixes="#")
    scene.read(E_SCENE)
    return scene.getfloat("shear", "inertial-number")


def rate_entry(inertial):
    return next(e for e in E_RATES if str(e["inertial_number"]) == inertial)


E_RUNS = ([("hot", s) for s in seeds("hot_seeds")] + [("shorter", s) for s in seeds("hot_seeds")]
          + [("cold", s) for s in seeds("cold_seeds")])
E_ENSEMBLES = [f"{ER}/ensemble_{start}_s{seed}.h5" for (start, seed) in E_RUNS]
E_ANNEALS = [f"{ER}/{name}.h5" for name in E_LADDERS]
TARGETS += [f"{ER}/prep.h5", f"{ER}/shear.h5", *E_RATE_FILES, *E_ENSEMBLES, *E_ANNEALS, f"{ER}/report"]

localrules: ergodicity_packing, ergodicity_runs, ergodicity_compare


def ensemble_steps(start):
    return E_ENSEMBLE["shorter_steps" if start == "shorter" else "steps"]


def ensemble_minutes(start):
    """Every rung's steps (the hot start's too) at the measured cost of a replica-step, N = 200."""
    rungs = len(E_ENSEMBLE["temperatures"])
    steps = ensemble_steps(start) + (E_ENSEMBLE["hot_steps"] if start != "cold" else 0)
    seconds = rungs * steps * COST["ensemble_s_per_million_replica_steps"] * 1e-6 * E_N / 200.0 + COST["startup_s"]
    return max(1, ceil(COST["safety"] * seconds / 60.0))


def shear_minutes(strain=None, inertial=None):
    """The shear's steps, strain x steps per strain at the inertial number, at the measured cost."""
    strain = float(E_SHEAR["strain"]) if strain is None else float(strain)
    inertial = scene_inertial_number() if inertial is None else float(inertial)
    steps = strain * COST["steps_per_strain_at_I1"]["emulsion"] / inertial
    seconds = steps * E_N * COST["ns_per_particle_step"]["frictionless"] * 1e-9 + COST["startup_s"]
    return max(1, ceil(COST["safety"] * seconds / 60.0))


rule ergodicity_prepare:
    output: f"{ER}/prep.h5"
    log: f"{ER}/logs/prep.log"
    params: exe=SHEAR_MD, scene=E_SCENE
    threads: 1
    resources: runtime=lambda w: max(1, ceil(COST["safety"] * COST["prepare_s"] * E_N / 1000 / 60)), mem_mb=memory(E_N)
    shell: "{RUN_POINT} {output} - 0 -- {params.exe} --scene {params.scene} --run.stages prepare > {log} 2>&1"

rule ergodicity_shear:
    input: prep=rules.ergodicity_prepare.output
    output: f"{ER}/shear.h5"
    log: f"{ER}/logs/shear.log"
    params: exe=SHEAR_MD, scene=E_SCENE, strain=E_SHEAR["strain"], samples=E_SHEAR["samples"],
            probe=E_SHEAR["probe_force"], max_lag=E_SHEAR["max_lag"], inherent=E_SHEAR["inherent_every"],
            discard=E_SHEAR.get("discard_strain", 0)
    threads: 1
    resources: runtime=lambda w: shear_minutes(), mem_mb=memory(E_N)
    group: lambda w: short(shear_minutes())
    shell: "{RUN_POINT} {output} - 0 -- {params.exe} --scene {params.scene} --run.stages shear --packing.from {input.prep} "
           "--shear.strain {params.strain} --output.samples {params.samples} --measure.msd 1 "
           "--measure.probe-force {params.probe} --measure.max-lag {params.max_lag} --measure.discard-strain {params.discard} "
           "--measure.inherent-every {params.inherent} > {log} 2>&1"

rule ergodicity_shear_rate:
    # the same shear at another inertial number: the lag window at the same strain, the same quenches
    input: prep=rules.ergodicity_prepare.output
    output: f"{ER}/shear_I{{inertial}}.h5"
    log: f"{ER}/logs/shear_I{{inertial}}.log"
    params: exe=SHEAR_MD, scene=E_SCENE, probe=E_SHEAR["probe_force"], inherent=E_SHEAR["inherent_every"],
            strain=lambda w: rate_entry(w.inertial)["strain"], samples=lambda w: rate_entry(w.inertial)["samples"],
            max_lag=lambda w: float(E_SHEAR["max_lag"]) * scene_inertial_number() / float(w.inertial),
            discard=E_SHEAR.get("discard_strain", 0)
    priority: 5
    threads: 1
    resources: runtime=lambda w: shear_minutes(rate_entry(w.inertial)["strain"], w.inertial), mem_mb=memory(E_N)
    group: lambda w: short(shear_minutes(rate_entry(w.inertial)["strain"], w.inertial))
    shell: "{RUN_POINT} {output} - 0 -- {params.exe} --scene {params.scene} --run.stages shear --packing.from {input.prep} "
           "--shear.inertial-number {wildcards.inertial} --shear.strain {params.strain} --output.samples {params.samples} "
           "--measure.msd 1 --measure.probe-force {params.probe} --measure.max-lag {params.max_lag} "
           "--measure.discard-strain {params.discard} --measure.inherent-every {params.inherent} > {log} 2>&1"

rule ensemble:
    # canonical replica exchange on the rungs' temperatures (units of E/N of the prepared packing)
    input: prep=rules.ergodicity_prepare.output
    output: f"{ER}/ensemble_{{start}}_s{{seed}}.h5"
    log: f"{ER}/logs/ensemble_{{start}}_s{{seed}}.log"
    wildcard_constraints: start="hot|shorter|cold"
    params: exe=REPLICA_EXCHANGE, temperatures=" ".join(str(t) for t in E_ENSEMBLE["temperatures"]),
            swap=E_ENSEMBLE["swap_every"], sample=E_ENSEMBLE["sample_every"],
            steps=lambda w: ensemble_steps(w.start),
            quench=lambda w: E_ENSEMBLE["shorter_quench_every" if w.start == "shorter" else "quench_every"],
            seed=lambda w: int(w.seed) + (100 if w.start == "shorter" else 0),
            start=lambda w: "" if w.start == "cold" else f"--ladder.start hot --ladder.hot-steps {E_ENSEMBLE['hot_steps']}"
    threads: 1
    resources: runtime=lambda w: ensemble_minutes(w.start), mem_mb=memory(E_N, len(E_ENSEMBLE["temperatures"]))
    group: lambda w: short(ensemble_minutes(w.start))
    shell: "{RUN_POINT} {output} - 0 -- {params.exe} --packing.from {input.prep} --ladder.temperatures '{params.temperatures}' "
           "--ladder.swap-every {params.swap} --measure.sample-every {params.sample} --run.steps {params.steps} "
           "--measure.quench-every {params.quench} --sampler.seed {params.seed} {params.start} > {log} 2>&1"

rule paper_method:
    # the Makse-Kurchan ladder, longest job of the default study: started first
    input: prep=rules.ergodicity_prepare.output, schedule=lambda w: E_LADDERS[w.name]
    output: f"{ER}/{{name}}.h5"
    log: f"{ER}/logs/{{name}}.log"
    wildcard_constraints: name="anneal|anneal_shorter|anneal_heating"
    params: exe=ANNEAL
    priority: 10
    threads: 1
    resources: runtime=lambda w: anneal_minutes(E_LADDERS[w.name], E_N), mem_mb=memory(E_N)
    group: lambda w: short(anneal_minutes(E_LADDERS[w.name], E_N))
    shell: "{RUN_POINT} {output} - 0 -- {params.exe} --schedule {input.schedule} --packing.from {input.prep} > {log} 2>&1"

rule ergodicity_packing:
    input: rules.ergodicity_prepare.output

rule ergodicity_runs:
    input: f"{ER}/shear.h5", E_RATE_FILES, E_ENSEMBLES, E_ANNEALS

rule ergodicity_compare:
    # the test: the sheared packings' inherent structures against the inherent-structure ensemble;
    # then the paper's method beside it (E as sampled; its inherent control inside)
    input: shear=f"{ER}/shear.h5", rates=E_RATE_FILES, ensembles=E_ENSEMBLES, anneals=E_ANNEALS
    output: directory(f"{ER}/report")
    log: ensemble=f"{ER}/logs/compare.log", paper=f"{ER}/logs/compare_paper_method.log"
    params: exe=COMPARE,
            runs=" ".join({"hot": "--anneal", "shorter": "--anneal-shorter", "cold": "--anneal-heating"}[start]
                          + f" {ER}/ensemble_{start}_s{seed}.h5" for (start, seed) in E_RUNS),
            ladders=" ".join(f"--{name.replace('_', '-')} {ER}/{name}.h5" for name in E_LADDERS),
            common=(f"--discard {E_COMPARE['discard']} --bootstrap {E_COMPARE['bootstrap']} "
                    f"--target-strain {E_COMPARE['target_strain']} --target-seeds {E_COMPARE['target_seeds']}"),
            blocks=E_ENSEMBLE["blocks"],
            rates=" ".join(f"--rate-shear {f}" for f in E_RATE_FILES)
    run:
        # The paper's method first, so that the main report can show its answer beside the flat
        # measure's and X_IS (compare --paper-method-summary); its report then moves inside.
        beside = ""
        if E_LADDERS:
            shell("rm -rf {output}.paper-method && {params.exe} --shear {input.shear} {params.ladders} "
                  "--out {output}.paper-method {params.common} > {log.paper} 2>&1")
            beside = f"--paper-method-summary {output}.paper-method/summary.json --paper-method-dir paper-method"
        shell("{params.exe} --shear {input.shear} --energy inherent {params.runs} --ensemble-blocks {params.blocks} "
              "--out {output} {params.common} {beside} {params.rates} > {log.ensemble} 2>&1")
        if E_LADDERS:
            shell("mv {output}.paper-method {output}/paper-method")
