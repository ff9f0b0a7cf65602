//! The 3D view: the robot of the current animation sample, the ball, the planned kick-foot
//! trajectory, the ZMP and COM ground tracks and the support polygon, on a ground grid; orbit
//! (drag), pan (right/middle drag or shift-drag) and zoom (scroll). Drawn by [`crate::render3d`]
//! through an `egui_wgpu` paint callback. The world frame is the support-foot frame.

use crate::render3d::mesh::MeshData;
use crate::render3d::{Instance, MeshId, Renderer, Scene};
use crate::robot3d::{LinkKind, link_meshes, mat4, vec3};
use crate::run::{RunSample, SimulatedKick};
use eframe::egui_wgpu;
use egui::{Color32, Rect, Vec2};
use glam::{Mat4, Vec3};
use kick_core::robot::{KinematicsData, RobotModel, forward_kinematics};
use kick_core::{Foot, KickPlan};

/// An orbiting camera around a target point.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OrbitCamera {
    /// Azimuth from +x towards +y, rad.
    pub yaw: f32,
    /// Elevation above the ground plane, rad.
    pub pitch: f32,
    /// Distance from the target, m.
    pub distance: f32,
    /// The point looked at (support-foot frame), m.
    pub target: [f32; 3],
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            yaw: -0.8,
            pitch: 0.38,
            distance: 1.05,
            target: [0.05, -0.03, 0.16],
        }
    }
}

/// A named camera direction of the 3D view.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraPreset {
    /// The default three-quarter view from the front right.
    ThreeQuarter,
    /// From the front (+x), looking back at the robot's face.
    Front,
    /// From the kick side.
    Side,
    /// From above.
    Top,
}

impl CameraPreset {
    /// Every preset, in UI order.
    pub const ALL: [Self; 4] = [Self::ThreeQuarter, Self::Front, Self::Side, Self::Top];

    /// The button label.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::ThreeQuarter => "3/4",
            Self::Front => "front",
            Self::Side => "side",
            Self::Top => "top",
        }
    }
}

impl OrbitCamera {
    /// Vertical field of view, rad.
    pub const FOV: f32 = 0.75;

    /// The camera of `preset` for a kick with the `kick` foot (the side view looks from the kick
    /// side), around the default target and distance.
    #[must_use]
    pub fn preset(preset: CameraPreset, kick: Foot) -> Self {
        let side = match kick {
            Foot::Right => -1.0,
            Foot::Left => 1.0,
        };
        let (yaw, pitch) = match preset {
            CameraPreset::ThreeQuarter => (0.8 * side, 0.38),
            CameraPreset::Front => (0.0, 0.12),
            CameraPreset::Side => (side * std::f32::consts::FRAC_PI_2, 0.12),
            CameraPreset::Top => (side * 0.05, 1.5),
        };
        Self {
            yaw,
            pitch,
            ..Self::default()
        }
    }

    /// Camera position.
    #[must_use]
    pub fn eye(&self) -> Vec3 {
        let dir = Vec3::new(
            self.pitch.cos() * self.yaw.cos(),
            self.pitch.cos() * self.yaw.sin(),
            self.pitch.sin(),
        );
        Vec3::from_array(self.target) + dir * self.distance
    }

    /// Clip from world for an `aspect` (width / height) viewport.
    #[must_use]
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        let view = Mat4::look_at_rh(self.eye(), Vec3::from_array(self.target), Vec3::Z);
        let proj = Mat4::perspective_rh(Self::FOV, aspect.max(1e-3), 0.01, 20.0);
        proj * view
    }

    /// Applies orbit / pan / zoom from the pointer.
    pub fn handle(&mut self, ui: &egui::Ui, response: &egui::Response) {
        let delta = response.drag_delta();
        let pan = response.dragged_by(egui::PointerButton::Secondary)
            || response.dragged_by(egui::PointerButton::Middle)
            || (response.dragged_by(egui::PointerButton::Primary)
                && ui.input(|i| i.modifiers.shift));
        if pan {
            let right = Vec3::new(-self.yaw.sin(), self.yaw.cos(), 0.0);
            let forward = Vec3::new(self.yaw.cos(), self.yaw.sin(), 0.0);
            let up = Vec3::Z * self.pitch.cos() - forward * self.pitch.sin();
            let scale = self.distance * 0.0025;
            let target = Vec3::from_array(self.target) + (right * delta.x + up * delta.y) * scale;
            self.target = target.to_array();
        } else if response.dragged_by(egui::PointerButton::Primary) {
            self.yaw -= delta.x * 0.01;
            self.pitch = (self.pitch + delta.y * 0.01).clamp(-0.2, 1.5);
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.distance = (self.distance * (-scroll * 0.002).exp()).clamp(0.15, 5.0);
            }
        }
    }
}

