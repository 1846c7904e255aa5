// The live page in a real browser: Debian's chromium, headless, driven by npm's puppeteer-core.
// Opens the page the bridge serves, waits until the sim time it shows advances, then clicks the
// page's NC and PDC buttons in turn and, after each, counts the snake's pixels in each mode colour
// in the rendered scene (the WebGL canvas) and saves a screenshot; checks that the strategy buttons
// and gait list are the controller's (its parameter descriptors, its gait file), and double-clicks
// the ground ahead of the body: a goal_pose, whose Traverse goal's feedback the page then shows.
// Prints one JSON object.
//   node browser_check.mjs http://127.0.0.1:PORT/ OUT_DIR
import puppeteer from "puppeteer-core";

const [url, outDir] = process.argv.slice(2);
const result = {};
// Each wait names what it waited for; 60 s, and 150 s for drawn frames: software WebGL on a
// loaded 2-core machine is slow (beside the demo under the whole suite, two frames once took
// longer than 60 s).
const waitFor = async (page, what, fn, arg, timeout = 60000) => {
  try {
    await page.waitForFunction(fn, { timeout, polling: 50 }, arg);
  } catch (e) {
    throw new Error(`${what}: ${e?.message ?? e}`);
  }
};
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  headless: true,
  timeout: 120000, // starting chromium on a loaded machine took longer than puppeteer's 30 s
  args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1280,720"],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 720 });
  page.on("pageerror", (e) => (result.pageErrors ??= []).push(String(e)));
  await page.goto(url, { waitUntil: "load", timeout: 120000 }); // not puppeteer's 30 s: a loaded machine
  await waitFor(page, "connected, links and sim time shown",
    () => window.snakeView?.connected && window.snakeView.links > 0 && window.snakeView.simTime > 0);
  result.simTimeStart = await page.evaluate(() => window.snakeView.simTime);
  await waitFor(page, "sim time advancing 1 s", (t) => window.snakeView.simTime > t + 1.0, result.simTimeStart);
  result.simTimeLater = await page.evaluate(() => window.snakeView.simTime);
  result.shown = await page.$eval("#sim-time", (e) => e.textContent);
  result.obstacles = await page.evaluate(() => window.snakeView.obstacles);
  await waitFor(page, "strategy buttons and gaits from the controller",
    () => window.snakeView.strategyChoices?.length && window.snakeView.gaitChoices?.length);
  result.strategyChoices = await page.evaluate(() => window.snakeView.strategyChoices);
  result.gaitChoices = await page.evaluate(() => window.snakeView.gaitChoices);
  result.strategyButtons = await page.$$eval("#strategies button", (bs) => bs.map((b) => b.id));

  // The scene's pixels in each mode colour (run.mp4's), within a small tolerance.
  const count = () => page.evaluate(() => {
    const gl = document.querySelector("#scene canvas");
    const c = document.createElement("canvas");
    c.width = gl.width;
    c.height = gl.height;
    const g = c.getContext("2d");
    g.drawImage(gl, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const colours = { nc: [60, 90, 170], pdc: [40, 160, 60], ndc: [210, 50, 40] };
    const n = { nc: 0, pdc: 0, ndc: 0 };
    for (let i = 0; i < d.length; i += 4)
      for (const [k, [r, gg, b]] of Object.entries(colours))
        if (Math.abs(d[i] - r) < 12 && Math.abs(d[i + 1] - gg) < 12 && Math.abs(d[i + 2] - b) < 12) n[k]++;
    return n;
  });
  for (const strategy of ["nc", "pdc"]) {
    await page.click(`#strategy-${strategy}`);
    // The controller confirms (controller_state's strategy), then every window is in that mode.
    await waitFor(page, `controller_state's strategy ${strategy}`, (s) => window.snakeView.strategy === s, strategy);
    const mode = strategy === "nc" ? 0 : 1;
    await waitFor(page, `every window in mode ${mode}`,
      (m) => window.snakeView.linkModes?.length && window.snakeView.linkModes.every((x) => x === m), mode);
    // Two frames drawn after that, in the new colours (software WebGL may take a while per frame).
    const frames = await page.evaluate(() => window.snakeView.frames);
    await waitFor(page, "two frames drawn", (f) => window.snakeView.frames > f + 2, frames, 150000);
    result[strategy] = { strategy: await page.evaluate(() => window.snakeView.strategy), pixels: await count() };
    await page.screenshot({ path: `${outDir}/live_${strategy}.png` });
  }
  // A goal 0.3 m ahead of the body (world), by a double click where the page draws that ground.
  await page.click("#strategy-ds"); // the demo's strategy again
  await waitFor(page, "the body and the odometry", () => window.snakeView.bodyInWorld() && window.snakeView.odomSeen);
  const target = await page.evaluate(() => {
    const b = window.snakeView.bodyInWorld();
    return { x: b.x + 0.3 * Math.cos(b.heading), y: b.y + 0.3 * Math.sin(b.heading) };
  });
  const at = await page.evaluate((t) => window.snakeView.screenOf(t.x, t.y), target);
  await page.mouse.click(at.x, at.y, { clickCount: 2 });
  await waitFor(page, "the goal sent", () => window.snakeView.goal);
  result.goal = await page.evaluate(() => window.snakeView.goal);
  result.goalTarget = target;
  await waitFor(page, "the Traverse goal's feedback", () => window.snakeView.goalFeedback);
  result.goalFeedback = await page.evaluate(() => window.snakeView.goalFeedback);
  result.goalText = await page.$eval("#goal", (e) => e.textContent);
  await page.screenshot({ path: `${outDir}/live_goal.png` });
} catch (e) {
  result.error = String(e?.message ?? e);
} finally {
  await browser.close();
}
process.stdout.write(JSON.stringify(result) + "\n");
process.exit(result.error ? 1 : 0);
