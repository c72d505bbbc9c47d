//! `apogee aero`: the mission's aerodynamic table, stability over Mach, and their plots.

use anyhow::{Context, Result};
use std::path::PathBuf;

pub fn aero(path: PathBuf, out: PathBuf, max_mach: f64, max_alpha: f64) -> Result<()> {
    use apogee_report::plot::{line_chart, Series};
    use std::fmt::Write as _;
    anyhow::ensure!(
        max_mach.is_finite() && max_mach > 0.0 && max_mach <= 25.0,
        "--max-mach {max_mach}: expected a Mach number from 0 to 25"
    );
    anyhow::ensure!(
        max_alpha.is_finite() && (0.0..=180.0).contains(&max_alpha),
        "--max-alpha {max_alpha}: expected an angle of attack from 0 to 180 degrees"
    );
    let (_, m) = apogee_mission::load(&path)?;
    let v = &m.vehicle;
    let t = &v.aero.table;
    let d = v.aero.reference_diameter_m;
    let t_burn = v.burnout_s();
    let (cg0, cg1) = (v.mass_state(0.0).cg_m, v.mass_state(t_burn + 1.0).cg_m);
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let n = (max_mach / 0.01).round() as usize;
    let machs: Vec<f64> = (0..=n).map(|i| i as f64 * 0.01).collect();
    let alphas: Vec<f64> = t
        .alphas_rad()
        .iter()
        .copied()
        .filter(|a| a.to_degrees() <= max_alpha + 1e-9)
        .collect();

    // The table over Mach x alpha, in RASAero II's column names with units (apogee reads it back as a
    // RASAero export).
    let mut csv = String::from("Mach,Alpha (deg),CD Power-Off,CD Power-On,CA Power-Off,CA Power-On,CN,CNalpha (0 to 4 deg) (per rad),CP (m),CP (0 to 4 deg) (m)\n");
    for &mach in &machs {
        for &a in &alphas {
            let (off, on) = (t.at(mach, a, false), t.at(mach, a, true));
            let _ = writeln!(
                csv,
                "{mach:.2},{:.3},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6}",
                a.to_degrees(),
                t.cd(mach, a, false),
                t.cd(mach, a, true),
                off.ca,
                on.ca,
                off.cn,
                t.cn_alpha0(mach),
                t.x_cp(mach, a),
                t.x_cp0(mach),
            );
        }
    }
    let table_file = out.join("aero.csv");
    apogee_report::write_atomically(&table_file, csv.as_bytes())?;

    // Stability and damping over Mach, at the centre of mass full (t = 0) and empty (after burnout).
    let mut st = String::from("Mach,CNalpha (per rad),CP (m),static margin full (cal),static margin empty (cal),Cmq full (per rad),Cmq empty (per rad),Clp (per rad),Cl cant\n");
    let (mut cd_off, mut cd_on, mut cna, mut cp, mut sm0, mut sm1) =
        (vec![], vec![], vec![], vec![], vec![], vec![]);
    for &mach in &machs {
        let dm = t.damping(mach);
        let (clf, clp) = t.roll(mach);
        let row = [
            t.cd0(mach, false),
            t.cd0(mach, true),
            t.cn_alpha0(mach),
            t.x_cp0(mach),
            t.static_margin(mach, cg0),
            t.static_margin(mach, cg1),
        ];
        let _ = writeln!(
            st,
            "{mach:.2},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6}",
            row[2],
            row[3],
            row[4],
            row[5],
            dm.cmq(cg0, d),
            dm.cmq(cg1, d),
            clp,
            clf
        );
        cd_off.push((mach, row[0]));
        cd_on.push((mach, row[1]));
        cna.push((mach, row[2]));
        cp.push((mach, row[3]));
        sm0.push((mach, row[4]));
        sm1.push((mach, row[5]));
    }
    let stab_file = out.join("stability.csv");
    apogee_report::write_atomically(&stab_file, st.as_bytes())?;

    let s = |name, points, color| Series {
        name,
        points,
        color,
        markers: false,
    };
    line_chart(
        &out.join("drag.svg"),
        &format!("{}: drag coefficient at zero angle of attack", m.name),
        "Mach",
        "C_D",
        &[
            s("power off", &cd_off, (31, 119, 180)),
            s("power on", &cd_on, (214, 39, 40)),
        ],
    )?;
    line_chart(
        &out.join("cn_alpha.svg"),
        &format!("{}: normal-force slope (0 to 4 deg)", m.name),
        "Mach",
        "C_N,alpha (per rad)",
        &[s("C_N,alpha", &cna, (31, 119, 180))],
    )?;
    line_chart(
        &out.join("cp.svg"),
        &format!("{}: centre of pressure (0 to 4 deg)", m.name),
        "Mach",
        "x from the nose tip (m)",
        &[s("centre of pressure", &cp, (31, 119, 180))],
    )?;
    line_chart(
        &out.join("static_margin.svg"),
        &format!("{}: static margin", m.name),
        "Mach",
        "calibres",
        &[
            s("full (t = 0)", &sm0, (31, 119, 180)),
            s("empty (after burnout)", &sm1, (214, 39, 40)),
        ],
    )?;
    // Normal force over angle of attack at a few Mach numbers.
    let curve_machs: Vec<f64> = [0.3, 0.8, 1.2, 2.0]
        .into_iter()
        .filter(|&x| x <= max_mach)
        .collect();
    let colors = [(31, 119, 180), (44, 160, 44), (255, 127, 14), (214, 39, 40)];
    let curves: Vec<(String, Vec<(f64, f64)>)> = curve_machs
        .iter()
        .map(|&mach| {
            let pts = (0..=(max_alpha.min(90.0) as usize))
                .map(|k| {
                    let a = (k as f64).to_radians();
                    (k as f64, t.at(mach, a, false).cn)
                })
                .collect();
            (format!("Mach {mach}"), pts)
        })
        .collect();
    let series: Vec<Series> = curves
        .iter()
        .zip(colors)
        .map(|((name, pts), c)| s(name.as_str(), pts, c))
        .collect();
    line_chart(
        &out.join("cn.svg"),
        &format!("{}: normal-force coefficient", m.name),
        "angle of attack (deg)",
        "C_N",
        &series,
    )?;
    println!(
        "{}: axial force {}, normal force {}",
        m.name, t.axial_source, t.normal_source
    );
    if t.axial_source == apogee_aero::AeroSource::Estimated
        && machs.iter().all(|&x| t.cd0(x, true) == t.cd0(x, false))
    {
        println!("  note: power-on drag equals power-off drag: no nozzle exit diameter (rocket.drag.nozzle_exit_diameter or motor.nozzle_exit_diameter) to reduce the base drag");
    }
    println!(
        "  at Mach 0.3: static margin {:.2} cal full, {:.2} cal empty; C_D {:.3} power off, {:.3} power on; C_N,alpha {:.2} per rad",
        t.static_margin(0.3, cg0),
        t.static_margin(0.3, cg1),
        t.cd0(0.3, false),
        t.cd0(0.3, true),
        t.cn_alpha0(0.3)
    );
    println!(
        "wrote {}, {} and drag.svg, cn_alpha.svg, cp.svg, static_margin.svg, cn.svg",
        table_file.display(),
        stab_file.display()
    );
    Ok(())
}
