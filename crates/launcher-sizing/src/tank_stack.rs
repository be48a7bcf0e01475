//! The tank stack of a stage: the propellant split, the two tanks' walls and their axial
//! layout, and the stack loads each barrel carries (thesis Fig. 3.3-3.4).
//!
//! - Split by the mixture ratio `R`: `m_ox = m_p R/(1+R)`, `m_f = m_p - m_ox`.
//! - Ullage pressure: the input, else 0.3 MPa pump-fed ([`PUMP_FED_TANK_PRESSURE_PA`],
//!   Humble et al. 1995: 0.2-0.35 MPa) or the feed budget pressure-fed
//!   ([`crate::turbopump::feed_pressure_pa`]: `1.35 pc + 0.05 MPa` for a regenerative
//!   chamber, `1.2 pc + 0.05 MPa` for an ablative one).
//! - Walls ([`crate::tank`]): separate tanks with their own heads, or a common bulkhead
//!   owned by the forward tank; the head ratio flattened for a very short tank.
//! - Layout from the stack top: forward tank, intertank (separate tanks: the facing heads
//!   plus the gap) or the shared head, aft tank; at most [`MAX_STACK_FINENESS`] diameters.
//! - Loads ([`crate::loads`]): the forward barrel carries the mass above, the aft barrel also
//!   the forward tank and its liquid, both the max q-alpha moment and their pressure; each
//!   tank then takes at least Akin's flight weight ([`crate::tank_mer`]).

use crate::error::SizingError;
use crate::loads::StackLoads;
use crate::spec::{Bulkhead, Feed, PropellantData, StageSpec};
use crate::tank::{self, Heads, MAX_STACK_FINENESS, TankLoad, TankWall};
use crate::{tank_mer, turbopump};

/// Default ullage pressure of pump-fed tanks, Pa (Humble et al. 1995: 0.2-0.35 MPa).
pub const PUMP_FED_TANK_PRESSURE_PA: f64 = 0.3e6;

/// Oxidizer and fuel masses `(m_ox, m_f)` of `propellant_kg` at mixture ratio `r`, kg.
pub fn propellant_split_kg(propellant_kg: f64, r: f64) -> (f64, f64) {
    let m_ox = propellant_kg * r / (1.0 + r);
    (m_ox, propellant_kg - m_ox)
}

/// Ullage pressures `(oxidizer, fuel)` of a stage, Pa: the inputs, else the feed default.
pub fn tank_pressures_pa(spec: &StageSpec) -> (f64, f64) {
    let default_p = match spec.engine.feed {
        Feed::Pump => PUMP_FED_TANK_PRESSURE_PA,
        Feed::Pressure => turbopump::feed_pressure_pa(
            spec.engine.design.chamber_pressure_pa,
            spec.engine.chamber.cooling,
        ),
    };
    let t = &spec.tanks;
    (
        t.oxidizer_pressure_pa.unwrap_or(default_p),
        t.fuel_pressure_pa.unwrap_or(default_p),
    )
}

/// One sized tank of the stack.
#[derive(Debug, Clone, Copy)]
pub struct StackTank<'a> {
    /// Whether it holds the oxidizer.
    pub is_oxidizer: bool,
    /// Its liquid, pressure and wall material.
    pub load: TankLoad<'a>,
    /// Its propellant.
    pub propellant: &'a PropellantData,
    /// Tank radius, m.
    pub radius_m: f64,
    /// The sized wall (pressure, stack loads, flight-weight floor).
    pub wall: TankWall,
    /// Forward end below the stack top, m.
    pub x_m: f64,
    /// Axial length (heads it owns plus barrel), m.
    pub length_m: f64,
}

impl StackTank<'_> {
    /// Tank diameter, m.
    pub fn diameter_m(&self) -> f64 {
        2.0 * self.radius_m
    }
}

/// The two tanks of a stage, placed and loaded.
#[derive(Debug, Clone, Copy)]
pub struct TankStack<'a> {
    /// The forward (upper) tank.
    pub forward: StackTank<'a>,
    /// The aft (lower) tank.
    pub aft: StackTank<'a>,
    /// Oxidizer mass, kg.
    pub oxidizer_mass_kg: f64,
    /// Fuel mass, kg.
    pub fuel_mass_kg: f64,
    /// Intertank length (0 under a common bulkhead), m.
    pub intertank_length_m: f64,
    /// Forward tank's outlet (its aft head apex, or the common bulkhead's) below the top, m.
    pub forward_outlet_x_m: f64,
    /// Length from the forward head's apex to the aft head's, m.
    pub length_m: f64,
    /// Mass on the intertank and aft barrel: the mass above, the forward tank and its
    /// liquid, kg.
    pub forward_total_kg: f64,
    /// Mass on the aft skirt: `forward_total_kg` plus the aft tank and its liquid, kg.
    pub total_kg: f64,
}

