// tmav replay player: a hand-written 3-D view of recorded runs on a 2-D canvas (a
// perspective projection, drawn back to front), with no library and no network access.
// Part of tmav (MIT licence). Each frame is a pure function of the slider's time and of
// the view (orbit, zoom); the clock only moves the slider while playing, so a frozen clock
// gives the same frames.
(function () {
  "use strict";

  const MISSING = -32768;
  const FOV = 0.8; // vertical field of view, rad
  const COLOURS = {
    path: "#222222", reference: "#E69F00", anchor: "#0072B2", start: "#000000",
    disturbance: "#882255", wind: "#56B4E9", thrust: "#D55E00", slack: "#999999",
    bodyX: "#D62728", bodyY: "#2CA02C", bodyZ: "#1F77B4", arm: "#444444", grid: "#E4E4E4",
    base: "#0072B2", text: "#111111",
  };
  // The tension colour ramp: blue (no tension), green, orange, red (the run's largest).
  const RAMP = [[0, [49, 111, 196]], [0.35, [0, 158, 115]], [0.65, [230, 159, 0]], [1, [213, 50, 0]]];

  // ---- decoding -------------------------------------------------------------------------
  function decode(channel, count) {
    const out = new Float64Array(count);
    if (channel === undefined) {
      out.fill(NaN);
      return out;
    }
    if ("c" in channel) {
      out.fill(channel.c === null ? NaN : channel.c);
      return out;
    }
    const bytes = atob(channel.d);
    for (let i = 0; i < count; i++) {
      let q = bytes.charCodeAt(2 * i) | (bytes.charCodeAt(2 * i + 1) << 8);
      if (q >= 32768) q -= 65536;
      out[i] = q === MISSING ? NaN : channel.o + channel.s * q;
    }
    return out;
  }

  // The frame at or before `t` and the fraction of the way to the next one.
  function locate(times, t) {
    const n = times.length;
    if (!(t > times[0])) return { i: 0, f: 0 };
    if (t >= times[n - 1]) return { i: n - 1, f: 0 };
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    const span = times[hi] - times[lo];
    return { i: lo, f: span > 0 ? (t - times[lo]) / span : 0 };
  }

  function lerp(values, at) {
    const a = values[at.i];
    const b = values[Math.min(at.i + 1, values.length - 1)];
    if (Number.isNaN(b) || at.f === 0) return a;
    if (Number.isNaN(a)) return b;
    return a + at.f * (b - a);
  }

  // ---- vectors --------------------------------------------------------------------------
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const scale = (a, k) => [a[0] * k, a[1] * k, a[2] * k];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => Math.sqrt(dot(a, a));
  const finite = (a) => a !== null && Number.isFinite(a[0]) && Number.isFinite(a[1]) && Number.isFinite(a[2]);

  // Rotates `v` by the unit quaternion `q` = [w, x, y, z] (body to world).
  function rotate(q, v) {
    const u = [q[1], q[2], q[3]];
    const t = scale(cross(u, v), 2);
    return add(add(v, scale(t, q[0])), cross(u, t));
  }

  function niceStep(span) {
    if (!(span > 0) || !Number.isFinite(span)) return 1;
    const power = Math.pow(10, Math.floor(Math.log10(span)));
    const m = span / power;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * power;
  }

  function tensionColour(fraction) {
    const u = Math.min(1, Math.max(0, fraction));
    for (let k = 1; k < RAMP.length; k++) {
      if (u <= RAMP[k][0]) {
        const [u0, c0] = RAMP[k - 1], [u1, c1] = RAMP[k];
        const f = (u - u0) / (u1 - u0);
        const c = [0, 1, 2].map((j) => Math.round(c0[j] + f * (c1[j] - c0[j])));
        return "rgb(" + c.join(",") + ")";
      }
    }
    return "rgb(213,50,0)";
  }

  // ---- the player -----------------------------------------------------------------------
  function Player(root, data) {
    this.root = root;
    this.data = data;
    this.canvas = root.querySelector("canvas");
    this.context = this.canvas.getContext("2d");
    this.slider = root.querySelector(".replay-time");
    this.clock = root.querySelector(".replay-clock");
    this.button = root.querySelector(".replay-play");
    this.speedSelect = root.querySelector(".replay-speed");
    this.times = Float64Array.from(data.times);
    const n = this.times.length;
    this.ch = {};
    for (const name of Object.keys(data.ch)) this.ch[name] = decode(data.ch[name], n);
    this.steps = {};
    for (const name of Object.keys(data.ch)) this.steps[name] = "s" in data.ch[name] ? data.ch[name].s : 0;
    this.tether = null;
    if (data.tether) {
      const t = data.tether, count = t.times.length * t.nodes;
      this.tether = { times: Float64Array.from(t.times), nodes: t.nodes, x: decode(t.x, count), y: decode(t.y, count), z: decode(t.z, count), T: decode(t.T, count) };
    }
    const s = data.scene;
    const lo = s.lo, hi = s.hi;
    this.diagonal = Math.max(1, norm(sub(hi, lo)));
    this.centre = scale(add(lo, hi), 0.5);
    // The vehicle is drawn enlarged (5 % of the scene's diagonal, at least 0.15 m), but never
    // larger than a tenth of its typical distance to the tether's lower end, so that on a
    // long moving-base run (a 560 m truck path, a 16 m tether) it does not hide its tether.
    this.reach = this.tetherReach();
    const cap = this.reach === null ? Infinity : 0.1 * this.reach;
    this.arm = Math.max(0.15, Math.min(0.05 * this.diagonal, cap));
    this.ground = s.ground === null ? Math.min(0, lo[2]) : s.ground;
    this.tensionReference = s.setpoint !== null && s.setpoint > 0 ? s.setpoint : Math.max(s.tensionMax / 20, 1e-9);
    this.rotorOffsets = this.rotorLayout();
    this.time = this.times[0];
    this.playing = false;
    this.lastStamp = null;
    this.draws = 0;
    this.followBox = root.querySelector(".replay-follow");
    // Following the vehicle is on from the start when the scene is so much larger than the
    // tether that the whole scene shows the vehicle and its tether as a few pixels.
    if (this.followBox !== null) this.followBox.checked = this.reach !== null && this.diagonal > 8 * this.reach;
    this.resetView();
    this.bind();
    this.draw();
  }

  // The median distance from the vehicle to the tether's lower end over the frames; null
  // without a tether (or without a finite distance).
  Player.prototype.tetherReach = function () {
    const anchor = this.data.scene.anchor;
    if (anchor === null && !("bx" in this.ch)) return null;
    const distances = [];
    for (let i = 0; i < this.times.length; i++) {
      const at = (p) => [this.ch[p + "x"][i], this.ch[p + "y"][i], this.ch[p + "z"][i]];
      const lower = "kx" in this.ch ? at("k") : "bx" in this.ch ? at("b") : anchor;
      const d = norm(sub([this.ch.x[i], this.ch.y[i], this.ch.z[i]], lower));
      if (Number.isFinite(d)) distances.push(d);
    }
    if (distances.length === 0) return null;
    distances.sort((a, b) => a - b);
    const median = distances[distances.length >> 1];
    return median > 0 ? median : null;
  };

  Player.prototype.following = function () {
    return this.followBox !== null && this.followBox.checked;
  };

  Player.prototype.rotorLayout = function () {
    const n = this.data.rotors, given = this.data.rotorPositions;
    if (given.length === n && n > 0) {
      const reach = Math.max(...given.map((p) => Math.hypot(p[0], p[1]))) || 1;
      return given.map((p) => scale(p, this.arm / reach));
    }
    const offsets = [];
    for (let k = 0; k < n; k++) {
      const angle = (2 * Math.PI * (k + 0.5)) / n;
      offsets.push([this.arm * Math.cos(angle), this.arm * Math.sin(angle), 0]);
    }
    return offsets;
  };

  // Following, the camera looks at the vehicle from four times its distance to the winch.
  Player.prototype.resetView = function () {
    const distance = this.following() ? 4 * this.reach : 1.3 * this.diagonal;
    this.view = { azimuth: -2.2, elevation: 0.45, distance: distance, target: this.centre.slice() };
  };

  // The recorded state at time `t`: every channel, linear between frames; the quaternion
  // normalised; `slack` from the frame at or before `t`.
  Player.prototype.sample = function (t) {
    const at = locate(this.times, t);
    const out = { t: t, frame: at.i };
    for (const name of Object.keys(this.ch)) out[name] = lerp(this.ch[name], at);
    if ("slack" in this.ch) out.slack = this.ch.slack[at.i];
    if ("qw" in this.ch) {
      const q = [out.qw, out.qx, out.qy, out.qz];
      const length = Math.hypot(q[0], q[1], q[2], q[3]);
      out.q = length > 0 && Number.isFinite(length) ? q.map((c) => c / length) : [1, 0, 0, 0];
    } else {
      out.q = [1, 0, 0, 0];
    }
    return out;
  };

  // The body-frame vector `v` in the world frame at time `t` (for checks of the attitude).
  Player.prototype.bodyAxis = function (t, v) {
    return rotate(this.sample(t).q, v);
  };

  Player.prototype.vector = function (state, prefix) {
    const v = [state[prefix + "x"], state[prefix + "y"], state[prefix + "z"]];
    return prefix + "x" in state && finite(v) ? v : null;
  };

  // ---- projection -----------------------------------------------------------------------
  Player.prototype.camera = function () {
    const v = this.view, w = this.canvas.width, h = this.canvas.height;
    let target = v.target;
    if (this.following()) {
      const state = this.sample(this.time);
      if (finite([state.x, state.y, state.z])) target = [state.x, state.y, state.z];
    }
    const ce = Math.cos(v.elevation), se = Math.sin(v.elevation);
    const ca = Math.cos(v.azimuth), sa = Math.sin(v.azimuth);
    const back = [ce * ca, ce * sa, se];
    const forward = scale(back, -1);
    const right = [-sa, ca, 0];
    return {
      eye: add(target, scale(back, v.distance)), forward: forward, right: right, up: cross(right, forward),
      focal: (0.5 * h) / Math.tan(0.5 * FOV), cx: 0.5 * w, cy: 0.5 * h, near: 1e-3 * v.distance,
    };
  };

  Player.prototype.toCamera = function (cam, p) {
    const d = sub(p, cam.eye);
    return [dot(d, cam.right), dot(d, cam.up), dot(d, cam.forward)];
  };

  Player.prototype.toScreen = function (cam, c) {
    return [cam.cx + (cam.focal * c[0]) / c[2], cam.cy - (cam.focal * c[1]) / c[2]];
  };

  Player.prototype.project = function (cam, p) {
    if (!finite(p)) return null;
    const c = this.toCamera(cam, p);
    return c[2] > cam.near ? this.toScreen(cam, c) : null;
  };

  // A 3-D segment on the screen, cut at the near plane; null when behind the camera.
  Player.prototype.segment = function (cam, a, b) {
    if (!finite(a) || !finite(b)) return null;
    let ca = this.toCamera(cam, a), cb = this.toCamera(cam, b);
    if (ca[2] <= cam.near && cb[2] <= cam.near) return null;
    if (ca[2] <= cam.near || cb[2] <= cam.near) {
      const f = (cam.near - ca[2]) / (cb[2] - ca[2]);
      const cut = add(ca, scale(sub(cb, ca), f));
      if (ca[2] <= cam.near) ca = cut; else cb = cut;
    }
    return [this.toScreen(cam, ca), this.toScreen(cam, cb)];
  };

  Player.prototype.line = function (cam, a, b, colour, width, dash) {
    const s = this.segment(cam, a, b);
    if (s === null) return;
    const g = this.context;
    g.strokeStyle = colour;
    g.lineWidth = width;
    g.setLineDash(dash || []);
    g.beginPath();
    g.moveTo(s[0][0], s[0][1]);
    g.lineTo(s[1][0], s[1][1]);
    g.stroke();
  };

  Player.prototype.polyline = function (cam, points, colour, width, dash) {
    const g = this.context;
    g.strokeStyle = colour;
    g.lineWidth = width;
    g.setLineDash(dash || []);
    g.beginPath();
    let open = false;
    for (let k = 1; k < points.length; k++) {
      const s = this.segment(cam, points[k - 1], points[k]);
      if (s === null) {
        open = false;
        continue;
      }
      if (!open) g.moveTo(s[0][0], s[0][1]);
      g.lineTo(s[1][0], s[1][1]);
      open = true;
    }
    g.stroke();
  };

  Player.prototype.arrow = function (cam, from, vector, colour, label) {
    const to = add(from, vector);
    const s = this.segment(cam, from, to);
    if (s === null || norm(vector) === 0) return;
    const g = this.context;
    this.line(cam, from, to, colour, 2.5);
    const [a, b] = s;
    const angle = Math.atan2(b[1] - a[1], b[0] - a[0]);
    g.setLineDash([]);
    g.fillStyle = colour;
    g.beginPath();
    g.moveTo(b[0], b[1]);
    g.lineTo(b[0] - 10 * Math.cos(angle - 0.4), b[1] - 10 * Math.sin(angle - 0.4));
    g.lineTo(b[0] - 10 * Math.cos(angle + 0.4), b[1] - 10 * Math.sin(angle + 0.4));
    g.closePath();
    g.fill();
    g.font = "12px sans-serif";
    g.fillText(label, b[0] + 6, b[1] - 6);
  };

  Player.prototype.marker = function (cam, p, shape, colour, size, label) {
    const s = this.project(cam, p);
    if (s === null) return;
    const g = this.context;
    g.setLineDash([]);
    g.strokeStyle = colour;
    g.fillStyle = colour;
    g.lineWidth = 2;
    g.beginPath();
    if (shape === "square") {
      g.rect(s[0] - size, s[1] - size, 2 * size, 2 * size);
      g.stroke();
    } else if (shape === "triangle") {
      g.moveTo(s[0], s[1] - size);
      g.lineTo(s[0] + size, s[1] + 0.8 * size);
      g.lineTo(s[0] - size, s[1] + 0.8 * size);
      g.closePath();
      g.fill();
    } else {
      g.arc(s[0], s[1], size, 0, 2 * Math.PI);
      g.stroke();
    }
    if (label) {
      g.font = "12px sans-serif";
      g.fillText(label, s[0] + size + 3, s[1] - size - 2);
    }
  };

  // ---- the scene ------------------------------------------------------------------------
  Player.prototype.drawGround = function (cam) {
    const s = this.data.scene;
    const step = niceStep(Math.max(s.hi[0] - s.lo[0], s.hi[1] - s.lo[1], 1) / 6);
    const x0 = Math.floor(s.lo[0] / step - 1) * step, x1 = Math.ceil(s.hi[0] / step + 1) * step;
    const y0 = Math.floor(s.lo[1] / step - 1) * step, y1 = Math.ceil(s.hi[1] / step + 1) * step;
    const z = this.ground;
    for (let k = 0, x = x0; x <= x1 + 1e-9 * step && k < 60; x += step, k++) this.line(cam, [x, y0, z], [x, y1, z], COLOURS.grid, 1);
    for (let k = 0, y = y0; y <= y1 + 1e-9 * step && k < 60; y += step, k++) this.line(cam, [x0, y, z], [x1, y, z], COLOURS.grid, 1);
    const origin = [0, 0, z];
    const g = this.context;
    for (const [axis, colour, name] of [[[step, 0, 0], COLOURS.bodyX, "x"], [[0, step, 0], COLOURS.bodyY, "y"], [[0, 0, step], COLOURS.bodyZ, "z"]]) {
      this.line(cam, origin, add(origin, axis), colour, 1.5);
      const tip = this.project(cam, add(origin, axis));
      if (tip !== null) {
        g.fillStyle = colour;
        g.font = "12px sans-serif";
        g.fillText(name, tip[0] + 3, tip[1] - 3);
      }
    }
    return step;
  };

  Player.prototype.drawReference = function (cam, state) {
    const s = this.data.scene;
    this.polyline(cam, s.waypoints, COLOURS.reference, 1.5, [8, 5]);
    const labels = new Map();
    s.waypoints.forEach((w, i) => {
      const key = w.join(",");
      labels.set(key, labels.has(key) ? labels.get(key) + ", " + (i + 1) : String(i + 1));
    });
    for (const [key, label] of labels) this.marker(cam, key.split(",").map(Number), "triangle", COLOURS.reference, 6, label);
    this.marker(cam, s.start, "ring", COLOURS.start, 5, "");
    const reference = this.vector(state, "r");
    if (reference !== null) this.marker(cam, reference, "ring", COLOURS.reference, 4, "");
  };

  // The lower end of the tether: a winch or base that moves, or the fixed anchor.
  Player.prototype.lowerEnd = function (state) {
    return this.vector(state, "k") || this.vector(state, "b") || this.data.scene.anchor;
  };

  Player.prototype.drawBase = function (cam, state, at) {
    const base = this.vector(state, "b");
    if (base !== null) {
      const trail = [];
      for (let k = 0; k <= at.i; k++) trail.push([this.ch.bx[k], this.ch.by[k], this.ch.bz[k]]);
      trail.push(base);
      this.polyline(cam, trail, COLOURS.base, 1.5);
      this.marker(cam, base, "square", COLOURS.base, 7, "base");
      // The winch rides on the base at an offset (a ship's winch 8 m up and 10 m aft): the
      // offset as a thin line, so the tether's lower end does not float in the air.
      const winch = this.vector(state, "k");
      if (winch !== null && norm(sub(winch, base)) > 1e-9 * this.diagonal) {
        this.line(cam, base, winch, COLOURS.base, 1.5, [3, 3]);
        this.marker(cam, winch, "ring", COLOURS.base, 4, "winch");
      }
    } else if (this.data.scene.anchor !== null) {
      this.marker(cam, this.data.scene.anchor, "square", COLOURS.anchor, 7, "anchor");
    }
  };

  Player.prototype.drawPath = function (cam, state, at) {
    const points = [];
    for (let k = 0; k <= at.i; k++) points.push([this.ch.x[k], this.ch.y[k], this.ch.z[k]]);
    points.push([state.x, state.y, state.z]);
    this.polyline(cam, points, COLOURS.path, 1.5);
  };

  Player.prototype.colourOf = function (tension) {
    const max = Math.max(this.data.scene.tensionMax, 1e-12);
    const t0 = this.tensionReference;
    return tensionColour(Math.log1p(Math.max(0, tension) / t0) / Math.log1p(max / t0));
  };

  // The viscoelastic tether: straight when taut; when slack, a sagging curve (a parabola
  // in the vertical plane, resting on the ground where it would go below) as long as the
  // deployed length.
  Player.prototype.drawViscoelasticTether = function (cam, state, top) {
    const bottom = this.lowerEnd(state);
    if (bottom === null || !finite(top)) return;
    const chord = norm(sub(top, bottom));
    const length = state.length;
    const slack = state.slack >= 0.5 || (Number.isFinite(length) && length > chord * (1 + 1e-9));
    if (!slack) {
      this.line(cam, bottom, top, this.colourOf(state.tension), 3);
      return;
    }
    const pieces = 24;
    const curve = (sag) => {
      const points = [];
      for (let k = 0; k <= pieces; k++) {
        const u = k / pieces;
        const p = add(bottom, scale(sub(top, bottom), u));
        p[2] = Math.max(this.ground, p[2] - 4 * sag * u * (1 - u));
        points.push(p);
      }
      return points;
    };
    const arc = (points) => points.slice(1).reduce((sum, p, k) => sum + norm(sub(p, points[k])), 0);
    let low = 0, high = Number.isFinite(length) ? Math.max(length, 0) : 0;
    for (let k = 0; k < 40 && high > 0; k++) {
      const mid = 0.5 * (low + high);
      if (arc(curve(mid)) < length) low = mid; else high = mid;
    }
    this.polyline(cam, curve(low), COLOURS.slack, 2, [6, 4]);
  };

  Player.prototype.drawLumpedTether = function (cam, t) {
    const tether = this.tether, at = locate(tether.times, t), n = tether.nodes;
    const node = (k) => {
      const i = at.i * n + k, j = Math.min(at.i + 1, tether.times.length - 1) * n + k;
      const pick = (values) => {
        const a = values[i], b = values[j];
        return Number.isNaN(b) || at.f === 0 ? a : Number.isNaN(a) ? b : a + at.f * (b - a);
      };
      return [pick(tether.x), pick(tether.y), pick(tether.z), pick(tether.T)];
    };
    let previous = null;
    for (let k = 0; k < n; k++) {
      const current = node(k);
      if (previous !== null) {
        const tension = previous[3];
        const taut = Number.isFinite(tension) && tension > 0;
        this.line(cam, previous.slice(0, 3), current.slice(0, 3), taut ? this.colourOf(tension) : COLOURS.slack, 3, taut ? [] : [6, 4]);
      }
      previous = finite(current.slice(0, 3)) ? current : null;
    }
  };

  Player.prototype.drawVehicle = function (cam, state) {
    const centre = [state.x, state.y, state.z];
    if (!finite(centre)) return;
    const q = state.q, arm = this.arm, s = this.data.scene;
    const body = (v) => add(centre, rotate(q, v));
    const rotors = this.rotorOffsets;
    if (rotors.length > 0) {
      const peak = Math.max(s.rotorMax, 1e-12);
      rotors.forEach((offset, k) => {
        const hub = body(offset);
        this.line(cam, centre, hub, COLOURS.arm, 2);
        const disc = [];
        for (let j = 0; j <= 16; j++) {
          const a = (2 * Math.PI * j) / 16;
          disc.push(body(add(offset, [0.35 * arm * Math.cos(a), 0.35 * arm * Math.sin(a), 0])));
        }
        this.polyline(cam, disc, COLOURS.arm, 1);
        const thrust = state["r" + (k + 1)];
        if (Number.isFinite(thrust)) {
          const fraction = Math.max(0, thrust) / peak;
          this.line(cam, hub, body(add(offset, [0, 0, 1.5 * arm * fraction])), tensionColour(fraction), 3);
        }
        const command = state["c" + (k + 1)];
        if (Number.isFinite(command)) {
          const tip = add(offset, [0, 0, 1.5 * arm * Math.max(0, command) / peak]);
          this.line(cam, body(add(tip, [-0.12 * arm, 0, 0])), body(add(tip, [0.12 * arm, 0, 0])), COLOURS.text, 2);
        }
      });
    } else {
      for (let k = 0; k < 8; k++) {
        const a = (2 * Math.PI * (k + 0.5)) / 8;
        this.line(cam, centre, body([arm * Math.cos(a), arm * Math.sin(a), 0]), COLOURS.arm, 2);
      }
      const fmax = s.thrustMax !== null && s.thrustMax > 0 ? s.thrustMax : 1;
      if (Number.isFinite(state.thrust)) this.line(cam, centre, body([0, 0, 2 * arm * Math.max(0, state.thrust) / fmax]), COLOURS.thrust, 3);
    }
    this.line(cam, centre, body([1.6 * arm, 0, 0]), COLOURS.bodyX, 2.5);
    this.line(cam, centre, body([0, 1.6 * arm, 0]), COLOURS.bodyY, 2.5);
    this.line(cam, centre, body([0, 0, 1.6 * arm]), COLOURS.bodyZ, 2.5);
  };

  Player.prototype.drawArrows = function (cam, state) {
    const s = this.data.scene, centre = [state.x, state.y, state.z];
    if (!finite(centre)) return;
    // A fifth of the scene, but at most half the tether's reach (a 112 m arrow would fill a
    // view that follows a truck on a 16 m tether).
    const length = Math.min(0.2 * this.diagonal, this.reach === null ? Infinity : 0.5 * this.reach);
    // Arrows shorter than 1 % of the run's largest are not drawn (a zero force decoded
    // from 16 bits may be a hair off zero).
    const d = this.vector(state, "d");
    if (d !== null && norm(d) > 0.01 * s.disturbanceMax) this.arrow(cam, centre, scale(d, length / s.disturbanceMax), COLOURS.disturbance, norm(d).toFixed(2) + " N");
    const w = this.vector(state, "w");
    if (w !== null && norm(w) > 0.01 * s.windMax) this.arrow(cam, centre, scale(w, length / s.windMax), COLOURS.wind, norm(w).toFixed(2) + " m/s");
  };

  Player.prototype.drawOverlay = function (state, gridStep) {
    const g = this.context, w = this.canvas.width, h = this.canvas.height;
    g.setLineDash([]);
    g.fillStyle = COLOURS.text;
    g.font = "14px sans-serif";
    const lines = [this.data.name, "t = " + state.t.toFixed(2) + " s"];
    if (this.data.scene.anchor !== null || this.tether !== null) {
      lines.push(state.slack >= 0.5 ? "tether slack" : "tension " + (Number.isFinite(state.tension) ? state.tension.toFixed(2) : "-") + " N");
    }
    if (Number.isFinite(state.thrust)) lines.push("thrust " + state.thrust.toFixed(2) + " N");
    lines.push("grid " + gridStep + " m");
    lines.forEach((text, k) => g.fillText(text, 10, 20 + 18 * k));
    const s = this.data.scene;
    if (s.tensionMax > 0) {
      const x0 = w - 230, y0 = h - 34, width = 200;
      for (let k = 0; k < width; k++) {
        g.fillStyle = tensionColour(k / (width - 1));
        g.fillRect(x0 + k, y0, 1, 10);
      }
      g.fillStyle = COLOURS.text;
      g.font = "12px sans-serif";
      g.fillText("tension [N]: 0", x0 - 2, y0 + 24);
      const max = s.tensionMax.toFixed(1);
      g.fillText(max, x0 + width - 6 * max.length, y0 + 24);
      if (s.setpoint !== null && s.setpoint > 0) {
        const u = Math.log1p(s.setpoint / this.tensionReference) / Math.log1p(s.tensionMax / this.tensionReference);
        const x = x0 + Math.min(1, u) * (width - 1);
        g.fillRect(x, y0 - 4, 1, 18);
        g.fillText("T* " + s.setpoint, x - 12, y0 - 7);
      }
    }
  };

  // Draws the frame of the slider's time: a pure function of the time and the view.
  Player.prototype.draw = function () {
    const g = this.context, t = this.time;
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.fillStyle = "#FFFFFF";
    g.fillRect(0, 0, this.canvas.width, this.canvas.height);
    const cam = this.camera();
    const state = this.sample(t);
    const at = locate(this.times, t);
    const gridStep = this.drawGround(cam);
    this.drawReference(cam, state);
    this.drawBase(cam, state, at);
    this.drawPath(cam, state, at);
    const top = add([state.x, state.y, state.z], rotate(state.q, this.data.scene.attach));
    if (this.tether !== null) this.drawLumpedTether(cam, t);
    else if (this.data.scene.anchor !== null || "bx" in this.ch) this.drawViscoelasticTether(cam, state, top);
    this.drawVehicle(cam, state);
    this.drawArrows(cam, state);
    this.drawOverlay(state, gridStep);
    this.clock.textContent = "t = " + t.toFixed(2) + " s";
    this.draws += 1;
  };

  // ---- controls -------------------------------------------------------------------------
  Player.prototype.setTime = function (t) {
    const first = this.times[0], last = this.times[this.times.length - 1];
    this.time = Number.isFinite(t) ? Math.min(last, Math.max(first, t)) : first;
    this.slider.value = String(this.time);
    this.draw();
  };

  Player.prototype.play = function () {
    if (this.time >= this.times[this.times.length - 1]) this.setTime(this.times[0]);
    this.playing = true;
    this.lastStamp = null;
    this.button.textContent = "Pause";
    requestAnimationFrame((stamp) => this.tick(stamp));
  };

  Player.prototype.pause = function () {
    this.playing = false;
    this.button.textContent = "Play";
  };

  // One animation step: the slider advances by the elapsed time times the speed (at most
  // a quarter second per step, so a hidden tab does not jump).
  Player.prototype.tick = function (stamp) {
    if (!this.playing) return;
    if (this.lastStamp !== null && Number.isFinite(stamp)) {
      const elapsed = Math.min(0.25, Math.max(0, (stamp - this.lastStamp) / 1000));
      this.setTime(this.time + elapsed * Number(this.speedSelect.value));
    }
    this.lastStamp = Number.isFinite(stamp) ? stamp : null;
    if (this.time >= this.times[this.times.length - 1]) this.pause();
    else requestAnimationFrame((next) => this.tick(next));
  };

  Player.prototype.bind = function () {
    this.slider.addEventListener("input", () => this.setTime(parseFloat(this.slider.value)));
    this.button.addEventListener("click", () => (this.playing ? this.pause() : this.play()));
    if (this.followBox !== null) {
      this.followBox.addEventListener("change", () => {
        this.resetView();
        this.draw();
      });
    }
    this.root.querySelector(".replay-reset").addEventListener("click", () => {
      this.resetView();
      this.draw();
    });
    const canvas = this.canvas;
    let drag = null;
    canvas.addEventListener("pointerdown", (e) => {
      drag = { x: e.clientX, y: e.clientY };
      if (canvas.setPointerCapture) canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener("pointermove", (e) => {
      if (drag === null) return;
      const ratio = canvas.width / Math.max(1, canvas.clientWidth);
      this.view.azimuth -= 0.01 * ratio * (e.clientX - drag.x);
      this.view.elevation = Math.min(1.5, Math.max(-1.5, this.view.elevation + 0.01 * ratio * (e.clientY - drag.y)));
      drag = { x: e.clientX, y: e.clientY };
      this.draw();
    });
    const release = () => (drag = null);
    canvas.addEventListener("pointerup", release);
    canvas.addEventListener("pointercancel", release);
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      const factor = Math.exp(0.0015 * Math.max(-500, Math.min(500, e.deltaY)));
      this.view.distance = Math.min(50 * this.diagonal, Math.max(0.02 * this.diagonal, this.view.distance * factor));
      this.draw();
    }, { passive: false });
    canvas.addEventListener("dblclick", () => {
      this.resetView();
      this.draw();
    });
  };

  const players = [];
  for (const data of window.tmavReplayData || []) {
    const root = document.getElementById(data.id);
    if (root !== null) players.push(new Player(root, data));
  }
  window.tmavReplay = { players: players };
})();
