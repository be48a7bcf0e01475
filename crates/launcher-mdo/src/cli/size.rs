//! `launcher-mdo size FILE.toml [--json]`: bottom-up sizing of one stage or a launcher.
//!
//! The file format is documented in docs/models/sizing.md: either one `[stage]` table, or
//! `[[stages]]` tables (first stage first) with an `[upper]` table for a whole launcher.
//! Propellant densities come from `liquid_propulsion::PropellantPair::builtin`; each engine
//! is the data-sheet engine design record of `liquid_propulsion::DataSheetEngine` (published
//! thrust, Isp, chamber pressure, area ratio and mixture ratio, frozen ideal nozzle).

use super::CliError;
use launcher_interface::G0_M_S2;
use launcher_mdo::vehicle_build::propellant_data;
use launcher_sizing::pressurization::TYPICAL_HEATED_GAS_TEMPERATURE_K;
use launcher_sizing::{
    BottleKind, Bulkhead, ChamberCooling, ChamberSettings, EngineSpec, Feed, LauncherSpec, Margins,
    Material, NoseShape, PayloadEnvelope, StageSpec, SubsystemSettings, TankSettings, TvcActuation,
    UpperStructureSpec, size_launcher, size_stage,
};
use liquid_propulsion::{DataSheetEngine, PropellantPair};
use serde::Deserialize;
use std::path::PathBuf;

/// Arguments of `size`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Stage or launcher file (TOML, see docs/models/sizing.md).
    pub file: PathBuf,
    /// Print one JSON document.
    #[arg(long)]
    pub json: bool,
}

/// One stage as written in the file, engineering units in the keys.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct StageFile {
    #[serde(default = "default_name")]
    name: String,
    propellant: String,
    mixture_ratio: f64,
    propellant_mass_kg: f64,
    diameter_m: f64,
    #[serde(default = "one")]
    n_engines: u32,
    thrust_vac_kn: f64,
    pc_bar: f64,
    expansion_ratio: f64,
    #[serde(default)]
    isp_vac_s: Option<f64>,
    #[serde(default)]
    mass_flow_kg_s: Option<f64>,
    #[serde(default)]
    feed: Feed,
    #[serde(default)]
    cooling: ChamberCooling,
    #[serde(default)]
    engine_mass_kg: Option<f64>,
    #[serde(default)]
    tank_material: Option<String>,
    #[serde(default)]
    common_bulkhead: bool,
    #[serde(default = "yes")]
    oxidizer_forward: bool,
    #[serde(default)]
    tank_pressure_bar: Option<f64>,
    #[serde(default = "yes")]
    avionics: bool,
    #[serde(default)]
    oxidizer_tank_diameter_m: Option<f64>,
    #[serde(default)]
    fuel_tank_diameter_m: Option<f64>,
    #[serde(default)]
    mass_above_kg: f64,
    #[serde(default)]
    length_margin: Option<f64>,
    #[serde(default)]
    dry_mass_margin: Option<f64>,
    #[serde(default)]
    heated_pressurant: bool,
    #[serde(default)]
    heated_gas_temperature_k: Option<f64>,
    #[serde(default)]
    bottle: BottleKind,
    #[serde(default)]
    electric_pumps: bool,
    #[serde(default)]
    rcs: bool,
    #[serde(default = "yes")]
    flight_termination: bool,
    #[serde(default)]
    tvc: TvcActuation,
    #[serde(default)]
    vehicle_mass_kg: Option<f64>,
}

/// The upper structure as written in the file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct UpperFile {
    payload_mass_kg: f64,
    #[serde(default)]
    payload_density_kg_m3: Option<f64>,
    #[serde(default)]
    payload_diameter_m: Option<f64>,
    #[serde(default)]
    payload_length_m: Option<f64>,
    #[serde(default)]
    nose: Option<String>,
    #[serde(default)]
    nose_fineness: Option<f64>,
    #[serde(default)]
    fairing_diameter_m: Option<f64>,
    #[serde(default)]
    veb_avionics_mass_kg: Option<f64>,
}

/// The whole file: one stage, or stages with an upper structure.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SizeFile {
    #[serde(default)]
    stage: Option<StageFile>,
    #[serde(default)]
    stages: Vec<StageFile>,
    #[serde(default)]
    upper: Option<UpperFile>,
}

fn default_name() -> String {
    "stage".into()
}
fn one() -> u32 {
    1
}
fn yes() -> bool {
    true
}