impl<'a> TankStack<'a> {
    /// Sizes the tanks of `spec` under `mass_above_kg` and the stack `loads`.
    ///
    /// # Errors
    /// [`SizingError::Geometry`] for a tank wider than the stage, a common bulkhead between
    /// tanks of different diameters, a tank too small for two heads of ratio
    /// [`tank::MAX_FLAT_HEAD_RATIO`], or a stack longer than [`MAX_STACK_FINENESS`] diameters.
    pub fn size(
        spec: &'a StageSpec,
        mass_above_kg: f64,
        loads: &StackLoads,
    ) -> Result<Self, SizingError> {
        let t = &spec.tanks;
        let d = spec.diameter_m;
        let (m_ox, m_f) = propellant_split_kg(spec.propellant_mass_kg, spec.mixture_ratio());
        let (p_ox, p_f) = tank_pressures_pa(spec);
        let load = |m, rho, p| TankLoad {
            liquid_mass_kg: m,
            density_kg_m3: rho,
            ullage_fraction: t.ullage_fraction,
            ullage_pressure_pa: p,
            head_accel_g: t.head_accel_g,
            material: &t.material,
            allowable_pa: loads.criteria.allowable_pa,
        };
        // Tank diameters: the stage's unless a smaller one is given (Delta's DCSS hangs a
        // 3.2 m LOX tank under its 4 m or 5 m hydrogen tank).
        let (d_ox, d_f) = (
            t.oxidizer_tank_diameter_m.unwrap_or(d),
            t.fuel_tank_diameter_m.unwrap_or(d),
        );
        for (name, dt) in [
            ("oxidizer_tank_diameter_m", d_ox),
            ("fuel_tank_diameter_m", d_f),
        ] {
            if dt > d {
                return Err(SizingError::Geometry(format!(
                    "{name} = {dt} m does not fit in the {d} m stage diameter"
                )));
            }
        }
        let ox = (
            true,
            load(m_ox, spec.oxidizer.density_kg_m3, p_ox),
            &spec.oxidizer,
            0.5 * d_ox,
        );
        let fuel = (
            false,
            load(m_f, spec.fuel.density_kg_m3, p_f),
            &spec.fuel,
            0.5 * d_f,
        );
        let ((fwd_ox, fwd, fwd_prop, r_fwd), (aft_ox, aft, aft_prop, r_aft)) = if t.oxidizer_forward
        {
            (ox, fuel)
        } else {
            (fuel, ox)
        };
        let (mut fwd_wall, mut aft_wall) = walls(&fwd, &aft, r_fwd, r_aft, t.bulkhead, t.dome)?;
        let (h, h_aft) = (fwd_wall.head_height_m, aft_wall.head_height_m);
        // Axial layout of the tank stack from its top.
        let len_fwd = 2.0 * h + fwd_wall.cylinder_length_m;
        let (x_aft, len_aft, intertank, x_aft_barrel, aft_depth_top, fwd_outlet) = match t.bulkhead
        {
            Bulkhead::Separate => {
                let x = len_fwd + t.intertank_gap_m;
                (
                    x,
                    2.0 * h_aft + aft_wall.cylinder_length_m,
                    h + h_aft + t.intertank_gap_m,
                    x + h_aft,
                    h_aft,
                    len_fwd,
                )
            }
            Bulkhead::Common => {
                let x = h + fwd_wall.cylinder_length_m;
                (x, h + aft_wall.cylinder_length_m, 0.0, x, 0.0, x + h)
            }
        };
        let stack = x_aft + len_aft;
        if stack > MAX_STACK_FINENESS * d {
            return Err(SizingError::Geometry(format!(
                "the tanks need {stack:.2} m in a {d:.3} m diameter (more than {MAX_STACK_FINENESS} diameters)"
            )));
        }
        carry_barrel_loads(&mut fwd_wall, &fwd, mass_above_kg, h, h, r_fwd, loads);
        floor_flight_weight(&mut fwd_wall, fwd_prop, fwd_ox);
        let fwd_total = mass_above_kg + fwd.liquid_mass_kg + fwd_wall.mass_kg;
        carry_barrel_loads(
            &mut aft_wall,
            &aft,
            fwd_total,
            x_aft_barrel,
            aft_depth_top,
            r_aft,
            loads,
        );
        floor_flight_weight(&mut aft_wall, aft_prop, aft_ox);
        let total = fwd_total + aft.liquid_mass_kg + aft_wall.mass_kg;
        Ok(Self {
            forward: StackTank {
                is_oxidizer: fwd_ox,
                load: fwd,
                propellant: fwd_prop,
                radius_m: r_fwd,
                wall: fwd_wall,
                x_m: 0.0,
                length_m: len_fwd,
            },
            aft: StackTank {
                is_oxidizer: aft_ox,
                load: aft,
                propellant: aft_prop,
                radius_m: r_aft,
                wall: aft_wall,
                x_m: x_aft,
                length_m: len_aft,
            },
            oxidizer_mass_kg: m_ox,
            fuel_mass_kg: m_f,
            intertank_length_m: intertank,
            forward_outlet_x_m: fwd_outlet,
            length_m: stack,
            forward_total_kg: fwd_total,
            total_kg: total,
        })
    }

