//! Property tests: OpenRocket's digest readers never panic, whatever the bytes, and the digest
//! does not depend on the order in which a file lists its points.

use apogee_propulsion::digest::{digest_rasp, digest_rocksim};
use proptest::prelude::*;

/// Text made of the pieces these formats are built from, so that the readers get past their
/// first checks.
fn format_like_text() -> impl Strategy<Value = String> {
    proptest::collection::vec(
        prop_oneof![
            Just("<".to_string()),
            Just(">".to_string()),
            Just("/>".to_string()),
            Just("=\"".to_string()),
            Just("\"".to_string()),
            Just(";".to_string()),
            Just(" ".to_string()),
            Just("\n".to_string()),
            Just("\r".to_string()),
            Just(
                "<engine mfg=\"M\" code=\"X\" dia=\"1\" len=\"2\" initWt=\"3\" propWt=\"1\""
                    .to_string()
            ),
            Just("<engine-list>".to_string()),
            Just("<data>".to_string()),
            Just("<eng-data".to_string()),
            Just(" t=".to_string()),
            Just(" f=".to_string()),
            Just(" m=".to_string()),
            Just(" auto-calc-mass=\"0\"".to_string()),
            Just("X 29 100 0 0.1 0.2 M\n".to_string()),
            Just("NaN".to_string()),
            Just("Infinity".to_string()),
            "-?[0-9]{1,3}(\\.[0-9]{0,2})?",
            "[a-zA-Z]{1,4}",
            any::<char>().prop_map(|c| c.to_string()),
        ],
        0..80,
    )
    .prop_map(|parts| parts.concat())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn readers_never_panic(text in format_like_text(), bytes in proptest::collection::vec(any::<u8>(), 0..200)) {
        let _ = digest_rasp(text.as_bytes(), "p.eng");
        let _ = digest_rocksim(text.as_bytes(), "p.rse");
        let _ = digest_rasp(&bytes, "p.eng");
        let _ = digest_rocksim(&bytes, "p.rse");
        let with_header = format!("X 29 100 0 0.1 0.2 M\n{text}");
        let _ = digest_rasp(with_header.as_bytes(), "p.eng");
        let wrapped = format!("<engine mfg=\"M\" code=\"X\" dia=\"1\" len=\"2\" initWt=\"3\" propWt=\"1\"><data>{text}</data></engine>");
        let _ = digest_rocksim(wrapped.as_bytes(), "p.rse");
    }

    /// OpenRocket sorts the points by time before anything else.
    #[test]
    fn point_order_does_not_matter(
        steps in proptest::collection::vec((1u32..500, 0u32..300_000), 2..30),
        rotate in 0usize..30,
    ) {
        let mut t = 0u32;
        let points: Vec<(f64, f64)> = steps
            .iter()
            .map(|&(dt, f)| { t += dt; (f64::from(t) / 1000.0, f64::from(f) / 100.0) })
            .collect();
        let eng = |pts: &[(f64, f64)]| {
            let mut s = String::from("X 29 100 0 0.1 0.2 M\n");
            for (t, f) in pts {
                s.push_str(&format!("{t} {f}\n"));
            }
            digest_rasp(s.as_bytes(), "p.eng").unwrap()[0].digest.clone()
        };
        let mut shuffled = points.clone();
        let k = rotate % shuffled.len();
        shuffled.rotate_left(k);
        prop_assert_eq!(eng(&points), eng(&shuffled));
    }
}
