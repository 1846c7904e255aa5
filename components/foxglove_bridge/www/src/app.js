// The live page of snake_dc's Foxglove bridge: the snake in 3D from /tf and robot_description,
// the obstacles from <ns>/obstacles, each link in its window's mode colour (as run.mp4), the
// regions' absition with the thresholds and DC episodes (the paper's Figs. 2 and 5), sim time,
// displacement and velocity; strategy and gait controls (parameters: the choices the controller's
// parameter descriptions and gait library give), a drive pad (cmd_vel) and a goal by a double
// click on the ground (goal_pose, shown with the path since and the Traverse goal's feedback).
// Talks the Foxglove WebSocket protocol with Foxglove's own client and CDR reader and writer.
import * as THREE from "three";
import { SnakeScene } from "./scene.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { FoxgloveClient } from "@foxglove/ws-protocol";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";

// geometry_msgs/msg/Twist as ROS 2 defines it, to write cmd_vel (no channel advertises it).
const TWIST = "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n" + "=".repeat(80) +
  "\nMSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n";
const POSE_STAMPED = "std_msgs/Header header\ngeometry_msgs/Pose pose\n" + "=".repeat(80) +
  "\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n" + "=".repeat(80) +
  "\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n" + "=".repeat(80) +
  "\nMSG: geometry_msgs/Pose\ngeometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n" + "=".repeat(80) +
  "\nMSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n" + "=".repeat(80) +
  "\nMSG: geometry_msgs/Quaternion\nfloat64 x\nfloat64 y\nfloat64 z\nfloat64 w\n";
const HISTORY_S = 30;

const $ = (id) => document.getElementById(id);
// What the page shows, for people and for the browser test.
const view = (window.snakeView = { connected: false, simTime: 0, strategy: "", gait: "", ns: "", links: 0, obstacles: 0, messages: 0 });

// --- scene (scene.js: the same one the 3D run video draws) ---
const snake = new SnakeScene($("scene").clientWidth, $("scene").clientHeight);
$("scene").appendChild(snake.canvas);
const { renderer, camera, world, frames } = snake;
const controls = new OrbitControls(camera, renderer.domElement);
let centre = null;
window.addEventListener("resize", () => snake.resize($("scene").clientWidth, $("scene").clientHeight));

// --- absition plot ---
const history = []; // {t, regions: [{absition, mode}]}
let thresholds = { upper: NaN, lower: NaN };
function drawAbsition() {
  const c = $("absition"), g = c.getContext("2d");
  g.clearRect(0, 0, c.width, c.height);
  if (!history.length) return;
  const t1 = history[history.length - 1].t, t0 = t1 - HISTORY_S;
  const values = history.flatMap((h) => h.regions.map((r) => r.absition)).concat([thresholds.upper, thresholds.lower]).filter(Number.isFinite);
  const hi = Math.max(...values, 0.1), lo = Math.min(...values, -0.1);
  const rows = history[history.length - 1].regions.length, rowH = c.height / Math.max(rows, 1);
  for (let k = 0; k < rows; k++) {
    const top = k * rowH, x = (t) => ((t - t0) / HISTORY_S) * c.width, y = (v) => top + rowH - 4 - ((v - lo) / (hi - lo)) * (rowH - 8);
    for (const h of history) { // DC episodes
      const r = h.regions[k];
      if (r && r.mode !== 0) {
        g.fillStyle = r.mode === 1 ? "rgba(40,160,60,0.18)" : "rgba(210,50,40,0.18)";
        g.fillRect(x(h.t), top, Math.max(1, c.width / 600), rowH);
      }
    }
    g.setLineDash([4, 3]);
    g.strokeStyle = "#888";
    for (const v of [thresholds.upper, thresholds.lower].filter(Number.isFinite)) {
      g.beginPath(); g.moveTo(0, y(v)); g.lineTo(c.width, y(v)); g.stroke();
    }
    g.setLineDash([]);
    g.strokeStyle = "#222";
    g.beginPath();
    history.forEach((h, i) => (i ? g.lineTo : g.moveTo).call(g, x(h.t), y(h.regions[k]?.absition ?? 0)));
    g.stroke();
    g.fillStyle = "#555";
    g.fillText(`region ${k + 1}`, 4, top + 12);
  }
}

