//! The radio and energy constants of one decision interval (paper section "Energy Models").

use serde::{Deserialize, Serialize};

/// What the bandwidth limit B h applies to: each UAV's radio, or one channel for the fleet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BandwidthScope {
    /// The paper's (bw) as written: each UAV's bits sent plus bits received from UAVs <= B h.
    #[default]
    PerUav,
    /// One channel for the whole fleet: every bit sent over any link (UAV to UAV or UAV to
    /// base) by any UAV counts once, and their sum over the interval <= B h.
    Shared,
}

impl BandwidthScope {
    /// True for the default, [`BandwidthScope::PerUav`] (it is not written in snapshots).
    pub fn is_per_uav(&self) -> bool {
        *self == BandwidthScope::PerUav
    }

    /// The contract's spelling: `per_uav` or `shared`.
    pub fn as_str(self) -> &'static str {
        match self {
            BandwidthScope::PerUav => "per_uav",
            BandwidthScope::Shared => "shared",
        }
    }
}

impl std::fmt::Display for BandwidthScope {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Radio, bandwidth and per-bit energy constants, SI units throughout.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Radio {
    /// Packet length L, bits per packet.
    pub packet_bits: f64,
    /// Channel bandwidth B, bit/s.
    pub bandwidth_bps: f64,
    /// Decision interval length h, s.
    pub interval_s: f64,
    /// Sensing energy eps_s, J/bit.
    pub sense_j_per_bit: f64,
    /// Processing (aggregation) energy eps_p, J/bit.
    pub process_j_per_bit: f64,
    /// Receiving energy eps_r, J/bit.
    pub receive_j_per_bit: f64,
    /// Distance-independent transmitting energy eps_t, J/bit.
    pub transmit_j_per_bit: f64,
    /// Amplifier energy eps_rf, J/bit/m^beta.
    pub amplifier_j_per_bit_m_beta: f64,
    /// Path-loss exponent beta (dimensionless).
    pub path_loss_exponent: f64,
    /// What B h limits: each UAV's sent plus received bits (default) or the fleet's sent bits.
    #[serde(default, skip_serializing_if = "BandwidthScope::is_per_uav")]
    pub bandwidth_scope: BandwidthScope,
}

impl Radio {
    /// The paper's tracking constants (section "Simulation settings"): L = 1024 bit, B = 7 kbit/s,
    /// h = 1 s, eps_s = 50 nJ/bit, eps_p = 10 nJ/bit, eps_r = 135 nJ/bit, eps_t = 45 nJ/bit,
    /// eps_rf = 0.1 nJ/bit/m^2, beta = 2.
    pub const PAPER_TRACKING: Radio = Radio {
        packet_bits: 1024.0,
        bandwidth_bps: 7000.0,
        interval_s: 1.0,
        sense_j_per_bit: 50e-9,
        process_j_per_bit: 10e-9,
        receive_j_per_bit: 135e-9,
        transmit_j_per_bit: 45e-9,
        amplifier_j_per_bit_m_beta: 0.1e-9,
        path_loss_exponent: 2.0,
        bandwidth_scope: BandwidthScope::PerUav,
    };

    /// B * h (bit), the right side of (bw): what one UAV may send plus receive in one interval,
    /// or with [`BandwidthScope::Shared`] what the whole fleet may send.
    pub fn capacity_bits(&self) -> f64 {
        self.bandwidth_bps * self.interval_s
    }

    /// True when B h limits the fleet's one shared channel rather than each UAV.
    pub fn shared_channel(&self) -> bool {
        self.bandwidth_scope == BandwidthScope::Shared
    }

    /// Transmitting energy per bit over distance `d_m`, eps_t + eps_rf * d^beta (J/bit).
    pub fn transmit_j_per_bit_over(&self, d_m: f64) -> f64 {
        self.transmit_j_per_bit
            + self.amplifier_j_per_bit_m_beta * d_m.powf(self.path_loss_exponent)
    }
}
