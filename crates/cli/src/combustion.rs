//! `apogee combustion`: the equilibrium chamber and nozzle of a propellant pair.

use anyhow::{bail, Context, Result};
use apogee_combustion::{
    Expansion, Flow, Mixture, Performance, PerformanceTable, Propellant, Rocket, Station, TableExit,
};
use apogee_mission::propellants::{propellants_from_file, resolve_propellant};
use apogee_mission::units::{parse_quantity, Dimension};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `apogee combustion`.
#[derive(clap::Args)]
pub struct CombustionArgs {
    /// Oxidiser: a library name (N2O, N2O(L), O2, LOX) or one defined in --propellants.
    #[arg(long)]
    oxidizer: String,
    /// Fuel: a library name (HTPB, paraffin, HDPE, ABS, PMMA, ethanol) or one defined in --propellants.
    #[arg(long)]
    fuel: String,
    /// Oxidiser-to-fuel mass ratio.
    #[arg(long)]
    of: Option<f64>,
    /// Chamber pressure with its unit, e.g. "30bar", "450 psi", "3 MPa" (a plain number is Pa).
    #[arg(long)]
    pc: Option<String>,
    /// Nozzle exit-to-throat area ratio (repeatable).
    #[arg(long)]
    eps: Vec<f64>,
    /// Chamber-to-exit pressure ratio (repeatable).
    #[arg(long)]
    pressure_ratio: Vec<f64>,
    /// Exit pressure with its unit, e.g. "1 atm" (repeatable). Without --eps, --pressure-ratio or --pe the
    /// nozzle is expanded to 1 atm.
    #[arg(long)]
    pe: Vec<String>,
    /// Composition frozen in the nozzle: at the chamber or at the throat (default: shifting equilibrium).
    #[arg(long, value_enum)]
    frozen: Option<FrozenAt>,
    /// Oxidiser temperature, e.g. "280 K" or "5 degC" (gases and liquid N2O; default 298.15 K).
    #[arg(long)]
    oxidizer_temperature: Option<String>,
    /// Fuel temperature (only where the fuel's enthalpy is known at other temperatures).
    #[arg(long)]
    fuel_temperature: Option<String>,
    /// A TOML file of [[propellant]] entries (name, formula, enthalpy_of_formation, ...) to use by name.
    #[arg(long)]
    propellants: Option<PathBuf>,
    /// Print one JSON object instead of the text table.
    #[arg(long)]
    json: bool,
    /// Write a CSV grid over --of-range and --pc-range to this file instead of one point.
    #[arg(long)]
    table: Option<PathBuf>,
    /// O/F grid of --table: "first:last:step", e.g. "1:12:0.5".
    #[arg(long, default_value = "1:12:0.5")]
    of_range: String,
    /// Chamber-pressure grid of --table: "first:last:step unit", e.g. "5:60:5 bar".
    #[arg(long, default_value = "5:60:5 bar")]
    pc_range: String,
    /// Smallest mole fraction listed.
    #[arg(long, default_value_t = 5e-5)]
    trace: f64,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum FrozenAt {
    /// Frozen at the chamber composition.
    Chamber,
    /// Equilibrium to the throat, frozen after.
    Throat,
}

fn quantity(text: &str, dim: Dimension, what: &str) -> Result<f64> {
    // On the command line every value is text: a bare number is SI, as in the mission file.
    if let Ok(si) = text.trim().parse::<f64>() {
        return Ok(si);
    }
    parse_quantity(text, dim)
        .map_err(|e| anyhow::anyhow!("{what}: {}", e.explain(text.trim(), dim)))
}

fn chamber_pressure(text: &str, what: &str) -> Result<f64> {
    let pc = quantity(text, Dimension::Pressure, what)?;
    if !(pc.is_finite() && pc > 0.0) {
        bail!("{what} = \"{text}\": must be positive");
    }
    if pc < 1.0e4 {
        bail!("{what} = \"{text}\" is {pc} Pa, below 0.1 bar: a plain number is read in pascals; write the unit, e.g. \"{text} bar\"");
    }
    Ok(pc)
}

fn range(text: &str, dim: Dimension, what: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        bail!("{what} = \"{text}\": expected \"first:last:step\", e.g. \"1:12:0.5\" or \"5:60:5 bar\"");
    }
    // A unit written after the step applies to all three numbers.
    let step_text = parts[2].trim();
    let split = apogee_mission::units::number_prefix_len(step_text);
    let unit = step_text[split..].trim();
    let read = |s: &str| -> Result<f64> {
        let s = s.trim();
        match dim {
            Dimension::Dimensionless => s
                .parse::<f64>()
                .with_context(|| format!("{what} = \"{text}\": '{s}' is not a number")),
            _ => quantity(&format!("{s} {unit}"), dim, what),
        }
    };
    let (a, b, h) = (read(parts[0])?, read(parts[1])?, read(&step_text[..split])?);
    if !(h > 0.0 && b >= a && a > 0.0) || (b - a) / h > 10_000.0 {
        bail!("{what} = \"{text}\": need 0 < first <= last and a positive step giving at most 10000 points");
    }
    let n = ((b - a) / h + 1e-9).floor() as usize;
    Ok((0..=n).map(|i| a + h * i as f64).collect())
}

