//! Convergence study of the nominal optimization (issue 8, acceptance of item 6): runs one
//! solver configuration on the nominal mission and prints the best design, or scans the
//! objective along one variable around a saved design.
//!
//! `cargo run --release --example nominal_study -- run key=value ...` runs `optimize()` with
//! the mission's `[optimizer]` (`mission=PATH`, default `examples/missions/nominal.toml`),
//! overridden by the keys `method`, `seed`, `evals`, `population`, `generations`, `sigma0`,
//! `restarts`, `stall`, `tol`; `out=PATH` saves the best vector (one value a line, round-trip exact).
//! `eval file=PATH` re-flies a saved vector. Model variants (one assumption at a time):
//! `cycle=gas-generator`, `losses=ideal`, `margins=none|double`, `dry_margin=FRACTION`,
//! `material=NAME`; mission variants `diameter_m=D`, `pc_max_bar=P1,P2`, `payload_kg=M`,
//! `max_axial_g=N`, `pin=table83` (see `mission_variant`).
//!
//! `... -- scan file=PATH var=INDEX half=FRACTION points=N` prints the objective terms along
//! variable INDEX within +- FRACTION of its unit-box range around the saved vector.

use launcher_mdo::{Cascade, Mission, RunOptions, optimize};
use launcher_sizing::{Margins, Material};
use liquid_propulsion::{LossFactors, UnknownCycle};
use mdo_core::Progress;
use std::collections::HashMap;
use std::time::Instant;

fn arg<T: std::str::FromStr>(kv: &HashMap<String, String>, key: &str, default: T) -> T {
    kv.get(key).and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let mode = args.next().unwrap_or_else(|| "run".into());
    let kv: HashMap<String, String> = args
        .filter_map(|a| {
            a.split_once('=')
                .map(|(k, v)| (k.to_string(), v.to_string()))
        })
        .collect();
    let text = match kv.get("mission") {
        Some(p) => std::fs::read_to_string(p)?,
        None => include_str!("missions/nominal.toml").to_string(),
    };
    let mut mission = Mission::from_toml_str(&text).map_err(|e| e.to_string())?;
    mission_variant(&mut mission, &kv)?;
    let cascade = variant(Cascade::try_new(&mission)?, &kv)?;
    match mode.as_str() {
        "scan" => scan(&cascade, &kv),
        "eval" => {
            let x = read_vector(&kv)?;
            report(&cascade, &x);
            Ok(())
        }
        _ => run(&cascade, &mission, &kv),
    }
}

/// Mission-level variants: `diameter_m=D` pins the diameter to `D +- 0.1 %`,
/// `pc_max_bar=P1,P2` lowers the chamber-pressure upper bounds, `payload_kg=M`,
/// `max_axial_g=N`, and `pin=table83` pins `M_p`, `D` and `(T/W)` of both stages to the
/// Table 8.3 reconstruction (gross masses 9.93 / 1.41 t, thrusts 236.82 / 10.97 kN).
fn mission_variant(
    mission: &mut Mission,
    kv: &HashMap<String, String>,
) -> Result<(), Box<dyn std::error::Error>> {
    let pin = |v: f64| [v * 0.999, v * 1.001];
    let b = &mut mission.bounds;
    if let Some(d) = kv.get("diameter_m") {
        b.diameter_m = vec![pin(d.parse()?)];
    }
    if let Some(p) = kv.get("pc_max_bar") {
        for (k, v) in p.split(',').enumerate() {
            b.chamber_pressure_bar[k][1] = v.parse()?;
        }
    }
    if let Some(m) = kv.get("payload_kg") {
        mission.payload.mass_kg = m.parse()?;
    }
    if let Some(g) = kv.get("max_axial_g") {
        mission.constraints.max_axial_load_g = g.parse()?;
    }
    if kv.get("pin").is_some_and(|p| p == "table83") {
        // Propellant masses that our sizing turns into the Table 8.3 stage masses at
        // D = 1.35 m; (T/W) from the Table 8.3 mean thrusts over the ignition weights
        // (11.564 t lift-off; 1.41 t + 219.71 kg upper structure).
        let b = &mut mission.bounds;
        b.propellant_mass_kg = vec![pin(8_860.0), pin(1_196.0)];
        b.diameter_m = vec![pin(1.35)];
        b.thrust_to_weight = vec![
            pin(236.82e3 / (11_564.0 * 9.80665)),
            pin(10.97e3 / (1_629.71 * 9.80665)),
        ];
    }
    mission.validate().map_err(|e| e.to_string())?;
    Ok(())
}

