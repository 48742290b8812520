// The camera's live video in Debian's Chromium (headless, playwright-core): reads each displayed
// frame's stamp (counter + capture time, robot_server/camera's frame stamp) back from the
// page's <video id="camera-video"> with requestVideoFrameCallback and a canvas. One JSON object
// per line on stdout for the C++ driver (tests/robot_server/camera/camera_view_test.cc):
//   {"step":"console", ...}     the console page plays and its counter advances
//   {"step":"two_viewers", ...} the dashboard plays too, alongside; it has no controls and
//                               its command is refused
//   {"step":"reload", ...}      the console page, reloaded, plays again
//   {"step":"restart_camera"}   waits for a line on stdin (the driver restarted the camera)
//   {"step":"restarted", ...}   the console page plays the new camera's frames
//   {"step":"done","ok":bool,"problems":[...]}
// With --bench S it only watches --dashboard for S seconds and reports glass-to-glass latency
// (capture -> expected display), frames dropped and the received bitrate:
//   {"step":"bench", "latency_ms":{"p50":..,"p99":..,"max":..}, "frames":.., "dropped":.., ...}
// With --watch MS it opens --dashboard, waits until it plays, then prints what the page shows
// every MS milliseconds until stdin closes (the driver cuts and restores the link meanwhile):
//   {"step":"watch", "t_ms":.., "newest_counter":.., "webrtc":.., "camera_state":.., "overlay":..}
// With --relay 1 the page may use TURN-relayed candidates only (iceTransportPolicy "relay"
// forced on every RTCPeerConnection it makes); it reports the candidate pair the video used:
//   {"step":"relay", "playing":.., "local_candidate_type":"relay", "remote_candidate_type":.., ...}
import { launchChromium } from "./chromium.mjs";
import readline from "node:readline";

const args = { console: "", dashboard: "", bench: 0, watch: 0, relay: 0 };
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, "")] = process.argv[i + 1];
args.bench = Number(args.bench);
args.watch = Number(args.watch);
args.relay = Number(args.relay);
const problems = [];
const print = (object) => process.stdout.write(JSON.stringify(object) + "\n");
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

const launch = () => launchChromium(["--autoplay-policy=no-user-gesture-required"]);

// Installs the stamp reader in the page: every displayed frame's stamp into window.handpickStamps
// (counter, capture µs, display µs on the same wall clock), unreadable frames counted.
function installStampReader() {
  const CELL = 16, BITS = 2 + 32 + 64 + 8;
  const video = document.getElementById("camera-video");
  const canvas = document.createElement("canvas");
  const context = canvas.getContext("2d", { willReadFrequently: true });
  const stamps = window.handpickStamps = { frames: [], unreadable: 0 };
  function readStamp() {
    const width = video.videoWidth, perRow = Math.floor(width / CELL);
    if (perRow < 1) return null;
    const height = Math.ceil(BITS / perRow) * CELL;
    canvas.width = width; canvas.height = height;
    context.drawImage(video, 0, 0, width, height, 0, 0, width, height);
    const pixels = context.getImageData(0, 0, width, height).data;
    const bit = (i) => {  // mean of the cell's central half, > 128 = 1
      const x0 = (i % perRow) * CELL + CELL / 4, y0 = Math.floor(i / perRow) * CELL + CELL / 4;
      let sum = 0;
      for (let y = y0; y < y0 + CELL / 2; y++)
        for (let x = x0; x < x0 + CELL / 2; x++) { const p = (y * width + x) * 4; sum += pixels[p] + pixels[p + 1] + pixels[p + 2]; }
      return sum / (3 * (CELL / 2) * (CELL / 2)) > 128 ? 1n : 0n;
    };
    const field = (from, bits) => { let v = 0n; for (let i = 0; i < bits; i++) v = (v << 1n) | bit(from + i); return v; };
    if (bit(0) !== 1n || bit(1) !== 0n) return null;
    const counter = field(2, 32), time = field(34, 64), check = field(98, 8);
    let xor = 0n;
    for (let i = 0n; i < 4n; i++) xor ^= (counter >> (8n * i)) & 0xffn;
    for (let i = 0n; i < 8n; i++) xor ^= (time >> (8n * i)) & 0xffn;
    if (xor !== check) return null;
    return { counter: Number(counter), capture_us: Number(BigInt.asIntN(64, time)) };
  }
  const onFrame = (now, meta) => {
    const stamp = readStamp();
    if (stamp) {
      stamp.display_us = (performance.timeOrigin + meta.expectedDisplayTime) * 1000;
      stamps.frames.push(stamp);
      if (stamps.frames.length > 20000) stamps.frames.shift();
    } else {
      stamps.unreadable++;
    }
    video.requestVideoFrameCallback(onFrame);
  };
  video.requestVideoFrameCallback(onFrame);
}

