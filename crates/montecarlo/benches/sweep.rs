//! One launch-sweep cell of the hybrid example (examples/hybrid/mission.toml with its range.geojson
//! zones): 200 flights at a wind and rail setting, reduced to landing, CEPs, zone probabilities and the
//! risk, as `apogee sweep` flies 300 of them for the 60,000-flight speed figure:
//! `cargo bench -p apogee-montecarlo --bench sweep`. The engines are fired in the warm-up (flight i of
//! every cell fires the same engine, kept in the build cache), so the median is the steady cost of a
//! cell. Throughput is 200 / median, in flights per second.

use apogee_montecarlo::hazard::read_zones;
use apogee_montecarlo::sweep::evaluate_cell;
use criterion::{criterion_group, criterion_main, Criterion};
use std::path::PathBuf;

fn bench(c: &mut Criterion) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/hybrid");
    let study = apogee_montecarlo::Study::load(&dir.join("mission.toml")).expect("hybrid example");
    let zones = read_zones(&dir.join("range.geojson"), &study.nominal.earth).expect("zones");
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    group.bench_function("hybrid_cell_200_flights", |b| {
        b.iter(|| {
            evaluate_cell(
                &study,
                &[
                    ("wind.speed", 6.0),
                    ("wind.from", 270.0),
                    ("rail.elevation", 84.0),
                    ("rail.azimuth", 270.0),
                ],
                200,
                1,
                &zones,
                Some([0.0, 0.0]),
            )
            .expect("cell")
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
