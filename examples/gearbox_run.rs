use driveline::model::State;
use driveline::reference::ReferenceGearbox;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
fn main() {
    let t_end: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.2);
    let g = ReferenceGearbox::hard();
    let m = g.build().unwrap();
    let mut s = State::initial(&m);
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut s).unwrap();
    let t0 = std::time::Instant::now();
    let mut k = 0;
    let mut obs = |m: &driveline::model::Model, _: &driveline::model::Params, st: &State| {
        k += 1;
        if k % 10000 == 0 {
            println!(
                "t {:.3} 2RG {:.6} M1_UR {:.1} TB {:.1} gB1 {:.1}",
                st.t,
                st.node_velocity(m, m.node_id("2RG").unwrap())[3],
                m.element_output(&m.params(), "M1_UR", "moment_nm", st)
                    .unwrap(),
                m.element_output(&m.params(), "TB", "force_z_n", st)
                    .unwrap(),
                m.element_output(&m.params(), "gB1", "force_magnitude_n", st)
                    .unwrap()
            );
        }
        true
    };
    let r = ga.run(&mut s, t_end, &mut obs);
    println!("{:?} in {:?}", r, t0.elapsed());
}