pub fn run(args: CombustionArgs) -> Result<()> {
    let user = match &args.propellants {
        Some(p) => propellants_from_file(p)?,
        None => Vec::new(),
    };
    let t_ox = args
        .oxidizer_temperature
        .as_deref()
        .map(|t| quantity(t, Dimension::Temperature, "--oxidizer-temperature"))
        .transpose()?;
    let t_fu = args
        .fuel_temperature
        .as_deref()
        .map(|t| quantity(t, Dimension::Temperature, "--fuel-temperature"))
        .transpose()?;
    let ox = resolve_propellant(&args.oxidizer, t_ox, &user).context("--oxidizer")?;
    let fuel = resolve_propellant(&args.fuel, t_fu, &user).context("--fuel")?;
    let flow = match args.frozen {
        None => Flow::Shifting,
        Some(FrozenAt::Chamber) => Flow::FrozenChamber,
        Some(FrozenAt::Throat) => Flow::FrozenThroat,
    };
    if let Some(path) = &args.table {
        let ofs = range(&args.of_range, Dimension::Dimensionless, "--of-range")?;
        let pcs = range(&args.pc_range, Dimension::Pressure, "--pc-range")?;
        if pcs.iter().any(|p| *p < 1.0e4) {
            bail!(
                "--pc-range = \"{}\" reaches below 0.1 bar: write the unit, e.g. \"5:60:5 bar\"",
                args.pc_range
            );
        }
        // As for one point: without --eps, --pressure-ratio or --pe the nozzle is expanded to 1 atm.
        let expansion = match (
            args.eps.as_slice(),
            args.pressure_ratio.as_slice(),
            args.pe.as_slice(),
        ) {
            ([e], [], []) => TableExit::Fixed(Expansion::AreaRatio(*e)),
            ([], [r], []) => TableExit::Fixed(Expansion::PressureRatio(*r)),
            ([], [], [pe]) => TableExit::ExitPressure(quantity(pe, Dimension::Pressure, "--pe")?),
            ([], [], []) => TableExit::ExitPressure(101_325.0),
            _ => bail!("--table takes at most one of --eps, --pressure-ratio or --pe, once"),
        };
        let expansion = Some(expansion);
        let table = PerformanceTable::compute(&ox, &fuel, &ofs, &pcs, expansion, flow)?;
        write_table(path, &table, &ox, &fuel, expansion, flow)?;
        eprintln!("wrote {} ({} points)", path.display(), table.rows.len());
        return Ok(());
    }
    let of = args
        .of
        .context("--of is required (the oxidiser-to-fuel mass ratio), unless --table is given")?;
    let pc_text = args.pc.as_deref().context(
        "--pc is required (the chamber pressure, e.g. \"30bar\"), unless --table is given",
    )?;
    let pc = chamber_pressure(pc_text, "--pc")?;
    let mut exits: Vec<Expansion> = args.eps.iter().map(|e| Expansion::AreaRatio(*e)).collect();
    exits.extend(
        args.pressure_ratio
            .iter()
            .map(|r| Expansion::PressureRatio(*r)),
    );
    for pe in &args.pe {
        let p = quantity(pe, Dimension::Pressure, "--pe")?;
        if !(p > 0.0 && p < pc) {
            bail!("--pe = \"{pe}\": the exit pressure must be positive and below the chamber pressure");
        }
        exits.push(Expansion::PressureRatio(pc / p));
    }
    let default_exit = exits.is_empty();
    if default_exit {
        if pc <= 101_325.0 {
            bail!("the chamber pressure is not above 1 atm: give --eps or --pressure-ratio");
        }
        exits.push(Expansion::PressureRatio(pc / 101_325.0));
    }
    let mix = Mixture::oxidizer_fuel(&ox, &fuel, of)?;
    let rocket = Rocket::new(&mix);
    let perf = rocket.performance(&mix, pc, &exits, flow)?;
    let point = Point {
        rocket: &rocket,
        perf: &perf,
        ox: &ox,
        fuel: &fuel,
        of,
        flow,
    };
    if args.json {
        println!("{}", json(&point));
    } else {
        print!("{}", text(&point, args.trace, default_exit));
    }
    Ok(())
}

