//! The robustness panel: a small kick study of the current design (the CLI's `kick study`, with
//! the same draws and the same kick runner, `kick_physics::study`) run in frame slices, so that
//! the UI never waits for it. The designer draws the balls' rest positions; the panel shows the
//! launch-direction histogram and the cell's statistics. It can be stopped at any kick; a new
//! design keeps the results but marks them as those of the earlier design.

use crate::design::Design;
use crate::run::{Controller, RobotSetup};
use egui::{Color32, RichText};
use egui_plot::{Bar, BarChart, Line, Plot, PlotPoints, Points, VLine};
use kick_core::engine::ControllerKind;
use kick_physics::study::{
    Cell, CellStats, Draw, KickOutcome, KickRun, Variation, cell_stats, kick_seed,
};
use nalgebra::Vector2;
use web_time::{Duration, Instant};

/// Kicks of the study by default.
pub const DEFAULT_KICKS: usize = 30;

/// The study's seed (as `kick study --seed 1`, so that the CLI reproduces the panel's kicks).
const SEED: u64 = 1;

/// A study of one design in progress or done.
pub struct Robustness {
    /// The design it studies.
    pub design: Design,
    /// The balancer it runs.
    pub controller: Controller,
    cell: Cell,
    kicks: usize,
    outcomes: Vec<KickOutcome>,
    current: Option<KickRun>,
    stopped: bool,
    spent: Duration,
}

impl Robustness {
    /// A study of `kicks` kicks of `design` with `controller`, with the default variation.
    #[must_use]
    pub fn new(design: &Design, controller: Controller, kicks: usize) -> Self {
        let r = &design.request;
        let cell = Cell {
            foot: r.kick_foot,
            direction: r.direction,
            duration: r.duration,
            speed: r.speed,
            controller: kind(controller),
            ball: r.ball,
        };
        Self {
            design: *design,
            controller,
            cell,
            kicks,
            outcomes: Vec::with_capacity(kicks),
            current: None,
            stopped: false,
            spent: Duration::ZERO,
        }
    }

    /// Whether kicks remain to be run.
    #[must_use]
    pub fn running(&self) -> bool {
        !self.stopped && self.outcomes.len() < self.kicks
    }

    /// Stops after the kicks done so far.
    pub fn stop(&mut self) {
        self.stopped = true;
        self.current = None;
    }

    /// Kicks done and in all.
    #[must_use]
    pub fn count(&self) -> (usize, usize) {
        (self.outcomes.len(), self.kicks)
    }

    /// The kicks done.
    #[must_use]
    pub fn outcomes(&self) -> &[KickOutcome] {
        &self.outcomes
    }

    /// Where the launched balls came to rest, support-foot frame, m.
    #[must_use]
    pub fn rest_positions(&self) -> Vec<Vector2<f64>> {
        self.outcomes
            .iter()
            .filter_map(KickOutcome::launch)
            .map(|b| Vector2::new(b.rest_position[0], b.rest_position[1]))
            .collect()
    }

    /// The statistics of the kicks done.
    #[must_use]
    pub fn stats(&self) -> CellStats {
        let kicks: Vec<&KickOutcome> = self.outcomes.iter().collect();
        cell_stats(&kicks)
    }

    /// Runs kicks for about `budget` (`None`: to the end); true once done or stopped.
    pub fn advance(&mut self, setup: &RobotSetup, budget: Option<Duration>) -> bool {
        let t0 = Instant::now();
        let params = self.design.kick_params(self.cell.controller);
        while self.running() {
            if budget.is_some_and(|b| t0.elapsed() >= b) {
                break;
            }
            let index = self.outcomes.len();
            if self.current.is_none() {
                let draw = Draw::sample(&Variation::default(), &params, kick_seed(SEED, 0, index));
                match KickRun::start(&setup.model, &params, &self.cell, (0, index), draw) {
                    Ok(run) => self.current = Some(run),
                    Err(refused) => {
                        self.outcomes.push(*refused);
                        continue;
                    }
                }
            }
            if let Some(run) = &mut self.current
                && run.slice()
                && let Some(run) = self.current.take()
            {
                self.outcomes.push(run.outcome());
            }
        }
        self.spent += t0.elapsed();
        !self.running()
    }

