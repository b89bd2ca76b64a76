//! The validated scenario of one decision interval: UAVs, base stations, data types, sensing,
//! radio.

use crate::error::SnapshotError;
use crate::motion::Target;
use crate::radio::Radio;

/// A node that can receive a link: another UAV (0-based index into the fleet) or a base station
/// (0-based index into the bases; the paper's node n+1 when there is one).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Node {
    /// UAV with this 0-based index (the paper's node i + 1).
    Uav(usize),
    /// The base station with this 0-based index, a sink of streams (0 in a single-base problem,
    /// the paper's node n+1).
    Base(usize),
}

/// One UAV at the start of the interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Uav {
    /// Position phi_i = (x_i, y_i), m.
    pub position: [f64; 2],
    /// Energy state e_i, J; `None` means no energy-state limit in this interval.
    pub battery_j: Option<f64>,
    /// Weight w_i of the UAV's energy in the objective sum_i w_i E_i (dimensionless, finite and
    /// > 0; 1 is the paper's plain energy).
    pub energy_weight: f64,
}

impl Uav {
    /// A UAV at `position` (m) with energy state `battery_j` (J, `None`: no limit) and energy
    /// weight 1.
    pub fn new(position: [f64; 2], battery_j: Option<f64>) -> Uav {
        Uav {
            position,
            battery_j,
            energy_weight: 1.0,
        }
    }
}

/// One data type z: the unit of aggregation (only data of one type can be aggregated).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DataType {
    /// Aggregation ratio gamma_z in [0, 1]: an aggregator's outflow over its inflow.
    pub gamma: f64,
    /// Sensing rate lambda_bar_z, packets per interval per sensor.
    pub sensing_rate: f64,
}

/// Free sensor choice (tracking): which eligible UAVs sense data type 0 is decided by the solver.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorChoice {
    /// Information contribution of UAV i as a sensor, tr(H_i^T log(R_i^-1) H_i) (dimensionless).
    pub info_gain: Vec<f64>,
    /// Minimum information contribution pi_min of (infocon) (dimensionless).
    pub min_info: f64,
    /// Whether UAV i may sense, i.e. is within the sensing range r_s of (srange).
    pub eligible: Vec<bool>,
}

impl SensorChoice {
    /// Information contribution pi of (infocon) of the UAVs that sense data type 0 in
    /// `sensors` (`sensors[i]` lists the types UAV i senses): the sum of their gains
    /// (dimensionless).
    pub fn information(&self, sensors: &[Vec<usize>]) -> f64 {
        self.info_gain
            .iter()
            .zip(sensors)
            .filter(|(_, types)| types.contains(&0))
            .map(|(g, _)| g)
            .sum()
    }
}

/// How sensors are determined: fixed c_0iz (mapping, (sensorAss)) or chosen (tracking, (infocon)).
#[derive(Debug, Clone, PartialEq)]
pub enum Sensing {
    /// `types[i]` lists the data types UAV i senses, sorted and without repeats.
    Fixed(Vec<Vec<usize>>),
    /// The solver picks sensors of data type 0 among eligible UAVs.
    Choice(SensorChoice),
}

/// A validated decision-interval problem: only constructible through [`Problem::new`] (one
/// base) or [`Problem::new_with_bases`] (a list of bases), refined by [`Problem::with_target`]
/// and [`Problem::with_distances`], so every value in it has passed validation. Distances and
/// per-bit transmit costs are precomputed.
///
/// Several bases reduce to one sink per sender: a link into base k costs the sender
/// eps_t + eps_rf d_ik^beta and nothing else (a base receives for free, and (bw) and the shared
/// channel count the bits sent whatever the receiver), so some optimal plan sends every base
/// link to the sender's [`Problem::nearest_base`]. [`Problem::tx_row`] is that reduced view.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    uavs: Vec<Uav>,
    /// Base-station positions, m (at least one).
    bases: Vec<[f64; 2]>,
    /// Whether the bases were given as a list (`bases`) rather than one `base`.
    listed_bases: bool,
    data_types: Vec<DataType>,
    sensing: Sensing,
    radio: Radio,
    /// The tracked target the sensor choice was computed from, if any.
    target: Option<Target>,
    /// Row-major n x (n+K): distance d_ij in m, columns n..n+K are the bases.
    distance_m: Vec<f64>,
    /// Row-major n x (n+K): eps_t + eps_rf * d_ij^beta in J/bit, columns n..n+K are the bases.
    tx_j_per_bit: Vec<f64>,
    /// Row-major n x (n+1): the UAV columns of `tx_j_per_bit` and, in column n, the cost to the
    /// sender's nearest base, J/bit.
    tx_reduced: Vec<f64>,
    /// `nearest[i]`: the base with the cheapest transmit cost from UAV i (lowest index on ties).
    nearest: Vec<usize>,
}

