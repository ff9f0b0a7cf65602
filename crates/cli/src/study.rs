//! `kick study`: Monte Carlo kick studies on the physics plant — the paper's Fig. 5 and its
//! distances in simulation (`--study fig5`), or any cells of one's own; one-at-a-time
//! sensitivity studies (`--sensitivity`) that say which variation explains the scatter.
//!
//! Every kick has its own seed ([`kick_physics::study::kick_seed`]) and runs independently, on
//! every core (rayon); the results are collected in cell and kick order, so a seed gives the same
//! bytes whatever the thread count (`RAYON_NUM_THREADS`).

use crate::output;
use crate::study_svg;
use crate::study_text::{csv, text};
use anyhow::{Context, Result, bail};
use clap::Args;
use kick_core::Foot;
use kick_core::display::Num;
use kick_core::engine::{ControllerKind, KickParams, plan_kick};
use kick_core::robot::{NaoVersion, RobotModel};
use kick_physics::study::{
    Cell, CellStats, Draw, KickOutcome, Source, Variation, cell_stats, kick_seed, place_ball,
    run_kick,
};
use nalgebra::Vector2;
use rayon::prelude::*;
use serde::Serialize;
use std::io::IsTerminal;
use std::path::PathBuf;

/// Which study.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum StudyKind {
    /// The paper's evaluation (Section 4, Fig. 5): both feet at 0°, 25°, 50° and 80°, T 0.9 s,
    /// v 1 m/s, and the fast straight kick, T 0.75 s, v 1.3 m/s; cart-table (preview) balancer.
    Fig5,
}

/// Arguments of `kick study`.
#[derive(Args, Debug)]
pub struct StudyArgs {
    /// A predefined study (its cells replace --foot, --direction, --duration, --speed).
    #[arg(long)]
    pub study: Option<StudyKind>,
    /// Kick feet of the cells (one cell per foot and direction).
    #[arg(long, value_delimiter = ',', default_value = "right")]
    pub foot: Vec<Foot>,
    /// Demanded directions of the cells, degrees (−180 … 180), comma-separated; for the left foot
    /// the mirror image (negated), as --ball's y, so that a direction means the same for both
    /// feet.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0",
        allow_hyphen_values = true
    )]
    pub direction: Vec<f64>,
    /// Kick-foot trajectory duration T, s (0 < T ≤ 10).
    #[arg(long, default_value_t = 0.9)]
    pub duration: f64,
    /// Demanded kick-foot speed at the ball v, m/s (0 < v ≤ 10).
    #[arg(long, default_value_t = 1.0)]
    pub speed: f64,
    /// The balancer.
    #[arg(long, default_value = "preview")]
    pub controller: ControllerKind,
    /// Where the robot believes the ball is, x,y in m (the left foot: y mirrored); "auto": the
    /// point nearest to (0.17, ∓0.10) m on a 10 mm grid whose kick the engine executes as
    /// requested, per cell.
    #[arg(long, default_value = "auto", allow_hyphen_values = true)]
    pub ball: String,
    /// Kicks per cell (1 … 10 000).
    #[arg(short = 'n', long, default_value_t = 50)]
    pub kicks: usize,
    /// The study's seed: every kick's draw and sensor noise derive from it.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// What varies: all, none, or a comma-separated list of ball, servo, model, friction, rolling.
    #[arg(long, value_delimiter = ',', default_value = "all")]
    pub vary: Vec<String>,
    /// One-at-a-time sensitivity: the cells again with each source alone (and with none), and
    /// the slope of the launch direction over the ball's sideways offset (the paper's
    /// hypothesis: a curved part of the foot turns the ball).
    #[arg(long)]
    pub sensitivity: bool,
    /// Parameter file (JSON, as `kick defaults` writes).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Robot version: v6 (default) or v5.
    #[arg(long, default_value = "v6")]
    pub robot: NaoVersion,
    /// Write JSON (the statistics per cell) instead of the text table.
    #[arg(long)]
    pub json: bool,
    /// Write every kick as a CSV row (its draw and outcome) to this file.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Write the SVG plots to this directory: fig5.svg (launch angle per kick, as the paper's
    /// Fig. 5), distance.svg (histogram), and with --sensitivity sensitivity.svg.
    #[arg(long)]
    pub svg: Option<PathBuf>,
}

