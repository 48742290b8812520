// Debian's Chromium, headless through playwright-core, in a fresh profile: what every browser
// check in tests/js starts. HANDPICK_CHROMIUM overrides the executable.
import { chromium } from "playwright-core";
import fs from "node:fs";
import path from "node:path";

export async function launchChromium(extraArgs = []) {
  const userDataDir = fs.mkdtempSync(path.join(process.env.TMPDIR || "/tmp", "handpick-chromium-"));
  return chromium.launchPersistentContext(userDataDir, {
    executablePath: process.env.HANDPICK_CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run", ...extraArgs],
    viewport: { width: 1280, height: 900 },
  });
}
