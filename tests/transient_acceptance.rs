//! Step acceptance of the generalized-alpha Newton iteration with a reused factorisation:
//! the gear pair with a 10 % mesh-stiffness variation (order 1, 25 teeth) from rest.
//! With acceptance on the residual alone (a diagonal estimate of the correction) and on a
//! contraction-rate estimate, the mean gear speed over 0.8..1 s differed from the
//! fresh-Jacobian run by 3.0e-9 relative at tol 1e-12 and did not converge with the
//! tolerance; with the correction-norm criterion it converges like the tolerance.

use driveline::elements::gear_mesh::MeshHarmonic;
use driveline::model::Params;
use driveline::model::{Model, State};
use driveline::reference::GearPair;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};

/// Mean gear speed over the last 0.2 s of a 1 s run from rest.
fn mean_speed(reuse: bool, tol: f64) -> f64 {
    let h = MeshHarmonic {
        order: 1,
        amplitude: 0.1,
        phase: 0.0,
    };
    let m = GearPair::benchmark()
        .builder_with_mesh(|x| x.stiffness_variation(25, vec![h]))
        .compile()
        .unwrap();
    let mut s = State::initial(&m);
    let opts = TransientOptions {
        abs_tol: tol,
        rel_tol: tol,
        reuse_jacobian: reuse,
        ..TransientOptions::default()
    };
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let g = m.nodes()[m.node_id("gear").unwrap().index()].dof_offset + 3;
    let (mut sum, mut n) = (0.0, 0usize);
    let mut obs = |_: &Model, _: &Params, st: &State| {
        if st.t > 0.8 + 1e-9 {
            sum += st.v[g];
            n += 1;
        }
        true
    };
    let stats = ga.run(&mut s, 1.0, &mut obs).unwrap();
    if reuse {
        // the factorisation is reused: a handful for 10^4 steps
        assert!(stats.factorizations < 20, "{stats:?}");
    }
    sum / n as f64
}

#[test]
fn reused_factorisation_converges_like_the_tolerance() {
    let fresh = mean_speed(false, 1e-12);
    let reuse_12 = mean_speed(true, 1e-12);
    let reuse_10 = mean_speed(true, 1e-10);
    let d12 = ((reuse_12 - fresh) / fresh).abs();
    let d10 = ((reuse_10 - fresh) / fresh).abs();
    eprintln!(
        "mean gear speed: fresh {fresh:.12}, reused at tol 1e-12 {reuse_12:.12} ({d12:.2e}), at 1e-10 {reuse_10:.12} ({d10:.2e})"
    );
    // measured after the fix: 5.9e-12 and 1.8e-10 (before: 3.0e-9 and 5.0e-9)
    assert!(d12 < 1e-10, "reused vs fresh at tol 1e-12: {d12:e}");
    assert!(d10 < 1e-9, "reused vs fresh at tol 1e-10: {d10:e}");
}
