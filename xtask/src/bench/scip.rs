//! The optional SCIP column: each instance's MILP exported as free MPS and solved by SCIP through
//! PySCIPOpt, in a Python process started by the harness (single thread, same time limit).

use std::path::PathBuf;
use std::process::Command;

use anyhow::{Context, Result};
use uavflow_formulation::{build, export::write_mps, FormulationOptions};

use super::suite::Instance;

/// The script the harness writes to a temporary file and runs as
/// `python3 SCRIPT TIME_LIMIT NAME=FILE.mps ...`; it prints one `result` line per file in the
/// format of [`super::record::Measurement::from_line`].
///
/// The objective is scaled by 1 / max|c_j| before solving and unscaled on output (the energies
/// are of order 1e-3 J and SCIP's epsilon is 1e-9), like the HiGHS backend does.
pub const SCRIPT: &str = r#"import resource, sys, time
from pyscipopt import Model, quicksum

def fmt(v):
    return "" if v is None else repr(float(v))

print("start\t" + str(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss), flush=True)
limit = float(sys.argv[1])
for arg in sys.argv[2:]:
    name, path = arg.split("=", 1)
    try:
        m = Model()
        m.hideOutput()
        start = time.perf_counter()
        m.readProblem(path)
        for key, value in (("limits/time", limit), ("lp/threads", 1),
                           ("parallel/maxnthreads", 1), ("randomization/randomseedshift", 0)):
            try:
                m.setParam(key, value)
            except Exception:
                pass
        costs = [(v, v.getObj()) for v in m.getVars()]
        cmax = max([abs(c) for _, c in costs] + [0.0])
        k = 1.0 / cmax if cmax > 0 else 1.0
        m.setObjective(quicksum((c * k) * v for v, c in costs if c != 0.0), "minimize")
        m.optimize()
        seconds = time.perf_counter() - start
        status = m.getStatus()
        energy = m.getObjVal() / k if m.getNSols() > 0 else None
        bound = m.getDualbound() / k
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

/// A temporary folder holding the script and the MPS files; removed on drop.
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

    /// Writes the MPS file of `instance` (the default formulation) and returns its path.
    pub fn write_mps(&self, instance: &Instance) -> Result<PathBuf> {
        let milp = build(&instance.problem(), &FormulationOptions::default()).milp;
        let path = self.dir.join(format!("{}.mps", instance.name));
        let mut file = std::io::BufWriter::new(
            std::fs::File::create(&path).with_context(|| format!("creating {}", path.display()))?,
        );
        write_mps(&milp, &instance.name, &mut file)
            .and_then(|()| std::io::Write::flush(&mut file))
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

impl Drop for Workdir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}
