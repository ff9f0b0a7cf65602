//! # Kick Studio (app)
//!
//! The egui/wgpu app that designs, balances and simulates kicks for the NAO with the `kick-core`
//! engine (Wenk & Röfer, RoboCup 2013), natively and in the browser.
//!
//! - [`design`]: the edited design (request + planner parameters), JSON files and URL fragment;
//! - [`run`]: the seam to the balance simulation: a simulated kick as time series (today a
//!   kinematic preview of the plan);
//! - [`designer`]: the top-view designer (paper Section 2, Fig. 1–2);
//! - [`view3d`], [`robot3d`], [`render3d`]: the 3D view, the robot's primitives from the model,
//!   and the egui-independent wgpu renderer;
//! - [`history`]: undo and redo of design changes; [`ball_search`]: where the ball of a refused
//!   design could be;
//! - [`messages`]: the message list (severity, UI units, proposed values); [`theme`]: text
//!   colours with AA contrast;
//! - [`plots`]: time plots; [`stats`]: measured frame costs; [`platform`]: native/web differences;
//! - [`app`]: the application.
//!
//! SI units inside (m, s, rad); millimetres and degrees only in the UI.

pub mod app;
pub mod ball_search;
pub mod design;
pub mod designer;
pub mod edits;
pub mod history;
pub mod messages;
pub mod platform;
pub mod plots;
pub mod render3d;
pub mod robot3d;
pub mod robustness;
pub mod run;
pub mod stats;
pub mod theme;
pub mod view3d;

pub use app::KickStudio;

/// The window / page title.
pub const TITLE: &str = "Kick Studio";

/// eframe options shared by the native app and the tests: the wgpu renderer without MSAA or a
/// depth buffer in the UI pass (the 3D view renders offscreen with its own).
#[cfg(not(target_arch = "wasm32"))]
#[must_use]
pub fn native_options() -> eframe::NativeOptions {
    eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title(TITLE)
            .with_inner_size([1400.0, 900.0])
            .with_min_inner_size([900.0, 600.0]),
        renderer: eframe::Renderer::Wgpu,
        multisampling: 0,
        depth_buffer: 0,
        ..eframe::NativeOptions::default()
    }
}

/// Starts the app in the canvas `canvas_id` of the page (web entry point, called from `main`).
#[cfg(target_arch = "wasm32")]
pub fn start_web(canvas_id: &'static str) {
    use wasm_bindgen::JsCast as _;
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    wasm_bindgen_futures::spawn_local(async move {
        let show_error = |message: &str| {
            log::error!("kick-studio failed to start: {message}");
            if let Some(document) = web_sys::window().and_then(|w| w.document())
                && let Some(el) = document.get_element_by_id("loading")
            {
                el.set_class_name("error");
                el.set_text_content(Some(&format!(
                    "Kick Studio could not start: {message}. It needs WebGPU or WebGL2."
                )));
            }
        };
        let Some(canvas) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id(canvas_id))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_error(&format!("no canvas #{canvas_id} in the page"));
            return;
        };
        let options = eframe::WebOptions {
            depth_buffer: 0,
            ..eframe::WebOptions::default()
        };
        let result = eframe::WebRunner::new()
            .start(
                canvas,
                options,
                Box::new(|cc| Ok(Box::new(KickStudio::new(cc)))),
            )
            .await;
        match result {
            Ok(()) => {
                if let Some(el) = web_sys::window()
                    .and_then(|w| w.document())
                    .and_then(|d| d.get_element_by_id("loading"))
                {
                    el.remove();
                }
            }
            Err(e) => show_error(&format!("{e:?}")),
        }
    });
}
