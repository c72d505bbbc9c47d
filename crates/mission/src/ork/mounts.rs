//! OpenRocket's motor mounts: the motors a mount holds in each configuration, with their ignition events, and
//! the mount's cluster of motors.

use roxmltree::Node;

use super::design::{Design, Motor};
use super::xml::{child, num, text};

/// A motor mount (`<motormount>` inside a body tube or inner tube): its motors, placed with their nozzle at the
/// mount's aft end plus the overhang, each with its configuration's ignition and the mount's cluster.
pub(crate) fn mount(d: &mut Design, c: Node, top: f64, len: f64) {
    let Some(mm) = child(c, "motormount") else {
        return;
    };
    d.mounts += 1;
    let aft = top + len + num(mm, "overhang").unwrap_or(0.0);
    let default_event = text(mm, "ignitionevent")
        .unwrap_or("automatic")
        .to_ascii_lowercase();
    let default_delay = num(mm, "ignitiondelay").unwrap_or(0.0);
    let (cluster_name, cluster_count, cluster_radius) = cluster(c);
    for m in mm
        .children()
        .filter(|m| m.is_element() && m.tag_name().name() == "motor")
    {
        let configid = m.attribute("configid").map(str::to_string);
        let ignition = mm
            .children()
            .filter(|i| i.is_element() && i.tag_name().name() == "ignitionconfiguration")
            .find(|i| i.attribute("configid") == configid.as_deref());
        let (ignition_event, ignition_delay) = match ignition {
            Some(i) => (
                text(i, "ignitionevent")
                    .unwrap_or(&default_event)
                    .to_ascii_lowercase(),
                num(i, "ignitiondelay").unwrap_or(default_delay),
            ),
            None => (default_event.clone(), default_delay),
        };
        d.motors.push(Motor {
            designation: text(m, "designation").unwrap_or("motor").to_string(),
            manufacturer: text(m, "manufacturer").unwrap_or("").to_string(),
            diameter: num(m, "diameter").unwrap_or(0.0),
            length: num(m, "length").unwrap_or(0.0),
            delay: num(m, "delay"),
            aft,
            configid,
            stage: d.current_stage,
            ignition_event,
            ignition_delay,
            cluster_count,
            cluster_radius,
            cluster_name: cluster_name.clone(),
            mount: d.mounts,
            digest: text(m, "digest").map(str::to_string),
        });
    }
}

/// OpenRocket's cluster of an inner tube (`<clusterconfiguration>`, `<clusterscale>`): its name, motor count
/// and the root-mean-square radius of the motors' axes. The configurations' points are OpenRocket's
/// (ClusterConfiguration: unit distance between the closest tubes), scaled by the tube's outer diameter times
/// the cluster scale.
fn cluster(c: Node) -> (String, u32, f64) {
    let cfg = text(c, "clusterconfiguration").unwrap_or("single");
    let s3 = 3f64.sqrt();
    let s2 = 2f64.sqrt();
    let r5 = 1.0 / (2.0 * (std::f64::consts::PI / 5.0).sin());
    let ring = |n: usize, r: f64| -> Vec<f64> { vec![r; n] };
    // Distances of the points from the centre.
    let radii: Vec<f64> = match cfg {
        "double" => vec![0.5, 0.5],
        "3-row" => vec![1.0, 0.0, 1.0],
        "4-row" => vec![1.5, 0.5, 0.5, 1.5],
        "3-ring" => ring(3, 1.0 / s3),
        "4-ring" => ring(4, 1.0 / s2),
        "5-ring" => ring(5, r5),
        "6-ring" => ring(6, 1.0),
        "3-star" => vec![0.0, 1.0, 1.0, 1.0],
        "4-star" => vec![0.0, 1.0, 1.0, 1.0, 1.0],
        "5-star" => vec![0.0, 1.0, 1.0, 1.0, 1.0, 1.0],
        "6-star" => vec![0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
        _ => vec![0.0],
    };
    let separation =
        2.0 * num(c, "outerradius").unwrap_or(0.0) * num(c, "clusterscale").unwrap_or(1.0);
    let n = radii.len();
    let rms = (radii.iter().map(|r| r * r).sum::<f64>() / n as f64).sqrt() * separation;
    (cfg.to_string(), n as u32, if n > 1 { rms } else { 0.0 })
}