    /// The oxidizer and fuel tanks `(oxidizer, fuel)`.
    pub fn by_propellant(&self) -> (&StackTank<'a>, &StackTank<'a>) {
        if self.forward.is_oxidizer {
            (&self.forward, &self.aft)
        } else {
            (&self.aft, &self.forward)
        }
    }
}

/// The pressure walls `(forward, aft)` of separate tanks or of a common-bulkhead pair.
fn walls(
    fwd: &TankLoad<'_>,
    aft: &TankLoad<'_>,
    r_fwd: f64,
    r_aft: f64,
    bulkhead: Bulkhead,
    dome: crate::dome::DomeShape,
) -> Result<(TankWall, TankWall), SizingError> {
    let k0 = dome.ratio();
    let (v_fwd, v_aft) = (tank::tank_volume_m3(fwd), tank::tank_volume_m3(aft));
    match bulkhead {
        Bulkhead::Separate => {
            let k_fwd = tank::head_ratio_for(r_fwd, k0, v_fwd)?;
            let k_aft = tank::head_ratio_for(r_aft, k0, v_aft)?;
            Ok((
                tank::size_tank(fwd, r_fwd, k_fwd, Heads::Both, 0.0),
                tank::size_tank(aft, r_aft, k_aft, Heads::Both, 0.0),
            ))
        }
        Bulkhead::Common => {
            if (r_fwd - r_aft).abs() > 1e-9 {
                return Err(SizingError::Geometry(
                    "a common bulkhead needs both tanks of the same diameter".into(),
                ));
            }
            let k = tank::head_ratio_for(r_fwd, k0, v_fwd)?;
            Ok((
                tank::size_tank(
                    fwd,
                    r_fwd,
                    k,
                    Heads::ForwardAndCommon,
                    aft.ullage_pressure_pa,
                ),
                tank::size_tank(aft, r_aft, k, Heads::AftOnly, 0.0),
            ))
        }
    }
}

/// Thickens a barrel starting at `x_top` below the stage top, `depth_top` below its liquid
/// surface, for `mass_above_kg`, the moment and its pressure at both ends
/// ([`TankWall::carry_loads`]).
fn carry_barrel_loads(
    wall: &mut TankWall,
    load: &TankLoad<'_>,
    mass_above_kg: f64,
    x_top: f64,
    depth_top: f64,
    radius_m: f64,
    loads: &StackLoads,
) {
    let p_u = load.ullage_pressure_pa;
    let head = load.density_kg_m3 * launcher_interface::G0_M_S2 * load.head_accel_g;
    let x_bot = x_top + wall.cylinder_length_m;
    let top = loads.section(mass_above_kg, x_top, p_u, p_u + head * depth_top);
    let bottom = loads.section(
        mass_above_kg,
        x_bot,
        p_u,
        p_u + head * (depth_top + wall.cylinder_length_m),
    );
    wall.carry_loads(&top, &bottom, radius_m, load.material, &loads.criteria);
}