/// The paper's numbers for a cell (Section 4), degrees and metres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PaperCell {
    /// Mean launch direction measured on the real robot, degrees.
    pub direction_mean: Option<f64>,
    /// Its standard deviation, degrees.
    pub direction_std: Option<f64>,
    /// Mean distance, m.
    pub distance_mean: Option<f64>,
    /// Its standard deviation, m.
    pub distance_std: Option<f64>,
    /// Largest distance, m.
    pub distance_max: Option<f64>,
}

/// −1 for the left foot, 1 for the right: the mirror of directions and ball y.
#[must_use]
pub fn mirror(foot: Foot) -> f64 {
    if foot == Foot::Left { -1.0 } else { 1.0 }
}

/// The paper's Section 4 for `foot` at `direction` (degrees, support-foot frame), T, v, in the
/// support-foot frame. The paper's directions of left-foot kicks are read as the mirror image of
/// the right foot's (module [`cells`]), so its left-foot angles are negated here.
fn paper(foot: Foot, direction: f64, duration: f64, speed: f64) -> Option<PaperCell> {
    let mut p = paper_mirrored(foot, direction * mirror(foot), duration, speed)?;
    p.direction_mean = p.direction_mean.map(|m| m * mirror(foot));
    Some(p)
}

/// The paper's numbers as printed (left-foot angles mirrored).
fn paper_mirrored(foot: Foot, direction: f64, duration: f64, speed: f64) -> Option<PaperCell> {
    let left = foot == Foot::Left;
    let normal = (duration - 0.9).abs() < 1e-9 && (speed - 1.0).abs() < 1e-9;
    let fast = (duration - 0.75).abs() < 1e-9 && (speed - 1.3).abs() < 1e-9;
    let d = direction.round();
    let mut p = PaperCell::default();
    if fast && d == 0.0 {
        p.distance_mean = Some(3.95);
        p.distance_std = Some(0.82);
        p.distance_max = Some(5.60);
        return Some(p);
    }
    if !normal {
        return None;
    }
    // `d` is a whole number of degrees within ±180 here.
    #[allow(clippy::cast_possible_truncation)]
    match d as i32 {
        0 => {
            p.direction_mean = Some(if left { -3.6 } else { -3.0 });
            p.direction_std = Some(if left { 3.7 } else { 3.1 });
            p.distance_mean = Some(2.68);
            p.distance_std = Some(0.51);
        }
        // "on average they only reached roughly half of the demanded angle".
        25 => p.direction_mean = Some(12.5),
        50 => {
            p.direction_mean = Some(32.0);
            p.direction_std = Some(if left { 13.0 } else { 7.0 });
        }
        80 => {
            p.direction_mean = Some(if left { 83.0 } else { 75.0 });
            p.direction_std = Some(if left { 9.0 } else { 10.0 });
        }
        _ => return None,
    }
    Some(p)
}

/// One cell as written: what was demanded, where the ball was put, the statistics and the
/// paper's numbers beside them.
#[derive(Clone, Debug, Serialize)]
pub struct CellReport {
    /// Kick foot.
    pub foot: Foot,
    /// Demanded direction, degrees.
    pub direction: f64,
    /// T, s.
    pub duration: f64,
    /// v, m/s.
    pub speed: f64,
    /// The balancer.
    pub controller: ControllerKind,
    /// The perceived (planned) ball, [x, y] m; `None` when no executable position was found.
    pub ball: Option<[f64; 2]>,
    /// Why the cell could not be run: the engine's reason at the preferred ball position when no
    /// position near it is executable as requested.
    pub placement_refused: Option<String>,
    /// What the engine changes of the cell's request to execute it (the kick of the planned ball,
    /// the same for every kick of the cell), as `kick plan` words it; empty: as requested.
    pub adapted: Vec<String>,
    /// The statistics over its kicks.
    #[serde(flatten)]
    pub stats: CellStats,
    /// The paper's measurement of this cell, where it gives one.
    pub paper: Option<PaperCell>,
}