/// Which overlays the 3D view draws.
#[allow(clippy::struct_excessive_bools)] // independent toggles
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Overlays {
    /// The planned kick-foot trajectory and its reference points.
    pub trajectory: bool,
    /// ZMP and COM ground tracks and their current points.
    pub zmp_com: bool,
    /// The support polygon on the ground.
    pub support_polygon: bool,
    /// The ground grid.
    pub grid: bool,
}

impl Default for Overlays {
    fn default() -> Self {
        Self {
            trajectory: true,
            zmp_com: true,
            support_polygon: true,
            grid: true,
        }
    }
}

/// What one frame of the 3D view shows.
pub struct SceneInput<'a> {
    /// The robot.
    pub model: &'a RobotModel,
    /// The plan, if the request is feasible.
    pub plan: Option<&'a KickPlan>,
    /// The ball centre on the ground and its radius, m (support-foot frame).
    pub ball: (nalgebra::Vector2<f64>, f64),
    /// The series being animated.
    pub run: Option<&'a SimulatedKick>,
    /// The sample shown.
    pub sample: Option<&'a RunSample>,
    /// The support foot.
    pub support: Foot,
    /// Support polygon of the support foot (its sole frame = world).
    pub support_polygon: &'a [nalgebra::Vector2<f64>],
    /// With "overlay both controllers": the other controller's series and its sample at the
    /// time shown, drawn dashed (its COM, ZMP or CoP, and the ball's path).
    pub other: Option<(&'a SimulatedKick, Option<&'a RunSample>)>,
}

/// The 3D view's GPU handles and camera.
pub struct View3d {
    links: Vec<(usize, LinkKind, MeshId)>,
    ball: MeshId,
    marker: MeshId,
    ground: MeshId,
    /// The camera.
    pub camera: OrbitCamera,
    /// Overlay toggles.
    pub overlays: Overlays,
    data: KinematicsData,
}

/// sRGB colour with alpha from a Color32.
fn rgba(c: Color32) -> [f32; 4] {
    let [r, g, b, a] = c.to_srgba_unmultiplied();
    [r, g, b, a].map(|v| f32::from(v) / 255.0)
}

/// Colours shared with the designer.
pub mod palette {
    use egui::Color32;
    /// The support foot.
    pub const SUPPORT: Color32 = Color32::from_rgb(70, 160, 110);
    /// The kick foot.
    pub const KICK: Color32 = Color32::from_rgb(225, 130, 50);
    /// The reachable trajectory.
    pub const TRAJECTORY: Color32 = Color32::from_rgb(60, 120, 230);
    /// Unreachable parts.
    pub const UNREACHABLE: Color32 = Color32::from_rgb(220, 40, 40);
    /// de Boor points and their polygon.
    pub const DE_BOOR: Color32 = Color32::from_rgb(200, 60, 160);
    /// The ball.
    pub const BALL: Color32 = Color32::from_rgb(240, 240, 235);
    /// The ZMP.
    pub const ZMP: Color32 = Color32::from_rgb(230, 60, 60);
    /// The cart-table ZMP.
    pub const ZMP_CART_TABLE: Color32 = Color32::from_rgb(240, 170, 30);
    /// The COM.
    pub const COM: Color32 = Color32::from_rgb(40, 90, 220);
    /// The measured centre of pressure (physics plant).
    pub const COP: Color32 = Color32::from_rgb(20, 150, 140);
    /// The ball's path and rest (physics plant).
    pub const BALL_PATH: Color32 = Color32::from_rgb(250, 250, 120);
    /// Where the kick foot first touched the ball.
    pub const CONTACT: Color32 = Color32::from_rgb(250, 60, 200);
    /// The ball's launch direction (physics plant).
    pub const LAUNCH: Color32 = Color32::from_rgb(30, 160, 150);
    /// The launch the plan predicts (impulse model), before any simulation.
    pub const PREDICTED: Color32 = Color32::from_rgb(120, 90, 200);
    /// A robustness study's balls at rest.
    pub const STUDY: Color32 = Color32::from_rgb(31, 95, 168);
    /// A directly edited reference point, and the handles that edit (the direction handle's
    /// yellow).
    pub const EDITED: Color32 = Color32::from_rgb(250, 200, 40);
    /// [`EDITED`] for text on a light background (4.5:1 against the light designer).
    pub const EDITED_ON_LIGHT: Color32 = Color32::from_rgb(140, 95, 0);
}

