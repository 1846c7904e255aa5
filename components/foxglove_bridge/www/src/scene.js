// The snake's 3D scene, one for the live page (app.js) and the 3D run video (render.js), so what
// a user watches and what they share are one picture: the links' cylinders from the URDF placed
// from /tf (world -> link_NN), each in its window's mode colour, the obstacles from their
// markers, a grid on the ground, the camera following the body.
import * as THREE from "three";

// The mode colours of run.mp4's top view (tools/video/include/snake_dc/video/run_video.hpp).
export const MODE_COLOURS = [0x3c5aaa, 0x28a03c, 0xd23228]; // NC, PDC, NDC
const BACKGROUND = 0xf5f3ec;

export class SnakeScene {
  /// A renderer of width x height pixels (resize() changes it); `preserve` keeps the drawn frame
  /// for reading back (the browser test, the video).
  constructor(width, height) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
    this.camera.position.set(0.6, 1.4, 1.2);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(2, 5, 3);
    this.scene.add(sun);
    this.world = new THREE.Group(); // ROS: z up; three.js: y up
    this.world.rotation.x = -Math.PI / 2;
    this.scene.add(this.world);
    const grid = new THREE.GridHelper(20, 80, 0xcccccc, 0xdddddd);
    grid.rotation.x = Math.PI / 2;
    this.world.add(grid);
    this.frames = new Map(); // link name -> Object3D placed from /tf
    this.linkMaterials = []; // by link index, head first
    this.links = 0;
    this.obstacles = 0;
    this.resize(width, height);
  }

  get canvas() { return this.renderer.domElement; }

  resize(width, height) {
    this.renderer.setSize(width, height);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }

  frameOf(name) {
    let f = this.frames.get(name);
    if (!f) {
      f = new THREE.Group();
      this.world.add(f);
      this.frames.set(name, f);
    }
    return f;
  }

  /// Places frame `name` (ROS axes: position {x, y, z}, rotation quaternion {x, y, z, w}).
  place(name, t, r) {
    const f = this.frameOf(name);
    f.position.set(t.x, t.y, t.z);
    f.quaternion.set(r.x, r.y, r.z, r.w);
  }

  /// The links' cylinders from the URDF, each in its link's frame (URDF rpy: fixed-axis, Rz Ry Rx).
  buildRobot(urdf) {
    const doc = new DOMParser().parseFromString(urdf, "application/xml");
    const links = [...doc.querySelectorAll("robot > link")];
    links.forEach((link, i) => {
      const cylinder = link.querySelector("visual geometry cylinder");
      if (!cylinder) return;
      const r = Number(cylinder.getAttribute("radius")), l = Number(cylinder.getAttribute("length"));
      const geometry = new THREE.CylinderGeometry(r, r, l, 20).rotateX(Math.PI / 2); // axis y -> z, as URDF's
      const material = new THREE.MeshBasicMaterial({ color: MODE_COLOURS[0] });
      this.linkMaterials[i] = material;
      const mesh = new THREE.Mesh(geometry, material);
      const origin = link.querySelector("visual origin");
      const xyz = (origin?.getAttribute("xyz") ?? "0 0 0").split(/\s+/).map(Number);
      const rpy = (origin?.getAttribute("rpy") ?? "0 0 0").split(/\s+/).map(Number);
      mesh.position.set(...xyz);
      mesh.rotation.set(rpy[0], rpy[1], rpy[2], "ZYX");
      this.frameOf(link.getAttribute("name")).add(mesh);
    });
    this.links = this.linkMaterials.filter(Boolean).length;
  }

  /// Pegs (CYLINDER) and rocks (CUBE) as two instanced meshes, from visualization_msgs/Marker.
  buildObstacles(markers) {
    const byType = { 3: [], 1: [] };
    for (const m of markers) byType[m.type]?.push(m);
    const material = new THREE.MeshLambertMaterial({ color: 0x78787f });
    const shapes = { 3: new THREE.CylinderGeometry(0.5, 0.5, 1, 24).rotateX(Math.PI / 2), 1: new THREE.BoxGeometry(1, 1, 1) };
    const m4 = new THREE.Matrix4(), q = new THREE.Quaternion(), p = new THREE.Vector3(), s = new THREE.Vector3();
    for (const [type, list] of Object.entries(byType)) {
      if (!list.length) continue;
      const mesh = new THREE.InstancedMesh(shapes[type], material, list.length);
      list.forEach((m, i) => {
        p.set(m.pose.position.x, m.pose.position.y, m.pose.position.z);
        q.set(m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w);
        s.set(m.scale.x, m.scale.y, m.scale.z);
        mesh.setMatrixAt(i, m4.compose(p, q, s));
      });
      this.world.add(mesh);
    }
    this.obstacles = markers.length;
  }

  /// Colours each link by the mode of the lateral window over it (link i spans body length
  /// i/(N-1)); returns the modes, head first.
  colourByWindows(windows) {
    const n = this.linkMaterials.length, modes = [];
    for (let i = 0; i < n; i++) {
      const s = Math.max(0, (i - 0.5) / (n - 1));
      const w = windows.find((w) => s >= w.s_left && s < w.s_right);
      const mode = w ? w.mode : 0;
      modes.push(mode);
      this.linkMaterials[i]?.color.setHex(MODE_COLOURS[mode] ?? MODE_COLOURS[0]);
    }
    return modes;
  }

  /// Moves the camera by as much as the body's centre (ROS axes) moved: it keeps its view of the body.
  follow(centre, target) {
    const at = new THREE.Vector3(centre.x, centre.z, -centre.y); // ROS -> three.js axes
    this.camera.position.add(at.clone().sub(target));
    target.copy(at);
  }

  /// Where a point of the world (ROS axes) is drawn: pixel x, y of the canvas.
  project(p) {
    const v = new THREE.Vector3(p.x, p.z ?? 0, -p.y).project(this.camera);
    const c = this.canvas;
    return { x: ((v.x + 1) / 2) * c.width, y: ((1 - v.y) / 2) * c.height };
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}