fn flow_name(flow: Flow) -> &'static str {
    match flow {
        Flow::Shifting => "shifting equilibrium",
        Flow::FrozenChamber => "frozen at the chamber",
        Flow::FrozenThroat => "frozen at the throat",
    }
}

fn describe(p: &Propellant) -> String {
    // The formula is given where the name is not the formula already (N2O, not "N2O N2O").
    let formula = if p.formula.to_string() == p.name {
        String::new()
    } else {
        format!("{}, ", p.formula)
    };
    format!(
        "{} ({formula}{}, {:.2} K, h = {:.3} kJ/mol)",
        p.name,
        p.phase,
        p.temperature,
        p.enthalpy / 1e6
    )
}

/// One solved point and what it was solved for.
struct Point<'a> {
    rocket: &'a Rocket,
    perf: &'a Performance,
    ox: &'a Propellant,
    fuel: &'a Propellant,
    of: f64,
    flow: Flow,
}

fn text(pt: &Point, trace: f64, default_exit: bool) -> String {
    let Point {
        rocket,
        perf,
        ox,
        fuel,
        of,
        flow,
    } = *pt;
    let mut s = String::new();
    let _ = writeln!(s, "oxidiser  {}", describe(ox));
    let _ = writeln!(s, "fuel      {}", describe(fuel));
    let st = Mixture::stoichiometric_of(ox, fuel);
    let _ = writeln!(
        s,
        "O/F {of} (stoichiometric {st:.3}, equivalence ratio {:.3}), chamber {:.3} bar, {}",
        st / of,
        perf.chamber.pressure / 1e5,
        flow_name(flow)
    );
    if default_exit {
        let _ = writeln!(
            s,
            "(no --eps, --pressure-ratio or --pe given: the nozzle is expanded to 1 atm)"
        );
    }
    let _ = writeln!(s);
    let stations: Vec<&Station> = std::iter::once(&perf.throat)
        .chain(perf.exits.iter())
        .collect();
    let mut head = format!("{:<26}{:>12}", "", "chamber");
    let _ = write!(head, "{:>12}", "throat");
    for _ in &perf.exits {
        let _ = write!(head, "{:>12}", "exit");
    }
    let _ = writeln!(s, "{head}");
    let c = &perf.chamber;
    let row =
        |s: &mut String, name: &str, ch: Option<f64>, f: &dyn Fn(&Station) -> f64, prec: usize| {
            let _ = write!(s, "{name:<26}");
            match ch {
                Some(v) => {
                    let _ = write!(s, "{v:>12.prec$}");
                }
                None => {
                    let _ = write!(s, "{:>12}", "");
                }
            }
            for st in &stations {
                let _ = write!(s, "{:>12.prec$}", f(st));
            }
            let _ = writeln!(s);
        };
    row(
        &mut s,
        "pressure (bar)",
        Some(c.pressure / 1e5),
        &|x| x.state.pressure / 1e5,
        4,
    );
    row(&mut s, "pc / p", Some(1.0), &|x| x.pressure_ratio, 3);
    row(
        &mut s,
        "temperature (K)",
        Some(c.temperature),
        &|x| x.state.temperature,
        2,
    );
    row(
        &mut s,
        "density (kg/m^3)",
        Some(c.density()),
        &|x| x.state.density(),
        5,
    );
    row(
        &mut s,
        "enthalpy (kJ/kg)",
        Some(c.enthalpy / 1e3),
        &|x| x.state.enthalpy / 1e3,
        2,
    );
    row(
        &mut s,
        "entropy (kJ/kg K)",
        Some(c.entropy / 1e3),
        &|x| x.state.entropy / 1e3,
        4,
    );
    row(
        &mut s,
        "molar mass (kg/kmol)",
        Some(c.molar_mass_mixture()),
        &|x| x.state.molar_mass_mixture(),
        4,
    );
    row(
        &mut s,
        "gas molar mass 1/n",
        Some(c.molar_mass()),
        &|x| x.state.molar_mass(),
        4,
    );
    row(
        &mut s,
        "cp equilibrium (kJ/kg K)",
        Some(c.cp_equilibrium / 1e3),
        &|x| x.state.cp_equilibrium / 1e3,
        4,
    );
    row(&mut s, "gamma_s", Some(c.gamma_s), &|x| x.state.gamma(), 5);
    row(
        &mut s,
        "sound speed (m/s)",
        Some(c.sound_speed()),
        &|x| x.state.sound_speed(),
        2,
    );
    row(&mut s, "Mach", Some(0.0), &|x| x.mach, 4);
    row(&mut s, "area ratio", None, &|x| x.area_ratio, 4);
    row(&mut s, "c* (m/s)", None, &|_| perf.cstar, 2);
    row(&mut s, "Cf vacuum", None, &|x| x.cf_vacuum, 5);
    row(&mut s, "Isp vacuum (s)", None, &|x| x.isp_vacuum, 2);
    row(&mut s, "Isp sea level (s)", None, &|x| x.isp_sea_level, 2);
    let _ = writeln!(s);
    let _ = writeln!(s, "chamber mole fractions (>= {trace:e}):");
    for (name, x) in rocket.products().mole_fractions(c, trace) {
        let _ = writeln!(s, "  {name:<10} {x:.5e}");
    }
    s
}