impl View3d {
    /// Creates the renderer in `render_state`'s callback resources and uploads the robot meshes.
    #[must_use]
    pub fn new(render_state: &egui_wgpu::RenderState, model: &RobotModel) -> Self {
        let device = &render_state.device;
        let samples = Renderer::supported_samples(&render_state.adapter);
        let mut renderer = Renderer::new(device, render_state.target_format, samples);
        let links = link_meshes(model)
            .into_iter()
            .map(|l| (l.link, l.kind, renderer.add_mesh(device, &l.mesh)))
            .collect();
        let ball = renderer.add_mesh(device, &MeshData::sphere(Vec3::ZERO, 1.0, 24));
        let marker = renderer.add_mesh(device, &MeshData::sphere(Vec3::ZERO, 1.0, 10));
        let ground = renderer.add_mesh(
            device,
            // Large enough for the ball's roll (a few metres) on the physics plant.
            &MeshData::cuboid(Vec3::new(1.0, 0.0, -0.003), Vec3::new(3.0, 2.5, 0.003)),
        );
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(renderer);
        Self {
            links,
            ball,
            marker,
            ground,
            camera: OrbitCamera::default(),
            overlays: Overlays::default(),
            data: KinematicsData::new(),
        }
    }

    /// Builds the scene for `input` at `aspect` (width / height).
    #[must_use]
    pub fn scene(&mut self, input: &SceneInput<'_>, aspect: f32, dark: bool) -> Scene {
        let mut scene = Scene {
            clip_from_world: self.camera.clip_from_world(aspect),
            eye: self.camera.eye(),
            light_dir: Vec3::new(0.4, 0.25, 0.9).normalize(),
            clear: if dark {
                [0.10, 0.11, 0.13, 1.0]
            } else {
                [0.80, 0.84, 0.88, 1.0]
            },
            ..Scene::default()
        };
        scene.instances.push(Instance {
            mesh: self.ground,
            world_from_mesh: Mat4::IDENTITY,
            colour: if dark {
                [0.22, 0.30, 0.22, 1.0]
            } else {
                [0.45, 0.62, 0.42, 1.0]
            },
        });
        if self.overlays.grid {
            let c = [1.0, 1.0, 1.0, 0.25];
            for k in -12i16..=12 {
                let v = f32::from(k) * 0.05;
                scene.line(Vec3::new(v, -0.6, 0.0005), Vec3::new(v, 0.6, 0.0005), c);
                scene.line(Vec3::new(-0.6, v, 0.0005), Vec3::new(0.6, v, 0.0005), c);
            }
            // Axes of the support-foot frame.
            scene.line(Vec3::ZERO, Vec3::X * 0.1, [0.9, 0.2, 0.2, 1.0]);
            scene.line(Vec3::ZERO, Vec3::Y * 0.1, [0.2, 0.8, 0.2, 1.0]);
            scene.line(Vec3::ZERO, Vec3::Z * 0.1, [0.2, 0.3, 0.9, 1.0]);
        }
        if let Some(sample) = input.sample {
            forward_kinematics(input.model, &sample.q, &mut self.data);
            // On the physics plant the robot stands where the physics has it (the support foot
            // may have slipped, tilted or fallen); otherwise on its support sole at the origin.
            let support_from_torso = sample.world.map_or_else(
                || self.data.support_from_torso(input.model, input.support),
                |w| w.torso,
            );
            for (link, kind, mesh) in &self.links {
                let pose = support_from_torso * self.data.torso_from_link[*link];
                let kick_side = input.support.other();
                let colour = match kind {
                    LinkKind::Torso | LinkKind::Head => Color32::from_rgb(235, 235, 238),
                    LinkKind::LeftFoot | LinkKind::RightFoot => {
                        let foot = if *kind == LinkKind::LeftFoot {
                            Foot::Left
                        } else {
                            Foot::Right
                        };
                        if foot == kick_side {
                            palette::KICK
                        } else {
                            palette::SUPPORT
                        }
                    }
                    // NAO: white shells on legs and arms, grey accents, dark eyes.
                    LinkKind::LeftLeg | LinkKind::RightLeg => Color32::from_rgb(228, 229, 233),
                    LinkKind::Other => Color32::from_rgb(215, 217, 222),
                    LinkKind::Accent => Color32::from_rgb(105, 110, 120),
                    LinkKind::Eyes => Color32::from_rgb(40, 70, 120),
                };
                scene.instances.push(Instance {
                    mesh: *mesh,
                    world_from_mesh: mat4(&pose),
                    colour: rgba(colour),
                });
            }
        }
        // The ball: where the physics has it, or at rest at the request's position.
        let (ball, radius) = input.ball;
        let centre = input
            .sample
            .and_then(|s| s.world)
            .map_or(nalgebra::Vector3::new(ball.x, ball.y, radius), |w| w.ball);
        #[allow(clippy::cast_possible_truncation)]
        let r = radius as f32;
        scene.instances.push(Instance {
            mesh: self.ball,
            world_from_mesh: Mat4::from_scale_rotation_translation(
                Vec3::splat(r),
                glam::Quat::IDENTITY,
                vec3(&centre),
            ),
            colour: rgba(palette::BALL),
        });
        if let Some(run) = input.run {
            self.ball_path(&mut scene, run);
        }
        if self.overlays.support_polygon && input.support_polygon.len() >= 3 {
            let p: Vec<Vec3> = input
                .support_polygon
                .iter()
                .map(|v| vec3(&nalgebra::Vector3::new(v.x, v.y, 0.001)))
                .collect();
            let fill = rgba(palette::SUPPORT.gamma_multiply(0.5));
            for k in 1..p.len() - 1 {
                scene.triangle(p[0], p[k], p[k + 1], fill);
            }
            let mut closed = p.clone();
            closed.push(p[0]);
            scene.polyline(&closed, rgba(palette::SUPPORT));
        }
        if self.overlays.trajectory
            && let Some(plan) = input.plan
        {
            self.trajectory(&mut scene, plan);
        }
        if self.overlays.zmp_com
            && let Some(run) = input.run
        {
            let at = |f: &dyn Fn(&RunSample) -> Vec3| run.samples.iter().map(f).collect::<Vec<_>>();
            let lift = |v: nalgebra::Vector2<f64>| vec3(&nalgebra::Vector3::new(v.x, v.y, 0.002));
            // On the physics plant the measured centre of pressure replaces the ZMP of the
            // welded-sole model (see the plots).
            let welded = run.physics.is_none();
            if welded {
                scene.polyline(&at(&|s| lift(s.zmp)), rgba(palette::ZMP));
                scene.polyline(
                    &at(&|s| lift(s.zmp_cart_table)),
                    rgba(palette::ZMP_CART_TABLE),
                );
            }
            scene.polyline(
                &at(&|s| vec3(&s.com)),
                rgba(palette::COM.gamma_multiply(0.7)),
            );
            let cop = cop_path(run);
            if cop.len() >= 2 {
                scene.polyline(&cop, rgba(palette::COP));
            }
            if let Some(c) = input.sample.and_then(|s| s.world).and_then(|w| w.cop) {
                self.marker_at(&mut scene, lift(c), 0.007, palette::COP);
            }
            if let Some(s) = input.sample {
                if welded && s.zmp.iter().all(|v| v.is_finite()) {
                    self.marker_at(&mut scene, lift(s.zmp), 0.007, palette::ZMP);
                }
                if welded {
                    self.marker_at(
                        &mut scene,
                        lift(s.zmp_cart_table),
                        0.006,
                        palette::ZMP_CART_TABLE,
                    );
                }
                let com = vec3(&s.com);
                self.marker_at(&mut scene, com, 0.009, palette::COM);
                let foot_of_com = Vec3::new(com.x, com.y, 0.002);
                scene.line(com, foot_of_com, rgba(palette::COM));
                self.marker_at(&mut scene, foot_of_com, 0.005, palette::COM);
            }
        }
        if let Some((other, sample)) = input.other {
            self.other_run(&mut scene, other, sample);
        }
        scene
    }

