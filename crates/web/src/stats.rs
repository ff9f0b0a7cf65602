//! Measured costs: re-plan, the engine's simulation of a design (spread over frames within the
//! app's budget), and the whole frame on the CPU (UI, designer, scene building, including any
//! re-plan and simulation cycles in that frame).

use web_time::Instant;

/// Exponential moving average weight of a new measurement.
const EMA: f64 = 0.1;

/// Timing of the last frames, milliseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameStats {
    /// Last re-plan, ms.
    pub plan_ms: f64,
    /// Engine time of the last finished simulation (all controllers, all its frames), ms.
    pub simulate_ms: f64,
    /// Frames the last finished simulation was spread over.
    pub simulate_frames: u32,
    /// Cycles of the last finished simulation (all controllers).
    pub simulate_cycles: usize,
    /// Last frame, ms.
    pub frame_ms: f64,
    /// Moving average of frames, ms.
    pub frame_avg_ms: f64,
    /// Largest frame since the last edit burst began, ms.
    pub frame_max_ms: f64,
    /// Frames measured.
    pub frames: u64,
    /// Re-plans done.
    pub replans: u64,
    /// Interval between the starts of the last two frames, ms (includes GPU and idle time).
    pub interval_ms: f64,
    /// The last frame that re-planned and re-simulated, ms (CPU, whole frame).
    pub edit_frame_ms: f64,
    /// Engine time (plan and simulation slice) of that frame, ms.
    pub edit_engine_ms: f64,
    /// Whether the last ended frame re-planned.
    pub last_frame_replanned: bool,
    /// Engine time (plan and simulation slice) of the last frame, ms.
    pub engine_ms: f64,
    /// The rest of the last frame (UI, designer, scene, plots), ms.
    pub ui_ms: f64,
    /// Moving average of [`FrameStats::ui_ms`], ms.
    pub ui_avg_ms: f64,
    engine_this_frame: f64,
    replanned: bool,
    started: Option<Instant>,
    previous_start: Option<Instant>,
}

impl FrameStats {
    /// Marks the start of a frame.
    pub fn begin_frame(&mut self) {
        let now = Instant::now();
        if let Some(prev) = self.previous_start {
            self.interval_ms = (now - prev).as_secs_f64() * 1e3;
        }
        self.previous_start = Some(now);
        self.started = Some(now);
    }

    /// Marks the end of a frame.
    pub fn end_frame(&mut self) {
        if let Some(start) = self.started.take() {
            let ms = start.elapsed().as_secs_f64() * 1e3;
            self.frame_ms = ms;
            self.frame_avg_ms = if self.frames == 0 {
                ms
            } else {
                self.frame_avg_ms + EMA * (ms - self.frame_avg_ms)
            };
            self.frame_max_ms = self.frame_max_ms.max(ms);
            self.engine_ms = self.engine_this_frame;
            self.ui_ms = (ms - self.engine_ms).max(0.0);
            if self.replanned {
                self.edit_engine_ms = self.engine_ms;
            }
            self.ui_avg_ms = if self.frames == 0 {
                self.ui_ms
            } else {
                self.ui_avg_ms + EMA * (self.ui_ms - self.ui_avg_ms)
            };
            self.engine_this_frame = 0.0;
            self.frames += 1;
            self.last_frame_replanned = self.replanned;
            if self.replanned {
                self.edit_frame_ms = ms;
                self.replanned = false;
            }
        }
    }

    /// Adds engine time (re-plan, simulation slice) spent in this frame, ms.
    pub fn record_engine_time(&mut self, ms: f64) {
        self.engine_this_frame += ms;
    }

    /// Records a re-plan.
    pub fn record_replan(&mut self, plan_ms: f64) {
        self.plan_ms = plan_ms;
        self.replans += 1;
        self.replanned = true;
    }

    /// Records a finished simulation: its engine time, the frames and the cycles it took.
    pub fn record_simulation(&mut self, ms: f64, frames: u32, cycles: usize) {
        self.simulate_ms = ms;
        self.simulate_frames = frames;
        self.simulate_cycles = cycles;
    }

    /// The one-line summary shown on screen.
    #[must_use]
    pub fn line(&self) -> String {
        format!(
            "re-plan {:.3} ms · simulation {:.1} ms over {} frames ({} cycles) · frame with re-plan {:.2} ms · frame (CPU) {:.2} ms = engine {:.2} + UI {:.2} (avg {:.2}, max {:.2}) · frame interval {:.1} ms · {} re-plans",
            self.plan_ms,
            self.simulate_ms,
            self.simulate_frames,
            self.simulate_cycles,
            self.edit_frame_ms,
            self.frame_ms,
            self.engine_ms,
            self.ui_ms,
            self.frame_avg_ms,
            self.frame_max_ms,
            self.interval_ms,
            self.replans
        )
    }

    /// Named values, for the browser test.
    #[must_use]
    pub fn fields(&self) -> [(&'static str, f64); 14] {
        [
            ("editEngineMs", self.edit_engine_ms),
            ("engineMs", self.engine_ms),
            ("uiMs", self.ui_ms),
            ("simulateFrames", f64::from(self.simulate_frames)),
            ("simulateCycles", self.simulate_cycles as f64),
            ("editFrameMs", self.edit_frame_ms),
            ("intervalMs", self.interval_ms),
            ("planMs", self.plan_ms),
            ("simulateMs", self.simulate_ms),
            ("frameMs", self.frame_ms),
            ("frameAvgMs", self.frame_avg_ms),
            ("frameMaxMs", self.frame_max_ms),
            ("frames", self.frames as f64),
            ("replans", self.replans as f64),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_frame_splits_into_engine_and_ui_time() {
        let mut stats = FrameStats::default();
        stats.begin_frame();
        stats.record_engine_time(1.5);
        stats.record_engine_time(0.5);
        stats.record_replan(0.1);
        std::thread::sleep(std::time::Duration::from_millis(3));
        stats.end_frame();
        assert!((stats.engine_ms - 2.0).abs() < 1e-12);
        assert!(stats.frame_ms >= 3.0);
        assert!((stats.engine_ms + stats.ui_ms - stats.frame_ms).abs() < 1e-9);
        assert!((stats.ui_avg_ms - stats.ui_ms).abs() < 1e-12);
        assert!(stats.last_frame_replanned);
        assert!((stats.edit_frame_ms - stats.frame_ms).abs() < 1e-12);
        // The next frame starts with no engine time.
        stats.begin_frame();
        stats.end_frame();
        assert!(stats.engine_ms.abs() < 1e-12);
        assert!(!stats.last_frame_replanned);
        assert!(stats.line().contains("engine"));
        assert_eq!(stats.fields().len(), 14);
        assert!((stats.edit_engine_ms - 2.0).abs() < 1e-12);
    }
}
