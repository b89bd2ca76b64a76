//! Plane geometry of the exact search: sectors of directions, and least distances from a point
//! to the set a UAV can reach (an annulus around its start, or an annular sector once its
//! heading is branched).

use std::f64::consts::TAU;

use crate::motion::bound::dist;

/// The unit vector at angle `theta` (rad).
pub(crate) fn unit(theta: f64) -> [f64; 2] {
    [theta.cos(), theta.sin()]
}

/// The angle of `v` (rad, in (-pi, pi]); 0 for the zero vector.
pub(crate) fn angle(v: [f64; 2]) -> f64 {
    v[1].atan2(v[0])
}

/// The directions from `lo` counter-clockwise over `width`, rad; 0 < width <= pi, so that the
/// cone of these directions is convex.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Sector {
    /// First direction, rad.
    pub lo: f64,
    /// Angular width, rad, in (0, pi].
    pub width: f64,
}

impl Sector {
    /// Whether direction `theta` (rad) lies in the sector, its edges included.
    pub fn contains(&self, theta: f64) -> bool {
        (theta - self.lo).rem_euclid(TAU) <= self.width
    }

    /// The middle direction, rad.
    pub fn mid(&self) -> f64 {
        self.lo + 0.5 * self.width
    }

    /// Offset of direction `theta` from `lo` counter-clockwise, rad, in [0, 2 pi).
    pub fn offset(&self, theta: f64) -> f64 {
        (theta - self.lo).rem_euclid(TAU)
    }

    /// The two halves of the sector split at offset `at` from `lo` (0 < at < width).
    pub fn split(&self, at: f64) -> [Sector; 2] {
        [
            Sector {
                lo: self.lo,
                width: at,
            },
            Sector {
                lo: self.lo + at,
                width: self.width - at,
            },
        ]
    }
}

/// Four sectors that cover the whole circle: one of width `width` (rad, in (0, pi)) centred on
/// `theta` (rad), first, then the rest of the circle in three equal parts (each narrower than
/// pi, so that every cone is convex).
pub(crate) fn around(theta: f64, width: f64) -> [Sector; 4] {
    let rest = (TAU - width) / 3.0;
    let lo = theta - 0.5 * width;
    [
        Sector { lo, width },
        Sector {
            lo: lo + width,
            width: rest,
        },
        Sector {
            lo: lo + width + rest,
            width: rest,
        },
        Sector {
            lo: lo + width + 2.0 * rest,
            width: rest,
        },
    ]
}

/// Least distance (m) from `c` to the annular sector {q + rho u(theta) : rho in [r, big_r],
/// theta in `sector`}, the whole annulus when `sector` is `None` (0 <= r <= big_r).
pub(crate) fn dist_to_annular_sector(
    c: [f64; 2],
    q: [f64; 2],
    r: f64,
    big_r: f64,
    sector: Option<&Sector>,
) -> f64 {
    let v = [c[0] - q[0], c[1] - q[1]];
    let delta = v[0].hypot(v[1]);
    let radial = (r - delta).max(delta - big_r).max(0.0);
    let Some(s) = sector else {
        return radial;
    };
    if delta == 0.0 {
        return r;
    }
    if s.contains(angle(v)) {
        return radial;
    }
    // Outside the sector's directions the nearest point lies on one of its two edges.
    [s.lo, s.lo + s.width]
        .iter()
        .map(|&theta| {
            let u = unit(theta);
            let along = (v[0] * u[0] + v[1] * u[1]).clamp(r, big_r);
            dist(c, [q[0] + along * u[0], q[1] + along * u[1]])
        })
        .fold(f64::INFINITY, f64::min)
}

/// Where one UAV can end within a search node: the annular sector of its motion,
/// r <= |p - q| <= R with its heading in `sector`, and for a sensor the disk |p - t| <= rho.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Region {
    /// Start position q, m.
    pub q: [f64; 2],
    /// Least distance flown r, m.
    pub r: f64,
    /// Greatest distance flown R, m.
    pub big_r: f64,
    /// Headings allowed (all when `None`).
    pub sector: Option<Sector>,
    /// For a sensor: the target t and the greatest distance rho from it, m.
    pub disk: Option<([f64; 2], f64)>,
}

impl Region {
    /// A lower bound on the distance (m) from `c` to the region.
    pub fn gap_to_point(&self, c: [f64; 2]) -> f64 {
        let mut d = dist_to_annular_sector(c, self.q, self.r, self.big_r, self.sector.as_ref());
        if let Some((t, rho)) = self.disk {
            d = d.max(dist(c, t) - rho);
        }
        d.max(0.0)
    }