fn stage_spec(s: &StageFile, key: &str) -> Result<StageSpec, CliError> {
    let pair = PropellantPair::builtin(&s.propellant)
        .map_err(|e| CliError::new(format!("{key}.propellant"), e))?;
    let thrust = s.thrust_vac_kn * 1e3;
    let isp_vac_s = match (s.mass_flow_kg_s, s.isp_vac_s) {
        (Some(q), _) if q.is_finite() && q > 0.0 => thrust / (G0_M_S2 * q),
        (Some(q), _) => {
            return Err(CliError::new(
                format!("{key}.mass_flow_kg_s"),
                format!("must be > 0, got {q}"),
            ));
        }
        (None, Some(isp)) if isp.is_finite() && isp > 0.0 => isp,
        (None, Some(isp)) => {
            return Err(CliError::new(
                format!("{key}.isp_vac_s"),
                format!("must be > 0, got {isp}"),
            ));
        }
        (None, None) => {
            return Err(CliError::new(key, "give isp_vac_s or mass_flow_kg_s"));
        }
    };
    let design = DataSheetEngine::new(
        thrust,
        isp_vac_s,
        s.pc_bar * 1e5,
        s.expansion_ratio,
        s.mixture_ratio,
    )
    .design()
    .map_err(|e| CliError::new(key, e))?;
    let mut tanks = TankSettings::default();
    if let Some(id) = &s.tank_material {
        tanks.material = Material::builtin(id).ok_or_else(|| {
            CliError::new(
                format!("{key}.tank_material"),
                format!(
                    "unknown '{id}' (known: {})",
                    Material::BUILTIN_IDS.join(", ")
                ),
            )
        })?;
    }
    if s.common_bulkhead {
        tanks.bulkhead = Bulkhead::Common;
    }
    tanks.oxidizer_forward = s.oxidizer_forward;
    if let Some(p) = s.tank_pressure_bar {
        tanks.oxidizer_pressure_pa = Some(p * 1e5);
        tanks.fuel_pressure_pa = Some(p * 1e5);
    }
    tanks.oxidizer_tank_diameter_m = s.oxidizer_tank_diameter_m;
    tanks.fuel_tank_diameter_m = s.fuel_tank_diameter_m;
    tanks.pressurant.bottle = s.bottle;
    tanks.pressurant.heated_gas_temperature_k = s.heated_gas_temperature_k.or(s
        .heated_pressurant
        .then_some(TYPICAL_HEATED_GAS_TEMPERATURE_K));
    let defaults = Margins::default();
    Ok(StageSpec {
        name: s.name.clone(),
        oxidizer: propellant_data(&pair.oxidizer),
        fuel: propellant_data(&pair.fuel),
        propellant_mass_kg: s.propellant_mass_kg,
        diameter_m: s.diameter_m,
        engine: EngineSpec {
            n_engines: s.n_engines,
            design,
            feed: s.feed,
            chamber: ChamberSettings {
                cooling: s.cooling,
                ..ChamberSettings::default()
            },
            mass_kg: s.engine_mass_kg,
            components: None,
        },
        tanks,
        margins: Margins {
            length_fraction: s.length_margin.unwrap_or(defaults.length_fraction),
            dry_mass_fraction: s.dry_mass_margin.unwrap_or(defaults.dry_mass_fraction),
        },
        carries_avionics: s.avionics,
        mass_above_kg: s.mass_above_kg,
        subsystems: SubsystemSettings {
            reaction_control: s.rcs,
            flight_termination: s.flight_termination,
            electric_pumps: s.electric_pumps,
            tvc: s.tvc,
            vehicle_mass_kg: s.vehicle_mass_kg,
            ..SubsystemSettings::default()
        },
    })
}

fn upper_spec(u: &UpperFile) -> Result<UpperStructureSpec, CliError> {
    let mut spec = UpperStructureSpec::with_payload(
        u.payload_mass_kg,
        u.payload_density_kg_m3.unwrap_or(200.0),
    );
    match (u.payload_diameter_m, u.payload_length_m) {
        (Some(diameter_m), Some(length_m)) => {
            spec.payload = PayloadEnvelope::Cylinder {
                diameter_m,
                length_m,
            }
        }
        (None, None) => {}
        _ => {
            return Err(CliError::new(
                "upper.payload_diameter_m",
                "give both payload_diameter_m and payload_length_m, or neither",
            ));
        }
    }
    let fineness = u.nose_fineness.unwrap_or(spec.nose.fineness());
    spec.nose = match u.nose.as_deref() {
        None | Some("ogive") => NoseShape::Ogive { fineness },
        Some("cone") => NoseShape::Cone { fineness },
        Some(other) => {
            return Err(CliError::new(
                "upper.nose",
                format!("must be ogive or cone, got '{other}'"),
            ));
        }
    };
    spec.fairing_diameter_m = u.fairing_diameter_m;
    if let Some(m) = u.veb_avionics_mass_kg {
        spec.veb_avionics_mass_kg = m;
    }
    Ok(spec)
}

/// Runs `size`.
///
/// # Errors
/// [`CliError`] naming the file or the key at fault.
pub fn run(args: &Args) -> Result<serde_json::Value, CliError> {
    let file_arg = args.file.display().to_string();
    let text = std::fs::read_to_string(&args.file).map_err(|e| CliError::new(&file_arg, e))?;
    let file: SizeFile =
        toml::from_str(&text).map_err(|e| CliError::new(&file_arg, e.message()))?;
    match (&file.stage, file.stages.is_empty(), &file.upper) {
        (Some(s), true, None) => {
            let spec = stage_spec(s, "stage")?;
            let b = size_stage(&spec).map_err(|e| CliError::new("stage", e))?;
            to_json(&b, &file_arg)
        }
        (None, false, Some(u)) => {
            let stages = file
                .stages
                .iter()
                .enumerate()
                .map(|(k, s)| stage_spec(s, &format!("stages[{k}]")))
                .collect::<Result<Vec<_>, _>>()?;
            let spec = LauncherSpec {
                upper: upper_spec(u)?,
                stages,
            };
            let b = size_launcher(&spec).map_err(|e| CliError::new(&file_arg, e))?;
            to_json(&b, &file_arg)
        }
        _ => Err(CliError::new(
            &file_arg,
            "give either one [stage] table, or [[stages]] tables with an [upper] table",
        )),
    }
}

/// The breakdown as one JSON document.
fn to_json<T: serde::Serialize>(value: &T, file_arg: &str) -> Result<serde_json::Value, CliError> {
    serde_json::to_value(value).map_err(|e| CliError::new(file_arg, e))
}
