//! Properties of the component engine mass over the propulsion range (issue 16).

use liquid_propulsion::mass::{EngineMass, MassSettings, engine_mass};
use liquid_propulsion::{
    Cycle, EngineInputs, PropellantPair, PropulsionError, PropulsionModel, Sizing, SurfaceModel,
};
use proptest::prelude::*;

fn mass(
    id: &str,
    cycle: Cycle,
    pc_bar: f64,
    eps: f64,
    thrust_n: f64,
) -> Result<EngineMass, PropulsionError> {
    let model = SurfaceModel::builtin(id)?;
    let perf = model
        .performance(&EngineInputs::with_expansion_ratio(pc_bar * 1e5, eps).with_cycle(cycle))?;
    let design = perf.size(Sizing::ThrustVac(thrust_n))?;
    let power = perf.power.ok_or(PropulsionError::NoChamberState)?;
    engine_mass(&design, model.pair(), &power, &MassSettings::DEFAULT)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// At fixed thrust a turbine-driven open-cycle engine is lightest at an interior chamber
    /// pressure: the shrinking throat (chamber, nozzle, gimbal) wins at low pressure, the
    /// pumps and valves, growing with the pressure rise, at high pressure.
    #[test]
    fn open_cycle_mass_has_an_interior_minimum_in_chamber_pressure(
        pair in 0usize..4,
        tap_off in any::<bool>(),
        log_thrust in 4.0f64..6.5,
        eps in 40.0f64..150.0,
    ) {
        let id = PropellantPair::BUILTIN_IDS[pair];
        let cycle = if tap_off { Cycle::TapOff } else { Cycle::GasGenerator };
        let thrust = 10f64.powf(log_thrust);
        let grid = [10.0, 20.0, 40.0, 70.0, 100.0, 140.0, 190.0, 250.0];
        let m: Vec<f64> = grid
            .iter()
            .map(|&pc| mass(id, cycle, pc, eps, thrust).map(|m| m.total_kg()))
            .collect::<Result<_, _>>()
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let (k_min, _) = m
            .iter()
            .enumerate()
            .fold((0, f64::INFINITY), |(k, best), (i, &v)| if v < best { (i, v) } else { (k, best) });
        prop_assert!(k_min > 0 && k_min + 1 < grid.len(), "{id} {cycle} {thrust} {eps}: {m:?}");
        // Beyond the optimum the mass grows with chamber pressure (not strictly at every grid
        // step: the pump stage count of a hydrogen pump jumps, Humble's head per stage).
        prop_assert!(m[grid.len() - 1] > m[k_min] && m[0] > m[k_min]);
    }

    /// No cycle panics or returns NaN anywhere in the propulsion range: a finite positive
    /// mass or a typed error.
    #[test]
    fn every_cycle_gives_a_finite_mass_or_a_typed_error(
        pair in 0usize..4,
        cycle in 0usize..6,
        pc_bar in 5.0f64..250.0,
        eps in 5.0f64..300.0,
        log_thrust in 3.0f64..7.0,
    ) {
        let id = PropellantPair::BUILTIN_IDS[pair];
        match mass(id, Cycle::ALL[cycle], pc_bar, eps, 10f64.powf(log_thrust)) {
            Ok(m) => prop_assert!(m.total_kg().is_finite() && m.total_kg() > 0.0, "{m:?}"),
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }
}