/// One assumption swapped at a time: `cycle=gas-generator`, `losses=ideal`,
/// `margins=none|double`, `dry_margin=FRACTION` (dry-mass margin alone), `material=NAME`.
fn variant(
    cascade: Cascade,
    kv: &HashMap<String, String>,
) -> Result<Cascade, Box<dyn std::error::Error>> {
    let mut inputs = cascade.inputs().clone();
    if let Some(c) = kv.get("cycle") {
        inputs.cycles = vec![c.parse().map_err(|e: UnknownCycle| e.to_string())?];
    }
    if kv.get("losses").is_some_and(|l| l == "ideal") {
        inputs.models = inputs
            .models
            .into_iter()
            .map(|m| m.with_losses(LossFactors::IDEAL))
            .collect();
    }
    match kv.get("margins").map(String::as_str) {
        Some("none") => inputs.margins = Margins::NONE,
        Some("double") => {
            inputs.margins.length_fraction *= 2.0;
            inputs.margins.dry_mass_fraction *= 2.0;
        }
        _ => {}
    }
    if let Some(f) = kv.get("dry_margin") {
        inputs.margins.dry_mass_fraction = f.parse()?;
    }
    if let Some(m) = kv.get("material") {
        inputs.tanks.material = Material::builtin(m).ok_or("unknown material")?;
    }
    Ok(cascade.with_inputs(inputs))
}

fn read_vector(kv: &HashMap<String, String>) -> Result<Vec<f64>, Box<dyn std::error::Error>> {
    let path = kv.get("file").ok_or("file=PATH needed")?;
    Ok(std::fs::read_to_string(path)?
        .lines()
        .filter_map(|l| l.trim().parse().ok())
        .collect())
}

fn report(cascade: &Cascade, x: &[f64]) {
    match cascade.evaluate_design(x) {
        Ok(e) => {
            let b = &e.launcher.breakdown;
            println!(
                "  upper structure {:.1} kg / {:.2} m, total length {:.2} m",
                b.upper.mass_kg, b.upper.length_m, b.length_m
            );
            println!(
                "M0 {:.1} kg  I_orbit {:.5}  I_c {:.5} ({} violated)  f {:.6}  status {:?}",
                e.lift_off_mass_kg,
                e.orbit_index,
                e.constraints.value(),
                e.constraints.violated(),
                e.objective,
                e.flight.as_ref().map(|f| f.status)
            );
            for (k, s) in b.stages.iter().enumerate() {
                println!(
                    "  stage {}: gross {:.1} dry {:.1} prop {:.1} L {:.2} D {:.3} Tvac {:.2} kN Isp {:.1} burn {:.1} TW {:.3} pc {:.1} bar pe {:.3} bar exit/D {:.3}",
                    k + 1,
                    s.gross_mass_kg,
                    s.gross_mass_kg - s.propellant_mass_kg,
                    s.propellant_mass_kg,
                    s.length_m,
                    s.diameter_m,
                    e.launcher.engine(k).thrust_vac_n / 1e3,
                    e.launcher.engine(k).isp_vac_s,
                    s.propellant_mass_kg / e.launcher.engine(k).mass_flow_kg_s,
                    e.launcher.thrust_to_weight(k),
                    e.design.stages[k].chamber_pressure_pa / 1e5,
                    e.design.stages[k].exit_pressure_pa / 1e5,
                    s.engine.exit_diameter_m / s.diameter_m,
                );
            }
            if let Ok(f) = &e.flight {
                println!(
                    "  flight {:.1} s, left {:.1} kg, max axial {:.3} g, normal {:.3} g, q {:.1} kPa",
                    f.t_s,
                    f.remaining_propellant_kg,
                    f.maxima.axial_load_factor,
                    f.maxima.normal_load_factor,
                    f.maxima.dynamic_pressure_pa / 1e3
                );
            }
        }
        Err(err) => println!("not built: {err}"),
    }
}