async function open(context, url, name) {
  const page = await context.newPage();
  page.on("pageerror", (e) => problems.push(`${name} page error: ${e.message}`));
  page.on("console", (m) => { if (m.type() === "error") problems.push(`${name} console error: ${m.text()}`); });
  page.on("load", () => page.evaluate(installStampReader).catch(() => {}));
  await page.goto(url, { waitUntil: "load" });
  return page;
}

const newestCounter = (page) => page.evaluate(() => {
  const f = window.handpickStamps && window.handpickStamps.frames;
  return f && f.length ? f[f.length - 1].counter : null;
});

// Waits until the page plays stamped frames whose counter advances over 1 s (a frame left on
// screen by a stopped camera does not count).
async function playing(page, name, timeoutMs = 30000) {
  const start = Date.now();
  let first = null, second = null;
  while (Date.now() - start < timeoutMs) {
    first = await newestCounter(page);
    await sleep(1000);
    second = await newestCounter(page);
    if (first !== null && second !== null && second > first) break;
  }
  const state = await page.evaluate(() => window.handpickCamera.state);
  const advanced = first !== null && second !== null && second > first;
  if (!advanced) problems.push(`${name}: no advancing frame counter within ${timeoutMs} ms (${first} -> ${second}, camera state '${state}')`);
  return { name, playing: second !== null, advanced, first_counter: first, second_counter: second,
           state, waited_ms: Date.now() - start - 1000 };
}

async function refusedCommand(page) {
  await page.evaluate(() => window.handpickSend("e-stop"));
  await sleep(500);
  return page.evaluate(() => {
    const reply = stats.replies.length ? stats.replies[stats.replies.length - 1] : null;  // the page's own record
    return { controls: document.querySelectorAll("[data-command]").length,
             reply: reply ? reply.text : "", accepted: reply ? reply.accepted : null };
  });
}

function percentile(sorted, q) { return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))]; }

async function bench(context) {
  const page = await open(context, args.dashboard, "dashboard");
  const ready = await playing(page, "dashboard");
  if (!ready.playing) return;
  await sleep(2000);  // past the first key frame and the jitter buffer's first adaptation
  const bytes = async () => page.evaluate(async () => {
    let total = 0;
    (await window.handpickCamera.pc.getStats()).forEach((r) => { if (r.type === "inbound-rtp" && r.kind === "video") total += r.bytesReceived; });
    return total;
  });
  await page.evaluate(() => { window.handpickStamps.frames = []; window.handpickStamps.unreadable = 0; });
  const bytes0 = await bytes(), t0 = Date.now();
  await sleep(args.bench * 1000);
  const bytes1 = await bytes(), seconds = (Date.now() - t0) / 1000;
  // The receiver's own view (Chromium's inbound-rtp statistics, since the page joined).
  const receiver = await page.evaluate(async () => {
    let found = {};
    (await window.handpickCamera.pc.getStats()).forEach((r) => {
      if (r.type !== "inbound-rtp" || r.kind !== "video") return;
      const keys = ["packetsReceived", "packetsLost", "nackCount", "pliCount", "firCount", "framesDecoded", "framesDropped",
                    "fecPacketsReceived", "fecPacketsDiscarded", "freezeCount", "totalFreezesDuration"];
      for (const k of keys) found[k] = r[k];
      found.jitterBufferDelayMs = r.jitterBufferEmittedCount ? 1000 * r.jitterBufferDelay / r.jitterBufferEmittedCount : null;
    });
    return found;
  });
  const { frames, unreadable } = await page.evaluate(() => window.handpickStamps);
  const latencies = frames.map((f) => (f.display_us - f.capture_us) / 1000).sort((a, b) => a - b);
  const counters = new Set(frames.map((f) => f.counter));
  const span = frames.length ? frames[frames.length - 1].counter - frames[0].counter + 1 : 0;
  print({ step: "bench", seconds, frames: counters.size, frames_expected: span,
          dropped: span - counters.size, dropped_percent: span ? 100 * (span - counters.size) / span : 100,
          unreadable, receiver, fps: counters.size / seconds, bitrate_kbps: (bytes1 - bytes0) * 8 / 1000 / seconds,
          latency_ms: { p50: percentile(latencies, 0.5), p99: percentile(latencies, 0.99),
                        max: latencies[latencies.length - 1], min: latencies[0] } });
}

