//! The convex programs of one structure: the relaxation of a search node (a superset of the
//! decisions in it, so its optimum bounds them from below) and the restriction at an anchor
//! point (a subset of the feasible decisions, so its optimum is feasible). Both are written in
//! scaled coordinates y = (p - origin) / unit for Clarabel.

use uavflow_model::REL_TOL;

use crate::motion::bound::dist;
use crate::motion::exact::conic::Conic;
use crate::motion::exact::node::Node;
use crate::motion::geometry::{unit, Region, Sector};
use crate::motion::scene::{Scene, MAX_N};
use crate::motion::structure::{sensing_radii, Structure};

/// Marks a variable that does not exist.
pub(crate) const NONE: usize = usize::MAX;

/// Slack of a relaxation's limits: half the checker's tolerance, so that the relaxation holds
/// every decision that keeps the limits within half the checker's slack (as the fixed-position
/// backends read (bw) and the batteries).
fn loosen(limit: f64) -> f64 {
    0.5 * REL_TOL * limit.abs().max(1.0)
}

/// The limits of a motion interval in m, as a relaxation (looser than the checker's) and as a
/// restriction (tighter than exact) uses them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Limits {
    /// Least distance flown, h v_min, m.
    pub r_min: f64,
    /// Greatest distance flown, h v_max, m.
    pub r_max: f64,
    /// Safety distance r_safe, m.
    pub safety: f64,
    /// Communication range r_c, m.
    pub comm: f64,
    /// Sensing range r_s, m.
    pub sensing: f64,
}

impl Limits {
    /// The relaxation's limits: each with half the checker's slack (speeds in m/s and
    /// distances in m; the sensing range, which the checker applies exactly, with a 1e-12
    /// relative slack).
    pub fn loose(scene: &Scene) -> Limits {
        let h = scene.h;
        let [v_min, v_max] = scene.speeds;
        Limits {
            r_min: (h * (v_min - loosen(v_min))).max(0.0),
            r_max: h * (v_max + loosen(v_max)),
            safety: (scene.safety - loosen(scene.safety)).max(0.0),
            comm: scene.comm + loosen(scene.comm),
            sensing: scene.sensing() * (1.0 + 1e-12),
        }
    }

    /// The restriction's limits: each 1e-12 relative inside its exact value.
    pub fn tight(scene: &Scene) -> Limits {
        Limits {
            r_min: scene.r_min * (1.0 + 1e-12),
            r_max: scene.r_max * (1.0 - 1e-12),
            safety: scene.safety * (1.0 + 1e-12),
            comm: scene.comm * (1.0 - 1e-12),
            sensing: scene.sensing() * (1.0 - 1e-12),
        }
    }
}

/// Scaled coordinates: y = (p - origin) / unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Frame {
    /// The point at y = 0, m.
    pub origin: [f64; 2],
    /// The length of one scaled unit, m.
    pub unit: f64,
}

impl Frame {
    /// The frame of `scene`: the mean start position, and the greatest distance flown (at
    /// least 1 m) as the unit.
    pub fn new(scene: &Scene) -> Frame {
        let n = scene.n as f64;
        let sx: f64 = scene.q.iter().map(|q| q[0]).sum();
        let sy: f64 = scene.q.iter().map(|q| q[1]).sum();
        Frame {
            origin: [sx / n, sy / n],
            unit: scene.r_max.max(1.0),
        }
    }

    /// The scaled coordinates of `p` (m).
    pub fn to(&self, p: [f64; 2]) -> [f64; 2] {
        [
            (p[0] - self.origin[0]) / self.unit,
            (p[1] - self.origin[1]) / self.unit,
        ]
    }

    /// The point (m) at scaled coordinates `y`.
    pub fn from(&self, y: [f64; 2]) -> [f64; 2] {
        [
            self.origin[0] + y[0] * self.unit,
            self.origin[1] + y[1] * self.unit,
        ]
    }
}

/// Everything the programs of one interval share.
#[derive(Debug, Clone)]
pub(crate) struct Setting {
    /// The interval.
    pub scene: Scene,
    /// Scaled coordinates.
    pub frame: Frame,
    /// The relaxations' limits.
    pub loose: Limits,
    /// The restrictions' limits.
    pub tight: Limits,
}