fn station_json(st: &Station) -> serde_json::Value {
    serde_json::json!({
        "pressure_pa": st.state.pressure,
        "temperature_k": st.state.temperature,
        "pressure_ratio": st.pressure_ratio,
        "area_ratio": st.area_ratio,
        "mach": st.mach,
        "velocity_mps": st.velocity,
        "gamma": st.state.gamma(),
        "molar_mass_kg_kmol": st.state.molar_mass_mixture(),
        "cf_vacuum": st.cf_vacuum,
        "isp_vac_s": st.isp_vacuum,
        "isp_sea_level_s": st.isp_sea_level,
    })
}

fn json(pt: &Point) -> String {
    let Point {
        rocket,
        perf,
        ox,
        fuel,
        of,
        flow,
    } = *pt;
    let c = &perf.chamber;
    let exit = perf.exits.first().expect("at least one exit");
    let fractions: serde_json::Map<String, serde_json::Value> = rocket
        .products()
        .mole_fractions(c, 1e-8)
        .into_iter()
        .map(|(n, x)| (n, serde_json::json!(x)))
        .collect();
    let v = serde_json::json!({
        "oxidizer": ox.name,
        "fuel": fuel.name,
        "of": of,
        "chamber_pressure_pa": c.pressure,
        "flow": flow_name(flow),
        "chamber_temperature_k": c.temperature,
        "molar_mass_kg_kmol": c.molar_mass_mixture(),
        "gas_molar_mass_kg_kmol": c.molar_mass(),
        "gamma": c.gamma_s,
        "cp_equilibrium_j_kgk": c.cp_equilibrium,
        "cstar_mps": perf.cstar,
        "isp_vac_s": exit.isp_vacuum,
        "isp_sea_level_s": exit.isp_sea_level,
        "cf_vacuum": exit.cf_vacuum,
        "area_ratio": exit.area_ratio,
        "exit_pressure_pa": exit.state.pressure,
        "exit_temperature_k": exit.state.temperature,
        "throat": station_json(&perf.throat),
        "exits": perf.exits.iter().map(station_json).collect::<Vec<_>>(),
        "chamber_mole_fractions": fractions,
    });
    serde_json::to_string_pretty(&v).expect("JSON of plain numbers")
}