fn invalid(field: impl Into<String>, problem: impl Into<String>) -> SnapshotError {
    SnapshotError::Invalid {
        field: field.into(),
        problem: problem.into(),
    }
}

fn finite(field: &str, v: f64) -> Result<(), SnapshotError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(invalid(field, format!("must be a finite number, got {v}")))
    }
}

fn non_negative(field: &str, v: f64, unit: &str) -> Result<(), SnapshotError> {
    finite(field, v)?;
    if v < 0.0 {
        return Err(invalid(
            field,
            format!("must be zero or positive ({unit}), got {v}"),
        ));
    }
    Ok(())
}

fn positive(field: &str, v: f64, unit: &str) -> Result<(), SnapshotError> {
    finite(field, v)?;
    if v <= 0.0 {
        return Err(invalid(
            field,
            format!("must be greater than zero ({unit}), got {v}"),
        ));
    }
    Ok(())
}

fn validate_radio(r: &Radio) -> Result<(), SnapshotError> {
    positive("radio.packet_bits", r.packet_bits, "bits per packet")?;
    if r.packet_bits.fract() != 0.0 {
        return Err(invalid(
            "radio.packet_bits",
            format!("must be a whole number of bits, got {}", r.packet_bits),
        ));
    }
    positive("radio.bandwidth_bps", r.bandwidth_bps, "bit/s")?;
    positive("radio.interval_s", r.interval_s, "s")?;
    non_negative("radio.sense_j_per_bit", r.sense_j_per_bit, "J/bit")?;
    non_negative("radio.process_j_per_bit", r.process_j_per_bit, "J/bit")?;
    non_negative("radio.receive_j_per_bit", r.receive_j_per_bit, "J/bit")?;
    non_negative("radio.transmit_j_per_bit", r.transmit_j_per_bit, "J/bit")?;
    non_negative(
        "radio.amplifier_j_per_bit_m_beta",
        r.amplifier_j_per_bit_m_beta,
        "J/bit/m^beta",
    )?;
    finite("radio.path_loss_exponent", r.path_loss_exponent)?;
    if r.path_loss_exponent < 1.0 {
        return Err(invalid(
            "radio.path_loss_exponent",
            format!(
                "must be at least 1 (free space is 2, the paper uses beta >= 2), got {}",
                r.path_loss_exponent
            ),
        ));
    }
    Ok(())
}

impl Problem {
    /// Validates the parts of a decision interval with one base station at `base` (m) and
    /// builds the problem; the error names the offending field with the snapshot's spelling
    /// (for example `data_types[1].gamma`).
    pub fn new(
        uavs: Vec<Uav>,
        base: [f64; 2],
        data_types: Vec<DataType>,
        sensing: Sensing,
        radio: Radio,
    ) -> Result<Problem, SnapshotError> {
        Problem::build(uavs, vec![base], false, data_types, sensing, radio)
    }

    /// Validates the parts of a decision interval with the base stations `bases` (m, at least
    /// one; a snapshot's `bases` list, so links name their base by index) and builds the
    /// problem; errors name the field as [`Problem::new`] does.
    pub fn new_with_bases(
        uavs: Vec<Uav>,
        bases: Vec<[f64; 2]>,
        data_types: Vec<DataType>,
        sensing: Sensing,
        radio: Radio,
    ) -> Result<Problem, SnapshotError> {
        Problem::build(uavs, bases, true, data_types, sensing, radio)
    }