impl Setting {
    /// The setting of `scene`.
    pub fn new(scene: Scene) -> Setting {
        Setting {
            frame: Frame::new(&scene),
            loose: Limits::loose(&scene),
            tight: Limits::tight(&scene),
            scene,
        }
    }

    /// The objective's unit for structure `st`, J: the least amplifier energy its links can
    /// have, at least 1e-3 of its constant part, so that Clarabel's absolute tolerances are
    /// small against the energy.
    pub fn energy_unit(&self, st: &Structure) -> f64 {
        (st.cheap_j - st.constant_j)
            .max(1e-3 * st.constant_j)
            .max(f64::MIN_POSITIVE.sqrt())
    }

    /// The scaled weight of UAV `i`'s link in the objective of `st`.
    fn weight(&self, st: &Structure, i: usize) -> f64 {
        st.weight[i] * self.frame.unit.powf(self.scene.beta) / self.energy_unit(st)
    }

    /// The energy (J) of structure `st` whose scaled objective is `value`.
    pub fn energy(&self, st: &Structure, value: f64) -> f64 {
        st.constant_j + value * self.energy_unit(st)
    }
}

/// Where the variables of one program are. Positions are always the first 2n variables
/// (y_i = variables 2i and 2i + 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Layout {
    /// Per UAV with a link, the variable of its length d_i (scaled), else [`NONE`].
    pub link: [usize; MAX_N],
    /// Per sensor whose distance is a variable, s_k >= max(|p_k - t|, 1 m) (scaled), else
    /// [`NONE`].
    pub sdist: [usize; MAX_N],
}

/// A relaxation as built: its layout and each sensor's distance interval, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Relaxed {
    /// Where the variables are.
    pub layout: Layout,
    /// Per sensor, the interval [lo, hi] of max(|p_k - t|, 1 m) in the node (m).
    pub sdist: [[f64; 2]; MAX_N],
}

/// Terms of y_i - y_j (coordinate `axis`), or y_i alone when `j` is `None`.
fn diff(i: usize, j: Option<usize>, axis: usize) -> [(usize, f64); 2] {
    match j {
        Some(j) => [(2 * i + axis, 1.0), (2 * j + axis, -1.0)],
        None => [(2 * i + axis, 1.0), (2 * i + axis, 0.0)],
    }
}

/// Adds |y_i - c| <= radius (scaled).
fn disk(c: &mut Conic, i: usize, centre: [f64; 2], radius: f64) {
    let (x, y) = (diff(i, None, 0), diff(i, None, 1));
    c.soc((&[], radius), &[(&x, -centre[0]), (&y, -centre[1])]);
}

/// Whether a distance of at most `span_m` is sure to keep a limit of `limit_m` (m) with room
/// for rounding: a constraint the reach disks imply this way is left out of a program, which
/// leaves its set of points as it is.
fn implied(span_m: f64, limit_m: f64) -> bool {
    span_m <= limit_m * (1.0 - 1e-9)
}

/// Adds |p_i - p_j| <= r_c (`comm`, m, scaled into the program) unless every pair of points the
/// reach disks (radius `r_max`, m) allow keeps it.
fn comm_disk(set: &Setting, c: &mut Conic, i: usize, j: usize, r_max: f64, comm: f64) {
    let scene = &set.scene;
    if !implied(dist(scene.q[i], scene.q[j]) + 2.0 * r_max, comm) {
        pair_disk(c, i, j, comm / set.frame.unit);
    }
}

/// Adds |y_i - y_j| <= radius (scaled).
fn pair_disk(c: &mut Conic, i: usize, j: usize, radius: f64) {
    let (x, y) = (diff(i, Some(j), 0), diff(i, Some(j), 1));
    c.soc((&[], radius), &[(&x, 0.0), (&y, 0.0)]);
}

