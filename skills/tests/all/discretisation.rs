//! Properties of the spherical discretisation: every bin's mid-value falls back into that bin,
//! and decoded movements have the length of their bin's middle.

use nalgebra::Vector3;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use skills::discretisation::Bins;

fn networks() -> [Bins; 2] {
    [Bins::new(8, 0.40, 0.5, 16, 16, 4), Bins::new(7, 0.20, 0.5, 16, 16, 4)]
}

proptest! {
    // Failures are kept beside this file (discretisation.proptest-regressions).
    #![proptest_config(ProptestConfig {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn relation_mid_values_rebin_to_the_same_bins(
        x in -0.45f64..0.45, y in -0.45f64..0.45, z in -0.45f64..0.45,
    ) {
        for bins in networks() {
            let b = bins.relation(&Vector3::new(x, y, z));
            prop_assert!(usize::from(b[0]) < bins.distance_count);
            prop_assert!(usize::from(b[1]) < bins.orientation_count);
            prop_assert!(usize::from(b[2]) < bins.inclination_count);
            prop_assert_eq!(bins.relation(&bins.decode_relation(b)), b);
        }
    }

    #[test]
    fn decoded_movements_sit_mid_bin(
        x in -0.1f64..0.1, y in -0.1f64..0.1, z in -0.1f64..0.1,
    ) {
        for bins in networks() {
            let b = bins.movement(&Vector3::new(x, y, z));
            let m = bins.decode_movement(b);
            let expected = (f64::from(b[0]) + 0.5) * bins.move_distance_bin;
            prop_assert!((m.norm() - expected).abs() < 1e-12);
            prop_assert_eq!(bins.movement(&m), b);
        }
    }
}