    /// A problem with these parts and this problem's bases, given the same way (`base` or
    /// `bases`); the target and any distances set by [`Problem::with_distances`] are not kept.
    pub fn rebuilt(
        &self,
        uavs: Vec<Uav>,
        data_types: Vec<DataType>,
        sensing: Sensing,
        radio: Radio,
    ) -> Result<Problem, SnapshotError> {
        Problem::build(
            uavs,
            self.bases.clone(),
            self.listed_bases,
            data_types,
            sensing,
            radio,
        )
    }

    fn build(
        uavs: Vec<Uav>,
        bases: Vec<[f64; 2]>,
        listed_bases: bool,
        data_types: Vec<DataType>,
        sensing: Sensing,
        radio: Radio,
    ) -> Result<Problem, SnapshotError> {
        let n = uavs.len();
        let m = data_types.len();
        if n == 0 {
            return Err(invalid("uavs", "the fleet is empty: give at least one UAV"));
        }
        if m == 0 {
            return Err(invalid(
                "data_types",
                "no data types: give at least one, such as {\"gamma\": 0.7, \"sensing_rate\": 5.0}",
            ));
        }
        for (i, u) in uavs.iter().enumerate() {
            finite(&format!("uavs[{i}].position[0]"), u.position[0])?;
            finite(&format!("uavs[{i}].position[1]"), u.position[1])?;
            if let Some(b) = u.battery_j {
                non_negative(&format!("uavs[{i}].battery_j"), b, "J")?;
            }
            let w = u.energy_weight;
            if !w.is_finite() || w <= 0.0 {
                return Err(invalid(
                    format!("uavs[{i}].energy_weight"),
                    format!(
                        "must be a finite number greater than zero (the weight of the UAV's \
                         energy in the objective; 1 for plain energy), got {w}"
                    ),
                ));
            }
        }
        if bases.is_empty() {
            return Err(invalid(
                "bases",
                "the list is empty: give at least one base station, such as [[0.0, 0.0]]",
            ));
        }
        for (k, b) in bases.iter().enumerate() {
            let field = |c: usize| {
                if listed_bases {
                    format!("bases[{k}][{c}]")
                } else {
                    format!("base[{c}]")
                }
            };
            finite(&field(0), b[0])?;
            finite(&field(1), b[1])?;
        }
        for (z, t) in data_types.iter().enumerate() {
            let field = format!("data_types[{z}].gamma");
            finite(&field, t.gamma)?;
            if !(0.0..=1.0).contains(&t.gamma) {
                return Err(invalid(
                    field,
                    format!(
                        "the aggregation ratio must lie in [0, 1] (1 = no reduction), got {}",
                        t.gamma
                    ),
                ));
            }
            positive(
                &format!("data_types[{z}].sensing_rate"),
                t.sensing_rate,
                "packets per interval",
            )?;
        }
        validate_radio(&radio)?;
        let sensing = match sensing {
            Sensing::Fixed(mut types) => {
                if types.len() != n {
                    return Err(invalid(
                        "sensors",
                        format!(
                            "has {} entries but there are {n} UAVs: give one list per UAV",
                            types.len()
                        ),
                    ));
                }
                for (i, list) in types.iter_mut().enumerate() {
                    for (k, &z) in list.iter().enumerate() {
                        if z >= m {
                            return Err(invalid(
                                format!("sensors[{i}][{k}]"),
                                format!(
                                    "data type {z} does not exist: valid indices are 0 to {} \
                                     (one per entry of `data_types`)",
                                    m - 1
                                ),
                            ));
                        }
                    }
                    list.sort_unstable();
                    if list.windows(2).any(|w| w[0] == w[1]) {
                        return Err(invalid(
                            format!("sensors[{i}]"),
                            "lists a data type twice: list each sensed type once",
                        ));
                    }
                }
                for z in 0..m {
                    if !types.iter().any(|l| l.contains(&z)) {
                        return Err(invalid(
                            "sensors",
                            format!("no UAV senses data type {z}: (c1) needs at least one sensor per type"),
                        ));
                    }
                }
                Sensing::Fixed(types)
            }
            Sensing::Choice(choice) => {
                if m != 1 {
                    return Err(invalid(
                        "sensor_choice",
                        format!("sensor choice allows exactly one data type, the snapshot has {m}"),
                    ));
                }
                if choice.info_gain.len() != n {
                    return Err(invalid(
                        "sensor_choice.info_gain",
                        format!(
                            "has {} entries but there are {n} UAVs: give one gain per UAV",
                            choice.info_gain.len()
                        ),
                    ));
                }
                if choice.eligible.len() != n {
                    return Err(invalid(
                        "sensor_choice.eligible",
                        format!(
                            "has {} entries but there are {n} UAVs: give one flag per UAV",
                            choice.eligible.len()
                        ),
                    ));
                }
                for (i, &g) in choice.info_gain.iter().enumerate() {
                    finite(&format!("sensor_choice.info_gain[{i}]"), g)?;
                }
                finite("sensor_choice.min_info", choice.min_info)?;
                Sensing::Choice(choice)
            }
        };
        let width = n + bases.len();
        let mut distance_m = Vec::with_capacity(n * width);
        for a in &uavs {
            for b in uavs.iter().map(|u| u.position).chain(bases.iter().copied()) {
                distance_m.push((a.position[0] - b[0]).hypot(a.position[1] - b[1]));
            }
        }
        let tx_j_per_bit: Vec<f64> = distance_m
            .iter()
            .map(|&d| radio.transmit_j_per_bit_over(d))
            .collect();
        // Finite coordinates can still be too far apart for f64 distances or d^beta.
        if let Some(k) = (0..distance_m.len())
            .find(|&k| !distance_m[k].is_finite() || !tx_j_per_bit[k].is_finite())
        {
            let i = k / width;
            return Err(invalid(
                format!("uavs[{i}].position"),
                format!(
                    "is so far from another node that the distance or eps_rf * d^beta overflows \
                     ({:e} m, {:e} J/bit): give positions in metres of a real mission area",
                    distance_m[k], tx_j_per_bit[k]
                ),
            ));
        }
        let mut problem = Problem {
            uavs,
            bases,
            listed_bases,
            data_types,
            sensing,
            radio,
            target: None,
            distance_m,
            tx_j_per_bit,
            tx_reduced: Vec::new(),
            nearest: Vec::new(),
        };
        problem.reduce();
        Ok(problem)
    }

