//! The LQR previewing its error's known changes ([`crate::control::lqr::LqrParams::preview`]).

use super::*;

/// The paper's 25° kicks swing the kick leg out sideways in the strike-out; the paper's LQR
/// meets the leg's weight only once it has moved the ZMP and lags it, the previewing LQR leans
/// against it as it comes: on the servo plant, checked every millisecond, it keeps the ZMP at
/// least 5 mm further inside the support polygon, and its weight shift ends sooner (it follows
/// the demanded ZMP's ramp instead of trailing it).
#[test]
fn the_previewing_lqr_leans_against_the_kick_legs_weight_before_it_comes() {
    let model = RobotModel::nao_v6();
    for request in paper_sideways_kicks() {
        let run = |preview: bool| {
            let mut params = KickParams {
                controller: ControllerKind::Lqr,
                ..KickParams::default()
            };
            params.lqr.preview = preview;
            let mut sim = Simulator::new(&model, &params, &request, 1).unwrap();
            while !sim.step(100).unwrap() {}
            let s = sim.into_simulation().summary;
            (s.min_margin, s.phases[0].duration, s.balanced)
        };
        let (paper, paper_shift, _) = run(false);
        let (previewed, previewed_shift, balanced) = run(true);
        assert!(balanced, "{}", request.kick_foot);
        assert!(
            previewed > paper + 0.005,
            "{}: {:.1} mm previewed, {:.1} mm the paper's",
            request.kick_foot,
            previewed * 1e3,
            paper * 1e3
        );
        assert!(
            previewed_shift < paper_shift,
            "{previewed_shift} {paper_shift}"
        );
    }
}

/// Preview on or off, the parameters that reach the engine are checked the same way: a horizon
/// outside 1 … 1000 cycles is refused naming it.
#[test]
fn the_previewing_lqr_refuses_what_the_paper_lqr_refuses() {
    let model = RobotModel::nao_v6();
    for preview in [false, true] {
        let mut params = KickParams {
            controller: ControllerKind::Lqr,
            ..KickParams::default()
        };
        params.lqr.preview = preview;
        params.lqr.horizon = 0;
        let Err(e) = KickEngine::new(&model, &params, &KickRequest::default()) else {
            panic!("horizon 0 accepted");
        };
        assert!(e.to_string().contains("lqr.horizon"), "{e}");
    }
}