/// Adds u . (y_a - y_b or - centre) >= value (scaled), for the vector from `from` to UAV `a`:
/// `from` is another UAV or a fixed point.
fn half_plane(c: &mut Conic, a: usize, from: From, u: [f64; 2], value: f64) {
    match from {
        From::Uav(b) => {
            let t = [
                (2 * a, u[0]),
                (2 * a + 1, u[1]),
                (2 * b, -u[0]),
                (2 * b + 1, -u[1]),
            ];
            c.ge0((&t, -value));
        }
        From::Point(q) => {
            let t = [(2 * a, u[0]), (2 * a + 1, u[1])];
            c.ge0((&t, -(u[0] * q[0] + u[1] * q[1]) - value));
        }
    }
}

/// The tail of a vector in a cone or half-plane: another UAV or a fixed point (scaled).
#[derive(Debug, Clone, Copy)]
enum From {
    Uav(usize),
    Point([f64; 2]),
}

/// Adds the cone of directions of `sector` for the vector from `from` to UAV `a`, and the
/// chord cut: within the sector, |v| >= r implies u_mid . v >= r cos(width / 2). The cone's
/// edges are widened by 1e-12 (scaled) so that neighbouring sectors overlap.
fn sector_cuts(c: &mut Conic, a: usize, from: From, s: &Sector, r: f64) {
    let lo = unit(s.lo);
    let hi = unit(s.lo + s.width);
    // cross(lo, v) >= 0 is n_lo . v >= 0 with n_lo = (-lo_y, lo_x); cross(v, hi) >= 0 is
    // n_hi . v >= 0 with n_hi = (hi_y, -hi_x).
    half_plane(c, a, from, [-lo[1], lo[0]], -1e-12);
    half_plane(c, a, from, [hi[1], -hi[0]], -1e-12);
    if r > 0.0 {
        half_plane(c, a, from, unit(s.mid()), r * (0.5 * s.width).cos());
    }
}

/// Adds the link variables d_i >= |y_i - y_parent| of `st` and their share of the objective
/// (scaled weight times d^beta); returns the link variables.
fn links(set: &Setting, st: &Structure, c: &mut Conic) -> [usize; MAX_N] {
    let scene = &set.scene;
    let n = scene.n;
    let mut link = [NONE; MAX_N];
    for (i, slot) in link.iter_mut().enumerate().take(n) {
        if !st.active(i) {
            continue;
        }
        let d = c.var();
        *slot = d;
        let p = usize::from(st.parent[i]);
        let head = [(d, 1.0)];
        if p < n {
            let (x, y) = (diff(i, Some(p), 0), diff(i, Some(p), 1));
            c.soc((&head, 0.0), &[(&x, 0.0), (&y, 0.0)]);
        } else {
            let base = set.frame.to(scene.base_of(p));
            let (x, y) = (diff(i, None, 0), diff(i, None, 1));
            c.soc((&head, 0.0), &[(&x, -base[0]), (&y, -base[1])]);
        }
        let w = set.weight(st, i);
        if w <= 0.0 {
            continue;
        }
        let beta = scene.beta;
        if beta == 2.0 {
            c.square(d, 2.0 * w);
        } else if beta == 1.0 {
            c.linear(d, w);
        } else {
            // tau >= d^beta through (tau, 1, d) in the power cone of exponent 1 / beta.
            let tau = c.var();
            c.linear(tau, w);
            c.pow(
                1.0 / beta,
                [(&[(tau, 1.0)], 0.0), (&[], 1.0), (&[(d, 1.0)], 0.0)],
            );
        }
    }
    link
}

/// The regions of every UAV in `node` (annular sectors; sensors within `rho` of the target).
fn regions(set: &Setting, st: &Structure, node: &Node, rho: &[f64; MAX_N]) -> [Region; MAX_N] {
    let scene = &set.scene;
    let mut out = [Region {
        q: [0.0; 2],
        r: 0.0,
        big_r: 0.0,
        sector: None,
        disk: None,
    }; MAX_N];
    for (i, region) in out.iter_mut().enumerate().take(scene.n) {
        *region = Region {
            q: scene.q[i],
            r: set.loose.r_min,
            big_r: set.loose.r_max,
            sector: node.heading[i],
            disk: st.senses(i).then_some((scene.t(), rho[i])),
        };
    }
    out
}

