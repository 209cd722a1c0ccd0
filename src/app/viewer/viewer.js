// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The gait viewer: plays the embedded episodes in 3-D (three.js) beside h(t) and d(t).
(function () {
  "use strict";

  // ---- The data: one JSON block, arrays as base64 little-endian float32 / int32 / uint8.
  const data = JSON.parse(document.getElementById("strider-data").textContent);

  function bytes(b64) {
    const text = atob(b64);
    const out = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) out[i] = text.charCodeAt(i);
    return out.buffer;
  }
  const f32 = (b64) => new Float32Array(bytes(b64));
  const i32 = (b64) => new Int32Array(bytes(b64));
  const u8 = (b64) => new Uint8Array(bytes(b64));

  // The episode's result (a JSON object as text, from the run or the file), or null.
  function result(text) {
    try {
      return text ? JSON.parse(text) : null;
    } catch (e) {
      return null;
    }
  }

  const colours = [0x3b6fb6, 0xb65a3b];
  const cssColours = ["#3b6fb6", "#b65a3b"];
  const lane = 1.2; // m between robots side by side (along y)

  const robots = data.robots.map((r, k) => {
    const robot = {
      label: r.label, model: r.model, info: result(r.result), n: r.samples,
      bodies: r.body_names.length, joints: r.joint_names.length,
      bodyNames: r.body_names, jointBodies: r.joint_bodies, shapes: r.shapes,
      step: i32(r.step), time: f32(r.time), com: f32(r.centre_of_mass),
      left: f32(r.left_foot), right: f32(r.right_foot), contact: u8(r.foot_contact),
      positions: f32(r.body_positions), anchors: f32(r.joint_anchors),
      orientations: r.body_orientations ? f32(r.body_orientations) : null,
      y: k * lane - (data.robots.length - 1) * lane / 2, colour: colours[k % 2], css: cssColours[k % 2],
    };
    // Solid bodies need both shapes and orientations; older files are drawn as sticks.
    robot.solid = robot.orientations !== null && robot.shapes.length > 0;
    return robot;
  });
  const tEnd = Math.max(...robots.map((r) => (r.n > 0 ? r.time[r.n - 1] : 0)));
  const tStart = Math.min(...robots.map((r) => (r.n > 0 ? r.time[0] : 0)));

  // The sample shown at time t: the last one at or before t.
  function indexAt(robot, t) {
    let lo = 0, hi = robot.n - 1;
    if (hi < 0) return -1;
    if (t <= robot.time[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (robot.time[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  // Bodies that are a foot or hang from one (toes): coloured while that foot touches.
  function footSide(robot) {
    const side = new Array(robot.bodies).fill(-1);
    side[robot.bodyNames.indexOf("left_foot")] = 0;
    side[robot.bodyNames.indexOf("right_foot")] = 1;
    for (let pass = 0; pass < robot.joints; ++pass) {
      for (const [parent, child] of robot.jointBodies) {
        if (side[parent] >= 0 && side[child] < 0) side[child] = side[parent];
      }
    }
    return side;
  }

  // ---- The scene: z up, the ground z = 0 with a 0.1 m grid, metre lines and their marks.
  const canvas = document.getElementById("scene");
  const renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe6ec);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.02, 200);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667766, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(2, -3, 5);
  scene.add(sun);

  let xMin = 0, xMax = 1;
  for (const r of robots) {
    for (let i = 0; i < r.n; ++i) {
      xMin = Math.min(xMin, r.com[3 * i]);
      xMax = Math.max(xMax, r.com[3 * i]);
    }
  }
  const x0 = Math.floor(xMin) - 2, x1 = Math.ceil(xMax) + 3;
  const yHalf = Math.max(2, robots.length * lane);
  {
    const ground = new THREE.Mesh(new THREE.PlaneBufferGeometry(x1 - x0, 2 * yHalf),
                                  new THREE.MeshLambertMaterial({ color: 0xc9cfc3 }));
    ground.position.set((x0 + x1) / 2, 0, -0.001);
    scene.add(ground);
    const fine = [], metre = [];
    for (let x = x0; x <= x1 + 1e-9; x += 0.1) {
      const line = Math.abs(x - Math.round(x)) < 1e-6 ? metre : fine;
      line.push(x, -yHalf, 0, x, yHalf, 0);
    }
    for (let y = -yHalf; y <= yHalf + 1e-9; y += 0.1) {
      const line = Math.abs(y - Math.round(y)) < 1e-6 ? metre : fine;
      line.push(x0, y, 0, x1, y, 0);
    }
    const lines = (points, colour) => {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(points, 3));
      return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: colour }));
    };
    scene.add(lines(fine, 0xb4baae));
    scene.add(lines(metre, 0x6d7368));
    // The marks run just beside the robots (on the camera's side), every metre of x.
    const markY = -(robots.length * lane) / 2 - 0.2;
    for (let x = x0; x <= x1; ++x) scene.add(mark("x = " + x + " m", x, markY));
  }

  // A distance mark: text on a sprite lying on the ground.
  function mark(text, x, y) {
    const c = document.createElement("canvas");
    c.width = 256; c.height = 64;
    const g = c.getContext("2d");
    g.font = "bold 40px sans-serif";
    g.fillStyle = "#333";
    g.textAlign = "center";
    g.textBaseline = "middle";
    g.fillText(text, 128, 32);
    const texture = new THREE.CanvasTexture(c);
    const plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(0.5, 0.125),
                                 new THREE.MeshBasicMaterial({ map: texture, transparent: true }));
    plane.position.set(x + 0.27, y, 0.002); // the text starts at its mark
    return plane;
  }

  // ---- The robots: a group per body (moved and turned each frame) holding its shapes,
  // or for files without orientations a stick figure of bodies, anchors and joints.
  function capsule(radius, length, material) {
    const group = new THREE.Group();
    const cylinder = Math.max(0, length - 2 * radius);
    const c = new THREE.Mesh(new THREE.CylinderBufferGeometry(radius, radius, cylinder, 20), material);
    c.rotation.x = Math.PI / 2; // three.js cylinders lie along y; ODE's capsules along z
    group.add(c);
    for (const end of [-1, 1]) {
      const s = new THREE.Mesh(new THREE.SphereBufferGeometry(radius, 20, 12), material);
      s.position.z = end * cylinder / 2;
      group.add(s);
    }
    return group;
  }

  const footColour = [new THREE.Color(0x2e9d4a), new THREE.Color(0xd08a1c)]; // left, right
  for (const r of robots) {
    r.side = footSide(r);
    r.root = new THREE.Group();
    r.root.position.y = r.y;
    scene.add(r.root);
    r.materials = [];
    if (r.solid) {
      r.groups = [];
      for (let b = 0; b < r.bodies; ++b) {
        const material = new THREE.MeshLambertMaterial({ color: r.colour });
        r.materials.push(material);
        const group = new THREE.Group();
        r.groups.push(group);
        r.root.add(group);
      }
      for (const s of r.shapes) {
        const m = r.materials[s.body];
        const mesh = s.kind === "box" ? new THREE.Mesh(new THREE.BoxBufferGeometry(s.size[0], s.size[1], s.size[2]), m)
                                      : capsule(s.size[0], s.size[1], m);
        mesh.position.set(s.offset[0], s.offset[1], s.offset[2]);
        r.groups[s.body].add(mesh);
      }
    } else {
      const g = new THREE.BufferGeometry();
      r.stick = new Float32Array(r.joints * 4 * 3);
      g.setAttribute("position", new THREE.BufferAttribute(r.stick, 3));
      r.stickLines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: r.colour }));
      r.root.add(r.stickLines);
      r.dots = [];
      for (let b = 0; b < r.bodies; ++b) {
        const material = new THREE.MeshLambertMaterial({ color: r.colour });
        r.materials.push(material);
        const dot = new THREE.Mesh(new THREE.SphereBufferGeometry(0.025, 12, 8), material);
        r.dots.push(dot);
        r.root.add(dot);
      }
    }
    // The centre of mass: its whole track on the ground, and where it is now.
    const track = [];
    for (let i = 0; i < r.n; ++i) track.push(r.com[3 * i], r.com[3 * i + 1], 0.003);
    const tg = new THREE.BufferGeometry();
    tg.setAttribute("position", new THREE.Float32BufferAttribute(track, 3));
    r.root.add(new THREE.Line(tg, new THREE.LineBasicMaterial({ color: 0xaa2222 })));
    r.comDot = new THREE.Mesh(new THREE.SphereBufferGeometry(0.03, 12, 8),
                              new THREE.MeshBasicMaterial({ color: 0xaa2222 }));
    r.root.add(r.comDot);
    r.comShadow = new THREE.Mesh(new THREE.CircleBufferGeometry(0.04, 16),
                                 new THREE.MeshBasicMaterial({ color: 0xaa2222 }));
    r.root.add(r.comShadow);
  }

  function pose(r, i) {
    if (i < 0) return;
    const p = r.positions, q = r.orientations;
    const base = new THREE.Color(r.colour);
    for (let b = 0; b < r.bodies; ++b) {
      const o = 3 * (i * r.bodies + b);
      const side = r.side[b];
      r.materials[b].color.copy(side >= 0 && r.contact[2 * i + side] ? footColour[side] : base);
      if (r.solid) {
        const g = r.groups[b];
        g.position.set(p[o], p[o + 1], p[o + 2]);
        const k = 4 * (i * r.bodies + b); // stored w, x, y, z; three.js wants x, y, z, w
        g.quaternion.set(q[k + 1], q[k + 2], q[k + 3], q[k]);
      } else {
        r.dots[b].position.set(p[o], p[o + 1], p[o + 2]);
      }
    }
    if (!r.solid) {
      for (let j = 0; j < r.joints; ++j) {
        const a = 3 * (i * r.joints + j);
        const [parent, child] = r.jointBodies[j];
        const pp = 3 * (i * r.bodies + parent), pc = 3 * (i * r.bodies + child);
        const seg = [p[pp], p[pp + 1], p[pp + 2], r.anchors[a], r.anchors[a + 1], r.anchors[a + 2],
                     r.anchors[a], r.anchors[a + 1], r.anchors[a + 2], p[pc], p[pc + 1], p[pc + 2]];
        r.stick.set(seg, 12 * j);
      }
      r.stickLines.geometry.attributes.position.needsUpdate = true;
    }
    r.comDot.position.set(r.com[3 * i], r.com[3 * i + 1], r.com[3 * i + 2]);
    r.comShadow.position.set(r.com[3 * i], r.com[3 * i + 1], 0.004);
  }

  // ---- The camera: orbits a target by dragging, zooms by the wheel; the target follows
  // the robots' centre of mass or stays where it is.
  const view = { azimuth: -1.25, elevation: 0.28, radius: 3.6, target: new THREE.Vector3(0, 0, 0.7) };
  function placeCamera() {
    const c = Math.cos(view.elevation);
    camera.position.set(view.target.x + view.radius * c * Math.cos(view.azimuth),
                        view.target.y + view.radius * c * Math.sin(view.azimuth),
                        view.target.z + view.radius * Math.sin(view.elevation));
    camera.lookAt(view.target);
  }
  let drag = null;
  canvas.addEventListener("pointerdown", (e) => { drag = { x: e.clientX, y: e.clientY }; });
  window.addEventListener("pointerup", () => { drag = null; });
  window.addEventListener("pointermove", (e) => {
    if (!drag) return;
    view.azimuth -= (e.clientX - drag.x) * 0.008;
    view.elevation = Math.min(1.5, Math.max(0.02, view.elevation + (e.clientY - drag.y) * 0.008));
    drag = { x: e.clientX, y: e.clientY };
    draw();
  });
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    view.radius = Math.min(40, Math.max(0.5, view.radius * Math.exp(e.deltaY * 0.001)));
    draw();
  }, { passive: false });

  // ---- The plots: h(t) of both feet with the support phases below, d(t); a cursor at t.
  const plotH = document.getElementById("plot-h"), plotD = document.getElementById("plot-d");
  const pad = { left: 70, right: 16, top: 14, bottom: 46 };
  function axes(c, yMin, yMax, unit) {
    const g = c.getContext("2d");
    g.clearRect(0, 0, c.width, c.height);
    g.font = "22px sans-serif";
    g.fillStyle = "#333";
    g.strokeStyle = "#999";
    g.lineWidth = 1;
    const w = c.width - pad.left - pad.right, h = c.height - pad.top - pad.bottom;
    const X = (t) => pad.left + (tEnd > tStart ? (t - tStart) / (tEnd - tStart) : 0) * w;
    const Y = (v) => pad.top + (1 - (v - yMin) / (yMax - yMin || 1)) * h;
    g.strokeRect(pad.left, pad.top, w, h);
    g.textAlign = "center";
    const tick = niceStep((tEnd - tStart) / 6);
    for (let t = Math.ceil(tStart / tick) * tick; t <= tEnd + 1e-9; t += tick) {
      g.fillText(+t.toFixed(3) + "", X(t), c.height - pad.bottom + 24);
    }
    g.fillText("t (s)", pad.left + w / 2, c.height - 4);
    g.textAlign = "right";
    const vtick = niceStep((yMax - yMin) / 4);
    for (let v = Math.ceil(yMin / vtick) * vtick; v <= yMax + 1e-12; v += vtick) {
      g.fillText(+v.toFixed(4) + "", pad.left - 6, Y(v) + 7);
    }
    g.save();
    g.translate(18, pad.top + h / 2);
    g.rotate(-Math.PI / 2);
    g.textAlign = "center";
    g.fillText(unit, 0, 0);
    g.restore();
    return { g: g, X: X, Y: Y };
  }
  function niceStep(raw) {
    if (!(raw > 0)) return 1;
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 5, 10]) if (raw <= m * p) return m * p;
    return 10 * p;
  }
  function series(a, r, values, stride, offset, colour, dash) {
    const g = a.g;
    g.strokeStyle = colour;
    g.lineWidth = 2;
    g.setLineDash(dash);
    g.beginPath();
    for (let i = 0; i < r.n; ++i) {
      const x = a.X(r.time[i]), y = a.Y(values(i));
      if (i === 0) g.moveTo(x, y); else g.lineTo(x, y);
    }
    g.stroke();
    g.setLineDash([]);
  }
  let plotImages = [];
  function drawPlots() {
    let hMax = 0.01;
    let dMin = 0, dMax = 0.01;
    for (const r of robots) {
      for (let i = 0; i < r.n; ++i) {
        hMax = Math.max(hMax, r.left[3 * i + 2], r.right[3 * i + 2]);
        const d = r.com[3 * i] - r.com[0];
        dMin = Math.min(dMin, d);
        dMax = Math.max(dMax, d);
      }
    }
    // h(t): the support phases as bars under the curves (Fig. 5), one row per foot and robot.
    const rows = 2 * robots.length, bar = 0.06 * hMax;
    const ah = axes(plotH, -bar * (rows + 0.5), hMax * 1.05, "h (m)");
    robots.forEach((r, k) => {
      const dash = k === 0 ? [] : [8, 5];
      series(ah, r, (i) => r.left[3 * i + 2], 3, 2, "#2e9d4a", dash);
      series(ah, r, (i) => r.right[3 * i + 2], 3, 2, "#d08a1c", dash);
      for (let side = 0; side < 2; ++side) {
        const row = 2 * k + side;
        const top = ah.Y(-bar * (row + 0.25)), bottom = ah.Y(-bar * (row + 1));
        ah.g.fillStyle = side === 0 ? "#2e9d4a" : "#d08a1c";
        for (let i = 0; i < r.n; ++i) {
          if (!r.contact[2 * i + side]) continue;
          const t1 = i + 1 < r.n ? r.time[i + 1] : r.time[i];
          ah.g.fillRect(ah.X(r.time[i]), top, Math.max(1, ah.X(t1) - ah.X(r.time[i])), bottom - top);
        }
      }
    });
    const ad = axes(plotD, dMin - 0.05 * (dMax - dMin), dMax + 0.05 * (dMax - dMin), "d (m)");
    robots.forEach((r, k) => series(ad, r, (i) => r.com[3 * i] - r.com[0], 3, 0, r.css, k === 0 ? [] : [8, 5]));
    plotImages = [[plotH, ah, plotH.getContext("2d").getImageData(0, 0, plotH.width, plotH.height)],
                  [plotD, ad, plotD.getContext("2d").getImageData(0, 0, plotD.width, plotD.height)]];
    const legend = document.getElementById("legend");
    legend.innerHTML = "";
    const item = (colour, text) => {
      const div = document.createElement("div");
      const sw = document.createElement("span");
      sw.className = "swatch";
      sw.style.background = colour;
      div.appendChild(sw);
      div.appendChild(document.createTextNode(text));
      legend.appendChild(div);
    };
    item("#2e9d4a", "left foot (h and support; the foot turns this colour while it touches)");
    item("#d08a1c", "right foot");
    item("#aa2222", "centre of mass and its track on the ground");
    robots.forEach((r, k) => item(r.css, r.label + (k > 0 ? " (dashed in the plots)" : "")));
  }
  function drawCursors() {
    for (const [c, a, image] of plotImages) {
      const g = c.getContext("2d");
      g.putImageData(image, 0, 0);
      g.strokeStyle = "#c00";
      g.lineWidth = 2;
      g.beginPath();
      g.moveTo(a.X(state.t), pad.top);
      g.lineTo(a.X(state.t), c.height - pad.bottom);
      g.stroke();
    }
  }
  for (const c of [plotH, plotD]) {
    c.addEventListener("pointerdown", (e) => {
      const box = c.getBoundingClientRect();
      const x = (e.clientX - box.left) * c.width / box.width;
      const w = c.width - pad.left - pad.right;
      seek(tStart + (x - pad.left) / w * (tEnd - tStart));
    });
  }

  // ---- The head-up text: time, and per robot its label and result.
  const hud = document.getElementById("hud");
  function fmt(v, digits, unit) { return typeof v === "number" ? v.toFixed(digits) + unit : "–"; }
  function hudText() {
    hud.innerHTML = "";
    for (const r of robots) {
      const div = document.createElement("div");
      div.className = "robot";
      div.style.color = r.css;
      let text = r.label + " — " + r.model + (r.solid ? "" : " (stick figure: no orientations in the file)");
      if (r.info) {
        text += " · fitness " + fmt(r.info.fitness, 3, "") + " · distance " + fmt(r.info.distance_m, 3, " m") +
                " · speed " + fmt(r.info.mean_speed_mps, 3, " m/s") + " · " + (r.info.termination || "");
      }
      div.textContent = text;
      hud.appendChild(div);
    }
  }

  // ---- Time: play, pause, speed, the slider and the clock.
  const state = { t: tStart, playing: true, speed: 1, last: null };
  const slider = document.getElementById("time"), clock = document.getElementById("clock");
  const playButton = document.getElementById("play"), follow = document.getElementById("follow");
  function seek(t) {
    state.t = Math.min(tEnd, Math.max(tStart, t));
    draw();
  }
  function setPlaying(on) {
    state.playing = on;
    state.last = null;
    playButton.textContent = on ? "pause" : "play";
  }
  playButton.addEventListener("click", () => setPlaying(!state.playing));
  document.getElementById("speed").addEventListener("change", (e) => { state.speed = +e.target.value; });
  slider.addEventListener("input", () => seek(tStart + slider.value / 1000 * (tEnd - tStart)));
  follow.addEventListener("change", draw);
  window.addEventListener("keydown", (e) => {
    if (e.key === " ") { e.preventDefault(); setPlaying(!state.playing); }
  });

  function draw() {
    let cx = 0, cy = 0, cz = 0, count = 0;
    for (const r of robots) {
      const i = indexAt(r, state.t);
      pose(r, i);
      if (i >= 0) { cx += r.com[3 * i]; cy += r.com[3 * i + 1] + r.y; cz += r.com[3 * i + 2]; ++count; }
    }
    if (follow.checked && count > 0) view.target.set(cx / count, cy / count, Math.max(0.3, cz / count));
    placeCamera();
    renderer.render(scene, camera);
    slider.value = tEnd > tStart ? Math.round((state.t - tStart) / (tEnd - tStart) * 1000) : 0;
    clock.textContent = "t = " + state.t.toFixed(2) + " s of " + tEnd.toFixed(2) + " s";
    drawCursors();
  }

  function resize() {
    const box = canvas.parentElement.getBoundingClientRect();
    renderer.setSize(Math.max(1, box.width), Math.max(1, box.height), false);
    camera.aspect = Math.max(1, box.width) / Math.max(1, box.height);
    camera.updateProjectionMatrix();
    draw();
  }
  window.addEventListener("resize", resize);

  function frame(now) {
    if (state.playing) {
      if (state.last !== null) {
        state.t += (now - state.last) / 1000 * state.speed;
        if (state.t > tEnd) state.t = tStart; // loop
      }
      state.last = now;
      draw();
    }
    requestAnimationFrame(frame);
  }

  // A time in the address (walk.html#t=2.5) opens paused there; #play starts playing from it.
  function fromHash() {
    const params = new URLSearchParams(location.hash.slice(1));
    if (params.has("t")) {
      setPlaying(params.has("play"));
      seek(parseFloat(params.get("t")) || 0);
    }
  }
  window.addEventListener("hashchange", fromHash);

  hudText();
  drawPlots();
  resize();
  fromHash();
  requestAnimationFrame(frame);
  // For tests and notebooks: the current time, seeking, and that the page is ready.
  window.strider = { seek: (t) => { setPlaying(false); seek(t); }, time: () => state.t, robots: robots.length, ready: true };
})();
