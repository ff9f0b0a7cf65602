// Real-browser test of the Kick Studio web build: headless Chromium (system /usr/bin/chromium)
// through playwright-core. Usage: node smoke.mjs http://127.0.0.1:8765/ [screenshot-dir]
//
// Checks: the page loads, the app logs that it started, no console errors, the canvas is not
// blank, the default kick's physics run in wasm is bit-identical to the native one (its digest
// equals `kick simulate --digest`, passed as the third argument), dragging the ball changes the
// design (seen in the URL fragment), File > Export design downloads it as JSON, a malformed file
// is refused on import and a valid one applied; prints the per-frame costs measured while
// dragging and the time of the whole physics run in wasm; r1 and the kick plane are dragged
// (direct edits, in the URL and the plan) and both taken back with Ctrl+Z; a link pasted into the
// open tab opens at once. Exits non-zero on any failure.

import { chromium } from "playwright-core";
import { inflateSync } from "node:zlib";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";

const url = process.argv[2] ?? "http://127.0.0.1:8765/";
const outDir = process.argv[3] ?? new URL("./out/", import.meta.url).pathname;
const nativeDigest = process.argv[4] ?? "";
const STARTED = "kick-studio: app started";
const WIDTH = 1400;
const HEIGHT = 900;

// Flags from reference/toolchain.md §3: WebGL2 on ANGLE/SwiftShader renders headless.
const ARGS = [
  "--no-sandbox",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
];

const failures = [];
let passed = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (ok) passed += 1;
  else failures.push(what);
}

// The number of distinct colours of a PNG (8-bit RGB/RGBA, non-interlaced, as Chromium writes).
function distinctColours(png) {
  let offset = 8;
  let width = 0, height = 0, colourType = 0;
  const idat = [];
  while (offset < png.length) {
    const length = png.readUInt32BE(offset);
    const type = png.toString("ascii", offset + 4, offset + 8);
    const data = png.subarray(offset + 8, offset + 8 + length);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error("unsupported PNG");
      colourType = data[9];
    } else if (type === "IDAT") {
      idat.push(data);
    }
    offset += 12 + length;
  }
  const channels = colourType === 6 ? 4 : colourType === 2 ? 3 : 0;
  if (!channels) throw new Error(`unsupported PNG colour type ${colourType}`);
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const prev = Buffer.alloc(stride);
  const line = Buffer.alloc(stride);
  const colours = new Set();
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? line[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let v = src[i];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      line[i] = v & 0xff;
    }
    for (let x = 0; x < width; x++) {
      const i = x * channels;
      colours.add((line[i] << 16) | (line[i + 1] << 8) | line[i + 2]);
    }
    line.copy(prev);
  }
  return colours.size;
}

function stats(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const q = (f) => sorted[Math.min(sorted.length - 1, Math.floor(f * sorted.length))];
  const mean = sorted.reduce((s, v) => s + v, 0) / Math.max(1, sorted.length);
  return { n: sorted.length, median: q(0.5), p90: q(0.9), max: sorted[sorted.length - 1], mean };
}

const fmt = (s) =>
  `n=${s.n} median=${s.median?.toFixed(2)} p90=${s.p90?.toFixed(2)} max=${s.max?.toFixed(2)} mean=${s.mean?.toFixed(2)} ms`;