/// One source's effect in the sensitivity study.
#[derive(Clone, Debug, Serialize)]
pub struct SensitivityRow {
    /// The source varied alone ("none": only the sensor noise; "all": every source).
    pub source: String,
    /// Per cell (the order of `cells`): the standard deviation of the launch direction, degrees.
    pub direction_std: Vec<Option<f64>>,
    /// Per cell: the standard deviation of the distance, m.
    pub distance_std: Vec<Option<f64>>,
}

/// The whole study as `--json` writes it.
#[derive(Clone, Debug, Serialize)]
pub struct StudyReport {
    /// The study's seed.
    pub seed: u64,
    /// Kicks per cell.
    pub kicks_per_cell: usize,
    /// What varied, with its spreads.
    pub variation: Variation,
    /// The sources that varied.
    pub sources: Vec<Source>,
    /// Every cell.
    pub cells: Vec<CellReport>,
    /// With `--sensitivity`: every source alone.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensitivity: Option<Vec<SensitivityRow>>,
    /// With `--sensitivity`, per cell: the slope of the launch direction over the ball's offset
    /// across the demanded direction, degrees per mm (from the ball-only run), and the slope a
    /// circular contour of radius ρ would give, 180/π/(ρ + r) °/mm, at the contour's curvature
    /// where the planned contact lies (`None` on a straight part).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub curvature: Option<Vec<CurvatureRow>>,
}

/// The paper's hypothesis, tested per cell.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct CurvatureRow {
    /// Least-squares slope of the launch direction over the sideways ball offset, °/mm.
    pub slope: Option<f64>,
    /// The slope a ball touching a circle of the contour's radius of curvature at the planned
    /// contact point would give, °/mm.
    pub contour_slope: Option<f64>,
    /// The contour's radius of curvature at the planned contact point, m.
    pub contour_radius: Option<f64>,
}

/// The sources named by `--vary`.
fn sources(names: &[String]) -> Result<Vec<Source>> {
    let mut out = Vec::new();
    for name in names {
        let name = name.trim();
        match name {
            "all" => return Ok(Source::ALL.to_vec()),
            "none" => {}
            _ => {
                let Some(s) = Source::ALL.iter().find(|s| s.name() == name) else {
                    bail!(
                        "--vary {:?}: expected all, none, or a list of ball, servo, model, friction, rolling",
                        kick_core::display::clip(name, 40)
                    );
                };
                if !out.contains(s) {
                    out.push(*s);
                }
            }
        }
    }
    Ok(out)
}

/// The cells of the study (before the ball is placed).
fn cells(args: &StudyArgs) -> Result<Vec<Cell>> {
    // For the left foot the mirror image, as for the ball: a direction "inwards" means the same
    // for both feet (and the paper's Fig. 5 puts both feet's 80° kicks near +80°).
    let base = |foot: Foot, direction: f64, duration, speed| Cell {
        foot,
        direction: (direction * mirror(foot)).to_radians() + 0.0,
        duration,
        speed,
        controller: args.controller,
        ball: Vector2::zeros(),
    };
    if args.study == Some(StudyKind::Fig5) {
        let mut cells = Vec::new();
        for d in [0.0, 25.0, 50.0, 80.0] {
            for foot in [Foot::Left, Foot::Right] {
                cells.push(Cell {
                    controller: ControllerKind::Preview,
                    ..base(foot, d, 0.9, 1.0)
                });
            }
        }
        for foot in [Foot::Left, Foot::Right] {
            cells.push(Cell {
                controller: ControllerKind::Preview,
                ..base(foot, 0.0, 0.75, 1.3)
            });
        }
        return Ok(cells);
    }
    if !(args.duration.is_finite() && args.duration > 0.0 && args.duration <= 10.0) {
        bail!(
            "--duration = {} s: expected 0 < T ≤ 10 s",
            Num(args.duration)
        );
    }
    if !(args.speed.is_finite() && args.speed > 0.0 && args.speed <= 10.0) {
        bail!("--speed = {} m/s: expected 0 < v ≤ 10 m/s", Num(args.speed));
    }
    if args.direction.len() * args.foot.len() > 64 {
        bail!(
            "{} cells: expected at most 64 (feet × directions)",
            args.direction.len() * args.foot.len()
        );
    }
    let mut cells = Vec::new();
    for d in &args.direction {
        if !(d.is_finite() && (-180.0..=180.0).contains(d)) {
            bail!("--direction = {}°: expected −180 … 180°", Num(*d));
        }
        for foot in &args.foot {
            cells.push(base(*foot, *d, args.duration, args.speed));
        }
    }
    Ok(cells)
}