fn run(
    cascade: &Cascade,
    mission: &Mission,
    kv: &HashMap<String, String>,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut o = mission.optimizer.clone();
    o.seed = arg(kv, "seed", o.seed);
    o.population = arg(kv, "population", o.population);
    o.max_generations = arg(kv, "generations", o.max_generations);
    o.stall_generations = arg(kv, "stall", o.stall_generations);
    o.tolerance = arg(kv, "tol", o.tolerance);
    o.sigma0 = arg(kv, "sigma0", o.sigma0);
    o.max_restarts = arg(kv, "restarts", o.max_restarts);
    if let Some(e) = kv.get("evals") {
        o.max_evaluations = Some(e.parse()?);
    }
    if let Some(m) = kv.get("method") {
        o.method = m.parse()?;
    }
    let t0 = Instant::now();
    let mut last = 0.0;
    let mut observer = |p: &Progress<'_>| {
        let t = p.elapsed.as_secs_f64();
        if t - last > 10.0 {
            last = t;
            println!(
                "  {:>6.1} s {:>8} evals gen {:>5} {} best {:.6}",
                t, p.evaluations, p.generation, p.phase, p.best_objective
            );
        }
    };
    let options = RunOptions {
        parallel: true,
        ..RunOptions::default()
    };
    let r = optimize(cascade, &o, &options, &mut observer)?;
    println!(
        "{} seed {}: {} evals, {:?}, {:.1} s, best {:.6}",
        o.method,
        o.seed,
        r.evaluations,
        r.termination,
        t0.elapsed().as_secs_f64(),
        r.best_objective
    );
    report(cascade, &r.best_point);
    if let Some(path) = kv.get("out") {
        // Shortest round-trip decimal form: the saved design re-flies bit for bit.
        let text: String = r.best_point.iter().map(|v| format!("{v:?}\n")).collect();
        std::fs::write(path, text)?;
    }
    for (n, v) in cascade.layout().names().iter().zip(&r.best_point) {
        println!("  {n} = {v:.6}");
    }
    Ok(())
}

fn scan(cascade: &Cascade, kv: &HashMap<String, String>) -> Result<(), Box<dyn std::error::Error>> {
    let x = read_vector(kv)?;
    let var: usize = arg(kv, "var", 0);
    let half: f64 = arg(kv, "half", 1e-3);
    let points: usize = arg(kv, "points", 21);
    let space = cascade.space();
    let u0 = space.try_to_unit(&x)?;
    for i in 0..points {
        let mut u = u0.clone();
        let d = half * (2.0 * i as f64 / (points - 1) as f64 - 1.0);
        u[var] = (u[var] + d).clamp(0.0, 1.0);
        let xp = space.to_physical(&u);
        match cascade.evaluate_design(&xp) {
            Ok(e) => println!(
                "{:+.3e} {:.6e}  M0 {:.4} I_orbit {:.6} I_c {:.6} f {:.6}",
                d,
                xp[var],
                e.lift_off_mass_kg,
                e.orbit_index,
                e.constraints.value(),
                e.objective
            ),
            Err(err) => println!("{d:+.3e} failed: {err}"),
        }
    }
    Ok(())
}