    /// Share done, 0 … 1.
    #[must_use]
    pub fn progress(&self) -> f64 {
        let partial = self.current.as_ref().map_or(0.0, KickRun::progress);
        (self.outcomes.len() as f64 + partial) / self.kicks.max(1) as f64
    }

    /// The panel: what runs, its statistics, the launch-direction histogram. `stale`: the design
    /// has changed since.
    pub fn ui(&self, ui: &mut egui::Ui, stale: bool) {
        let (done, all) = self.count();
        let s = self.stats();
        let state = if self.running() {
            format!("running: {done} of {all} kicks")
        } else if self.stopped && done < all {
            format!("stopped after {done} of {all} kicks")
        } else {
            format!("{done} kicks in {:.1} s", self.spent.as_secs_f64())
        };
        ui.label(format!(
            "{state} ({}, physics plant, seed {SEED})",
            self.controller.label()
        ));
        if stale {
            ui.label(
                RichText::new("for an earlier design: run again for this one")
                    .color(ui.visuals().warn_fg_color),
            );
        }
        let opt = |x: Option<f64>, scale: f64, digits: usize| {
            x.map_or_else(|| "–".to_owned(), |v| format!("{:.digits$}", v * scale))
        };
        egui::Grid::new("robustness").num_columns(2).show(ui, |ui| {
            let mut row = |k: &str, v: String| {
                ui.label(k);
                ui.label(v);
                ui.end_row();
            };
            row(
                "launch direction",
                format!(
                    "{}° ± {}° (demanded {:.1}°)",
                    opt(s.direction_mean, 1.0, 1),
                    opt(s.direction_std, 1.0, 1),
                    self.cell.direction.to_degrees()
                ),
            );
            row(
                "distance",
                format!(
                    "{} m ± {} m",
                    opt(s.distance_mean, 1.0, 2),
                    opt(s.distance_std, 1.0, 2)
                ),
            );
            row(
                "fell · balanced",
                format!(
                    "{} % · {} %",
                    opt(s.fall_rate, 100.0, 0),
                    opt(s.balanced_share, 100.0, 0)
                ),
            );
            row(
                "foot touches",
                format!(
                    "{} per kick · {} % twice or more",
                    opt(s.touches_mean, 1.0, 1),
                    opt(s.multi_touch_share, 100.0, 0)
                ),
            );
            row(
                "prediction error",
                format!(
                    "{}° RMS (impulse model at first touch)",
                    opt(s.prediction_direction_error_rms, 1.0, 1)
                ),
            );
        });
        let directions: Vec<f64> = self
            .outcomes
            .iter()
            .filter_map(|k| k.launch().map(|b| b.launch_direction))
            .collect();
        let bars = histogram(&directions, 2.0);
        let demanded = self.cell.direction.to_degrees();
        fixed_plot("robustness_histogram", 110.0)
            .x_axis_label("launch direction, °")
            .y_axis_label("kicks")
            .show(ui, |plot| {
                plot.bar_chart(
                    BarChart::new("kicks per 2°", bars).color(Color32::from_rgb(31, 95, 168)),
                );
                plot.vline(
                    VLine::new("demanded", demanded)
                        .color(Color32::from_gray(120))
                        .style(egui_plot::LineStyle::dashed_loose()),
                );
            });
        // Where the balls came to rest: a top view turned as the designer is (forward up, left
        // to the left), with the ball's start and the demanded direction.
        let rests: Vec<[f64; 2]> = self.rest_positions().iter().map(|p| [-p.y, p.x]).collect();
        let ball = self.cell.ball;
        let reach = rests
            .iter()
            .map(|p| (p[1] - ball.x).hypot(p[0] + ball.y))
            .fold(1.0_f64, f64::max);
        let (s, c) = self.cell.direction.sin_cos();
        let aim = [
            [-ball.y, ball.x],
            [-(ball.y + s * reach), ball.x + c * reach],
        ];
        fixed_plot("robustness_rests", 150.0)
            .data_aspect(1.0)
            .x_axis_label("← left · right →, m")
            .y_axis_label("forward, m")
            .x_axis_formatter(|mark, _| format!("{:.1}", -mark.value + 0.0))
            .show(ui, |plot| {
                plot.line(
                    Line::new("demanded direction", PlotPoints::from(aim.to_vec()))
                        .color(Color32::from_gray(120))
                        .style(egui_plot::LineStyle::dashed_loose()),
                );
                plot.points(
                    Points::new("balls at rest", PlotPoints::from(rests))
                        .radius(2.5)
                        .color(Color32::from_rgb(31, 95, 168)),
                );
                plot.points(
                    Points::new("ball start", PlotPoints::from(vec![[-ball.y, ball.x]]))
                        .radius(4.0)
                        .color(Color32::from_rgb(230, 150, 30)),
                );
            });
    }
}

