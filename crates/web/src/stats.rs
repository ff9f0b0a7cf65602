//! Measured per-frame costs: re-plan, re-simulate, and the whole frame on the CPU (UI, designer,
//! scene building, including any re-plan and re-simulation in that frame).

use web_time::Instant;

/// Exponential moving average weight of a new measurement.
const EMA: f64 = 0.1;

/// Timing of the last frames, milliseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameStats {
    /// Last re-plan, ms.
    pub plan_ms: f64,
    /// Last re-simulation, ms.
    pub simulate_ms: f64,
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
    /// Whether the last ended frame re-planned.
    pub last_frame_replanned: bool,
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
            self.frames += 1;
            self.last_frame_replanned = self.replanned;
            if self.replanned {
                self.edit_frame_ms = ms;
                self.replanned = false;
            }
        }
    }

    /// Records a re-plan and re-simulation.
    pub fn record_replan(&mut self, plan_ms: f64, simulate_ms: f64) {
        self.plan_ms = plan_ms;
        self.simulate_ms = simulate_ms;
        self.replans += 1;
        self.replanned = true;
    }

    /// The one-line summary shown on screen.
    #[must_use]
    pub fn line(&self) -> String {
        format!(
            "re-plan {:.3} ms · re-simulate {:.3} ms · frame with re-plan {:.2} ms · frame (CPU) {:.2} ms (avg {:.2}, max {:.2}) · frame interval {:.1} ms · {} re-plans",
            self.plan_ms,
            self.simulate_ms,
            self.edit_frame_ms,
            self.frame_ms,
            self.frame_avg_ms,
            self.frame_max_ms,
            self.interval_ms,
            self.replans
        )
    }

    /// Named values, for the browser test.
    #[must_use]
    pub fn fields(&self) -> [(&'static str, f64); 9] {
        [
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