/// The relaxation of `node` (of structure `st`) into `c`, or `None` when the node is empty by
/// its geometry alone. Every decision of the node is a point of it with an objective no
/// larger: (yawcons)'s v_min and (colcons)'s r_safe are replaced by their chord cuts within
/// the node's sectors, each sensor's ln max(d, 1) by its secant over the node's interval, each
/// link's length by max(|p_i - p_j|, least length in the node), and every path of links is at
/// least as long as the distance between its ends' regions.
pub(crate) fn relaxation(
    set: &Setting,
    st: &Structure,
    node: &Node,
    c: &mut Conic,
) -> Option<Relaxed> {
    let scene = &set.scene;
    let frame = &set.frame;
    let lim = &set.loose;
    let n = scene.n;
    let u = frame.unit;
    c.clear();
    for _ in 0..2 * n {
        c.var();
    }
    // Distances from the target: the node's interval, narrowed by the geometry.
    let plain = regions(set, st, node, &[f64::INFINITY; MAX_N]);
    let mut lo = [1.0; MAX_N];
    for k in 0..n {
        if st.senses(k) {
            lo[k] = node.sdist[k][0]
                .max(plain[k].gap_to_point(scene.t()))
                .max(1.0);
        }
    }
    let count = st.sensor_count();
    let rho = sensing_radii(scene, st.sensors, &lo, scene.info.relaxed_min(count))?;
    let mut sdist = [[0.0; 2]; MAX_N];
    for k in 0..n {
        if st.senses(k) {
            let far = dist(scene.q[k], scene.t()) + lim.r_max;
            let hi = node.sdist[k][1]
                .min(rho[k].min(lim.sensing))
                .min(far)
                .max(1.0);
            if lo[k] > hi * (1.0 + 1e-12) {
                return None;
            }
            sdist[k] = [lo[k], hi.max(lo[k])];
        }
    }
    // max(d, 1) <= hi puts the sensor within hi of the target.
    let mut radius = [0.0; MAX_N];
    for k in 0..n {
        if st.senses(k) {
            radius[k] = sdist[k][1];
        }
    }
    let region = regions(set, st, node, &radius);
    let t = frame.to(scene.t());
    for (i, &rad) in radius.iter().enumerate().take(n) {
        let q = frame.to(scene.q[i]);
        disk(c, i, q, lim.r_max / u);
        if let Some(s) = &node.heading[i] {
            sector_cuts(c, i, From::Point(q), s, lim.r_min / u);
        }
        // With two or more sensors and kappa > 0 the distance variable below keeps
        // |p_i - t| <= s_i <= hi = rad already; else the reach disk may imply the disk.
        let by_sdist = count >= 2 && scene.info.kappa > 0.0;
        if st.senses(i) && !by_sdist && !implied(dist(scene.q[i], scene.t()) + lim.r_max, rad) {
            disk(c, i, t, rad / u);
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            comm_disk(set, c, i, j, lim.r_max, lim.comm);
            if let Some(s) = &node.pair[scene.pair_index(i, j)] {
                sector_cuts(c, j, From::Uav(i), s, lim.safety / u);
            }
        }
    }
    let link = links(set, st, c);
    // Least lengths of links, battery limits, and paths.
    for i in 0..n {
        if link[i] == NONE {
            continue;
        }
        let p = usize::from(st.parent[i]);
        let least = if p < n {
            region[i].gap_to(&region[p]).max(lim.safety)
        } else {
            region[i].gap_to_point(scene.base_of(p))
        };
        if least > st.link_max[i] || (p < n && least > lim.comm) {
            return None;
        }
        c.ge0((&[(link[i], 1.0)], -least / u));
        if st.link_max[i].is_finite() {
            c.le0((&[(link[i], 1.0)], -st.link_max[i] / u));
        }
        // The way to its base is at least as long as the straight line.
        let mut terms = [(0usize, 0.0); MAX_N];
        let mut len = 0;
        for k in st.path(i, n) {
            terms[len] = (link[k], 1.0);
            len += 1;
        }
        if len > 1 {
            let far = region[i].gap_to_point(scene.base_of(st.root_base(i, n)));
            c.ge0((&terms[..len], -far / u));
        }
    }
    // Between two UAVs with links, the links joining them are at least as long as the
    // distance between them, which is at least r_safe and the distance between their regions.
    for i in 0..n {
        for j in i + 1..n {
            if link[i] == NONE || link[j] == NONE {
                continue;
            }
            let mut terms = [(0usize, 0.0); 2 * MAX_N];
            let mut len = 0;
            for k in st.path(i, n) {
                if !st.path(j, n).any(|m| m == k) {
                    terms[len] = (link[k], 1.0);
                    len += 1;
                }
            }
            for k in st.path(j, n) {
                if !st.path(i, n).any(|m| m == k) {
                    terms[len] = (link[k], 1.0);
                    len += 1;
                }
            }
            let apart = region[i].gap_to(&region[j]).max(lim.safety);
            if len > 0 && apart > 0.0 {
                c.ge0((&terms[..len], -apart / u));
            }
        }
    }
    // (infocon) with two or more sensors: the secant of ln over each sensor's interval.
    let mut layout = Layout {
        link,
        sdist: [NONE; MAX_N],
    };
    if count >= 2 && scene.info.kappa > 0.0 {
        let budget = scene.info.log_budget(count, scene.info.relaxed_min(count));
        let mut terms = [(0usize, 0.0); MAX_N];
        let mut len = 0;
        let mut rhs = budget;
        for (k, &[a, b]) in sdist.iter().enumerate().take(n) {
            if !st.senses(k) {
                continue;
            }
            let s = c.var();
            layout.sdist[k] = s;
            let (x, y) = (diff(k, None, 0), diff(k, None, 1));
            c.soc((&[(s, 1.0)], 0.0), &[(&x, -t[0]), (&y, -t[1])]);
            c.ge0((&[(s, 1.0)], -a / u));
            c.le0((&[(s, 1.0)], -b / u));
            let slope = secant_slope(a, b);
            // ln s >= ln a + slope (s - a) on [a, b]; s in m is u times the variable.
            terms[len] = (s, slope * u);
            len += 1;
            rhs -= a.ln() - slope * a;
        }
        c.le0((&terms[..len], -rhs));
    }
    Some(Relaxed { layout, sdist })
}

