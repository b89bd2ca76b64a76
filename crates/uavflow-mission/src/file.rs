//! Helpers for a mission's configuration file: the radio table as commented TOML, the same for
//! every mission, with the mission's own paper values.

use uavflow_model::Radio;

/// A float as TOML: Rust's shortest round-trip form, which always has a `.` or an exponent.
pub fn toml_float(v: f64) -> String {
    format!("{v:?}")
}

/// The table `[TABLE]` of `radio` as commented TOML: every field with its unit and symbol and,
/// in brackets, the mission's paper value from `paper`; `packet_note` and `bandwidth_note`
/// replace the bracketed values of L and B when given (for example "1280 x 720 = 921600").
/// Parsing the table gives back `radio`.
pub fn radio_toml(
    table: &str,
    radio: &Radio,
    paper: &Radio,
    packet_note: Option<&str>,
    bandwidth_note: Option<&str>,
) -> String {
    let f = toml_float;
    // nJ/bit to six decimals, so that 135e-9 J/bit reads 135, not 135.00000000000003.
    let nj = |j: f64| format!("{} nJ/bit", (j * 1e15).round() / 1e6);
    let plain = |v: f64| toml_float(v).trim_end_matches(".0").to_string();
    format!(
        r#"[{table}]
# Packet length L, bit/packet [{packet}].
packet_bits = {l}
# Channel bandwidth B, bit/s [{bandwidth}].
bandwidth_bps = {b}
# Decision interval h, s [{paper_h}].
interval_s = {h}
# Sensing energy eps_s, J/bit [{paper_es}].
sense_j_per_bit = {es}
# Processing energy eps_p, J/bit [{paper_ep}].
process_j_per_bit = {ep}
# Receiving energy eps_r, J/bit [{paper_er}].
receive_j_per_bit = {er}
# Distance-independent transmitting energy eps_t, J/bit [{paper_et}].
transmit_j_per_bit = {et}
# Amplifier energy eps_rf, J/bit/m^beta [{paper_erf}/m^2].
amplifier_j_per_bit_m_beta = {erf}
# Path-loss exponent beta [{paper_beta}].
path_loss_exponent = {beta}
# What B h limits in (bw), bit per interval: "per_uav" [the paper: each UAV's bits sent plus
# bits received from UAVs] or "shared" [one channel for the fleet: every bit any UAV sends, to a
# UAV or to the base, counts once].
bandwidth_scope = "{scope}"
"#,
        packet = packet_note.map_or_else(|| plain(paper.packet_bits), str::to_string),
        bandwidth = bandwidth_note.map_or_else(
            || format!("{} bit/s", plain(paper.bandwidth_bps)),
            str::to_string
        ),
        paper_h = plain(paper.interval_s),
        paper_es = nj(paper.sense_j_per_bit),
        paper_ep = nj(paper.process_j_per_bit),
        paper_er = nj(paper.receive_j_per_bit),
        paper_et = nj(paper.transmit_j_per_bit),
        paper_erf = nj(paper.amplifier_j_per_bit_m_beta),
        paper_beta = plain(paper.path_loss_exponent),
        l = f(radio.packet_bits),
        b = f(radio.bandwidth_bps),
        h = f(radio.interval_s),
        es = f(radio.sense_j_per_bit),
        ep = f(radio.process_j_per_bit),
        er = f(radio.receive_j_per_bit),
        et = f(radio.transmit_j_per_bit),
        erf = f(radio.amplifier_j_per_bit_m_beta),
        beta = f(radio.path_loss_exponent),
        scope = radio.bandwidth_scope,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_tracking_radio_in_words() {
        let p = Radio::PAPER_TRACKING;
        let text = radio_toml("tracking.radio", &p, &p, None, None);
        for line in [
            "[tracking.radio]",
            "# Packet length L, bit/packet [1024].",
            "packet_bits = 1024.0",
            "# Channel bandwidth B, bit/s [7000 bit/s].",
            "# Decision interval h, s [1].",
            "# Sensing energy eps_s, J/bit [50 nJ/bit].",
            "# Receiving energy eps_r, J/bit [135 nJ/bit].",
            "# Amplifier energy eps_rf, J/bit/m^beta [0.1 nJ/bit/m^2].",
            "path_loss_exponent = 2.0",
        ] {
            assert!(text.lines().any(|l| l == line), "{line} missing:\n{text}");
        }
    }
}