/// Raises a tank to at least Akin's flight weight of its volume ([`tank_mer::mass_kg`]).
fn floor_flight_weight(wall: &mut TankWall, prop: &PropellantData, is_oxidizer: bool) {
    wall.mass_kg = wall
        .mass_kg
        .max(tank_mer::mass_kg(prop, is_oxidizer, wall.volume_m3));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loads::{Bending, Criteria};
    use crate::spec::{EngineSpec, Margins, TankSettings};
    use approx::assert_relative_eq;
    use launcher_interface::{EngineDesign, EngineDesignInputs};

    /// A 200 kN, 80 bar (or `pc_pa`) LOX/CH4 engine of area ratio 20, 60 kg/s, O/F 3.4.
    fn design(pc_pa: f64) -> EngineDesign {
        let (q, cf) = (60.0, 1.85);
        EngineDesign::try_new(EngineDesignInputs {
            chamber_pressure_pa: pc_pa,
            exit_pressure_pa: pc_pa / 200.0,
            mixture_ratio: 3.4,
            area_ratio: 20.0,
            mass_flow_kg_s: q,
            chamber_mass_flow_kg_s: q,
            isp_vac_s: 2e5 / (launcher_interface::G0_M_S2 * q),
            c_star_m_s: 2e5 / (q * cf),
            thrust_coefficient_vac: cf,
        })
        .expect("design")
    }

    fn spec() -> StageSpec {
        let liquid = |name: &str, rho, t| PropellantData {
            name: name.into(),
            density_kg_m3: rho,
            storage_temperature_k: t,
            cryogenic: true,
        };
        StageSpec {
            name: "s".into(),
            oxidizer: liquid("LOX", 1141.2, 90.17),
            fuel: liquid("LCH4", 422.4, 111.64),
            propellant_mass_kg: 8000.0,
            diameter_m: 1.35,
            engine: EngineSpec {
                n_engines: 1,
                design: design(8e6),
                feed: Feed::Pump,
                chamber: Default::default(),
                mass_kg: None,
                components: None,
            },
            tanks: TankSettings::default(),
            margins: Margins::NONE,
            carries_avionics: false,
            mass_above_kg: 0.0,
            subsystems: Default::default(),
        }
    }

    fn no_bending(s: &StageSpec) -> StackLoads {
        StackLoads {
            criteria: Criteria::of_tanks(&s.tanks),
            bending: Bending {
                normal_force_n: 0.0,
                arm_m: 0.0,
            },
        }
    }

    #[test]
    fn layout_adds_up_and_masses_flow_down() {
        let s = spec();
        let st = TankStack::size(&s, 500.0, &no_bending(&s)).expect("sized");
        assert!(st.forward.is_oxidizer);
        assert_relative_eq!(st.aft.x_m, st.forward.length_m);
        assert_relative_eq!(st.length_m, st.forward.length_m + st.aft.length_m);
        assert_relative_eq!(
            st.intertank_length_m,
            st.forward.wall.head_height_m + st.aft.wall.head_height_m
        );
        assert_relative_eq!(
            st.total_kg,
            500.0 + 8000.0 + st.forward.wall.mass_kg + st.aft.wall.mass_kg,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            st.oxidizer_mass_kg / st.fuel_mass_kg,
            3.4,
            max_relative = 1e-12
        );
    }

    #[test]
    fn common_bulkhead_shortens_the_stack_and_moves_the_outlet() {
        let mut s = spec();
        let separate_length = TankStack::size(&s, 0.0, &no_bending(&s))
            .expect("sized")
            .length_m;
        s.tanks.bulkhead = Bulkhead::Common;
        let common = TankStack::size(&s, 0.0, &no_bending(&s)).expect("sized");
        assert!(common.length_m < separate_length);
        assert_eq!(common.intertank_length_m, 0.0);
        // The forward tank drains from the common head's apex, inside the aft tank.
        assert_relative_eq!(
            common.forward_outlet_x_m,
            common.aft.x_m + common.forward.wall.head_height_m
        );
    }

    #[test]
    fn pressure_fed_default_is_the_injector_inlet() {
        let mut s = spec();
        s.engine.feed = Feed::Pressure;
        s.engine.design = design(2e6);
        let (p_ox, p_f) = tank_pressures_pa(&s);
        assert_relative_eq!(p_ox, 1.35 * 2e6 + 0.05e6);
        assert_eq!(p_ox, p_f);
        s.engine.chamber.cooling = crate::spec::ChamberCooling::Ablative;
        assert_relative_eq!(tank_pressures_pa(&s).0, 1.2 * 2e6 + 0.05e6);
        s.tanks.fuel_pressure_pa = Some(3e6);
        assert_eq!(tank_pressures_pa(&s).1, 3e6);
    }

    #[test]
    fn a_pressure_fed_tank_below_the_chamber_pressure_is_refused() {
        let mut s = spec();
        s.engine.feed = Feed::Pressure;
        s.engine.design = design(2e6);
        s.tanks.fuel_pressure_pa = Some(1.5e6);
        assert!(matches!(
            s.validate(),
            Err(SizingError::OutOfRange {
                name: "fuel_pressure_pa",
                ..
            })
        ));
        // The same tank pressure feeds a pump.
        s.engine.feed = Feed::Pump;
        assert!(s.validate().is_ok());
    }

    #[test]
    fn a_tank_wider_than_the_stage_is_refused() {
        let mut s = spec();
        s.tanks.fuel_tank_diameter_m = Some(2.0);
        assert!(matches!(
            TankStack::size(&s, 0.0, &no_bending(&s)),
            Err(SizingError::Geometry(_))
        ));
    }
}