/// A plot of `height` points that neither pans nor zooms (the panel is scrolled instead).
fn fixed_plot(id: &'static str, height: f32) -> Plot<'static> {
    Plot::new(id)
        .height(height)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
}

/// The balancer's engine kind.
const fn kind(c: Controller) -> ControllerKind {
    match c {
        Controller::Preview => ControllerKind::Preview,
        Controller::Lqr => ControllerKind::Lqr,
    }
}

/// Bars of a histogram of `values` with bins of `width` (centred on multiples of it).
fn histogram(values: &[f64], width: f64) -> Vec<Bar> {
    let mut bins: Vec<(i64, usize)> = Vec::new();
    for v in values {
        #[allow(clippy::cast_possible_truncation)]
        let k = (v / width).round() as i64;
        match bins.iter_mut().find(|(b, _)| *b == k) {
            Some((_, n)) => *n += 1,
            None => bins.push((k, 1)),
        }
    }
    bins.sort_unstable();
    bins.into_iter()
        .map(|(k, n)| Bar::new(k as f64 * width, n as f64).width(width * 0.9))
        .collect()
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // counts and bin centres are exact
mod tests {
    use super::*;

    #[test]
    fn the_histogram_counts_each_value_once_in_its_bin() {
        let bars = histogram(&[0.4, 0.9, 1.2, 5.1, -3.0], 2.0);
        let total: f64 = bars.iter().map(|b| b.value).sum();
        assert_eq!(total, 5.0);
        assert_eq!(
            bars.iter().map(|b| b.argument).collect::<Vec<_>>(),
            vec![-4.0, 0.0, 2.0, 6.0]
        );
    }

    #[test]
    fn a_study_in_slices_gives_the_kicks_of_a_study_run_at_once() {
        let setup = RobotSetup::nao_v6().unwrap();
        let design = Design::default();
        let mut sliced = Robustness::new(&design, Controller::Preview, 2);
        let mut frames = 0;
        while !sliced.advance(&setup, Some(Duration::from_millis(5))) {
            frames += 1;
            assert!(frames < 100_000);
        }
        assert!(frames > 10, "{frames} slices");
        let mut whole = Robustness::new(&design, Controller::Preview, 2);
        assert!(whole.advance(&setup, None));
        assert_eq!(sliced.outcomes(), whole.outcomes());
        // And the CLI's runner (kick study) gives the same kicks.
        let params = design.kick_params(ControllerKind::Preview);
        for (k, o) in whole.outcomes().iter().enumerate() {
            let draw = Draw::sample(&Variation::default(), &params, kick_seed(SEED, 0, k));
            let cli =
                kick_physics::study::run_kick(&setup.model, &params, &whole.cell, (0, k), draw);
            assert_eq!(&cli, o);
        }
        assert_eq!(whole.rest_positions().len(), whole.stats().n);
    }

    #[test]
    fn a_stopped_study_keeps_its_kicks() {
        let setup = RobotSetup::nao_v6().unwrap();
        let mut r = Robustness::new(&Design::default(), Controller::Preview, 3);
        while r.count().0 == 0 {
            r.advance(&setup, Some(Duration::from_millis(5)));
        }
        r.stop();
        assert!(!r.running());
        assert!(r.advance(&setup, None));
        assert_eq!(r.count(), (1, 3));
    }
}