/// Slope of the secant of ln over [a, b] (1 / a when the interval is a point), 1/m.
pub(crate) fn secant_slope(a: f64, b: f64) -> f64 {
    if b - a > 1e-12 * a {
        (b.ln() - a.ln()) / (b - a)
    } else {
        1.0 / a
    }
}

/// The restriction of structure `st` at `anchor` (end positions, m) into `c`: v_min and
/// r_safe as half-planes through the anchor's directions (u . (p_i - q_i) >= h v_min implies
/// |p_i - q_i| >= h v_min), each sensor's ln d by its tangent at the anchor's distance (ln
/// lies below its tangents), every other limit as it is, each 1e-12 relative inside. A point
/// of it meets every constraint of the interval with the structure's sensors and links.
pub(crate) fn restriction(
    set: &Setting,
    st: &Structure,
    anchor: &[[f64; 2]],
    c: &mut Conic,
) -> Layout {
    let scene = &set.scene;
    let frame = &set.frame;
    let lim = &set.tight;
    let n = scene.n;
    let u = frame.unit;
    c.clear();
    for _ in 0..2 * n {
        c.var();
    }
    let t = frame.to(scene.t());
    let count = st.sensor_count();
    let budget = scene.info.log_budget(count, scene.info.min_info);
    let single = count == 1 || scene.info.kappa == 0.0;
    for i in 0..n {
        let q = frame.to(scene.q[i]);
        disk(c, i, q, lim.r_max / u);
        if lim.r_min > 0.0 {
            let dir = direction(anchor, &scene.q, i, From::Point(scene.q[i]));
            half_plane(c, i, From::Point(q), dir, lim.r_min / u);
        }
        if st.senses(i) {
            let mut radius = lim.sensing;
            if single && budget.is_finite() {
                // One sensor: (infocon) is the disk ln max(d, 1) <= Lambda.
                radius = radius.min(budget.exp() * (1.0 - 1e-12));
            }
            if !implied(dist(scene.q[i], scene.t()) + lim.r_max, radius) {
                disk(c, i, t, radius / u);
            }
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            comm_disk(set, c, i, j, lim.r_max, lim.comm);
            if lim.safety > 0.0 {
                let dir = direction(anchor, &scene.q, j, From::Uav(i));
                half_plane(c, j, From::Uav(i), dir, lim.safety / u);
            }
        }
    }
    let link = links(set, st, c);
    for (&d, &max) in link.iter().zip(&st.link_max_kept).take(n) {
        if d != NONE && max.is_finite() {
            c.le0((&[(d, 1.0)], -max * (1.0 - 1e-12) / u));
        }
    }
    let mut layout = Layout {
        link,
        sdist: [NONE; MAX_N],
    };
    if !single {
        // sum of ln a_k + (s_k - a_k) / a_k <= Lambda, s_k >= max(|p_k - t|, 1 m).
        let mut terms = [(0usize, 0.0); MAX_N];
        let mut len = 0;
        let mut rhs = budget - 1e-12 * budget.abs().max(1.0);
        for (k, &at) in anchor.iter().enumerate().take(n) {
            if !st.senses(k) {
                continue;
            }
            let s = c.var();
            layout.sdist[k] = s;
            let (x, y) = (diff(k, None, 0), diff(k, None, 1));
            c.soc((&[(s, 1.0)], 0.0), &[(&x, -t[0]), (&y, -t[1])]);
            c.ge0((&[(s, 1.0)], -1.0 / u));
            let a = dist(at, scene.t()).max(1.0);
            terms[len] = (s, u / a);
            len += 1;
            rhs -= a.ln() - 1.0;
        }
        c.le0((&terms[..len], -rhs));
    }
    layout
}