    /// The overlay's other controller, dashed: its COM path and COM at the time shown, its
    /// ZMP (servo plant) or measured CoP (physics plant), and the ball's path and rest.
    fn other_run(&self, scene: &mut Scene, run: &SimulatedKick, sample: Option<&RunSample>) {
        const DASH: f32 = 0.006;
        let lift = |v: nalgebra::Vector2<f64>| vec3(&nalgebra::Vector3::new(v.x, v.y, 0.002));
        if self.overlays.zmp_com {
            let com: Vec<Vec3> = run.samples.iter().map(|s| vec3(&s.com)).collect();
            scene.dashed_polyline(&com, DASH, rgba(palette::COM.gamma_multiply(0.7)));
            if run.physics.is_none() {
                let zmp: Vec<Vec3> = run.samples.iter().map(|s| lift(s.zmp)).collect();
                scene.dashed_polyline(&zmp, DASH, rgba(palette::ZMP));
            } else {
                scene.dashed_polyline(&cop_path(run), DASH, rgba(palette::COP));
            }
            if let Some(s) = sample {
                self.marker_at(scene, vec3(&s.com), 0.006, palette::COM.gamma_multiply(0.6));
            }
        }
        if run.ball_path.len() >= 2 {
            let path: Vec<Vec3> = run
                .ball_path
                .iter()
                .map(|v| vec3(&nalgebra::Vector3::new(v.x, v.y, 0.002)))
                .collect();
            scene.dashed_polyline(&path, 2.0 * DASH, rgba(palette::BALL_PATH));
            if let Some(rest) = path.last() {
                self.marker_at(scene, *rest, 0.009, palette::BALL_PATH.gamma_multiply(0.6));
            }
        }
    }

