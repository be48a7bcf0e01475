//! A thesis-like two-stage LOX/CH4 launcher (Table 8.3 scale) shared by tests and benches.

use launcher_sizing::{
    EngineDesign, EngineDesignError, EngineDesignInputs, EngineSpec, Feed, LauncherSpec, Margins,
    PropellantData, StageSpec, UpperStructureSpec,
};

/// Vacuum thrust coefficient of the test engines (a delivered C_F of bells of area ratio
/// 20-80, Sutton & Biblarz Fig. 3-7): the throat is `A_t = F / (C_F p_c)`.
pub const THRUST_COEFFICIENT: f64 = 1.85;

/// One engine of vacuum thrust `thrust_n`, chamber pressure `pc_pa`, area ratio `eps`,
/// vacuum Isp `isp_s` and mixture ratio `mixture_ratio`, with [`THRUST_COEFFICIENT`].
pub fn engine(
    thrust_n: f64,
    pc_pa: f64,
    eps: f64,
    isp_s: f64,
    mixture_ratio: f64,
) -> Result<EngineDesign, EngineDesignError> {
    let q = thrust_n / (launcher_interface::G0_M_S2 * isp_s);
    EngineDesign::try_new(EngineDesignInputs {
        chamber_pressure_pa: pc_pa,
        // Not read by the sizing; any value below p_c.
        exit_pressure_pa: pc_pa / (10.0 * eps),
        mixture_ratio,
        area_ratio: eps,
        mass_flow_kg_s: q,
        chamber_mass_flow_kg_s: q,
        isp_vac_s: isp_s,
        c_star_m_s: thrust_n / (q * THRUST_COEFFICIENT),
        thrust_coefficient_vac: THRUST_COEFFICIENT,
    })
}

/// Liquid oxygen and methane at their normal boiling points (NIST WebBook).
pub fn lox_ch4() -> (PropellantData, PropellantData) {
    (
        PropellantData {
            name: "liquid oxygen".into(),
            density_kg_m3: 1141.2,
            storage_temperature_k: 90.17,
            cryogenic: true,
        },
        PropellantData {
            name: "liquid methane".into(),
            density_kg_m3: 422.4,
            storage_temperature_k: 111.64,
            cryogenic: true,
        },
    )
}

/// One LOX/CH4 stage at mixture ratio 3.4.
pub fn stage(
    name: &str,
    propellant_kg: f64,
    thrust_n: f64,
    pc_pa: f64,
    eps: f64,
    isp_s: f64,
) -> StageSpec {
    let design = engine(thrust_n, pc_pa, eps, isp_s, 3.4).expect("a valid test engine");
    stage_with(name, propellant_kg, design)
}

/// One LOX/CH4 stage with the engine `design`.
pub fn stage_with(name: &str, propellant_kg: f64, design: EngineDesign) -> StageSpec {
    let (ox, fuel) = lox_ch4();
    StageSpec {
        name: name.into(),
        oxidizer: ox,
        fuel,
        propellant_mass_kg: propellant_kg,
        diameter_m: 1.35,
        engine: EngineSpec {
            n_engines: 1,
            design,
            feed: Feed::Pump,
            chamber: Default::default(),
            mass_kg: None,
            components: None,
        },
        tanks: Default::default(),
        margins: Margins::default(),
        carries_avionics: false,
        mass_above_kg: 0.0,
        subsystems: Default::default(),
    }
}

/// Two stages of 8.4 t and 1.15 t under a 130 kg payload.
pub fn two_stage() -> LauncherSpec {
    LauncherSpec {
        upper: UpperStructureSpec::with_payload(130.0, 200.0),
        stages: vec![
            stage("first stage", 8400.0, 260e3, 8e6, 20.0, 330.0),
            stage("second stage", 1150.0, 11e3, 4e6, 80.0, 350.0),
        ],
    }
}
