// Opens a harvest report page (a local file) in Debian's headless Chromium and prints one JSON
// object: the problems seen (console or page errors, any request that is not the file itself),
// the number of drawn figures, and the text of the tiles by id, for the C++ test
// (tests/operator_station/monitor/harvest_report_test.cc) to compare with the figures it computed.
// Usage: node report_page_check.mjs --page FILE.html
import { chromium } from "playwright-core";
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";

const pageIndex = process.argv.indexOf("--page");
if (pageIndex < 0 || !process.argv[pageIndex + 1]) {
  process.stderr.write("usage: node report_page_check.mjs --page FILE.html\n");
  process.exit(2);
}
const pageUrl = pathToFileURL(path.resolve(process.argv[pageIndex + 1])).href;
const problems = [];
const userDataDir = fs.mkdtempSync(path.join(process.env.TMPDIR || "/tmp", "handpick-report-"));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: process.env.HANDPICK_CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"],
});
try {
  const page = await context.newPage();
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console error: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("request", (r) => {
    if (r.url() !== pageUrl && !r.url().startsWith("data:")) problems.push(`requested ${r.url()}`);
  });
  const started = Date.now();
  await page.goto(pageUrl, { waitUntil: "load" });
  const loadMs = Date.now() - started;
  const seen = await page.evaluate(() => {
    const tiles = {};
    for (const b of document.querySelectorAll(".tile b")) tiles[b.id] = b.textContent;
    const svgs = [...document.querySelectorAll("svg")];
    return {
      tiles,
      figures: svgs.length,
      empty_figures: svgs.filter((s) => s.getBBox().width === 0).length,
      marks: document.querySelectorAll("svg circle, svg path").length,
      failure_rows: document.querySelectorAll("#failure-reasons tr").length - 1,
    };
  });
  process.stdout.write(JSON.stringify({ ok: problems.length === 0, problems, load_ms: loadMs, ...seen }) + "\n");
} finally {
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
