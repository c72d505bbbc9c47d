//! `apogee fly`: one flight, its files and its printed summary.

use anyhow::{Context, Result};
use std::path::PathBuf;

use crate::IntegratorArg;

pub fn fly(
    path: PathBuf,
    out: PathBuf,
    integrator: Option<IntegratorArg>,
    output_rate: Option<f64>,
    descent_output_rate: Option<f64>,
    quiet: bool,
) -> Result<()> {
    let mut spec = apogee_mission::MissionSpec::from_file(&path)?;
    if let Some(i) = integrator {
        use apogee_mission::spec::{IntegratorKind, MethodSpec};
        match i {
            IntegratorArg::Adaptive => {
                spec.simulation.integrator = IntegratorKind::Adaptive;
                spec.simulation.method = MethodSpec::DormandPrince;
            }
            IntegratorArg::Fixed => {
                spec.simulation.integrator = IntegratorKind::Fixed;
                spec.simulation.method = MethodSpec::Fehlberg;
            }
        }
    }
    if let Some(r) = output_rate {
        anyhow::ensure!(
            r.is_finite() && r > 0.0 && r <= 10_000.0,
            "--output-rate {r}: expected a rate from 0 to 10000 samples per second"
        );
        spec.simulation.output_rate_hz = r;
    }
    if let Some(r) = descent_output_rate {
        anyhow::ensure!(
            r.is_finite() && r > 0.0 && r <= 10_000.0,
            "--descent-output-rate {r}: expected a rate from 0 to 10000 samples per second"
        );
        spec.simulation.descent_output_rate_hz = r;
    }
    let mission = apogee_mission::build(&spec)?;
    let mut flight =
        apogee_flight::simulate(&mission).with_context(|| format!("flying {}", path.display()))?;
    flight.summary.mission_sha256 = spec.sha256.clone();
    flight.summary.mission_file = path.display().to_string();
    if let Some(warning) = coarse_step_warning(&flight, spec.simulation.fixed_step_s) {
        eprintln!("warning: {warning}");
    }
    let _lock = crate::outdir::prepare(&out, apogee_report::html::Kind::Fly, false)?;
    let files = apogee_report::write_flight(&flight, &out)?;
    if !quiet {
        print_summary(&flight);
        for f in files {
            println!("wrote {}", f.display());
        }
    }
    Ok(())
}

/// A warning when a fixed step was too coarse for the flight: its largest local error estimate is above what
/// an adaptive run at the check's tolerances accepts.
pub fn coarse_step_warning(flight: &apogee_flight::Flight, step_s: f64) -> Option<String> {
    let e = flight.stats.fixed_step_error;
    (e > 1.0).then(|| {
        format!(
            "the fixed step of {step_s} s is too coarse for this flight: its local error estimate reached {e:.3e} \
             times the tolerance of an adaptive run (relative {:e}), so the results may be off; use integrator = \
             \"adaptive\" (the default) or a smaller [simulation] step",
            apogee_numerics::ode::FIXED_STEP_CHECK_RTOL
        )
    })
}

/// A position east and north of the pad in whole metres, with W and S for negative values: "137 m E 4 m S"
/// (never "-0 m N").
fn offset(east_m: f64, north_m: f64) -> String {
    let part = |x: f64, plus: &str, minus: &str| {
        let r = x.round();
        if r < 0.0 {
            format!("{:.0} m {minus}", -r)
        } else {
            format!("{:.0} m {plus}", r.abs())
        }
    };
    format!("{} {}", part(east_m, "E", "W"), part(north_m, "N", "S"))
}

fn print_summary(f: &apogee_flight::Flight) {
    let s = &f.summary;
    println!(
        "{} — motor {} ({}, {:.0} N s)",
        s.mission, s.motor.name, s.motor.classification, s.motor.total_impulse_ns
    );
    println!(
        "  static margin   {:.2} cal at liftoff, {:.2} cal at rail exit",
        s.liftoff.static_margin_cal, s.rail_exit.static_margin_cal
    );
    println!(
        "  rail exit       {:.3} s at {:.1} m/s (forward button off the rail {:.3} s at {:.1} m/s)",
        s.rail_exit.time_s,
        s.rail_exit.speed_mps,
        s.rail_exit.forward_button_time_s,
        s.rail_exit.forward_button_speed_mps
    );
    if s.burnout.altitude_agl_m.is_finite() {
        println!(
            "  burnout         {:.2} s, {:.0} m AGL, {:.1} m/s",
            s.burnout.time_s, s.burnout.altitude_agl_m, s.burnout.speed_mps
        );
    } else {
        println!(
            "  burnout         not reached: the flight ended before the motor's {:.2} s",
            s.burnout.time_s
        );
    }
    println!(
        "  max             {:.1} m/s (Mach {:.3}), {:.1} m/s^2, {:.1} kPa",
        s.max.speed_mps,
        s.max.mach,
        s.max.acceleration_mps2,
        s.max.dynamic_pressure_pa / 1000.0
    );
    println!(
        "  apogee          {:.1} m AGL ({:.1} m ASL) at {:.2} s, {} of the pad",
        s.apogee.altitude_agl_m,
        s.apogee.altitude_asl_m,
        s.apogee.time_s,
        offset(s.apogee.east_m, s.apogee.north_m)
    );
    println!(
        "                  a barometric altimeter zeroed on the pad reads {:.1} m",
        s.apogee.barometric_altitude_agl_m
    );
    println!(
        "  landing         {:.1} s, {} ({:.0} m from the pad) at {:.2} m/s; {:.6}, {:.6}",
        s.landing.time_s,
        offset(s.landing.east_m, s.landing.north_m),
        s.landing.distance_m,
        s.landing.speed_mps,
        s.landing.latitude_deg,
        s.landing.longitude_deg
    );
    let ev: Vec<String> = s
        .events
        .iter()
        .map(|e| format!("{} {:.2}", e.name, e.time_s))
        .collect();
    println!("  events          {}", ev.join(", "));
    for b in &s.bodies {
        println!(
            "  stage {:<9} separated at {:.2} s ({:.0} m AGL, {:.1} m/s, {:.2} kg); highest {:.0} m AGL; landed {:.1} s, {} ({:.0} m from the pad) at {:.1} m/s",
            b.name,
            b.separation.time_s,
            b.separation.altitude_agl_m,
            b.separation.speed_mps,
            b.mass_kg,
            b.apogee.altitude_agl_m,
            b.landing.time_s,
            offset(b.landing.east_m, b.landing.north_m),
            b.landing.distance_m,
            b.landing.speed_mps
        );
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn offsets_never_print_minus_zero() {
        assert_eq!(super::offset(137.2, -0.3), "137 m E 0 m N");
        assert_eq!(super::offset(-25.6, -4.5), "26 m W 5 m S");
        assert_eq!(super::offset(-0.4, 0.4), "0 m E 0 m N");
    }
}
