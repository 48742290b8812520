// Layout checks of the operator console page at a given viewport size, run in the page:
// no tile or badge text overflows its box, no word is broken across lines, the emergency-stop
// bar covers no panel and stays reachable, the camera is the main view, and no visible text is a
// raw wire enum name. Each check returns a list of findings (empty: passed).
import path from "node:path";

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Runs in the page. `enumValues`: the enum names the last snapshot carried (mode, phase, ...).
function pageFindings(enumValues) {
  // A word, up to and with a hyphen: a line may end after "re-" as in print, never inside "arm".
  const WORD = /[^\s-]+-?|-/g;
  const findings = [];
  const describe = (e) => (e.id ? "#" + e.id : e.className ? e.tagName.toLowerCase() + "." +
      String(e.className).trim().replace(/\s+/g, ".") : e.tagName.toLowerCase());
  const visible = (e) => e.checkVisibility ? e.checkVisibility() : e.offsetParent !== null;

  // Every word of `element`'s text, as [word, Range] pairs.
  function words(element) {
    const result = [];
    const walker = document.createTreeWalker(element, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      if (!visible(node.parentElement)) continue;
      for (const match of node.data.matchAll(WORD)) {
        const range = document.createRange();
        range.setStart(node, match.index);
        range.setEnd(node, match.index + match[0].length);
        result.push([match[0], range]);
      }
    }
    return result;
  }
  // A word laid out on more than one line: its Range has client rects at different heights.
  function brokenWords(element) {
    return words(element).filter(([, range]) => {
      const tops = new Set([...range.getClientRects()].filter((r) => r.width > 0)
                               .map((r) => Math.round(r.top)));
      return tops.size > 1;
    }).map(([word]) => word);
  }
  function overflows(element) {
    if (element.scrollWidth > element.clientWidth + 1) return true;
    const box = (element.classList.contains("badge") ? element.parentElement : element).getBoundingClientRect();
    return words(element).some(([, range]) => [...range.getClientRects()].some(
        (r) => r.left < box.left - 1 || r.right > box.right + 1));
  }
  const boxes = [...document.querySelectorAll(".tile, .tile .value, .tile .label, .badge, button, h2")]
                    .filter(visible);
  for (const box of boxes) {
    if (overflows(box)) findings.push(`text overflows ${describe(box)}: "${box.textContent.trim()}"`);
  }
  for (const block of [...document.querySelectorAll("header, section, footer, #estop")].filter(visible)) {
    for (const word of brokenWords(block)) findings.push(`word broken across lines in ${describe(block)}: "${word}"`);
  }
  for (const e of [document.scrollingElement, ...document.querySelectorAll("body > *")]) {
    if (e.scrollWidth > e.clientWidth + 1) findings.push(`${describe(e)} scrolls sideways (${e.scrollWidth} px in ${e.clientWidth})`);
  }
  findings.push(...rawEnumFindings(enumValues));
  return findings;

  function rawEnumFindings(values) {
    const known = new Set(values);
    const raw = new Set();
    for (const block of [...document.querySelectorAll("header, section, footer, #estop")].filter(visible)) {
      for (const [word] of words(block)) {
        const bare = word.replace(/^[^A-Za-z0-9_]+|[^A-Za-z0-9_]+$/g, "");
        if (/^[A-Z][A-Z0-9_]{2,}$/.test(bare) || known.has(bare)) raw.add(bare);
      }
    }
    return [...raw].map((name) => `raw enum name shown: "${name}"`);
  }
}

// Runs in the page: the e-stop bar against every panel's visible part (a panel's box clipped by
// its scrolling ancestors), and whether the bar can be clicked.
function estopFindings() {
  const bar = document.getElementById("estop");
  if (!bar) return [];
  const findings = [];
  const b = bar.getBoundingClientRect();
  const intersect = (a, c) => ({ left: Math.max(a.left, c.left), right: Math.min(a.right, c.right),
                                 top: Math.max(a.top, c.top), bottom: Math.min(a.bottom, c.bottom) });
  const empty = (r) => r.right - r.left < 1 || r.bottom - r.top < 1;
  function visiblePart(element) {
    let rect = element.getBoundingClientRect();
    for (let e = element.parentElement; e && e !== document.documentElement; e = e.parentElement) {
      if (getComputedStyle(e).overflowY !== "visible") rect = intersect(rect, e.getBoundingClientRect());
    }
    return intersect(rect, { left: 0, top: 0, right: innerWidth, bottom: innerHeight });
  }
  for (const panel of document.querySelectorAll("header, section, footer")) {
    const part = visiblePart(panel);
    if (!empty(part) && !empty(intersect(part, b))) {
      findings.push(`the emergency-stop bar covers ${panel.id || panel.tagName.toLowerCase()} ` +
                    `(${Math.round(part.bottom - Math.max(part.top, b.top))} px)`);
    }
  }
  const inView = b.top >= 0 && b.bottom <= innerHeight + 1 && b.left >= 0 && b.right <= innerWidth + 1;
  const hit = document.elementFromPoint((b.left + b.right) / 2, (b.top + b.bottom) / 2);
  if (!inView || !bar.contains(hit)) findings.push("the emergency-stop bar is not in view and clickable");
  return findings;
}

