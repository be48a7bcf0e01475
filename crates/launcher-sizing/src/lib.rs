//! Bottom-up weights and sizing of liquid launchers (thesis chapter 3, Fig. 3.1-3.4).
//!
//! Plain-data inputs ([`StageSpec`], [`UpperStructureSpec`], [`LauncherSpec`]) go in; a
//! serde-serializable [`Breakdown`] comes out, with every component's mass, axial place
//! and size, the totals per stage, upper structure and launcher, and mass properties
//! (centre of gravity, axial and transverse inertia) as functions of the propellant
//! consumed. The crate depends on no other discipline crate.
//!
//! One module per component, each citing its relation: [`tank`] (membrane thickness from
//! pressure and head, Huzel & Huang), [`dome`], [`insulation`], [`pressurization`],
//! [`tank_mer`] (flight-weight tank floor, Akin), [`turbopump`], [`chamber`], [`nozzle`],
//! [`engine`] (Humble et al.'s and Akin's engine relations),
//! [`thrust_structure`], [`interstage`] (skirts, intertank, interstage), [`buckling`]
//! (axial compression, NASA SP-8007), [`loads`] (stack axial load, max q-alpha bending and
//! pressure on every shell), [`feed_lines`], [`avionics`] (large-vehicle and small-launcher
//! avionics and wiring, blended by [`scale`]), [`tvc`] (electromechanical actuators),
//! [`battery`] (electric pumps), [`subsystems`] (separation, reaction control, flight
//! termination),
//! [`fairing`] (thesis eq. 3.1), [`adapter`]. A stage is assembled in [`stage`] from the
//! tank stack of [`tank_stack`] (tanks, their layout and stack loads) and the engine bay of
//! [`engine_bay`] (engines, thrust structure, gimbals, feed lines); the upper structure in
//! [`upper`], the launcher in [`launcher`].
//!
//! The engines come in as the propulsion block's design record ([`EngineDesign`], from the
//! bottom crate `launcher-interface`, re-exported here): the chamber and the bell are sized
//! around its throat and exit areas.
//!
//! ```
//! use launcher_sizing::{size_stage, EngineDesign, EngineDesignInputs, EngineSpec, Feed, Margins, PropellantData, StageSpec};
//! let lox = PropellantData { name: "LOX".into(), density_kg_m3: 1141.2, storage_temperature_k: 90.17, cryogenic: true };
//! let ch4 = PropellantData { name: "LCH4".into(), density_kg_m3: 422.4, storage_temperature_k: 111.64, cryogenic: true };
//! // 250 kN vacuum, 80 bar, area ratio 20, c* 1800 m/s, C_F 1.85 (Isp 339.6 s).
//! let design = EngineDesign::try_new(EngineDesignInputs {
//!     chamber_pressure_pa: 8e6, exit_pressure_pa: 0.6e5, mixture_ratio: 3.4, area_ratio: 20.0,
//!     mass_flow_kg_s: 75.0, chamber_mass_flow_kg_s: 75.0, isp_vac_s: 1800.0 * 1.85 / 9.80665,
//!     c_star_m_s: 1800.0, thrust_coefficient_vac: 1.85,
//! })?;
//! let stage = StageSpec {
//!     name: "first stage".into(), oxidizer: lox, fuel: ch4,
//!     propellant_mass_kg: 8500.0, diameter_m: 1.35,
//!     engine: EngineSpec { n_engines: 1, design, feed: Feed::Pump, chamber: Default::default(), mass_kg: None, components: None },
//!     tanks: Default::default(), margins: Margins::default(), carries_avionics: true, mass_above_kg: 1500.0,
//!     subsystems: Default::default(),
//! };
//! let s = size_stage(&stage).expect("sized");
//! assert!(s.dry_mass_kg > 0.0 && s.length_m > 5.0);
//! assert_eq!(s.engine.exit_diameter_m, design.exit_diameter_m());
//! # Ok::<(), launcher_sizing::EngineDesignError>(())
//! ```

pub mod adapter;
pub mod avionics;
pub mod battery;
pub mod breakdown;
pub mod buckling;
pub mod chamber;
pub mod dome;
pub mod engine;
pub mod engine_bay;
mod error;
pub mod fairing;
pub mod feed_lines;
pub mod insulation;
pub mod interstage;
pub mod launcher;
pub mod loads;
pub mod material;
pub mod nozzle;
pub mod pressurization;
pub mod scale;
pub mod spec;
pub mod stage;
pub mod subsystems;
pub mod tank;
pub mod tank_mer;
pub mod tank_stack;
pub mod thrust_structure;
pub mod turbopump;
pub mod tvc;
pub mod upper;

pub use breakdown::{
    Breakdown, Component, ComponentKind, FlightState, MassProperties, OuterSection, SectionKind,
    Shape, StageBreakdown, UpperBreakdown,
};
pub use dome::DomeShape;
pub use error::SizingError;
pub use launcher::size_launcher;
pub use launcher_interface::{EngineDesign, EngineDesignError, EngineDesignInputs};
pub use material::{Material, SafetyFactors};
pub use spec::{
    BatteryCells, BottleKind, Bulkhead, ChamberCooling, ChamberSettings, EngineSpec, Feed,
    LauncherSpec, Margins, NoseShape, PayloadEnvelope, PressurantSettings, PropellantData,
    StageSpec, SubsystemSettings, TankSettings, TvcActuation, UpperStructureSpec,
};
pub use stage::size_stage;
pub use upper::size_upper;
