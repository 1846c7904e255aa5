// The 3D run video's frames: the live page's scene (scene.js) drawn from a recording, one frame
// at a time, at a fixed size, the camera following the body, with a text overlay (time,
// strategy, distance) in the browser's own font. Driven by tools/video/render_run_3d.mjs:
//   snakeRender.setup({width, height, urdf, markers})  once
//   snakeRender.frame({transforms, windows, centre, lines}) -> {jpeg (data URL), camera (16)}
import { SnakeScene } from "./scene.js";
import * as THREE from "three";

let snake = null, out = null, target = null;

function setup({ width, height, urdf, markers }) {
  snake = new SnakeScene(width, height);
  snake.buildRobot(urdf);
  snake.buildObstacles(markers);
  out = document.getElementById("frame");
  out.width = width;
  out.height = height;
  target = new THREE.Vector3();
  return { links: snake.links, obstacles: snake.obstacles };
}

function frame({ transforms, windows, centre, lines }) {
  for (const t of transforms) snake.place(t.child, t.translation, t.rotation);
  if (windows) snake.colourByWindows(windows);
  if (centre) {
    snake.follow(centre, target);
    snake.camera.lookAt(target);
  }
  snake.render();
  const g = out.getContext("2d");
  g.drawImage(snake.canvas, 0, 0);
  const size = Math.round(out.height / 24);
  g.font = `${size}px "DejaVu Sans", "Liberation Sans", sans-serif`;
  const pad = size * 0.6, w = Math.max(...lines.map((l) => g.measureText(l).width)) + 2 * pad;
  g.fillStyle = "rgba(255,255,255,0.8)";
  g.fillRect(0, 0, w, lines.length * size * 1.3 + pad);
  g.fillStyle = "#222";
  lines.forEach((l, i) => g.fillText(l, pad, pad + size * (1 + 1.3 * i) - size * 0.25));
  // The camera as a matrix from ROS world coordinates to clip space (the test projects with it).
  snake.world.updateMatrixWorld();
  const m = new THREE.Matrix4().multiplyMatrices(snake.camera.projectionMatrix, snake.camera.matrixWorldInverse)
    .multiply(snake.world.matrixWorld);
  return { jpeg: out.toDataURL("image/jpeg", 0.9), camera: m.elements };
}

window.snakeRender = { setup, frame };
window.snakeRenderReady = true;
