//! Turbopump power from flow and pressure rise.
//!
//! Pump power `P = m_dot dp / (rho eta)` for each propellant (Humble, Henry & Larson 1995,
//! ch. 5; Huzel & Huang 1992, ch. 6), the pump raising the tank pressure to the injector
//! inlet pressure `pc (1 + 0.2 + 0.15) + 0.05 MPa` (injector drop 20 % of `pc`, regenerative
//! jacket 15 % of `pc`, lines and valves 0.05 MPa: Humble et al.'s preliminary allowances).
//! The turbopump's mass is part of the engine mass relation (see [`crate::engine`]).
//! [`feed_pressure_pa`] drops the jacket allowance for an ablative chamber (the pressure-fed
//! tank pressure of [`crate::tank_stack`]); the pump power keeps the regenerative budget.

use crate::spec::ChamberCooling;

/// Injector pressure drop over the chamber pressure (Humble et al. 1995: about 20 %).
pub const INJECTOR_DROP_FRACTION: f64 = 0.20;

/// Regenerative-jacket pressure drop over the chamber pressure (Humble et al. 1995: about 15 %).
pub const JACKET_DROP_FRACTION: f64 = 0.15;

/// Line and valve losses between tank and injector, Pa (Humble et al. 1995: about 0.05 MPa).
pub const LINE_LOSSES_PA: f64 = 0.05e6;

/// Pressure the feed must deliver for chamber pressure `pc_pa` and chamber `cooling`, Pa:
/// `pc (1 + f_inj + f_jacket) + dp_lines`, with `f_jacket = 0` for an ablative chamber. The
/// pump discharge of a pump-fed engine, the tank pressure of a pressure-fed one.
pub fn feed_pressure_pa(pc_pa: f64, cooling: ChamberCooling) -> f64 {
    let jacket = match cooling {
        ChamberCooling::Regenerative => JACKET_DROP_FRACTION,
        ChamberCooling::Ablative => 0.0,
    };
    pc_pa * (1.0 + INJECTOR_DROP_FRACTION + jacket) + LINE_LOSSES_PA
}

/// Injector inlet pressure of a regeneratively cooled chamber at `pc_pa`:
/// `1.35 pc + 0.05 MPa` ([`feed_pressure_pa`]), Pa.
pub fn injector_inlet_pressure_pa(pc_pa: f64) -> f64 {
    feed_pressure_pa(pc_pa, ChamberCooling::Regenerative)
}

/// Default pump efficiency (Humble et al.: 0.5-0.8 for liquid-rocket pumps).
pub const PUMP_EFFICIENCY: f64 = 0.65;

/// Hydraulic power to pump `mass_flow_kg_s` of a liquid of density `rho` from
/// `tank_pressure_pa` to the injector inlet of chamber pressure `pc_pa`, W.
pub fn pump_power_w(mass_flow_kg_s: f64, rho: f64, tank_pressure_pa: f64, pc_pa: f64) -> f64 {
    let dp = (injector_inlet_pressure_pa(pc_pa) - tank_pressure_pa).max(0.0);
    mass_flow_kg_s * dp / (rho * PUMP_EFFICIENCY)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_ablative_chamber_needs_no_jacket_drop() {
        let pc = 0.93e6;
        approx::assert_relative_eq!(
            feed_pressure_pa(pc, ChamberCooling::Regenerative)
                - feed_pressure_pa(pc, ChamberCooling::Ablative),
            0.15 * pc,
            max_relative = 1e-12
        );
        approx::assert_relative_eq!(
            injector_inlet_pressure_pa(1e7),
            1.355e7,
            max_relative = 1e-12
        );
    }

    #[test]
    fn power_scales_with_flow_over_density() {
        let p_lox = pump_power_w(100.0, 1141.0, 3e5, 1e7);
        let p_lh2 = pump_power_w(100.0, 70.85, 3e5, 1e7);
        approx::assert_relative_eq!(p_lh2 / p_lox, 1141.0 / 70.85, max_relative = 1e-12);
        approx::assert_relative_eq!(
            p_lox,
            100.0 * (1.35e7 + 0.05e6 - 3e5) / (1141.0 * 0.65),
            max_relative = 1e-12
        );
    }
}
