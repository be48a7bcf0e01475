//! Convergence of a run per generation (thesis Figs 8.1-8.2): the best objective and the
//! lift-off mass of the best design, from mdo-core's [`History`].

use crate::cascade::Cascade;
use mdo_core::History;
use serde::Serialize;

/// One generation of the convergence history.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ConvergencePoint {
    /// Generation (gradient iterations continue the count).
    pub generation: u64,
    /// Objective evaluations so far.
    pub evaluations: u64,
    /// Best objective eq. 7.1 so far.
    pub best_objective: f64,
    /// Lift-off mass of the best design so far, kg (NaN when it cannot be sized).
    pub lift_off_mass_kg: f64,
    /// Solver phase (`genetic`, `gradient`, `cma-es`, `sqp`).
    #[serde(skip)]
    pub phase: &'static str,
}

/// The solver phases a history names, as static labels (`other` for an unknown one).
fn phase_label(phase: &str) -> &'static str {
    match phase {
        "genetic" => "genetic",
        "gradient" => "gradient",
        "cma-es" | "cmaes" => "cma-es",
        "sqp" => "sqp",
        _ => "other",
    }
}

/// The convergence points of `history`, sizing each new best design once (propulsion and
/// sizing only, no flight).
pub fn convergence(cascade: &Cascade, history: &History) -> Vec<ConvergencePoint> {
    let mut last: Option<(&[f64], f64)> = None;
    history
        .records
        .iter()
        .map(|r| {
            let mass = match last {
                Some((x, m)) if x == r.best_point.as_slice() => m,
                _ => {
                    let m = lift_off_mass_kg(cascade, &r.best_point);
                    last = Some((&r.best_point, m));
                    m
                }
            };
            ConvergencePoint {
                generation: r.generation,
                evaluations: r.evaluations,
                best_objective: r.best_objective,
                lift_off_mass_kg: mass,
                phase: phase_label(&r.phase),
            }
        })
        .collect()
}

/// Lift-off mass of the physical design `x`, kg (NaN when it cannot be sized).
pub fn lift_off_mass_kg(cascade: &Cascade, x: &[f64]) -> f64 {
    cascade
        .size(x)
        .map_or(f64::NAN, |(_, b)| b.breakdown.gross_mass_kg)
}

/// The convergence history as CSV (header line, one row per generation).
pub fn to_csv(points: &[ConvergencePoint]) -> String {
    let mut s = String::from("generation,evaluations,best_objective,lift_off_mass_kg\n");
    for p in points {
        s.push_str(&format!(
            "{},{},{},{}\n",
            p.generation, p.evaluations, p.best_objective, p.lift_off_mass_kg
        ));
    }
    s
}
