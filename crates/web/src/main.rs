//! Kick Studio: native window, or the browser entry point when built for wasm32.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> anyhow::Result<()> {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("info")).init();
    eframe::run_native(
        kick_studio::TITLE,
        kick_studio::native_options(),
        Box::new(|cc| Ok(Box::new(kick_studio::KickStudio::new(cc)))),
    )
    .map_err(|e| anyhow::anyhow!("cannot open the Kick Studio window: {e}"))
}

#[cfg(target_arch = "wasm32")]
fn main() {
    kick_studio::start_web("kick_studio_canvas");
}
