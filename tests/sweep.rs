//! A dense sweep over the spec's extremes: every tier and float backend must stay inside its
//! contract.
//!
//! `cargo test --release --test sweep -- --nocapture` prints the measured worst cases per tier
//! (the contract tables in `benches/mcu/README.md`).

use spotlight::float::{LibmLight, MicromathLight};
use spotlight::{fast, point_from_f64, precise, Affine, Evaluate, SpotLight};

use testkit::sweep::{row_sweep, soft, sweep, Worst};

fn report<E: Evaluate>(w: Worst) -> Worst {
    report_as(E::NAME, E::CONTRACT, w)
}

fn report_as(name: &str, c: spotlight::Contract, w: Worst) -> Worst {
    println!(
        "| {} | {} | 2^{} | {:.2e} rad | {:.2e} | {:.2} q ({}) | {:.0}% ({}) | {} |",
        name,
        w.points,
        c.output_step.log2(),
        c.angle,
        c.distance,
        w.flat_error,
        w.flat_where,
        100.0 * w.budget_used,
        w.budget_where,
        w.violations,
    );
    w
}

#[test]
fn dense_sweep_within_contract() {
    println!("| tier | points | q | δθ | δd | max error away from edges | most of δθ, δd needed | violations |");
    println!("|---|---|---|---|---|---|---|---|");
    let worst = [
        report::<fast::Light>(sweep::<fast::Light>()),
        report::<precise::Light>(sweep::<precise::Light>()),
        report::<LibmLight>(sweep::<LibmLight>()),
        report::<MicromathLight>(sweep::<MicromathLight>()),
    ];
    for w in worst {
        assert_eq!(w.violations, 0);
        assert!(w.flat_error <= 1.0);
    }
}

/// The sweep's lights lit by rows (`Light::along`): chords across each cone at distances from
/// 10⁻² to beyond the radius and a row along the axis, every point within the contract.
#[test]
fn rows_of_the_sweep_within_contract() {
    println!("| tier, by rows | points | q | δθ | δd | max error away from edges | most of δθ, δd needed | violations |");
    println!("|---|---|---|---|---|---|---|---|");
    let worst = [
        report_as("fast rows", fast::CONTRACT, row_sweep::<fast::Fast>()),
        report_as(
            "precise rows",
            precise::CONTRACT,
            row_sweep::<precise::Precise>(),
        ),
    ];
    for w in worst {
        assert!(w.points > 10_000, "{}", w.points);
        assert_eq!(w.violations, 0);
    }
}

/// Every one of 65 536 consecutive point-format values of x along a line across the soft
/// spot's ramp and the default light's hard edge: exhaustive in one 16-bit coordinate step.
#[test]
fn every_raw_x_across_the_edges() {
    fn line<E: Evaluate>(light: &SpotLight, y: f64, z: f64, x0: f64) -> usize {
        let compiled = E::compile_placed(light, &Affine::IDENTITY).unwrap();
        let q = E::CONTRACT.output_step;
        let mut violations = 0;
        for i in 0..65_536 {
            let p = [x0 + i as f64 / 65_536.0, y, z];
            let out = E::to_f64(compiled.at(point_from_f64(p)));
            if !E::CONTRACT.bracket(light, p).light.admits(out, q) {
                violations += 1;
            }
        }
        violations
    }
    let s = soft();
    // On the floor 3 below the soft spot, the ramp spans x from 3·tan 0.3 to 3·tan 0.6.
    let (ramp, edge) = (3.0 * 0.3f64.tan(), 3.0 * 0.6f64.tan());
    for (light, z, x0) in [
        (s, 0.0, ramp - 0.2),
        (s, 0.0, (ramp + edge) / 2.0 - 0.5),
        (s, 0.0, edge - 0.5),
        (SpotLight::VRML97, -3.0, 2.5),
    ] {
        assert_eq!(line::<fast::Light>(&light, 0.1, z, x0), 0);
        assert_eq!(line::<precise::Light>(&light, 0.1, z, x0), 0);
        assert_eq!(line::<LibmLight>(&light, 0.1, z, x0), 0);
        assert_eq!(line::<MicromathLight>(&light, 0.1, z, x0), 0);
    }
}