    /// The ball's path on the physics plant (on the ground, to its rest), the ball where the kick
    /// foot first touched it, and its rest.
    fn ball_path(&self, scene: &mut Scene, run: &SimulatedKick) {
        if run.ball_path.len() < 2 {
            return;
        }
        let ground = |v: &nalgebra::Vector3<f64>| vec3(&nalgebra::Vector3::new(v.x, v.y, 0.002));
        let path: Vec<Vec3> = run.ball_path.iter().map(ground).collect();
        scene.polyline(&path, rgba(palette::BALL_PATH));
        if let Some(rest) = run.ball_path.last() {
            self.marker_at(scene, ground(rest), 0.012, palette::BALL_PATH);
        }
        if let Some(contact) = run.physics.and_then(|p| p.ball).map(|b| b.contact_time)
            && let Some(at) = run.sample_at(contact).and_then(|s| s.world)
        {
            self.marker_at(scene, vec3(&at.ball), 0.008, palette::CONTACT);
        }
    }

    fn marker_at(&self, scene: &mut Scene, at: Vec3, radius: f32, colour: Color32) {
        scene.instances.push(Instance {
            mesh: self.marker,
            world_from_mesh: Mat4::from_scale_rotation_translation(
                Vec3::splat(radius),
                glam::Quat::IDENTITY,
                at,
            ),
            colour: rgba(colour),
        });
    }

    fn trajectory(&self, scene: &mut Scene, plan: &KickPlan) {
        let unreachable = plan.unreachable_intervals();
        let n = 200u16;
        let total = plan.duration();
        let mut prev: Option<Vec3> = None;
        for k in 0..=n {
            let t = total * f64::from(k) / f64::from(n);
            let p = vec3(&plan.evaluate(t).position);
            if let Some(q) = prev {
                let bad = unreachable.iter().any(|(a, b)| t >= *a && t <= *b);
                let colour = if bad {
                    palette::UNREACHABLE
                } else {
                    palette::TRAJECTORY
                };
                scene.line(q, p, rgba(colour));
                // Drop line to the ground every 10th sample, to read the height.
                if k % 10 == 0 {
                    scene.line(p, Vec3::new(p.x, p.y, 0.0), [0.3, 0.45, 0.9, 0.35]);
                }
            }
            prev = Some(p);
        }
        for r in &plan.reference_points {
            self.marker_at(scene, vec3(r), 0.004, palette::TRAJECTORY);
        }
    }

    /// Shows the view in `ui`, filling the available space.
    pub fn ui(&mut self, ui: &mut egui::Ui, input: &SceneInput<'_>) -> egui::Response {
        // A fixed id, so that an orbit survives a message appearing above.
        let (rect, response) = crate::designer::canvas(ui, Vec2::new(64.0, 64.0), "3D view");
        self.camera.handle(ui, &response);
        let scene = self.scene(input, rect.width() / rect.height(), ui.visuals().dark_mode);
        ui.painter().add(egui_wgpu::Callback::new_paint_callback(
            rect,
            SceneCallback { scene, rect },
        ));
        self.legend(ui, rect, input);
        response
    }