/// The unit direction of the vector from `from` to UAV `a` at `anchor`; when the anchor puts
/// them (nearly) together, the direction between their start positions, or away from the
/// nearest other UAV, or the x axis.
fn direction(anchor: &[[f64; 2]], q: &[[f64; 2]], a: usize, from: From) -> [f64; 2] {
    let (tail, tail_start) = match from {
        From::Uav(b) => (anchor[b], Some(q[b])),
        From::Point(p) => (p, None),
    };
    let v = [anchor[a][0] - tail[0], anchor[a][1] - tail[1]];
    let len = v[0].hypot(v[1]);
    let scale = q[a][0].abs().max(q[a][1].abs()).max(1.0);
    if len > 1e-9 * scale {
        return [v[0] / len, v[1] / len];
    }
    if let Some(s) = tail_start {
        let w = [q[a][0] - s[0], q[a][1] - s[1]];
        let l = w[0].hypot(w[1]);
        if l > 1e-9 * scale {
            return [w[0] / l, w[1] / l];
        }
    }
    let nearest = (0..anchor.len())
        .filter(|&k| k != a)
        .map(|k| anchor[k])
        .min_by(|x, y| {
            let dx = (x[0] - anchor[a][0]).hypot(x[1] - anchor[a][1]);
            let dy = (y[0] - anchor[a][0]).hypot(y[1] - anchor[a][1]);
            dx.total_cmp(&dy)
        });
    if let Some(o) = nearest {
        let w = [anchor[a][0] - o[0], anchor[a][1] - o[1]];
        let l = w[0].hypot(w[1]);
        if l > 1e-9 * scale {
            return [w[0] / l, w[1] / l];
        }
    }
    [1.0, 0.0]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn implied_limits_leave_room_for_rounding() {
        // Two UAVs 400 m apart that fly at most 30 m each end at most 460 m apart: within
        // r_c = 500 m, so the pair's disk is left out.
        assert!(implied(400.0 + 2.0 * 30.0, 500.0));
        // 480 m apart they may end 540 m apart: the disk stays.
        assert!(!implied(480.0 + 2.0 * 30.0, 500.0));
        // Exactly at the limit, or within its 1e-9 (5e-7 m of 500 m), the disk stays too.
        assert!(!implied(500.0, 500.0));
        assert!(!implied(500.0 - 4e-7, 500.0));
        assert!(implied(500.0 - 6e-7, 500.0));
    }
}
