// Drives Debian's Chromium (headless, through playwright-core) against a running operator
// console and a read-only dashboard. Prints one JSON object per line on stdout for the C++ test
// driver (tests/operator_station/console/console_browser_test.cc), which checks the robot's side over DDS:
//   {"step":"console", ...}            page loaded, updates, arm and plots changed, and its
//                                      layout findings at 1280 and 390 px ("layout": [])
//   {"step":"dashboard", ...}          dashboard has no controls and refused commands, a page
//                                      of another origin could not reach the console, layout
//   {"step":"estop_clicked","time_ms"} the emergency stop button was clicked (after the driver
//                                      closed stdin, having checked the dashboard over DDS)
//   {"step":"done","ok":bool,"problems":[...]}
// With --load N --seconds S it only opens N console pages and reports each one's update rate.
// Node 18 features only.
import { launchChromium } from "./chromium.mjs";
import WebSocket from "ws";
import fs from "node:fs";
import path from "node:path";
import { checkLayout } from "./console_layout_checks.mjs";

function parseArgs(argv) {
  const args = { console: "", dashboard: "", artifacts: "", load: 0, seconds: 10 };
  for (let i = 2; i < argv.length; i += 2) args[argv[i].replace(/^--/, "")] = argv[i + 1];
  args.load = Number(args.load);
  args.seconds = Number(args.seconds);
  return args;
}

const args = parseArgs(process.argv);
const problems = [];
const print = (object) => process.stdout.write(JSON.stringify(object) + "\n");
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

const launch = () => launchChromium();