async function watch(context) {
  const page = await open(context, args.dashboard, "dashboard");
  print({ step: "playing", ...(await playing(page, "dashboard")) });
  let open_ = true;
  const input = readline.createInterface({ input: process.stdin });
  input.once("close", () => { open_ = false; });
  while (open_) {
    print({ step: "watch", t_ms: Date.now(), ...(await page.evaluate(() => {
      const f = window.handpickStamps.frames;
      return { newest_counter: f.length ? f[f.length - 1].counter : null, webrtc: window.handpickCamera.state,
               joins: window.handpickCamera.joins, camera_state: document.getElementById("camera-view").dataset.cameraState || "",
               overlay: document.getElementById("camera-state").textContent };
    })) });
    await sleep(args.watch);
  }
}

// Every RTCPeerConnection of the page gathers and uses relayed candidates only.
function forceRelayOnly() {
  const Native = window.RTCPeerConnection;
  window.RTCPeerConnection = function (config) { return new Native(Object.assign({}, config, { iceTransportPolicy: "relay" })); };
  window.RTCPeerConnection.prototype = Native.prototype;
}

async function relay(context) {
  await context.addInitScript(forceRelayOnly);
  const page = await open(context, args.dashboard, "dashboard");
  const played = await playing(page, "dashboard through TURN");
  const used = await page.evaluate(async () => {
    const stats = await window.handpickCamera.pc.getStats();
    const all = [...stats.values()];
    const transport = all.find((r) => r.type === "transport" && r.selectedCandidatePairId);
    const pair = transport ? stats.get(transport.selectedCandidatePairId)
                           : all.find((r) => r.type === "candidate-pair" && r.nominated && r.state === "succeeded");
    const local = pair && stats.get(pair.localCandidateId), remote = pair && stats.get(pair.remoteCandidateId);
    return { policy: window.handpickCamera.pc.getConfiguration().iceTransportPolicy,
             local_candidate_type: local ? local.candidateType : null, remote_candidate_type: remote ? remote.candidateType : null,
             relay_protocol: local ? local.relayProtocol || null : null, local_address: local ? `${local.address}:${local.port}` : null,
             gathered: all.filter((r) => r.type === "local-candidate").map((r) => r.candidateType),
             bytes_received: pair ? pair.bytesReceived : 0 };
  });
  print({ step: "relay", ...played, ...used });
}

async function scenario(context) {
  const consolePage = await open(context, args.console, "console");
  print({ step: "console", ...(await playing(consolePage, "console")) });
  const dashboard = await open(context, args.dashboard, "dashboard");
  const dashboardPlays = await playing(dashboard, "dashboard");
  const consoleStill = await playing(consolePage, "console beside the dashboard", 5000);
  print({ step: "two_viewers", dashboard: dashboardPlays, console: consoleStill, ...(await refusedCommand(dashboard)) });
  await consolePage.reload({ waitUntil: "load" });
  print({ step: "reload", ...(await playing(consolePage, "console after a reload")) });
  print({ step: "restart_camera" });
  const input = readline.createInterface({ input: process.stdin });
  await new Promise((resolve) => { input.once("line", resolve); input.once("close", resolve); });
  await consolePage.evaluate(() => { window.handpickStamps.frames = []; });
  await dashboard.evaluate(() => { window.handpickStamps.frames = []; });
  print({ step: "restarted", console: await playing(consolePage, "console after the camera restart", 40000),
          dashboard: await playing(dashboard, "dashboard after the camera restart", 20000) });
}

const context = await launch();
try {
  await (args.bench > 0 ? bench(context) : args.watch > 0 ? watch(context)
    : args.relay > 0 ? relay(context) : scenario(context));
} catch (e) {
  problems.push(`script failed: ${e.stack || e}`);
}
await context.close();
print({ step: "done", ok: problems.length === 0, problems });
process.exit(0);