    /// Recomputes the nearest base of every UAV and the reduced cost rows from `tx_j_per_bit`.
    fn reduce(&mut self) {
        let (n, k) = (self.n(), self.bases.len());
        let width = n + k;
        self.nearest.clear();
        self.tx_reduced.clear();
        for i in 0..n {
            let row = &self.tx_j_per_bit[i * width..(i + 1) * width];
            // Strictly cheaper wins, so ties keep the lowest index.
            let best = (1..k).fold(0, |b, c| if row[n + c] < row[n + b] { c } else { b });
            self.nearest.push(best);
            self.tx_reduced.extend_from_slice(&row[..n]);
            self.tx_reduced.push(row[n + best]);
        }
    }

    /// The same interval with its sensors chosen against `target` (a tracking interval at fixed
    /// positions): the sensing becomes `target.sensor_choice` at the UAVs' positions, so pi_i
    /// and eligibility (srange) are measured there, and the problem remembers the target. Needs
    /// exactly one data type; the error names the `target` field at fault.
    pub fn with_target(mut self, target: Target) -> Result<Problem, SnapshotError> {
        target.validate()?;
        if self.m() != 1 {
            return Err(invalid(
                "target",
                format!(
                    "a tracking interval has exactly one data type (the target's state), \
                     `data_types` has {}",
                    self.m()
                ),
            ));
        }
        let positions: Vec<[f64; 2]> = self.uavs.iter().map(|u| u.position).collect();
        let choice = target.sensor_choice(&positions);
        if let Some(i) = choice.info_gain.iter().position(|g| !g.is_finite()) {
            return Err(invalid(
                "target",
                format!(
                    "the information contribution of UAV {i}, {} m from the target, is not a \
                     finite number: check `noise_coeff` and `noise_exponent`",
                    target.distance_m(positions[i])
                ),
            ));
        }
        self.sensing = Sensing::Choice(choice);
        self.target = Some(target);
        Ok(self)
    }