// Opens `url` and records console errors, page errors and every request that is not to the
// page's own server.
async function openWatched(context, url, name) {
  const page = await context.newPage();
  const origin = new URL(url);
  page.on("console", (m) => { if (m.type() === "error") problems.push(`${name} console error: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`${name} page error: ${e.message}`));
  page.on("request", (r) => {
    const u = new URL(r.url());
    const local = (u.protocol === "http:" || u.protocol === "ws:") && u.host === origin.host;
    if (!local && u.protocol !== "data:") problems.push(`${name} requested ${r.url()}`);
  });
  page.on("websocket", (ws) => {
    if (new URL(ws.url()).host !== origin.host) problems.push(`${name} opened websocket ${ws.url()}`);
  });
  await page.goto(url, { waitUntil: "load" });
  return page;
}

const consoleStats = (page) => page.evaluate(() => {
  const s = window.handpickConsole;
  const last = s.last || { joints: { arm: [] }, robot: {} };
  return { states: s.states, plotPoints: s.plotPoints, rate: s.rate,
           joints: (last.joints.arm || []).map((j) => j.position_rad), mode: last.robot.mode,
           newestPlot: s.plotPoints ? s.last && s.last.plot.length ? s.last.plot[s.last.plot.length - 1].t : 0 : 0,
           replies: s.replies };
});

async function waitFor(page, test, timeoutMs, what) {
  const deadline = Date.now() + timeoutMs;
  while (Date.now() < deadline) {
    const stats = await consoleStats(page);
    if (test(stats)) return stats;
    await sleep(100);
  }
  problems.push(`timed out after ${timeoutMs} ms waiting for ${what}`);
  return consoleStats(page);
}

// Canvas pixels as a data URL, to see that drawings change.
const canvasImage = (page, id) => page.evaluate((i) => document.getElementById(i).toDataURL(), id);

async function checkConsole(context) {
  const page = await openWatched(context, args.console, "console");
  const first = await waitFor(page, (s) => s.states >= 5 && s.joints.length === 4, 15000, "console snapshots");
  const armBefore = await canvasImage(page, "arm-side");
  const plotBefore = await canvasImage(page, "plot-position");
  const t0 = Date.now();
  await sleep(3000);
  const second = await consoleStats(page);
  const rateHz = (second.states - first.states) / ((Date.now() - t0) / 1000);

  // The scripted hand dwells at each fruit: give the arm up to 20 s to move somewhere new.
  const moved = await waitFor(page, (s) => first.joints.some((q, i) => Math.abs(q - s.joints[i]) > 1e-3),
                              20000, "the arm to move");
  const jointsChanged = first.joints.some((q, i) => Math.abs(q - moved.joints[i]) > 1e-3);
  const armChanged = (await canvasImage(page, "arm-side")) !== armBefore;
  const plotChanged = (await canvasImage(page, "plot-position")) !== plotBefore;
  if (rateHz < 10) problems.push(`console updated ${rateHz.toFixed(1)} times a second (< 10)`);
  if (!armChanged || !jointsChanged) problems.push("the arm view did not change while the arm moved");
  if (!plotChanged || second.plotPoints <= first.plotPoints) problems.push("the plots did not grow");
  const estopVisible = await page.isVisible("#estop");
  if (!estopVisible) problems.push("the emergency stop button is not visible");
  const layout = await checkLayouts(page, "console", true);
  const estopOnPhone = await page.isVisible("#estop");
  if (!estopOnPhone) problems.push("the emergency stop button is not visible at phone width");
  await page.setViewportSize({ width: 1280, height: 900 });
  print({ step: "console", rate_hz: rateHz, arm_changed: armChanged, plot_changed: plotChanged,
          joints_changed: jointsChanged, plot_points: second.plotPoints, mode: second.mode,
          estop_visible: estopVisible && estopOnPhone, layout });
  return page;
}

// The page laid out for a laptop and a phone (the phone's last: the caller checks it there);
// returns the findings, which are problems too.
async function checkLayouts(page, name, controls) {
  const findings = [];
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    findings.push(...await checkLayout(page, { width, height, name: `${name}_${width}`,
                                               artifacts: args.artifacts, controls }));
  }
  problems.push(...findings);
  return findings;
}

// A raw WebSocket to the dashboard, as its own page would open it (same Origin): sends an e-stop
// and returns the server's reply.
function rawCommand(url) {
  return new Promise((resolve) => {
    const ws = new WebSocket(url.replace(/^http/, "ws").replace(/\/$/, "") + "/ws",
                             { origin: new URL(url).origin });
    const timer = setTimeout(() => { ws.terminate(); resolve(null); }, 10000);
    ws.on("open", () => ws.send(JSON.stringify({ type: "command", id: 77, command: "e-stop" })));
    ws.on("message", (data) => {
      const m = JSON.parse(data.toString());
      if (m.type === "reply") { clearTimeout(timer); ws.close(); resolve(m); }
    });
    ws.on("error", () => { clearTimeout(timer); resolve(null); });
  });
}

// A page of another origin (the dashboard's port) that knows the console's token opens a
// WebSocket to the console and sends an e-stop, as any site the operator visits could try:
// the console must refuse it at the upgrade. "refused", "opened" or "timeout".
async function foreignPageAttempt(context) {
  const consoleUrl = new URL(args.console);
  const token = new URLSearchParams(consoleUrl.hash.slice(1)).get("token");
  const page = await context.newPage();
  await page.goto(args.dashboard, { waitUntil: "load" });
  const outcome = await page.evaluate((target) => new Promise((resolve) => {
    const ws = new WebSocket(target);
    ws.onopen = () => { ws.send(JSON.stringify({ type: "command", id: 99, command: "e-stop" })); resolve("opened"); };
    ws.onerror = () => resolve("refused");
    setTimeout(() => resolve("timeout"), 5000);
  }), `ws://${consoleUrl.host}/ws?token=${token}`);
  await page.close();
  if (outcome !== "refused") problems.push(`a page of another origin reached the console: ${outcome}`);
  return outcome;
}

async function checkDashboard(context) {
  const page = await openWatched(context, args.dashboard, "dashboard");
  const first = await waitFor(page, (s) => s.states >= 5, 15000, "dashboard snapshots");
  const controls = await page.$$eval("button, select, input, [data-command]", (e) => e.length);
  if (controls !== 0) problems.push(`the dashboard shows ${controls} controls`);
  await page.evaluate(() => window.handpickSend("e-stop"));
  const afterPage = await waitFor(page, (s) => s.replies.length > 0, 5000, "the dashboard's reply");
  const pageReply = afterPage.replies[0] || {};
  const raw = await rawCommand(args.dashboard);
  const refused = pageReply.accepted === false && raw !== null && raw.accepted === false;
  if (!refused) problems.push(`the dashboard did not refuse: ${JSON.stringify([pageReply, raw])}`);
  const layout = await checkLayouts(page, "dashboard", false);
  const foreign = await foreignPageAttempt(context);
  print({ step: "dashboard", controls, refused, page_reply: pageReply.text || "",
          raw_reply: raw ? raw.text : "", states: afterPage.states - first.states + 5,
          foreign_page: foreign, layout });
  await page.close();
}

// Resolves when the driver closes our stdin (its cue to go on).
function stdinClosed() {
  return new Promise((resolve) => {
    process.stdin.on("end", resolve);
    process.stdin.on("error", resolve);
    process.stdin.resume();
  });
}

async function clickEstop(page) {
  await page.click("#estop");
  print({ step: "estop_clicked", time_ms: Date.now() });
  await waitFor(page, (s) => s.mode === "EMERGENCY_STOP", 10000, "the page to show EMERGENCY_STOP");
  await page.screenshot({ path: path.join(args.artifacts, "console_estop.png") });
  await checkLayouts(page, "console_estop", true);  // the stopped robot's mode, fault and events
}

async function measureLoad(context) {
  const pages = [];
  for (let i = 0; i < args.load; ++i) pages.push(await openWatched(context, args.console, `page${i}`));
  await sleep(2000);
  const before = await Promise.all(pages.map(consoleStats));
  const t0 = Date.now();
  await sleep(args.seconds * 1000);
  const after = await Promise.all(pages.map(consoleStats));
  const seconds = (Date.now() - t0) / 1000;
  print({ step: "load", pages: args.load, seconds,
          rates_hz: after.map((s, i) => (s.states - before[i].states) / seconds) });
}

async function main() {
  fs.mkdirSync(args.artifacts || ".", { recursive: true });
  const context = await launch();
  try {
    if (args.load > 0) {
      await measureLoad(context);
    } else {
      const page = await checkConsole(context);
      await checkDashboard(context);
      await stdinClosed();  // the driver has checked over DDS that nothing got through
      await clickEstop(page);
    }
  } catch (e) {
    problems.push(`exception: ${e.stack || e}`);
  } finally {
    await context.close();
  }
  print({ step: "done", ok: problems.length === 0, problems });
}

main();
