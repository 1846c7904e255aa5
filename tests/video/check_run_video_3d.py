#!/usr/bin/python3
"""The 3D run video (snake_launch --video-3d) of a short lockstep demo: one frame per 1/25 s of
sim time, and in two frames the snake's pixels lie where ground_truth.csv has the body, through
the camera each frame was drawn with (run.mp4.frames.json).

usage: check_run_video_3d.py BIN_DIR SOURCE_DIR"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

MODE_COLOURS = [(60, 90, 170), (40, 160, 60), (210, 50, 40)]  # NC, PDC, NDC (scene.js)


def frame_rgb(video, index, width, height):
    raw = subprocess.run(["ffmpeg", "-loglevel", "error", "-i", video, "-vf", f"select=eq(n\\,{index})",
                          "-frames:v", "1", "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         check=True, capture_output=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(height, width, 3).astype(int)


def snake_pixels(rgb):
    mask = np.zeros(rgb.shape[:2], bool)
    for c in MODE_COLOURS:
        mask |= (np.abs(rgb - np.array(c)) < 24).all(axis=2)
    ys, xs = np.nonzero(mask)
    return xs, ys


def project(camera, p, width, height):
    m = np.array(camera).reshape(4, 4).T  # three.js Matrix4.elements: column-major
    clip = m @ np.array([p[0], p[1], p[2], 1.0])
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height


def main():
    bin_dir, source = sys.argv[1], sys.argv[2]
    out = tempfile.mkdtemp(prefix="video3d_")
    duration = 3.0
    ns = f"/video3d_{os.getpid()}"
    run = subprocess.run([os.path.join(bin_dir, "snake_launch"), os.path.join(source, "config/launch/peg_array_demo.yaml"),
                          "--duration", str(duration), "--no-plots", "--video-3d", "--output", out, "--namespace", ns],
                         capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "run.mp4 (3D): frames" in run.stdout, run.stdout
    run_dir = os.path.join(out, os.listdir(out)[0])
    video = os.path.join(run_dir, "run.mp4")
    meta = json.load(open(video + ".frames.json"))
    width, height, fps = meta["width"], meta["height"], meta["fps"]
    frames = meta["frames"]
    probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                            "stream=nb_read_frames,width,height,r_frame_rate", "-of", "json", video],
                           check=True, capture_output=True, text=True)
    stream = json.loads(probe.stdout)["streams"][0]
    # One frame per 1/25 s of sim time, from 0 to the end of the recording.
    assert fps == 25 and stream["r_frame_rate"] == "25/1", stream
    assert int(stream["nb_read_frames"]) == len(frames), (stream, len(frames))
    # t, cx, cy, cz, ..., x0, y0, ... each link's x and y, z0 ... each link's z: by the header's names.
    truth_file = os.path.join(run_dir, "ground_truth.csv")
    header = open(truth_file).readline().strip().split(",")
    truth = np.loadtxt(truth_file, delimiter=",", skiprows=1)
    n_links = sum(1 for h in header if h.startswith("x") and h[1:].isdigit())
    link_columns = [(header.index(f"x{i}"), header.index(f"y{i}"), header.index(f"z{i}")) for i in range(n_links)]
    # The recording runs a little past the duration (the launch stops after it): its last pose.
    recorded = truth[-1, 0]
    assert recorded >= duration, recorded
    assert abs(len(frames) - (int(recorded * fps + 1e-6) + 1)) <= 1, (len(frames), recorded)
    assert all(abs(f["t"] - k / fps) < 1e-9 for k, f in enumerate(frames))
    result = {}
    for index in (len(frames) // 3, len(frames) - 1):
        t = frames[index]["t"]
        row = truth[np.argmin(np.abs(truth[:, 0] - t))]
        xs, ys = snake_pixels(frame_rgb(video, index, width, height))
        assert len(xs) > 500, f"frame {index}: {len(xs)} snake pixels"
        # Each link where ground_truth.csv has it, projected through the frame's camera: a snake
        # pixel within 8 px of it (a link is ~15 px wide here; the end links' frames lie at the
        # body's ends, at the edge of what is drawn).
        misses = []
        for link, (cx, cy, cz) in enumerate(link_columns):
            px, py = project(frames[index]["camera"], (row[cx], row[cy], row[cz]), width, height)
            nearest = float(np.sqrt(np.min((xs - px) ** 2 + (ys - py) ** 2)))
            if nearest > 8.0:
                misses.append((link, round(nearest, 1)))
        result[index] = {"t": t, "pixels": int(len(xs)), "links": n_links, "missed": misses}
        assert n_links == 17 and not misses, result
    print(json.dumps(result))


if __name__ == "__main__":
    main()