    /// What the markers and lines of the scene are, for the legend.
    #[must_use]
    pub fn legend_entries(&self, input: &SceneInput<'_>) -> Vec<(Color32, String)> {
        let mut out: Vec<(Color32, String)> = vec![
            (palette::KICK, "kick foot".to_owned()),
            (palette::SUPPORT, "support foot".to_owned()),
        ];
        if self.overlays.trajectory && input.plan.is_some() {
            out.push((palette::TRAJECTORY, "planned foot path, r0…r5".to_owned()));
        }
        if let Some(run) = input.run.filter(|_| self.overlays.zmp_com) {
            out.push((palette::COM, "COM and its ground point".to_owned()));
            if run.physics.is_some() {
                out.push((palette::COP, "CoP (measured)".to_owned()));
            } else {
                out.push((palette::ZMP, "ZMP".to_owned()));
                out.push((palette::ZMP_CART_TABLE, "cart-table ZMP".to_owned()));
            }
        }
        if input.run.is_some_and(|r| r.ball_path.len() >= 2) {
            out.push((palette::BALL_PATH, "ball path, rest".to_owned()));
            out.push((palette::CONTACT, "ball at contact".to_owned()));
        }
        if let Some((other, _)) = input.other {
            out.push((
                Color32::from_gray(140),
                format!("dashed: {}", other.source.short_label()),
            ));
        }
        out
    }

    /// The legend of the scene's markers, at the bottom left of `rect`. In a small view (where
    /// it would cover more than a third of the robot's height) only a "legend" tab shows, and
    /// the legend opens while the pointer is over it.
    fn legend(&self, ui: &egui::Ui, rect: Rect, input: &SceneInput<'_>) {
        let entries = self.legend_entries(input);
        let font = egui::FontId::proportional(11.0);
        let line = 15.0;
        #[allow(clippy::cast_precision_loss, reason = "a few entries")]
        let height = entries.len() as f32 * line + 8.0;
        let width = 170.0;
        let area = Rect::from_min_size(
            rect.left_bottom() + egui::vec2(6.0, -height - 6.0),
            egui::vec2(width, height),
        );
        let painter = ui.painter_at(rect);
        let dark = ui.visuals().dark_mode;
        if height > rect.height() / 3.0 {
            let tab = Rect::from_min_size(
                rect.left_bottom() + egui::vec2(6.0, -26.0),
                egui::vec2(64.0, 20.0),
            );
            let open = ui
                .ctx()
                .pointer_hover_pos()
                .is_some_and(|p| tab.contains(p) || (area.contains(p) && rect.contains(p)));
            if !open {
                painter.rect_filled(tab, 4.0, legend_backdrop(dark));
                painter.text(
                    tab.center(),
                    egui::Align2::CENTER_CENTER,
                    "legend",
                    font,
                    if dark {
                        Color32::from_gray(225)
                    } else {
                        Color32::from_gray(25)
                    },
                );
                return;
            }
        }
        painter.rect_filled(area, 4.0, legend_backdrop(dark));
        let text = if dark {
            Color32::from_gray(225)
        } else {
            Color32::from_gray(25)
        };
        for (k, (colour, label)) in entries.iter().enumerate() {
            #[allow(clippy::cast_precision_loss, reason = "a few entries")]
            let y = area.top() + 4.0 + line * (k as f32 + 0.5);
            painter.circle_filled(egui::pos2(area.left() + 10.0, y), 4.5, *colour);
            painter.text(
                egui::pos2(area.left() + 20.0, y),
                egui::Align2::LEFT_CENTER,
                label,
                font.clone(),
                text,
            );
        }
    }
}

/// The measured centre of pressure's path of a physics run, 2 mm above the ground (empty on the
/// servo plant).
fn cop_path(run: &SimulatedKick) -> Vec<Vec3> {
    run.samples
        .iter()
        .filter_map(|s| s.world.and_then(|w| w.cop))
        .map(|c| vec3(&nalgebra::Vector3::new(c.x, c.y, 0.002)))
        .collect()
}

/// The backdrop of the 3D legend and its tab.
fn legend_backdrop(dark: bool) -> Color32 {
    if dark {
        Color32::from_black_alpha(150)
    } else {
        Color32::from_white_alpha(190)
    }
}

/// The paint callback carrying one frame's scene to the renderer.
struct SceneCallback {
    scene: Scene,
    rect: Rect,
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(renderer) = resources.get_mut::<Renderer>() {
            let ppp = screen.pixels_per_point;
            // Pixel sizes of an on-screen rectangle: small positive values.
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let size = [
                (self.rect.width() * ppp).round().max(1.0) as u32,
                (self.rect.height() * ppp).round().max(1.0) as u32,
            ];
            renderer.prepare(device, queue, encoder, &self.scene, size);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(renderer) = resources.get::<Renderer>() {
            renderer.paint(render_pass);
        }
    }
}
