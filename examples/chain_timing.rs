use driveline::model::State;
use driveline::reference::TorsionalChain;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100);
    let t0 = std::time::Instant::now();
    let model = TorsionalChain::benchmark(n).builder().compile().unwrap();
    let mut state = State::initial(&model);
    let mut ga =
        GeneralizedAlpha::new(&model, &model.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut state).unwrap();
    let t1 = std::time::Instant::now();
    let st = ga.run(&mut state, 2.0, &mut ()).unwrap();
    println!(
        "n={n} compile {:?} run {:?} {:?}",
        t1 - t0,
        t1.elapsed(),
        st
    );
}
