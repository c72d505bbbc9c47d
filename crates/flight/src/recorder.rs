//! The recorder of a flight: output samples at a fixed rate, located events, running maxima, solver work.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use crate::dynamics::{rotation, Diagnostics};
use crate::mission::Mission;
use crate::segment::OutputGrid;
use crate::trajectory::{EventRecord, Phase, Sample, SolverStats};

/// Records samples at the output rate, events, and running maxima.
#[derive(Clone)]
pub(crate) struct Recorder<'a> {
    m: &'a Mission,
    pub samples: Vec<Sample>,
    pub events: Vec<EventRecord>,
    /// The output times still to come.
    pub grid: OutputGrid,
    pub max: Maxima,
    pub stats: SolverStats,
    pad_rot_t: Matrix3<f64>,
}

/// Maxima over the ascent (liftoff to apogee), taken over every integrator step and output sample.
#[derive(Debug, Clone, Copy, Default)]
pub struct Maxima {
    pub speed_mps: f64,
    pub speed_time_s: f64,
    pub mach: f64,
    pub acceleration_mps2: f64,
    pub dynamic_pressure_pa: f64,
}

impl Maxima {
    /// Takes the values of one instant `t` into the maxima.
    pub(crate) fn track(
        &mut self,
        t: f64,
        v_world: &Vector3<f64>,
        mach: f64,
        accel_world: &Vector3<f64>,
        dynamic_pressure_pa: f64,
    ) {
        let s = v_world.norm();
        if s > self.speed_mps {
            self.speed_mps = s;
            self.speed_time_s = t;
        }
        self.mach = self.mach.max(mach);
        self.acceleration_mps2 = self.acceleration_mps2.max(accel_world.norm());
        self.dynamic_pressure_pa = self.dynamic_pressure_pa.max(dynamic_pressure_pa);
    }
}

impl<'a> Recorder<'a> {
    pub(crate) fn new(m: &'a Mission) -> Self {
        let pad_rot_t = Matrix3::from_columns(&[
            m.earth.world_from_pad_enu(&Vector3::x()),
            m.earth.world_from_pad_enu(&Vector3::y()),
            m.earth.world_from_pad_enu(&Vector3::z()),
        ])
        .transpose();
        Recorder {
            m,
            samples: Vec::new(),
            events: Vec::new(),
            grid: OutputGrid {
                next: 0.0,
                dt: 1.0 / m.options.output_rate_hz,
            },
            max: Maxima::default(),
            stats: SolverStats::default(),
            pad_rot_t,
        }
    }

    pub(crate) fn track_max(&mut self, t: f64, d: &Diagnostics, v_world: &Vector3<f64>) {
        self.max
            .track(t, v_world, d.mach, &d.accel_world, d.dynamic_pressure_pa);
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn sample(
        &self,
        t: f64,
        phase: Phase,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        d: &Diagnostics,
        q_world: Option<[f64; 4]>,
        w: [f64; 3],
    ) -> Sample {
        let enu = self.m.earth.enu_position(r);
        let venu = self.m.earth.pad_enu_from_world(v);
        let g = self.m.earth.geodetic(r);
        let quaternion = match q_world {
            Some(q) => {
                let rw = rotation(&[
                    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, q[0], q[1], q[2], q[3], 0.0, 0.0, 0.0,
                ]);
                let r_enu = Rotation3::from_matrix_unchecked(self.pad_rot_t * rw);
                let uq = UnitQuaternion::from_rotation_matrix(&r_enu);
                [uq.w, uq.i, uq.j, uq.k]
            }
            None => [f64::NAN; 4],
        };
        Sample {
            time_s: t,
            phase,
            east_m: enu.x,
            north_m: enu.y,
            up_m: enu.z,
            latitude_deg: g.latitude_rad.to_degrees(),
            longitude_deg: g.longitude_rad.to_degrees(),
            altitude_asl_m: d.local.height_m,
            altitude_agl_m: d.local.height_m - self.m.site.elevation_m,
            vel_east_mps: venu.x,
            vel_north_mps: venu.y,
            vel_up_mps: venu.z,
            speed_mps: v.norm(),
            airspeed_mps: d.airspeed_mps,
            mach: d.mach,
            angle_of_attack_deg: d.alpha_rad.to_degrees(),
            dynamic_pressure_pa: d.dynamic_pressure_pa,
            acceleration_mps2: d.accel_world.norm(),
            thrust_n: d.thrust_n,
            drag_n: d.drag_n,
            mass_kg: d.mass.mass_kg,
            cg_m: d.mass.cg_m,
            cp_m: d.cp_m,
            static_margin_cal: d.static_margin_cal,
            quaternion,
            body_rates_radps: w,
        }
    }

    pub(crate) fn event(&mut self, name: &str, t: f64, r: &Vector3<f64>, v: &Vector3<f64>) {
        let enu = self.m.earth.enu_position(r);
        let local = self.m.earth.local(r);
        let h = local.height_m - self.m.site.elevation_m;
        let g = self.m.earth.geodetic(r);
        let airspeed = (v - crate::dynamics::wind_world(self.m, &local, t)).norm();
        let mach = airspeed / self.m.atmosphere.at(local.height_m).speed_of_sound_mps;
        self.events.push(EventRecord {
            name: name.to_string(),
            time_s: t,
            altitude_agl_m: h,
            east_m: enu.x,
            north_m: enu.y,
            latitude_deg: g.latitude_rad.to_degrees(),
            longitude_deg: g.longitude_rad.to_degrees(),
            speed_mps: v.norm(),
            mach,
        });
    }

    pub(crate) fn add_stats<const N: usize>(&mut self, o: &apogee_numerics::Outcome<N>) {
        self.stats.steps += o.steps;
        self.stats.rejected += o.rejected;
        self.stats.evaluations += o.evaluations;
        self.stats.fixed_step_error = self.stats.fixed_step_error.max(o.fixed_step_error);
    }

    pub(crate) fn event_time(&self, name: &str) -> Option<f64> {
        self.events
            .iter()
            .find(|e| e.name == name)
            .map(|e| e.time_s)
    }
}
