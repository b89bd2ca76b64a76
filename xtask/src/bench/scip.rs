//! The optional SCIP column: each fixed-position instance's MILP exported as free MPS, and each
//! motion instance's MINLP ([`uavflow_formulation::build_motion`]) as JSON, solved by SCIP
//! through PySCIPOpt in a Python process started by the harness (single thread, same time
//! limit).

use std::path::PathBuf;
use std::process::Command;

use anyhow::{Context, Result};
use serde_json::{json, Value};
use uavflow_formulation::{build, build_motion, export::write_mps, FormulationOptions, VarKind};
use uavflow_model::{Interval, MotionProblem, Node};

use super::suite::Instance;

/// The script the harness writes to a temporary file and runs as
/// `python3 SCRIPT TIME_LIMIT NAME=FILE.mps ...`; it prints one `result` line per file in the
/// format of [`super::record::Measurement::from_line`].
///
/// The objective is scaled by 1 / max|c_j| before solving and unscaled on output (the energies
/// are of order 1e-3 J and SCIP's epsilon is 1e-9), like the HiGHS backend does.
pub const SCRIPT: &str = r#"import json, math, resource, sys, time
from pyscipopt import Model, log, quicksum

def fmt(v):
    return "" if v is None else repr(float(v))

print("start\t" + str(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss), flush=True)
limit = float(sys.argv[1])
def read_mps(m, path):
    m.readProblem(path)
    costs = [(v, v.getObj()) for v in m.getVars()]
    cmax = max([abs(c) for _, c in costs] + [0.0])
    k = 1.0 / cmax if cmax > 0 else 1.0
    m.setObjective(quicksum((c * k) * v for v, c in costs if c != 0.0), "minimize")
    return k, 0.0

def read_motion(m, path):
    """The tracking interval with motion (uavflow_formulation::build_motion, as JSON)."""
    d = json.load(open(path))
    x = [m.addVar(name, vtype=kind, lb=lo, ub=hi)
         for name, kind, lo, hi, cost in d["vars"]]
    n, h = len(d["starts"]), d["interval_s"]
    vmin, vmax = d["speed_mps"]
    reach = h * vmax
    px = [m.addVar("px%d" % i, lb=q[0] - reach, ub=q[0] + reach) for i, q in enumerate(d["starts"])]
    py = [m.addVar("py%d" % i, lb=q[1] - reach, ub=q[1] + reach) for i, q in enumerate(d["starts"])]
    def sq(i, j):
        bx, by = (d["bases"][-1 - j] if j < 0 else (px[j], py[j]))
        return (px[i] - bx) ** 2 + (py[i] - by) ** 2
    def far(i, pt):
        q = d["starts"][i]
        return ((abs(q[0] - pt[0]) + reach) ** 2 + (abs(q[1] - pt[1]) + reach) ** 2)
    for i, q in enumerate(d["starts"]):
        step = (px[i] - q[0]) ** 2 + (py[i] - q[1]) ** 2
        m.addCons(step <= (h * vmax) ** 2, "yawcons_max_u%d" % i)
        if vmin > 0:
            m.addCons(step >= (h * vmin) ** 2, "yawcons_min_u%d" % i)
    for i in range(n):
        for j in range(i + 1, n):
            m.addCons(sq(i, j) <= d["comm_range_m"] ** 2, "colcons_rc_u%d_u%d" % (i, j))
            if d["safety_m"] > 0:
                m.addCons(sq(i, j) >= d["safety_m"] ** 2, "colcons_rsafe_u%d_u%d" % (i, j))
    # Squared distance of every link, as a variable, and the amplifier energy of its flow.
    beta = d["beta"]
    dist = {}
    def dvar(i, j):
        if (i, j) not in dist:
            hi = far(i, d["bases"][-1 - j]) if j < 0 else 4 * reach * reach + far(i, d["starts"][j])
            v = m.addVar("dsq_u%d_%s" % (i, "base%d" % (-1 - j) if j < 0 else "u%d" % j), lb=0.0, ub=hi)
            m.addCons(v == sq(i, j))
            dist[(i, j)] = v
        return dist[(i, j)]
    amp, obj = {}, []
    for flow, i, j, w, ow in d["amplifier"]:
        term = sq(i, j) if beta == 2.0 else dvar(i, j) ** (beta / 2.0)
        amp.setdefault(i, []).append(w * x[flow] * term)
        obj.append(ow * x[flow] * term)
    # Information pi_i = a - b ln max(|p_i - t|^2, 1) and the sensing range (srange).
    a, b = d["information"]["a"], d["information"]["b"]
    t, rs = d["target"], d["sensing_range_m"]
    info = []
    for i, s in enumerate(d["sensors"]):
        umax = max(far(i, t), 1.0)
        u = m.addVar("usq_u%d" % i, lb=1.0, ub=umax)
        m.addCons(u >= (px[i] - t[0]) ** 2 + (py[i] - t[1]) ** 2)
        g = m.addVar("pi_u%d" % i, lb=a - b * math.log(umax), ub=a)
        m.addCons(g <= a - b * log(u))
        m.addCons((px[i] - t[0]) ** 2 + (py[i] - t[1]) ** 2
                  <= rs * rs + max(umax - rs * rs, 0.0) * (1 - x[s]), "srange_u%d" % i)
        info.append(x[s] * g)
    batteries = {r: i for i, r in enumerate(d["batteries"]) if r is not None}
    for r, (name, terms, lo, hi) in enumerate(d["rows"]):
        lin = quicksum(c * x[v] for v, c in terms)
        if r == d["infocon"]:
            m.addCons(quicksum(info) >= lo, name)
            continue
        if r in batteries:
            lin = lin + quicksum(amp.get(batteries[r], []))
        if lo is not None and hi is not None and lo == hi:
            m.addCons(lin == lo, name)
        else:
            if lo is not None:
                m.addCons(lin >= lo, name)
            if hi is not None:
                m.addCons(lin <= hi, name)
    cmax = max([abs(v[4]) for v in d["vars"]] + [0.0])
    k = 1.0 / cmax if cmax > 0 else 1.0
    # The amplifier energy in the objective's scaled units, so that SCIP's feasibility
    # tolerance on this row is one of the objective's, not 1e-6 J (which is 1e-4 of an energy).
    eta = m.addVar("amplifier_scaled", lb=0.0)
    m.addCons(eta >= quicksum(k * e for e in obj))
    m.setObjective(quicksum((v[4] * k) * x[j] for j, v in enumerate(d["vars"]) if v[4] != 0.0)
                   + eta, "minimize")
    return k, d["objective_constant"]