mkdirSync(outDir, { recursive: true });
const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ARGS });
try {
  const page = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT }, deviceScaleFactor: 1 });
  const consoleErrors = [];
  const dragLogs = [];
  let started = false;
  page.on("console", (msg) => {
    const text = msg.text();
    if (text.includes(STARTED)) started = true;
    if (text.includes("kick-studio: drag of")) dragLogs.push(text);
    if (msg.type() === "error") consoleErrors.push(text);
  });
  page.on("pageerror", (e) => consoleErrors.push(`pageerror: ${e.message}`));

  const t0 = Date.now();
  const response = await page.goto(url, { waitUntil: "load" });
  check(response !== null && response.ok(), `page loads (${response?.status()})`);
  for (let i = 0; i < 600 && !started; i++) await page.waitForTimeout(100);
  check(started, `the app logs "${STARTED}" (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
  // Let a few frames render.
  await page.waitForFunction(() => (window.__kickStudio?.frames ?? 0) > 5, null, { timeout: 30000 }).catch(() => {});
  await page.waitForTimeout(500);

  const shot = await page.screenshot({ path: join(outDir, "loaded.png") });
  const colours = distinctColours(shot);
  check(colours > 300, `the canvas is not blank (${colours} distinct colours)`);
  const loadingGone = await page.evaluate(() => document.getElementById("loading") === null);
  check(loadingGone, "the loading message is gone");

  const before = await page.evaluate(() => ({ hash: location.hash, probe: { ...window.__kickStudio } }));
  check(before.hash.includes("ball=170,-100"), `the URL fragment encodes the default design (${before.hash})`);
  const { ballX, ballY } = before.probe;
  // The first design is simulated whole before the first frame: in wasm, the default kick on the
  // physics plant.
  const hex = (v) => (v >>> 0).toString(16).padStart(8, "0");
  const wasmDigest =
    Number.isFinite(before.probe.digestHi) && Number.isFinite(before.probe.digestLo)
      ? hex(before.probe.digestHi) + hex(before.probe.digestLo)
      : "none";
  check(
    nativeDigest !== "" && wasmDigest === nativeDigest,
    `the default kick's physics run in wasm is bit-identical to the native one (digest ${wasmDigest}, native ${nativeDigest || "not given"})`,
  );
  const wasmPhysicsMs = before.probe.simulateMs;
  console.log(`     the whole default physics kick in wasm took ${wasmPhysicsMs?.toFixed(0)} ms (construction, settling, every substep, the ball to rest)`);
  check(Number.isFinite(ballX) && Number.isFinite(ballY), `the app publishes the ball's screen position (${ballX}, ${ballY})`);

  // Drag the ball 40 px left (inwards, where the kick stays feasible) and 25 px up in 40 moves, recording what the app measured each frame
  // and the browser's frame intervals.
  await page.evaluate(() => {
    window.__intervals = [];
    let last = performance.now();
    const tick = (now) => {
      window.__intervals.push(now - last);
      last = now;
      if (!window.__stopTicks) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const frameMs = [], planMs = [], simulateMs = [], editFrameMs = [], appIntervals = [], engineMs = [], uiMs = [], editEngineMs = [];
  await page.mouse.move(ballX, ballY);
  await page.mouse.down();
  const steps = 40;
  // The costs of a re-planning frame are taken only from samples after a new re-plan (the
  // first move may not have been drawn yet: its values would be those of a frame before the
  // drag).
  let replansSeen = await page.evaluate(() => window.__kickStudio.replans);
  for (let k = 1; k <= steps; k++) {
    await page.mouse.move(ballX - (40 * k) / steps, ballY - (25 * k) / steps);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const s = await page.evaluate(() => ({ ...window.__kickStudio }));
    frameMs.push(s.frameMs);
    simulateMs.push(s.simulateMs);
    appIntervals.push(s.intervalMs);
    engineMs.push(s.engineMs);
    uiMs.push(s.uiMs);
    if (s.replans > replansSeen) {
      planMs.push(s.planMs);
      editFrameMs.push(s.editFrameMs);
      editEngineMs.push(s.editEngineMs);
      replansSeen = s.replans;
    }
  }
  await page.mouse.up();
  // The app writes the URL fragment once the button is released (not in every frame of a drag).
  await page
    .waitForFunction((h) => location.hash !== h, before.hash, { timeout: 30000 })
    .catch(() => {});
  await page.waitForTimeout(300);
  const intervals = await page.evaluate(() => {
    window.__stopTicks = true;
    return window.__intervals.slice(1);
  });
  const after = await page.evaluate(() => ({ hash: location.hash, probe: { ...window.__kickStudio } }));
  await page.screenshot({ path: join(outDir, "dragged.png") });

  check(after.hash !== before.hash, `dragging the ball changes the design: ${before.hash} -> ${after.hash}`);
  const m = /ball=(-?[\d.]+),(-?[\d.]+)/.exec(after.hash);
  const bx = m ? Number(m[1]) : NaN, by = m ? Number(m[2]) : NaN;
  // 25 px up = +x, 40 px left = +y, at the designer's scale (mm per px = 1000 / scale).
  const mmPerPx = 1000 / after.probe.designerScale;
  check(
    Math.abs(bx - (170 + 25 * mmPerPx)) < 1.0 && Math.abs(by - (-100 + 40 * mmPerPx)) < 1.0,
    `the ball moved with the pointer: (${bx}, ${by}) mm, expected (${(170 + 25 * mmPerPx).toFixed(1)}, ${(-100 + 40 * mmPerPx).toFixed(1)})`,
  );
  check(after.probe.replans > before.probe.replans, `the app re-planned while dragging (${after.probe.replans - before.probe.replans} re-plans)`);

  // File menu (egui draws it at the top left): export the design as JSON (a download), then
  // import a malformed file (refused, design kept) and a valid one (applied).
  // Software rendering is slow: wait for the app to draw `n` more frames after an input.
  async function nextFrames(n) {
    const start = await page.evaluate(() => window.__kickStudio.frames);
    await page.waitForFunction((f) => window.__kickStudio.frames >= f, start + n, { timeout: 30000 });
  }
  async function openFileMenuItem(y) {
    await page.mouse.click(19, 12);
    await nextFrames(2);
    await page.mouse.click(80, y);
    await nextFrames(2);
  }
  const exported = await (async () => {
    const download = page.waitForEvent("download", { timeout: 30000 });
    await openFileMenuItem(40); // "Export design (JSON)…"
    const d = await download;
    return { name: d.suggestedFilename(), text: readFileSync(await d.path(), "utf8") };
  })().catch((e) => ({ name: "", text: "", error: String(e) }));
  let design = null;
  try {
    design = JSON.parse(exported.text);
  } catch (e) {
    design = null;
  }
  check(
    exported.name === "kick-design.json" && design?.format === "kick-studio-design",
    `File > Export design downloads ${exported.name || "nothing"} (${exported.error ?? design?.format})`,
  );
  const exportedBall = design?.design?.request?.ball;
  check(
    Array.isArray(exportedBall) && Math.abs(exportedBall[0] * 1000 - bx) < 0.05 && Math.abs(exportedBall[1] * 1000 - by) < 0.05,
    `the exported design has the dragged ball (${exportedBall})`,
  );
  async function importFile(name, text) {
    const chooser = page.waitForEvent("filechooser", { timeout: 30000 });
    await openFileMenuItem(62); // "Import design (JSON)…"
    await (await chooser).setFiles({ name, mimeType: "application/json", buffer: Buffer.from(text) });
    await nextFrames(3);
    return page.evaluate(() => location.hash);
  }
  const beforeImport = await page.evaluate(() => location.hash);
  const afterBad = await importFile("broken.json", '{"format": "kick-studio-design", "version": 1, "design": {"request": ').catch((e) => `error: ${e}`);
  check(afterBad === beforeImport, `a malformed design file is refused and the design kept (${afterBad})`);
  if (design) {
    design.design.request.ball = [0.175, -0.045];
    const afterGood = await importFile("good.json", JSON.stringify(design)).catch((e) => `error: ${e}`);
    check(afterGood.includes("ball=175,-45"), `a valid design file is imported (${afterGood})`);
  }
  await page.screenshot({ path: join(outDir, "imported.png") });

  // Direct editing: drag r1 in the top view and the kick plane's handle in the side view; each
  // re-plans and lands in the URL; Ctrl+Z twice takes both back.
  async function dragFromTo(x0, y0, dx, dy, steps = 8) {
    // As a person does: arrive, press, then move (each seen by the app in its own frame).
    await page.mouse.move(x0, y0);
    await nextFrames(2);
    await page.mouse.down();
    await nextFrames(1);
    for (let k = 1; k <= steps; k++) {
      await page.mouse.move(x0 + (dx * k) / steps, y0 + (dy * k) / steps);
      await nextFrames(1);
    }
    await nextFrames(1);
    await page.mouse.up();
    await nextFrames(3);
  }
  async function hashAfter(previous) {
    await page.waitForFunction((h) => location.hash !== h, previous, { timeout: 30000 }).catch(() => {});
    await nextFrames(2);
    return page.evaluate(() => ({ hash: location.hash, probe: { ...window.__kickStudio } }));
  }
  const unedited = await page.evaluate(() => ({ hash: location.hash, probe: { ...window.__kickStudio } }));
  check(
    Number.isFinite(unedited.probe.r1X) && Number.isFinite(unedited.probe.planeX),
    `the app publishes r1 (${unedited.probe.r1X}, ${unedited.probe.r1Y}) and the kick plane handle (${unedited.probe.planeX}, ${unedited.probe.planeY})`,
  );
  // r1 15 px forward (up) and 8 px to the left.
  await dragFromTo(unedited.probe.r1X, unedited.probe.r1Y, -8, -15);
  const r1Edited = await hashAfter(unedited.hash);
  const mmPx = 1000 / unedited.probe.designerScale;
  const r1Moved = [(r1Edited.probe.r1x - unedited.probe.r1x) * 1000, (r1Edited.probe.r1y - unedited.probe.r1y) * 1000];
  check(
    /p\.strike_out_dx=/.test(r1Edited.hash) && Math.abs(r1Moved[0] - 15 * mmPx) < 0.5 && Math.abs(r1Moved[1] - 8 * mmPx) < 0.5,
    `dragging r1 edits it and the plan follows: moved (${r1Moved.map((v) => v.toFixed(1))}) mm, expected (${(15 * mmPx).toFixed(1)}, ${(8 * mmPx).toFixed(1)}) at ${unedited.probe.designerScale.toFixed(1)} px/m (after: ${r1Edited.probe.designerScale.toFixed(1)}); ${r1Edited.hash}`,
  );
  await page.screenshot({ path: join(outDir, "edited-r1.png") });
  await dragFromTo(r1Edited.probe.planeX, r1Edited.probe.planeY, 0, -10);
  const raised = await hashAfter(r1Edited.hash);
  check(
    /p\.kick_height=/.test(raised.hash) &&
      raised.probe.kickHeight > unedited.probe.kickHeight + 0.002 &&
      Math.abs(raised.probe.planKickHeight - raised.probe.kickHeight) < 1e-9,
    `dragging the kick plane raises it and the plan: ${(unedited.probe.kickHeight * 1000).toFixed(1)} -> ${(raised.probe.kickHeight * 1000).toFixed(1)} mm (plan ${(raised.probe.planKickHeight * 1000).toFixed(1)} mm)`,
  );
  await page.screenshot({ path: join(outDir, "edited-plane.png") });
  await page.keyboard.press("Control+z");
  await nextFrames(3);
  await page.keyboard.press("Control+z");
  const undone = await hashAfter(raised.hash);
  await page.waitForFunction((h) => location.hash === h, unedited.hash, { timeout: 30000 }).catch(() => {});
  const undoneHash = await page.evaluate(() => location.hash);
  const undoneProbe = await page.evaluate(() => ({ ...window.__kickStudio }));
  check(
    undoneHash === unedited.hash &&
      Math.abs(undoneProbe.planKickHeight - unedited.probe.kickHeight) < 1e-9 &&
      Math.abs(undoneProbe.r1x - unedited.probe.r1x) < 1e-9,
    `Ctrl+Z twice takes both edits back (URL ${undoneHash}, plan kick height ${(undoneProbe.planKickHeight * 1000).toFixed(1)} mm; after the first ${undone.hash})`,
  );

  // A link pasted into the open tab (a hashchange, no reload) opens its design at once.
  await page.evaluate(() => {
    location.hash = "#v=1&foot=left&ball=160,90&dir=-10&T=1.2&speed=1";
  });
  await page
    .waitForFunction(() => window.__kickStudio.kickFootLeft === 1 && Math.abs(window.__kickStudio.ballYmm - 90) < 1e-6, null, { timeout: 30000 })
    .catch(() => {});
  const pasted = await page.evaluate(() => ({ ...window.__kickStudio }));
  check(
    pasted.kickFootLeft === 1 && Math.abs(pasted.ballXmm - 160) < 1e-6 && Math.abs(pasted.ballYmm - 90) < 1e-6,
    `a link pasted into the open tab opens at once (left foot ${pasted.kickFootLeft}, ball ${pasted.ballXmm}, ${pasted.ballYmm} mm)`,
  );
  await page.screenshot({ path: join(outDir, "pasted-link.png") });

  // A drag over designs the engine refuses after searching its adaptations (50° at the default
  // ball with the torso upright, b.torso_roll=0: every position of this drag is refused): the
  // search runs in the frames' share, so a re-planning frame pays only for the request as given.
  await page.evaluate(() => {
    location.hash = "#v=1&foot=right&ball=170,-100&dir=50&T=0.9&speed=1&b.torso_roll=0";
  });
  await page
    .waitForFunction(() => window.__kickStudio.kickFootLeft === 0 && Math.abs(window.__kickStudio.ballYmm + 100) < 1e-6 && window.__kickStudio.feasible === 0, null, { timeout: 30000 })
    .catch(() => {});
  await page.waitForTimeout(500);
  const refusedStart = await page.evaluate(() => ({ ...window.__kickStudio }));
  const refusedFrameMs = [], refusedEngineMs = [];
  await page.mouse.move(refusedStart.ballX, refusedStart.ballY);
  await page.mouse.down();
  let refusedReplans = refusedStart.replans;
  for (let k = 1; k <= 20; k++) {
    // 3 px inward and 3 px back at most: refused all the way (30 mm inward is the nearest ball that works).
    const f = k % 2 ? k / 20 : 1 - k / 20;
    await page.mouse.move(refusedStart.ballX - 3 * f, refusedStart.ballY + 3 * f);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const s = await page.evaluate(() => ({ ...window.__kickStudio }));
    if (s.replans > refusedReplans) {
      refusedFrameMs.push(s.editFrameMs);
      refusedEngineMs.push(s.editEngineMs);
      refusedReplans = s.replans;
    }
  }
  await page.mouse.up();
  await page.waitForTimeout(500);
  const refusedEnd = await page.evaluate(() => ({ ...window.__kickStudio }));
  check(
    refusedStart.feasible === 0 && refusedEnd.feasible === 0 && refusedFrameMs.length > 5,
    `a drag over refused designs re-planned ${refusedFrameMs.length} times, refused before and after (feasible ${refusedStart.feasible}, ${refusedEnd.feasible})`,
  );
  await page.screenshot({ path: join(outDir, "refused-drag.png") });

  const unexpected = consoleErrors.filter((e) => !e.includes("favicon"));
  check(unexpected.length === 0, `no console errors${unexpected.length ? ": " + unexpected.join(" | ") : ""}`);

  // For comparison: the frame interval with the animation playing and no input from the test.
  const idle = await page.evaluate(
    () =>
      new Promise((resolve) => {
        const out = [];
        let last = performance.now();
        const tick = (now) => {
          out.push(now - last);
          last = now;
          if (out.length < 40) requestAnimationFrame(tick);
          else resolve(out.slice(1));
        };
        requestAnimationFrame(tick);
      }),
  );

  console.log("\nper-frame cost while dragging the ball (performance.now(), 0.1 ms resolution):");
  console.log(`  re-plan                         ${fmt(stats(planMs))}`);
  console.log(`  re-simulate (engine simulation) ${fmt(stats(simulateMs))}`);
  console.log(`  whole frame with re-plan (CPU)  ${fmt(stats(editFrameMs))}`);
  console.log(`    engine: plan, sim slice       ${fmt(stats(editEngineMs))}`);
  console.log(`    the rest: UI, views           ${fmt(stats(editFrameMs.map((f, i) => f - editEngineMs[i])))}`);
  console.log(`  last frame (CPU)                ${fmt(stats(frameMs))}`);
  console.log(`    engine: plan, sim slice       ${fmt(stats(engineMs))}`);
  console.log(`    the rest: UI, views           ${fmt(stats(uiMs))}`);
  console.log(`  app frame interval (incl. GPU)  ${fmt(stats(appIntervals))}`);
  console.log(`  whole frame with re-plan, refused designs (50°, the search in slices) ${fmt(stats(refusedFrameMs))}`);
  console.log(`    engine: request as given, search slice                       ${fmt(stats(refusedEngineMs))}`);
  console.log(`  rAF interval during the drag    ${fmt(stats(intervals))}`);
  console.log(`  rAF interval, playing, no input ${fmt(stats(idle))}`);
  for (const line of dragLogs) console.log(`  app log: ${line}`);
  writeFileSync(
    join(outDir, "drag-costs.json"),
    JSON.stringify({ wasmPhysicsMs, refusedFrameMs, refusedEngineMs, planMs, simulateMs, editFrameMs, frameMs, engineMs, uiMs, editEngineMs, appIntervals, intervals, idle }, null, 1),
  );
} finally {
  await browser.close();
}

console.log(`\n${passed} passed, ${failures.length} failed`);
if (failures.length) process.exit(1);