    /// The problem with `target` recorded as the one its sensor choice was computed from (the
    /// caller has validated the target and computed the choice at the positions).
    pub(crate) fn remembering(mut self, target: Target) -> Problem {
        self.target = Some(target);
        self
    }

    /// The same interval with the distances d_ij replaced by `distance_m` (m; row-major
    /// n x (n+K) for K bases, columns n..n+K the bases, so n x (n+1) with column n the base for
    /// one; d_ii = 0, symmetric between UAVs), and the per-bit transmit costs and nearest bases
    /// recomputed from them. The positions stay as they were and no longer determine the
    /// distances: such a problem is a relaxation or a what-if for the backends (which read only
    /// distances and costs), not something a snapshot file can describe.
    pub fn with_distances(mut self, distance_m: Vec<f64>) -> Result<Problem, SnapshotError> {
        let n = self.n();
        let width = n + self.n_bases();
        if distance_m.len() != n * width {
            return Err(invalid(
                "distance_m",
                format!(
                    "has {} entries, a fleet of {n} UAVs and {} bases needs n (n + K) = {}",
                    distance_m.len(),
                    self.n_bases(),
                    n * width
                ),
            ));
        }
        for i in 0..n {
            for j in 0..width {
                let d = distance_m[i * width + j];
                let field = format!("distance_m[{i}][{j}]");
                non_negative(&field, d, "m")?;
                if j == i && d != 0.0 {
                    return Err(invalid(field, format!("a UAV is 0 m from itself, got {d}")));
                }
                if j < n && d != distance_m[j * width + i] {
                    return Err(invalid(
                        field,
                        format!(
                            "is {d} m but distance_m[{j}][{i}] is {} m: distances are symmetric",
                            distance_m[j * width + i]
                        ),
                    ));
                }
            }
        }
        let radio = self.radio;
        let tx_j_per_bit: Vec<f64> = distance_m
            .iter()
            .map(|&d| radio.transmit_j_per_bit_over(d))
            .collect();
        if let Some(k) = tx_j_per_bit.iter().position(|c| !c.is_finite()) {
            return Err(invalid(
                format!("distance_m[{}][{}]", k / width, k % width),
                format!(
                    "eps_rf * d^beta overflows at {:e} m: give distances of a real mission area",
                    distance_m[k]
                ),
            ));
        }
        self.distance_m = distance_m;
        self.tx_j_per_bit = tx_j_per_bit;
        self.reduce();
        Ok(self)
    }

    /// Number of UAVs n.
    pub fn n(&self) -> usize {
        self.uavs.len()
    }

    /// Number of data types m.
    pub fn m(&self) -> usize {
        self.data_types.len()
    }

    /// The fleet, indexed by 0-based UAV number.
    pub fn uavs(&self) -> &[Uav] {
        &self.uavs
    }

    /// Weight w_i of UAV `i`'s energy in the objective sum_i w_i E_i (dimensionless).
    pub fn energy_weight(&self, i: usize) -> f64 {
        self.uavs[i].energy_weight
    }

    /// True when some energy weight w_i differs from 1, so the objective sum_i w_i E_i is not
    /// the plain energy sum_i E_i.
    pub fn is_weighted(&self) -> bool {
        self.uavs.iter().any(|u| u.energy_weight != 1.0)
    }

    /// The objective sum_i w_i E_i of per-UAV energies `energy_j` (J, index order): with every
    /// weight 1 it is their plain sum bit for bit.
    pub fn objective_of(&self, energy_j: impl IntoIterator<Item = f64>) -> f64 {
        self.uavs
            .iter()
            .zip(energy_j)
            .map(|(u, e)| u.energy_weight * e)
            .sum()
    }

