//! The radio section of the mapping configuration: the model's [`Radio`] with the paper's
//! mapping constants as per-field defaults.

use serde::{Deserialize, Serialize};
use uavflow_model::{BandwidthScope, Radio};

/// The paper's mapping radio: L = 1280 x 720 bit, B = 10 Mbit/s, h = 5 s, eps_s = 50 nJ/bit,
/// eps_p = 10 nJ/bit, eps_r = 135 nJ/bit, eps_t = 45 nJ/bit, eps_rf = 0.1 nJ/bit/m^2, beta = 2.
pub const PAPER_RADIO: Radio = Radio {
    packet_bits: 1280.0 * 720.0,
    bandwidth_bps: 10e6,
    interval_s: 5.0,
    sense_j_per_bit: 50e-9,
    process_j_per_bit: 10e-9,
    receive_j_per_bit: 135e-9,
    transmit_j_per_bit: 45e-9,
    amplifier_j_per_bit_m_beta: 0.1e-9,
    path_loss_exponent: 2.0,
    bandwidth_scope: BandwidthScope::PerUav,
};

/// The radio and energy constants as a configuration section: the fields of
/// [`uavflow_model::Radio`], each optional with the paper's mapping value ([`PAPER_RADIO`]) as
/// default, so that a file can change one of them (say the bandwidth) alone.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RadioConfig {
    /// Packet length L, bit/packet (paper 1280 x 720 = 921600).
    pub packet_bits: f64,
    /// Channel bandwidth B, bit/s (paper 10 Mbit/s; also 6 and 13 Mbit/s).
    pub bandwidth_bps: f64,
    /// Decision interval h, s (paper 5).
    pub interval_s: f64,
    /// Sensing energy eps_s, J/bit (paper 50 nJ/bit).
    pub sense_j_per_bit: f64,
    /// Processing energy eps_p, J/bit (paper 10 nJ/bit).
    pub process_j_per_bit: f64,
    /// Receiving energy eps_r, J/bit (paper 135 nJ/bit).
    pub receive_j_per_bit: f64,
    /// Distance-independent transmitting energy eps_t, J/bit (paper 45 nJ/bit).
    pub transmit_j_per_bit: f64,
    /// Amplifier energy eps_rf, J/bit/m^beta (paper 0.1 nJ/bit/m^2).
    pub amplifier_j_per_bit_m_beta: f64,
    /// Path-loss exponent beta (paper 2).
    pub path_loss_exponent: f64,
    /// What B h limits: `per_uav` (paper, each UAV's bits sent plus received) or `shared` (the
    /// bits the whole fleet sends over one channel).
    pub bandwidth_scope: BandwidthScope,
}

impl Default for RadioConfig {
    fn default() -> Self {
        RadioConfig::from(PAPER_RADIO)
    }
}

impl From<Radio> for RadioConfig {
    fn from(r: Radio) -> Self {
        RadioConfig {
            packet_bits: r.packet_bits,
            bandwidth_bps: r.bandwidth_bps,
            interval_s: r.interval_s,
            sense_j_per_bit: r.sense_j_per_bit,
            process_j_per_bit: r.process_j_per_bit,
            receive_j_per_bit: r.receive_j_per_bit,
            transmit_j_per_bit: r.transmit_j_per_bit,
            amplifier_j_per_bit_m_beta: r.amplifier_j_per_bit_m_beta,
            path_loss_exponent: r.path_loss_exponent,
            bandwidth_scope: r.bandwidth_scope,
        }
    }
}

impl From<RadioConfig> for Radio {
    fn from(r: RadioConfig) -> Self {
        Radio {
            packet_bits: r.packet_bits,
            bandwidth_bps: r.bandwidth_bps,
            interval_s: r.interval_s,
            sense_j_per_bit: r.sense_j_per_bit,
            process_j_per_bit: r.process_j_per_bit,
            receive_j_per_bit: r.receive_j_per_bit,
            transmit_j_per_bit: r.transmit_j_per_bit,
            amplifier_j_per_bit_m_beta: r.amplifier_j_per_bit_m_beta,
            path_loss_exponent: r.path_loss_exponent,
            bandwidth_scope: r.bandwidth_scope,
        }
    }
}
