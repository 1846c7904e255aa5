// run.mp4 in 3D: a run folder's run.mcap drawn by the live page's scene (render.html, bundled with
// the page) in headless Chromium, one frame per 1/fps s of sim time, the camera following the
// body, time, strategy and distance as a text overlay, encoded by ffmpeg (H.264).
//   node render_run_3d.mjs RUN_DIR PAGE.html [--fps 25] [--size 960x540] [--output run.mp4]
// Also writes <output>.frames.json: per frame its sim time and camera matrix (ROS world -> clip
// space), so a test can check the body is drawn where ground_truth.csv has it.
// Prints one line: "frames N in S s".
import { open, readFile, writeFile } from "node:fs/promises";
import { spawn } from "node:child_process";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress } from "fzstd";
import puppeteer from "puppeteer-core";

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args.splice(i, 2)[1] : fallback;
};
const fps = Number(option("--fps", "25"));
const [width, height] = option("--size", "960x540").split("x").map(Number);
const [runDir, pageFile] = args;
const output = option("--output", undefined) ?? path.join(runDir ?? ".", "run.mp4");
if (!runDir || !pageFile || !(fps > 0) || !(width > 0 && height > 0)) {
  console.error("usage: node render_run_3d.mjs RUN_DIR PAGE.html [--fps 25] [--size 960x540] [--output FILE]");
  process.exit(2);
}
const started = Date.now();

// --- the recording: the scene once, then per topic the messages by header stamp (sim time) ---
const handle = await open(path.join(runDir, "run.mcap"), "r");
const reader = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, size) => {
      const buffer = new Uint8Array(Number(size));
      await handle.read(buffer, 0, Number(size), Number(offset));
      return buffer;
    },
  },
  decompressHandlers: { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) },
});
const decoders = new Map();
const channelTopic = new Map();
for (const [id, channel] of reader.channelsById) {
  const schema = reader.schemasById.get(channel.schemaId);
  decoders.set(id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  channelTopic.set(id, channel.topic);
}
const stampOf = (h) => h.stamp.sec + (h.stamp.nanosec ?? h.stamp.nsec) * 1e-9;
let urdf = null, markers = [];
const tf = [], states = [], truth = [];
const wanted = (topic) => topic === "/tf" || /\/(robot_description|obstacles|controller_state|ground_truth)$/.test(topic);
for await (const message of reader.readMessages()) {
  const topic = channelTopic.get(message.channelId);
  if (!wanted(topic)) continue;
  const m = decoders.get(message.channelId).readMessage(message.data);
  if (topic.endsWith("/robot_description")) urdf ??= m.data;
  else if (topic.endsWith("/obstacles")) markers = markers.length ? markers : m.markers;
  else if (topic === "/tf") {
    const world = m.transforms.filter((t) => t.header.frame_id === "world");
    if (world.length) tf.push({ t: stampOf(world[0].header), transforms: world });
  } else if (topic.endsWith("/controller_state")) {
    states.push({ t: stampOf(m.header), strategy: m.strategy, windows: m.lateral.windows.map((w) => ({ s_left: w.s_left, s_right: w.s_right, mode: w.mode })) });
  } else if (topic.endsWith("/ground_truth")) {
    truth.push({ t: stampOf(m.header), centre: m.geometric_center });
  }
}
await handle.close();
if (!urdf || !tf.length) throw new Error(`${runDir}/run.mcap has no robot_description or no /tf from world`);
for (const list of [tf, states, truth]) list.sort((a, b) => a.t - b.t);
// The run's sim time as summary.json has it (the recording runs a little past it while the
// launch stops), as the top view and ground_truth.csv end there.
let duration = tf[tf.length - 1].t;
try {
  duration = Math.min(duration, JSON.parse(await readFile(path.join(runDir, "summary.json"), "utf8")).sim_time_s ?? duration);
} catch {
  // no summary: the whole recording
}

// --- the frames, in Chromium ---
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  headless: true,
  timeout: 120000,
  args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--allow-file-access-from-files",
         `--window-size=${width},${height}`],
});
const ffmpeg = spawn("ffmpeg", ["-loglevel", "error", "-y", "-f", "image2pipe", "-c:v", "mjpeg", "-framerate", String(fps), "-i", "-",
  "-c:v", "libx264", "-preset", "veryfast", "-pix_fmt", "yuv420p", "-movflags", "+faststart", output], { stdio: ["pipe", "inherit", "inherit"] });
const ffmpegDone = new Promise((resolve, reject) => ffmpeg.on("close", (code) => (code === 0 ? resolve() : reject(new Error(`ffmpeg exited with ${code}`)))));
const cameras = [];
try {
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  page.on("pageerror", (e) => console.error(`render page: ${e}`));
  await page.goto(pathToFileURL(path.resolve(pageFile)).href, { waitUntil: "load", timeout: 120000 });
  await page.waitForFunction(() => window.snakeRenderReady, { timeout: 60000 });
  await page.evaluate((s) => window.snakeRender.setup(s), { width, height, urdf, markers });
  // The latest of each list at or before t (the lists are in time order; frames go forward).
  const cursor = (list) => {
    let i = -1;
    return (t) => {
      while (i + 1 < list.length && list[i + 1].t <= t + 1e-9) i++;
      return i >= 0 ? list[i] : null;
    };
  };
  const tfAt = cursor(tf), stateAt = cursor(states), truthAt = cursor(truth);
  const start = truth.length ? truth[0].centre : null;
  const frames = Math.floor(duration * fps + 1e-6) + 1;
  const batch = 10; // frames per round trip to the page
  for (let first = 0; first < frames; first += batch) {
    const inputs = [];
    for (let k = first; k < Math.min(frames, first + batch); k++) {
      const t = k / fps;
      const pose = tfAt(t), state = stateAt(t), here = truthAt(t);
      const lines = [`t = ${t.toFixed(1)} s`, `strategy ${state?.strategy ?? "-"}`];
      if (here && start) lines.push(`distance ${Math.hypot(here.centre.x - start.x, here.centre.y - start.y).toFixed(2)} m`);
      inputs.push({
        t,
        transforms: (pose?.transforms ?? []).map((x) => ({ child: x.child_frame_id, translation: x.transform.translation, rotation: x.transform.rotation })),
        windows: state?.windows, centre: here?.centre, lines,
      });
    }
    const drawn = await page.evaluate((fs) => fs.map((f) => window.snakeRender.frame(f)), inputs);
    for (let j = 0; j < drawn.length; j++) {
      cameras.push({ t: inputs[j].t, camera: drawn[j].camera });
      if (!ffmpeg.stdin.write(Buffer.from(drawn[j].jpeg.slice(drawn[j].jpeg.indexOf(",") + 1), "base64")))
        await new Promise((resolve) => ffmpeg.stdin.once("drain", resolve));
    }
  }
} finally {
  ffmpeg.stdin.end();
  await browser.close();
}
await ffmpegDone;
await writeFile(`${output}.frames.json`, JSON.stringify({ fps, width, height, frames: cameras }));
console.log(`frames ${cameras.length} in ${((Date.now() - started) / 1000).toFixed(1)} s`);