for arg in sys.argv[2:]:
    name, path = arg.split("=", 1)
    try:
        m = Model()
        m.hideOutput()
        start = time.perf_counter()
        k, constant = (read_motion if path.endswith(".json") else read_mps)(m, path)
        for key, value in (("limits/time", limit), ("lp/threads", 1),
                           ("parallel/maxnthreads", 1), ("randomization/randomseedshift", 0)):
            try:
                m.setParam(key, value)
            except Exception:
                pass
        m.optimize()
        seconds = time.perf_counter() - start
        status = m.getStatus()
        energy = m.getObjVal() / k + constant if m.getNSols() > 0 else None
        bound = m.getDualbound() / k + constant
        if bound != bound or abs(bound) > 1e300:
            bound = None
        if status == "optimal":
            outcome = "optimal"
        elif status in ("infeasible", "inforunbd"):
            outcome, energy, bound = "infeasible", None, None
        elif status in ("timelimit", "userinterrupt", "nodelimit", "memlimit", "gaplimit"):
            outcome = "feasible" if energy is not None else "limit_reached"
        else:
            outcome = "error"
        note = "" if outcome != "error" else "SCIP status " + status
        nodes = str(m.getNNodes())
    except Exception as e:
        outcome, energy, bound, seconds, nodes = "error", None, None, 0.0, ""
        note = ("SCIP failed: " + repr(e)).replace("\t", " ").replace("\n", " ")
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print("\t".join(["result", name, "scip", outcome, fmt(energy), fmt(bound), repr(seconds),
                     repr(seconds), "1", nodes, str(rss), note]), flush=True)
"#;

/// SCIP's version when `python3` can import `pyscipopt`, or why the column is skipped.
pub fn detect() -> Result<String, String> {
    let out = Command::new("python3")
        .args([
            "-c",
            "import pyscipopt; print(pyscipopt.Model().version(), pyscipopt.__version__)",
        ])
        .output()
        .map_err(|e| format!("python3 could not be run ({e})"))?;
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        let last = err.lines().last().unwrap_or("").trim().to_string();
        return Err(format!("python3 cannot import pyscipopt ({last})"));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let mut words = text.split_whitespace();
    match (words.next(), words.next()) {
        (Some(scip), Some(py)) => Ok(format!("SCIP {scip} through PySCIPOpt {py}")),
        _ => Ok(format!("SCIP through PySCIPOpt ({})", text.trim())),
    }
}

/// With this variable set in the environment, the folder of SCIP's model files is kept (its
/// path is printed), so that a model can be solved again by hand.
pub const KEEP_ENV: &str = "UAVFLOW_BENCH_KEEP";

/// A temporary folder holding the script and the model files; removed on drop unless
/// [`KEEP_ENV`] is set.
#[derive(Debug)]
pub struct Workdir {
    dir: PathBuf,
}