/// The perceived ball of `cell`: `--ball x,y` (y mirrored for the left foot), or placed.
fn ball_of(
    spec: &str,
    model: &RobotModel,
    params: &KickParams,
    cell: &Cell,
) -> Result<Result<Vector2<f64>, String>> {
    let mirror = mirror(cell.foot);
    if spec.trim() == "auto" {
        let preferred = Vector2::new(0.17, -0.10 * mirror);
        return Ok(place_ball(model, params, cell, preferred));
    }
    let parts: Vec<f64> = spec
        .split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| {
            anyhow::anyhow!(
                "--ball {:?}: expected x,y in m or auto",
                kick_core::display::clip(spec, 40)
            )
        })?;
    let [x, y] = parts.as_slice() else {
        bail!(
            "--ball {:?}: expected x,y in m or auto",
            kick_core::display::clip(spec, 40)
        );
    };
    for v in [x, y] {
        if !(v.is_finite() && v.abs() <= 1.0) {
            bail!("--ball coordinate {} m: expected within ±1 m", Num(*v));
        }
    }
    Ok(Ok(Vector2::new(*x, *y * mirror)))
}

/// Runs `kicks` kicks of every runnable cell with `variation`, on every core, with a progress
/// bar on a terminal; the outcomes in cell and kick order.
fn run_cells(
    model: &RobotModel,
    params: &KickParams,
    cells: &[(Cell, Option<String>)],
    variation: &Variation,
    kicks: usize,
    seed: u64,
    label: &str,
) -> Vec<KickOutcome> {
    let jobs: Vec<(usize, usize)> = cells
        .iter()
        .enumerate()
        .filter(|(_, (_, refused))| refused.is_none())
        .flat_map(|(c, _)| (0..kicks).map(move |k| (c, k)))
        .collect();
    let bar = if std::io::stderr().is_terminal() {
        let bar = indicatif::ProgressBar::new(jobs.len() as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{msg} [{bar:40}] {pos}/{len} kicks, {elapsed} elapsed, about {eta} left",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(label.to_owned());
        Some(bar)
    } else {
        None
    };
    let outcomes: Vec<KickOutcome> = jobs
        .par_iter()
        .map(|&(c, k)| {
            let draw = Draw::sample(variation, params, kick_seed(seed, c, k));
            let outcome = run_kick(model, params, &cells[c].0, (c, k), draw);
            if let Some(bar) = &bar {
                bar.inc(1);
            }
            outcome
        })
        .collect();
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    outcomes
}

/// Statistics per cell of `outcomes`.
fn stats_per_cell(n_cells: usize, outcomes: &[KickOutcome]) -> Vec<CellStats> {
    (0..n_cells)
        .map(|c| {
            let kicks: Vec<&KickOutcome> = outcomes.iter().filter(|k| k.cell == c).collect();
            cell_stats(&kicks)
        })
        .collect()
}

/// Least-squares slope of y over x.
fn slope(points: &[(f64, f64)]) -> Option<f64> {
    if points.len() < 3 {
        return None;
    }
    let n = points.len() as f64;
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = points.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// The contour's radius of curvature at the planned contact point of `cell`, m.
fn contour_radius(model: &RobotModel, params: &KickParams, cell: &Cell) -> Option<f64> {
    let plan = plan_kick(model, params, &cell.request()).ok()?;
    let planner = kick_core::engine::planner_params(model, params).ok()?;
    planner
        .contour
        .curvature_radius(plan.plan.contact.parameter)
}

/// `kick study`.
///
/// # Errors
/// A refused argument or parameter file, or an output that cannot be written.
pub fn run(args: &StudyArgs) -> Result<()> {
    if !(1..=10_000).contains(&args.kicks) {
        bail!(
            "--kicks = {}: expected 1 … 10 000 kicks per cell",
            args.kicks
        );
    }
    let sources = sources(&args.vary)?;
    let model = RobotModel::nao(args.robot);
    let params = crate::simulate::load_params(args.params.as_ref(), args.robot)?;
    crate::simulate::check_params(&params, args.robot)?;
    let variation = Variation::default().only(&sources, &params);
    variation.validate()?;
    for path in [&args.csv].into_iter().flatten() {
        output::check_writable(path)?;
    }
    if let Some(dir) = &args.svg {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create the directory {}", dir.display()))?;
    }
    let mut placed = Vec::new();
    for cell in cells(args)? {
        let mut p = params;
        p.controller = cell.controller;
        match ball_of(&args.ball, &model, &p, &cell)? {
            Ok(ball) => placed.push((Cell { ball, ..cell }, None)),
            Err(reason) => placed.push((cell, Some(reason))),
        }
    }
    let outcomes = run_cells(
        &model, &params, &placed, &variation, args.kicks, args.seed, "study",
    );
    let stats = stats_per_cell(placed.len(), &outcomes);
    let reports: Vec<CellReport> = placed
        .iter()
        .zip(&stats)
        .map(|((cell, refused), stats)| {
            let direction = cell.direction.to_degrees();
            let cell_params = KickParams {
                controller: cell.controller,
                ..params
            };
            let adapted = if refused.is_none() {
                plan_kick(&model, &cell_params, &cell.request()).map_or_else(
                    |_| Vec::new(),
                    |p| {
                        p.adaptations
                            .iter()
                            .filter(|a| a.changes_request())
                            .map(ToString::to_string)
                            .collect()
                    },
                )
            } else {
                Vec::new()
            };
            CellReport {
                foot: cell.foot,
                direction,
                duration: cell.duration,
                speed: cell.speed,
                controller: cell.controller,
                ball: refused.is_none().then_some([cell.ball.x, cell.ball.y]),
                placement_refused: refused.clone(),
                adapted,
                stats: *stats,
                paper: paper(cell.foot, direction, cell.duration, cell.speed),
            }
        })
        .collect();
    let (sensitivity, curvature) = if args.sensitivity {
        let (rows, curvature) = sensitivity(&model, &params, &placed, args, &stats);
        (Some(rows), Some(curvature))
    } else {
        (None, None)
    };
    let report = StudyReport {
        seed: args.seed,
        kicks_per_cell: args.kicks,
        variation,
        sources,
        cells: reports,
        sensitivity,
        curvature,
    };
    if let Some(path) = &args.csv {
        std::fs::write(path, csv(&placed, &outcomes, &model))
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    if let Some(dir) = &args.svg {
        let write = |name: &str, text: String| {
            let path = dir.join(name);
            std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))
        };
        write("fig5.svg", study_svg::fig5(&report, &outcomes))?;
        write(
            "distance.svg",
            study_svg::distance_histogram(&report, &outcomes),
        )?;
        if report.sensitivity.is_some() {
            write("sensitivity.svg", study_svg::sensitivity(&report))?;
        }
    }
    if args.json {
        output::line(&output::json_line(&report)?)?;
    } else {
        output::stdout(&text(&report))?;
    }
    Ok(())
}

/// The sensitivity study: each source alone, none and all (the main run's statistics), and the
/// curvature hypothesis from the ball-only run.
fn sensitivity(
    model: &RobotModel,
    params: &KickParams,
    placed: &[(Cell, Option<String>)],
    args: &StudyArgs,
    all: &[CellStats],
) -> (Vec<SensitivityRow>, Vec<CurvatureRow>) {
    let full = Variation::default();
    let mut rows = Vec::new();
    let mut curvature = Vec::new();
    for (name, sources) in std::iter::once(("none", Vec::new()))
        .chain(Source::ALL.iter().map(|s| (s.name(), vec![*s])))
    {
        let variation = full.only(&sources, params);
        let outcomes = run_cells(
            model, params, placed, &variation, args.kicks, args.seed, name,
        );
        let stats = stats_per_cell(placed.len(), &outcomes);
        if sources == [Source::Ball] {
            for (c, (cell, _)) in placed.iter().enumerate() {
                // The sideways axis: perpendicular to the demanded direction, toward +y at 0°.
                let (s, co) = (cell.direction.sin(), cell.direction.cos());
                let points: Vec<(f64, f64)> = outcomes
                    .iter()
                    .filter(|k| k.cell == c)
                    .filter_map(|k| {
                        let b = k.launch()?;
                        let [dx, dy] = k.draw.ball_offset;
                        Some(((-s * dx + co * dy) * 1e3, b.launch_direction))
                    })
                    .collect();
                let mut p = *params;
                p.controller = cell.controller;
                let radius = contour_radius(model, &p, cell);
                let r = params.planner.ball_radius;
                curvature.push(CurvatureRow {
                    slope: slope(&points),
                    contour_slope: radius
                        .map(|rho| 180.0 / std::f64::consts::PI / ((rho + r) * 1e3)),
                    contour_radius: radius,
                });
            }
        }
        rows.push(SensitivityRow {
            source: name.to_owned(),
            direction_std: stats.iter().map(|s| s.direction_std).collect(),
            distance_std: stats.iter().map(|s| s.distance_std).collect(),
        });
    }
    rows.push(SensitivityRow {
        source: "all".to_owned(),
        direction_std: all.iter().map(|s| s.direction_std).collect(),
        distance_std: all.iter().map(|s| s.distance_std).collect(),
    });
    (rows, curvature)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slope_of_a_line_is_its_slope() {
        let pts: Vec<(f64, f64)> = (0..5)
            .map(|i| (f64::from(i), 2.0 * f64::from(i) + 1.0))
            .collect();
        assert!((slope(&pts).unwrap() - 2.0).abs() < 1e-12);
        assert_eq!(slope(&pts[..2]), None);
    }

    #[test]
    fn the_paper_cells_carry_the_papers_numbers() {
        // Left-foot angles are mirrored: the paper's 83° is −83° in the support-foot frame.
        let p = paper(Foot::Left, -80.0, 0.9, 1.0).unwrap();
        assert_eq!(
            (p.direction_mean, p.direction_std),
            (Some(-83.0), Some(9.0))
        );
        let p = paper(Foot::Right, 80.0, 0.9, 1.0).unwrap();
        assert_eq!(
            (p.direction_mean, p.direction_std),
            (Some(75.0), Some(10.0))
        );
        let p = paper(Foot::Right, 0.0, 0.75, 1.3).unwrap();
        assert_eq!(p.distance_mean, Some(3.95));
        assert!(paper(Foot::Right, 30.0, 0.9, 1.0).is_none());
    }

    #[test]
    fn vary_names_the_sources() {
        assert_eq!(sources(&["all".into()]).unwrap(), Source::ALL.to_vec());
        assert!(sources(&["none".into()]).unwrap().is_empty());
        assert_eq!(
            sources(&["ball".into(), "rolling".into()]).unwrap(),
            vec![Source::Ball, Source::Rolling]
        );
        assert!(sources(&["bal".into()]).is_err());
    }
}