fn write_table(
    path: &std::path::Path,
    table: &PerformanceTable,
    ox: &Propellant,
    fuel: &Propellant,
    expansion: Option<TableExit>,
    flow: Flow,
) -> Result<()> {
    let exp = match expansion {
        Some(TableExit::Fixed(Expansion::AreaRatio(e))) => format!("area ratio {e}"),
        Some(TableExit::Fixed(Expansion::PressureRatio(r))) => format!("pressure ratio {r}"),
        Some(TableExit::ExitPressure(p)) => format!("exit pressure {:.5} bar", p / 1e5),
        None => "no nozzle exit".into(),
    };
    let preamble = format!(
        "# apogee combustion: oxidiser {}; fuel {}; {}; nozzle exit at {exp}\n",
        describe(ox),
        describe(fuel),
        flow_name(flow)
    );
    let mut rows: Vec<Vec<String>> = vec![[
        "of",
        "pc_bar",
        "chamber_temperature_k",
        "molar_mass_kg_kmol",
        "gamma",
        "cstar_mps",
        "throat_temperature_k",
        "exit_temperature_k",
        "exit_pressure_bar",
        "area_ratio",
        "isp_vac_s",
        "isp_sea_level_s",
        "cf_vacuum",
    ]
    .map(String::from)
    .to_vec()];
    for r in &table.rows {
        let mut row = vec![
            r.of.to_string(),
            (r.chamber_pressure / 1e5).to_string(),
            format!("{:.3}", r.chamber_temperature),
            format!("{:.5}", r.molar_mass),
            format!("{:.6}", r.gamma),
            format!("{:.3}", r.cstar),
            format!("{:.3}", r.throat_temperature),
        ];
        match &r.exit {
            Some(e) => row.extend([
                format!("{:.3}", e.temperature),
                format!("{:.6}", e.pressure / 1e5),
                format!("{:.5}", e.area_ratio),
                format!("{:.3}", e.isp_vacuum),
                format!("{:.3}", e.isp_sea_level),
                format!("{:.6}", e.cf_vacuum),
            ]),
            None => row.extend(std::iter::repeat_n(String::new(), 6)),
        }
        rows.push(row);
    }
    // Written beside the target and renamed over it, so that a reader never sees half a table.
    apogee_report::write_atomically(path, &apogee_report::csv_bytes(&preamble, &rows)?)?;
    Ok(())
}