    /// Base-station positions, m, indexed as in [`Node::Base`] (at least one).
    pub fn bases(&self) -> &[[f64; 2]] {
        &self.bases
    }

    /// Number of base stations K (at least 1).
    pub fn n_bases(&self) -> usize {
        self.bases.len()
    }

    /// Whether the bases were given as a list (a snapshot's `bases`, links written
    /// `{"base": k}`) rather than as one `base` (links written `"base"`).
    pub fn lists_bases(&self) -> bool {
        self.listed_bases
    }

    /// The base with the cheapest transmit cost eps_t + eps_rf d_ik^beta from UAV `i` (lowest
    /// index on ties): where an optimal plan may send every base link of UAV `i`.
    pub fn nearest_base(&self, i: usize) -> usize {
        self.nearest[i]
    }

    /// The data types, indexed by 0-based type number.
    pub fn data_types(&self) -> &[DataType] {
        &self.data_types
    }

    /// How sensors are determined in this interval.
    pub fn sensing(&self) -> &Sensing {
        &self.sensing
    }

    /// Radio and energy constants.
    pub fn radio(&self) -> &Radio {
        &self.radio
    }

    /// The tracked target whose sensor choice this problem uses (see [`Problem::with_target`]).
    pub fn target(&self) -> Option<&Target> {
        self.target.as_ref()
    }

    /// Index into the n x (n+K) matrices; a node out of range is a caller's bug (the checker
    /// reports such links before asking for their cost).
    fn index(&self, from: usize, to: Node) -> usize {
        let (n, k) = (self.n(), self.n_bases());
        let column = match to {
            Node::Uav(j) => {
                assert!(j < n, "UAV {j} does not exist (the fleet has {n})");
                j
            }
            Node::Base(b) => {
                assert!(b < k, "base {b} does not exist (there are {k})");
                n + b
            }
        };
        assert!(from < n, "UAV {from} does not exist (the fleet has {n})");
        from * (n + k) + column
    }

    /// Distance d_ij from UAV `from` to node `to` (a UAV or any base), m.
    pub fn distance_m(&self, from: usize, to: Node) -> f64 {
        self.distance_m[self.index(from, to)]
    }

    /// Transmitting energy per bit from UAV `from` to node `to` (a UAV or any base),
    /// eps_t + eps_rf d^beta (J/bit).
    pub fn tx_j_per_bit(&self, from: usize, to: Node) -> f64 {
        self.tx_j_per_bit[self.index(from, to)]
    }

    /// Row of per-bit transmit costs of UAV `from` as the backends see it: entries 0..n are
    /// UAVs, entry n the cost to its [`Problem::nearest_base`] (J/bit).
    pub fn tx_row(&self, from: usize) -> &[f64] {
        let w = self.n() + 1;
        &self.tx_reduced[from * w..(from + 1) * w]
    }

    /// The node column `c` of [`Problem::tx_row`] stands for when UAV `from` sends on it: UAV
    /// `c` for c < n, the sender's nearest base for c = n.
    pub fn node_of_column(&self, from: usize, c: usize) -> Node {
        if c == self.n() {
            Node::Base(self.nearest_base(from))
        } else {
            Node::Uav(c)
        }
    }

    /// Whether UAV `i` may sense data type `z`: fixed assignment, or eligibility in sensor choice.
    pub fn may_sense(&self, i: usize, z: usize) -> bool {
        match &self.sensing {
            Sensing::Fixed(types) => types[i].contains(&z),
            Sensing::Choice(c) => z == 0 && c.eligible[i],
        }
    }

    /// The bound |G_z| of (c7): fixed sensors of type z, or the eligible UAVs in sensor choice
    /// (model.md, point 2).
    pub fn max_sensors(&self, z: usize) -> usize {
        (0..self.n()).filter(|&i| self.may_sense(i, z)).count()
    }
}