    /// A lower bound on the distance (m) between a point of this region and one of `other`:
    /// the distance from each region to a disk holding the other.
    pub fn gap_to(&self, other: &Region) -> f64 {
        let mut d =
            (self.gap_to_point(other.q) - other.big_r).max(other.gap_to_point(self.q) - self.big_r);
        if let Some((t, rho)) = other.disk {
            d = d.max(self.gap_to_point(t) - rho);
        }
        if let Some((t, rho)) = self.disk {
            d = d.max(other.gap_to_point(t) - rho);
        }
        d.max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn sectors_contain_their_directions() {
        let s = Sector {
            lo: 3.0,
            width: 1.0,
        };
        // 3.5 rad lies inside; so does 3.5 - 2 pi; 2.9 and 4.1 do not.
        assert!(s.contains(3.5) && s.contains(3.5 - TAU));
        assert!(!s.contains(2.9) && !s.contains(4.1));
        let [a, b] = s.split(0.25);
        assert_eq!((a.lo, a.width), (3.0, 0.25));
        assert_eq!((b.lo, b.width), (3.25, 0.75));
        assert!((s.offset(3.0 - 0.5) - (TAU - 0.5)).abs() < 1e-12);
    }

    #[test]
    fn distances_to_an_annular_sector_by_hand() {
        let q = [0.0, 0.0];
        // Annulus 10 <= rho <= 30: from (50, 0) the nearest point is (30, 0), 20 m; from the
        // centre every inner point is 10 m; from (5, 0), 5 m; from (20, 0), inside, 0.
        assert_eq!(
            dist_to_annular_sector([50.0, 0.0], q, 10.0, 30.0, None),
            20.0
        );
        assert_eq!(
            dist_to_annular_sector([0.0, 0.0], q, 10.0, 30.0, None),
            10.0
        );
        assert_eq!(dist_to_annular_sector([5.0, 0.0], q, 10.0, 30.0, None), 5.0);
        assert_eq!(
            dist_to_annular_sector([20.0, 0.0], q, 10.0, 30.0, None),
            0.0
        );
        // The first quadrant only: from (-20, 0) the nearest point is the edge at pi / 2's
        // inner end (0, 10) or the edge at 0's inner end (10, 0): sqrt(400 + 100) = 22.36 m,
        // and 30 m to (10, 0); the first is nearer.
        let s = Sector {
            lo: 0.0,
            width: FRAC_PI_2,
        };
        let d = dist_to_annular_sector([-20.0, 0.0], q, 10.0, 30.0, Some(&s));
        assert!((d - 500f64.sqrt()).abs() < 1e-12, "{d}");
        // From (20, -5), below the edge at angle 0: its foot (20, 0) lies on the edge, 5 m.
        let d = dist_to_annular_sector([20.0, -5.0], q, 10.0, 30.0, Some(&s));
        assert!((d - 5.0).abs() < 1e-12, "{d}");
        // From (20, 20), inside the directions: radial, 28.28 - 30 < 0 and 28.28 > 10: 0.
        assert_eq!(
            dist_to_annular_sector([20.0, 20.0], q, 10.0, 30.0, Some(&s)),
            0.0
        );
        // The half plane of directions [pi/2, 3 pi/2] from (40, 0): both edges' nearest point
        // is (0, +-10), sqrt(1600 + 100) m.
        let h = Sector {
            lo: FRAC_PI_2,
            width: PI,
        };
        let d = dist_to_annular_sector([40.0, 0.0], q, 10.0, 30.0, Some(&h));
        assert!((d - 1700f64.sqrt()).abs() < 1e-12, "{d}");
    }

    #[test]
    fn region_gaps_by_hand() {
        // A: the annulus 10..30 m round (0, 0), sensing within 40 m of t = (0, 60). The point
        // (0, 100) is 100 - 30 = 70 m from the annulus and 100 - 60 - 40 = 0 m from the disk:
        // the bound is 70 m.
        let a = Region {
            q: [0.0, 0.0],
            r: 10.0,
            big_r: 30.0,
            sector: None,
            disk: Some(([0.0, 60.0], 40.0)),
        };
        assert!((a.gap_to_point([0.0, 100.0]) - 70.0).abs() < 1e-12);
        let b = Region {
            q: [100.0, 0.0],
            disk: None,
            ..a
        };
        // B: the annulus 10..30 m round (100, 0). The bounds: A to B's disk of 30 m, with A's
        // sensing disk 116.62 - 40 = 76.62 m from (100, 0), less 30: 46.62; B to A's disk of
        // 30 m: 100 - 30 - 30 = 40; B to A's sensing disk: 116.62 - 30 - 40 = 46.62. The
        // largest is sqrt(100^2 + 60^2) - 70 = 46.62 m.
        let expected = 13600f64.sqrt() - 70.0;
        assert!((a.gap_to(&b) - expected).abs() < 1e-12, "{}", a.gap_to(&b));
        assert!((b.gap_to(&a) - expected).abs() < 1e-12);
    }
}