impl Workdir {
    /// Creates the folder under the system's temporary directory and writes the script.
    pub fn new() -> Result<Self> {
        let dir = std::env::temp_dir().join(format!("uavflow-bench-{}", std::process::id()));
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let w = Workdir { dir };
        std::fs::write(w.script(), SCRIPT)
            .with_context(|| format!("writing {}", w.script().display()))?;
        Ok(w)
    }

    /// Path of the Python script.
    pub fn script(&self) -> PathBuf {
        self.dir.join("scip_solve.py")
    }

    /// Writes the model of `instance` (a fixed interval's MILP in the default formulation as
    /// MPS, a motion interval's MINLP as JSON) and returns its path.
    pub fn write_model(&self, instance: &Instance) -> Result<PathBuf> {
        let motion = match instance.interval()? {
            Interval::Fixed(problem) => {
                let milp = build(&problem, &FormulationOptions::default()).milp;
                let path = self.dir.join(format!("{}.mps", instance.name));
                let mut file = std::io::BufWriter::new(
                    std::fs::File::create(&path)
                        .with_context(|| format!("creating {}", path.display()))?,
                );
                write_mps(&milp, &instance.name, &mut file)
                    .and_then(|()| std::io::Write::flush(&mut file))
                    .with_context(|| format!("writing {}", path.display()))?;
                return Ok(path);
            }
            Interval::Moving(m) => m,
        };
        let path = self.dir.join(format!("{}.json", instance.name));
        std::fs::write(&path, motion_json(&motion).to_string())
            .with_context(|| format!("writing {}", path.display()))?;
        Ok(path)
    }

    /// The command that solves `files` (instance name, MPS path) with `time_limit_s`.
    pub fn command(&self, time_limit_s: f64, files: &[(String, PathBuf)]) -> Command {
        let mut cmd = Command::new("python3");
        cmd.arg(self.script()).arg(time_limit_s.to_string());
        for (name, path) in files {
            cmd.arg(format!("{name}={}", path.display()));
        }
        cmd
    }
}

/// The motion interval's MINLP as the script's `read_motion` reads it: the position-free MILP
/// (variables `[name, "B" | "C", lower, upper or null, cost]`, rows `[name, [[var, coef]],
/// lower or null, upper or null]`), the amplifier terms `[flow, from, to (-1 - k: base k), weight, objective weight]`,
/// the sensor variables, the (infocon) and battery rows, pi's coefficients and the geometry.
fn motion_json(problem: &MotionProblem) -> Value {
    let minlp = build_motion(problem, &FormulationOptions::default());
    let finite = |v: f64| v.is_finite().then_some(v);
    let vars: Vec<Value> = minlp
        .milp
        .vars()
        .iter()
        .map(|v| {
            let kind = match v.kind {
                VarKind::Binary => "B",
                VarKind::Continuous => "C",
            };
            json!([v.name, kind, finite(v.lower), finite(v.upper), v.cost])
        })
        .collect();
    let rows: Vec<Value> = minlp
        .milp
        .rows()
        .iter()
        .map(|r| {
            let terms: Vec<Value> = r.terms.iter().map(|(v, c)| json!([v.0, c])).collect();
            json!([r.name, terms, finite(r.lower), finite(r.upper)])
        })
        .collect();
    let amplifier: Vec<Value> = minlp
        .amplifier
        .iter()
        .map(|t| {
            let to = match t.to {
                Node::Uav(j) => j as i64,
                Node::Base(k) => -1 - k as i64,
            };
            json!([t.flow.0, t.from, to, t.weight, t.objective_weight])
        })
        .collect();
    let start = problem.start();
    let limits = problem.limits();
    json!({
        "vars": vars,
        "rows": rows,
        "objective_constant": minlp.milp.objective_constant(),
        "amplifier": amplifier,
        "sensors": minlp.sensors.iter().map(|s| s.0).collect::<Vec<_>>(),
        "infocon": minlp.infocon,
        "batteries": minlp.batteries,
        "information": {"a": minlp.information.a, "b": minlp.information.b},
        "beta": minlp.beta,
        "interval_s": start.radio().interval_s,
        "speed_mps": limits.speed_mps,
        "safety_m": limits.safety_m,
        "comm_range_m": limits.comm_range_m,
        "starts": start.uavs().iter().map(|u| u.position).collect::<Vec<_>>(),
        "bases": start.bases(),
        "target": problem.target().position,
        "sensing_range_m": problem.target().sensing_range_m,
    })
}

impl Drop for Workdir {
    fn drop(&mut self) {
        if std::env::var_os(KEEP_ENV).is_some() {
            eprintln!("SCIP's model files are kept in {}", self.dir.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.dir);
        }
    }
}