// --- the connection ---
const client = new FoxgloveClient({ ws: new WebSocket(`ws://${location.host}`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const handlers = new Map(); // subscription id -> (message) => void
let twistChannel = null;
const twistWriter = new MessageWriter(parse(TWIST, { ros2: true }));
const poseWriter = new MessageWriter(parse(POSE_STAMPED, { ros2: true }));
let firstCentre = null;

function status(text) { $("status").textContent = text; }
client.on("open", () => { view.connected = true; $("connection").textContent = "connected"; });
client.on("close", () => { view.connected = false; $("connection").textContent = "closed"; });
client.on("status", (s) => status(s.message));
client.on("time", ({ timestamp }) => {
  view.simTime = Number(timestamp) * 1e-9;
  $("sim-time").textContent = `${view.simTime.toFixed(2)} s`;
});
client.on("serverInfo", (info) => {
  view.clientPublish = info.capabilities.includes("clientPublish");
  twistChannel = goalChannel = null; // advertised once the namespace is known (onNamespace)
});
client.on("advertise", (channels) => {
  for (const c of channels) {
    if (c.topic.endsWith("/controller_state") && !view.ns) {
      view.ns = c.topic.slice(0, -"/controller_state".length);
      onNamespace();
    }
  }
  for (const c of channels) subscribeIfWanted(c);
});
client.on("message", ({ subscriptionId, data }) => {
  view.messages += 1;
  handlers.get(subscriptionId)?.(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
});
client.on("parameterValues", ({ parameters }) => {
  for (const p of parameters) {
    if (p.name.endsWith(".gait_file")) loadGaits(p.value);
    if (p.name.endsWith(".threshold_upper")) thresholds.upper = p.value ?? NaN;
    if (p.name.endsWith(".threshold_lower")) thresholds.lower = p.value ?? NaN;
    if (p.name.endsWith(".threshold_scale")) thresholds.scale = p.value;
    if (p.name.endsWith(".lateral.amplitude")) thresholds.a0 = p.value;
  }
  if (!Number.isFinite(thresholds.upper) && thresholds.scale && thresholds.a0) thresholds.upper = thresholds.scale * thresholds.a0;
  if (!Number.isFinite(thresholds.lower) && thresholds.scale && thresholds.a0) thresholds.lower = -thresholds.scale * thresholds.a0;
});

const pendingChannels = [];
function subscribeIfWanted(c) {
  if (!view.ns) return pendingChannels.push(c);
  const decode = (fn) => {
    const reader = new MessageReader(parse(c.schema, { ros2: true }));
    handlers.set(client.subscribe(c.id), (bytes) => {
      try {
        fn(reader.readMessage(bytes));
      } catch (e) {
        status(`${c.topic}: ${e}`);
        (view.errors ??= []).push(`${c.topic}: ${e}`);
      }
    });
  };
  const ns = view.ns;
  if (c.topic === "/tf") decode((m) => {
    for (const t of m.transforms) {
      const tr = t.transform.translation, r = t.transform.rotation;
      if (t.header.frame_id === "odom") { // the controller's estimate, not a place in the world
        view.odomSeen = true;
        odomPose = { x: tr.x, y: tr.y, yaw: Math.atan2(2 * (r.w * r.z + r.x * r.y), 1 - 2 * (r.y * r.y + r.z * r.z)) };
        continue;
      }
      snake.place(t.child_frame_id, tr, r);
    }
  });
  else if (c.topic === `${ns}/robot_description`) decode((m) => {
    view.robotDescription = m.data.length;
    if (!view.links) view.links = (snake.buildRobot(m.data), snake.links);
  });
  else if (c.topic === `${ns}/obstacles`) decode((m) => { if (!view.obstacles) view.obstacles = (snake.buildObstacles(m.markers), snake.obstacles); });
  else if (c.topic === `${ns}/ground_truth`) decode((m) => {
    const p = m.geometric_center, v = m.center_velocity;
    centre = new THREE.Vector3(p.x, p.y, p.z);
    firstCentre ??= centre.clone();
    $("displacement").textContent = `${Math.hypot(p.x - firstCentre.x, p.y - firstCentre.y).toFixed(3)} m`;
    $("velocity").textContent = `${(Math.hypot(v.x, v.y) * 1000).toFixed(1)} mm/s`;
    if (goal) addToPath(p);
  });
  else if (c.topic === `${ns}/traverse/_action/feedback`) decode((m) => {
    view.goalFeedback = { distance_remaining: m.feedback.distance_remaining, progress: m.feedback.progress };
    $("goal").textContent = `${m.feedback.distance_remaining.toFixed(2)} m to go, ${(m.feedback.progress * 100).toFixed(0)} %`;
  });
  else if (c.topic === `${ns}/controller_state`) decode(onControllerState);
}

function onNamespace() {
  const ctl = `${view.ns}/controller`;
  // The page's writers, made now rather than at the first click: a goal_pose writer made at the
  // double click sent before the controller's reader had matched it, and that goal was lost
  // (volatile, reliable: a loaded machine lost it in one of twenty runs of the browser test).
  if (view.clientPublish) {
    twistChannel ??= client.advertise({ topic: `${view.ns}/cmd_vel`, encoding: "cdr", schemaName: "geometry_msgs/msg/Twist" });
    goalChannel ??= client.advertise({ topic: `${view.ns}/goal_pose`, encoding: "cdr", schemaName: "geometry_msgs/msg/PoseStamped" });
  }
  // The strategy buttons from the choices the controller's parameter table declares.
  fetch(`api/parameters${ctl}`).then((r) => (r.ok ? r.json() : [])).then((descriptors) => {
    const strategy = descriptors.find((d) => d.name === "strategy");
    view.strategyChoices = strategy?.choices ?? [];
    for (const s of view.strategyChoices) {
      const b = document.createElement("button");
      b.id = `strategy-${s}`;
      b.textContent = s.toUpperCase().replace("_", "+");
      b.onclick = () => setParameter("strategy", s);
      $("strategies").append(b);
    }
  });
  client.getParameters([`${ctl}.gait_file`], "gait_file");
  client.getParameters([`${ctl}.lateral.amplitude`, `${ctl}.lateral.threshold_scale`, `${ctl}.lateral.threshold_upper`, `${ctl}.lateral.threshold_lower`], "thresholds");
  for (const c of pendingChannels.splice(0)) subscribeIfWanted(c);
}

function onControllerState(m) {
  view.strategy = m.strategy;
  view.gait = m.gait;
  $("strategy").textContent = m.strategy;
  $("gait").textContent = m.gait || "(parameters)";
  for (const s of view.strategyChoices ?? []) $(`strategy-${s}`)?.classList.toggle("on", s === m.strategy);
  view.linkModes = snake.colourByWindows(m.lateral.windows); // each link in its window's mode colour
  const stamp = m.header.stamp; // Foxglove's reader names builtin_interfaces/Time's fields sec, nsec
  const t = stamp.sec + (stamp.nsec ?? stamp.nanosec) * 1e-9;
  if (!history.length || t > history[history.length - 1].t + 0.04) {
    history.push({ t, regions: m.lateral.regions.map((r) => ({ absition: r.absition, mode: r.mode })) });
    while (history.length && history[0].t < t - HISTORY_S) history.shift();
  }
}

// --- controls ---
function setParameter(name, value) {
  if (!view.ns) return;
  client.setParameters([{ name: `${view.ns}/controller.${name}`, value }], name);
}
$("gait-apply").onclick = () => setParameter("gait", $("gait-select").value);
// The gait library's names, from the file the controller's gait_file names (the bridge serves it).
function loadGaits(file) {
  fetch(`api/config/${file}`).then((r) => (r.ok ? r.text() : "")).then((text) => {
    view.gaitChoices = [...text.matchAll(/^ {2}([a-z_]+):\s*$/gm)].map((m) => m[1]);
    $("gait-select").replaceChildren(...view.gaitChoices.map((n) => new Option(n, n)));
  });
}

// --- a goal by a double click on the ground ---
let odomPose = null; // base_link in odom (the controller's /tf)
let goal = null, goalChannel = null, pathLine = null;
const goalMarker = new THREE.Mesh(new THREE.RingGeometry(0.05, 0.07, 32), new THREE.MeshBasicMaterial({ color: 0xe08a00 }));
goalMarker.visible = false;
world.add(goalMarker);
const path = [];
function addToPath(p) {
  const last = path[path.length - 1];
  if (last && Math.hypot(p.x - last.x, p.y - last.y) < 0.01) return;
  path.push(new THREE.Vector3(p.x, p.y, 0.002));
  if (pathLine) world.remove(pathLine);
  pathLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints(path), new THREE.LineBasicMaterial({ color: 0xe08a00 }));
  world.add(pathLine);
}
// The body's place in the world (ROS axes): the links' mean, heading from the tail half to the head half.
function bodyInWorld() {
  const links = [...frames.entries()].filter(([n]) => /^link_\d+$/.test(n)).sort().map(([, f]) => f.position);
  if (links.length < 2) return null;
  const mean = (ps) => ps.reduce((a, p) => a.add(p), new THREE.Vector3()).multiplyScalar(1 / ps.length);
  const head = mean(links.slice(0, links.length >> 1)), tail = mean(links.slice(links.length >> 1));
  const c = mean(links);
  return { x: c.x, y: c.y, heading: Math.atan2(head.y - tail.y, head.x - tail.x) };
}
// A point of the world (ROS axes) in odom: where it lies from the body, from base_link's pose in odom.
function worldToOdom(p) {
  const body = bodyInWorld();
  if (!body || !odomPose) return null;
  const dx = p.x - body.x, dy = p.y - body.y, a = odomPose.yaw - body.heading;
  return { x: odomPose.x + Math.cos(a) * dx - Math.sin(a) * dy, y: odomPose.y + Math.sin(a) * dx + Math.cos(a) * dy };
}
// For the browser test: where a ground point (ROS axes) is on the screen, and the body.
view.screenOf = (x, y) => {
  const p = snake.project({ x, y }), r = renderer.domElement.getBoundingClientRect();
  return { x: r.left + p.x, y: r.top + p.y };
};
view.bodyInWorld = bodyInWorld;
const raycaster = new THREE.Raycaster(), ground = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);
renderer.domElement.addEventListener("dblclick", (e) => {
  const rect = renderer.domElement.getBoundingClientRect();
  raycaster.setFromCamera(new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1), camera);
  const hit = raycaster.ray.intersectPlane(ground, new THREE.Vector3());
  if (!hit || !view.ns) return;
  const p = { x: hit.x, y: -hit.z }; // three.js -> ROS axes
  const target = worldToOdom(p);
  if (!target) return status("no goal: the controller's odometry (odom -> base_link) is not here yet");
  goalChannel ??= client.advertise({ topic: `${view.ns}/goal_pose`, encoding: "cdr", schemaName: "geometry_msgs/msg/PoseStamped" });
  const sec = Math.floor(view.simTime), nanosec = Math.round((view.simTime - sec) * 1e9);
  client.sendMessage(goalChannel, poseWriter.writeMessage({ header: { stamp: { sec, nanosec }, frame_id: "odom" },
    pose: { position: { x: target.x, y: target.y, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } } }));
  goal = { world: p, odom: target };
  view.goal = goal;
  path.length = 0;
  goalMarker.position.set(p.x, p.y, 0.003);
  goalMarker.visible = true;
  $("goal").textContent = `sent (${target.x.toFixed(2)}, ${target.y.toFixed(2)}) m in odom`;
});

let driving = null;
function drive(linear, angular) {
  if (!view.ns) return;
  twistChannel ??= client.advertise({ topic: `${view.ns}/cmd_vel`, encoding: "cdr", schemaName: "geometry_msgs/msg/Twist" });
  const send = () => client.sendMessage(twistChannel, twistWriter.writeMessage({ linear: { x: linear, y: 0, z: 0 }, angular: { x: 0, y: 0, z: angular } }));
  clearInterval(driving);
  send();
  driving = linear || angular ? setInterval(send, 100) : null; // the controller's deadman: 0.5 s
}
const pad = { forward: [0.05, 0], back: [-0.05, 0], left: [0.05, 0.5], right: [0.05, -0.5] };
for (const [id, [v, w]] of Object.entries(pad)) {
  const b = $(`drive-${id}`);
  b.onpointerdown = () => drive(v, w);
  b.onpointerup = b.onpointerleave = () => driving && drive(0, 0);
}
$("drive-stop").onclick = () => drive(0, 0);

// --- render loop ---
function animate() {
  if (centre) snake.follow(centre, controls.target);
  controls.update();
  snake.render();
  view.frames = (view.frames ?? 0) + 1;
  drawAbsition();
  requestAnimationFrame(animate);
}
animate();