// Runs in the page: the camera slot exists, with its video and state overlay, and is the main
// view: the first panel below the status tiles, fully on the first screen, most of the width,
// larger than any drawing.
function cameraFindings() {
  const view = document.getElementById("camera-view");
  const video = document.getElementById("camera-video");
  const state = document.getElementById("camera-state");
  if (!view || !video || !state) return ["no #camera-view with #camera-video and #camera-state"];
  const findings = [];
  if (!(video.autoplay && video.muted && video.playsInline)) findings.push("#camera-video is not autoplay muted playsinline");
  const v = video.getBoundingClientRect();
  if (v.top < 0 || v.bottom > innerHeight) findings.push("the camera video is not fully on the first screen");
  if (v.width < innerWidth * 0.55) findings.push(`the camera view is ${Math.round(v.width)} px wide of ${innerWidth}`);
  for (const other of document.querySelectorAll("section, canvas")) {
    if (view.contains(other) || !other.checkVisibility()) continue;
    const r = other.getBoundingClientRect();
    if (r.top < view.getBoundingClientRect().top - 1) findings.push(`${other.id} is above the camera view`);
    if (other.tagName === "CANVAS" && r.width * r.height > v.width * v.height) findings.push(`${other.id} is larger than the camera view`);
  }
  return findings;
}

// Runs in the page: every label the page can put in an enum tile or badge still fits, set one
// after the other and measured before the next render (the page's JavaScript cannot run between).
function labelSweepFindings() {
  const labels = window.handpickLabels;
  if (!labels) return ["the page exposes no label table (window.handpickLabels)"];
  const findings = [];
  const targets = ["mode", "phase", "fault", "link"].map((id) => document.getElementById(id))
      .concat([...document.querySelectorAll(".badge")]).filter(Boolean);
  for (const target of targets) {
    const saved = target.textContent;
    for (const label of new Set(Object.values(labels))) {
      target.textContent = label;
      // A badge is as wide as its text: it must fit the line that holds it.
      const box = (target.classList.contains("badge") ? target.parentElement : target).getBoundingClientRect();
      const range = document.createRange();
      range.selectNodeContents(target);
      const rects = [...range.getClientRects()];
      const tops = new Set(rects.map((r) => Math.round(r.top)));
      const words = label.match(/[^\s-]+-?/g).length;
      if (target.scrollWidth > target.clientWidth + 1 || rects.some((r) => r.right > box.right + 1)) {
        findings.push(`"${label}" overflows #${target.id || target.className}`);
      } else if (tops.size > words) {
        findings.push(`"${label}" breaks inside a word in #${target.id || target.className}`);
      }
    }
    target.textContent = saved;
  }
  return findings;
}

// Runs in the page: each enum tile and badge keeps the raw wire name in its title, for support.
function rawTitleFindings() {
  const s = window.handpickConsole.last;
  if (!s || !s.robot.seen) return ["no robot status to check the titles against"];
  const findings = [];
  for (const [id, raw] of [["mode", s.robot.mode], ["phase", s.robot.phase], ["link", s.robot.link]]) {
    const e = document.getElementById(id);
    if (!e || e.title !== raw) findings.push(`#${id} shows "${e && e.textContent}" with title "${e && e.title}", not the raw "${raw}"`);
  }
  for (const badge of document.querySelectorAll(".badge")) {
    if (!/^[A-Z][A-Z0-9_]+$/.test(badge.title)) findings.push(`badge "${badge.textContent}" has no raw name in its title`);
  }
  return findings;
}

// The enum names of the last snapshot: what the page must show as readable labels.
const snapshotEnums = (page) => page.evaluate(() => {
  const s = window.handpickConsole.last;
  if (!s) return [];
  const r = s.robot;
  return [r.mode, r.phase, r.link, r.harvest_gesture, r.last_fault,
          ...(r.self_check || []).map((c) => c.result),
          ...s.faults.flatMap((f) => [f.code, f.severity]),
          ...s.commands.map((c) => c.command)].filter((v) => typeof v === "string" && v.length > 1);
});

// Scrolls every scroll container that holds the panels (the window or the page's own) to `where`.
const scrollPanels = (page, where) => page.evaluate((to) => {
  const holders = [document.scrollingElement, ...document.querySelectorAll("body *")]
      .filter((e) => e && e.scrollHeight > e.clientHeight + 1 && e.querySelector("section") &&
              (e === document.scrollingElement || /auto|scroll/.test(getComputedStyle(e).overflowY)));
  for (const e of holders) e.scrollTop = to === "top" ? 0 : e.scrollHeight;
}, where);

// Checks the page at width x height, saves `name`.png (first screen) and `name`_full.png (a
// viewport tall enough for the whole page); returns the findings, each prefixed with the size.
export async function checkLayout(page, { width, height, name, artifacts, controls }) {
  await page.setViewportSize({ width, height });
  await sleep(400);  // a few snapshots rendered at the new size
  const findings = [];
  const values = await snapshotEnums(page);
  findings.push(...await page.evaluate(pageFindings, values));
  findings.push(...await page.evaluate(cameraFindings));
  findings.push(...await page.evaluate(labelSweepFindings));
  findings.push(...await page.evaluate(rawTitleFindings));
  if (controls) {
    for (const where of ["top", "bottom"]) {
      await scrollPanels(page, where);
      findings.push(...(await page.evaluate(estopFindings)).map((f) => `scrolled to ${where}: ${f}`));
    }
    await scrollPanels(page, "top");
  }
  await page.screenshot({ path: path.join(artifacts, `${name}.png`) });
  const fullHeight = await page.evaluate(() => innerHeight + Math.max(
      ...[document.scrollingElement, ...document.querySelectorAll("body *")]
          .filter((e) => e.querySelector("section")).map((e) => e.scrollHeight - e.clientHeight)));
  await page.setViewportSize({ width, height: Math.min(fullHeight, 6000) });
  await sleep(300);
  await page.screenshot({ path: path.join(artifacts, `${name}_full.png`) });
  await page.setViewportSize({ width, height });
  return [...new Set(findings)].map((f) => `${name} ${width}x${height}: ${f}`);
}
