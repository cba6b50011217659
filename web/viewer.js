// viewer.js: the replay viewer (docs/viewer.md). manifest.js hands over the manifest; each
// chunk's script (chunks/chunk_NNNNNN.js) hands over its frames as base64 of zlib-compressed
// bytes, loaded when the time shown needs them. Each channel is quantised between its minimum
// and maximum in the chunk and delta-coded along time (the layout is in src/sim/replay.cpp and
// docs/viewer.md).
'use strict';

(function () {
  const kCachedChunks = 8;      // decoded chunks kept
  const kPalette = ['#e6194b', '#3cb44b', '#ffe119', '#4363d8', '#f58231', '#911eb4', '#46f0f0',
                    '#f032e6', '#bcf60c', '#fabebe', '#008080', '#e6beff', '#9a6324', '#fffac8'];

  // milliseconds since the page began: when this script ran, the manifest came, the 3-D scene
  // was built and the first frame drawn (window.replayTimings, for docs/viewer.md's measurements)
  const timings = { script: performance.now() };
  let manifest = null;
  let threeMissing = false;
  const waiting = new Map();    // chunk index -> resolve of its script's data
  const loading = new Map();    // chunk index -> Promise of its script's data, while it loads
  const decoded = new Map();    // chunk index -> Promise of Float32Array (frames x channels)

  function message(text) {
    const m = document.getElementById('message');
    m.textContent = text;
    m.style.display = 'block';
  }

  // ---- chunks

  function chunkName(i) { return 'chunks/chunk_' + String(i).padStart(6, '0') + '.js'; }

  // one script per chunk at a time, shared by the frames shown and the reading of the whole run
  function chunkScript(i) {
    if (loading.has(i)) return loading.get(i);
    const p = new Promise((resolve, reject) => {
      waiting.set(i, resolve);
      const s = document.createElement('script');
      s.src = chunkName(i);
      s.onerror = () => reject(new Error('cannot load ' + chunkName(i)));
      s.onload = () => s.remove();
      document.head.appendChild(s);
    });
    const done = () => { loading.delete(i); waiting.delete(i); };
    p.then(done, done);
    loading.set(i, p);
    return p;
  }

  // the frames of chunk i, frames x channels; with `only` (channel indices) just those channels
  async function decode(i, base64, only) {
    const text = atob(base64), packed = new Uint8Array(text.length);
    for (let k = 0; k < text.length; ++k) packed[k] = text.charCodeAt(k);
    const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream('deflate'));
    const raw = new Uint8Array(await new Response(stream).arrayBuffer());
    const view = new DataView(raw.buffer);
    if (view.getUint32(0, true) !== 0x43524c50) throw new Error(chunkName(i) + ': not a chunk');
    const n = view.getUint32(4, true), c = view.getUint32(8, true);
    if (c !== manifest.channels) throw new Error(chunkName(i) + ': wrong channel count');
    const levels = 12 + 8 * c, low = levels + 2 * c, high = low + c * n;
    const out = new Float32Array(n * c);
    // the differences summed back, then scaled into each channel's range
    for (const ch of only || Array.from({ length: c }, (_, k) => k)) {
      const lo = view.getFloat32(12 + 4 * ch, true), hi = view.getFloat32(12 + 4 * (c + ch), true);
      const step = (hi - lo) / view.getUint16(levels + 2 * ch, true);
      let q = 0;
      for (let f = 0; f < n; ++f) {
        const d = raw[low + ch * n + f] | (raw[high + ch * n + f] << 8);
        q = (q + ((d >>> 1) ^ -(d & 1))) & 0xffff;
        out[f * c + ch] = lo + step * q;
      }
    }
    if (only) return out;
    // the robot shapes after the first were stored relative to it
    const shapes = manifest.shapes.length;
    for (let f = 0; f < n; ++f)
      for (let s = 1; s < shapes; ++s)
        for (let j = 0; j < 3; ++j) out[f * c + 7 * s + j] += out[f * c + j];
    return out;
  }

  const ready = new Map();       // chunk index -> its decoded frames, once decoded

  function chunk(i) {
    if (!decoded.has(i)) {
      decoded.set(i, chunkScript(i).then((b64) => decode(i, b64)));
      // forget the oldest decoded chunks
      while (decoded.size > kCachedChunks) {
        const oldest = decoded.keys().next().value;
        decoded.delete(oldest);
        ready.delete(oldest);
      }
    }
    return decoded.get(i);
  }

  // the decoded frames of chunk i when ready, else null (and start loading it)
  function chunkNow(i) {
    if (i < 0 || i >= manifest.chunks) return null;
    if (ready.has(i) && decoded.has(i)) return ready.get(i);
    chunk(i).then((v) => {
      if (decoded.has(i)) ready.set(i, v);
      absorb(i, v);
      draw();
    }, (e) => message(String(e)));
    return null;
  }

  // the values of frame f, or null while its chunk loads
  function frameValues(f) {
    const k = Math.floor(f / manifest.chunk_frames);
    const v = chunkNow(k);
    if (!v) return null;
    const c = manifest.channels, at = (f - k * manifest.chunk_frames) * c;
    return v.subarray(at, at + c);
  }

  // ---- the 3-D scene

  let renderer = null, scene = null, camera = null;
  const meshes = [];
  const view = { mode: 'follow', azimuth: -2.4, elevation: 0.45, distance: 2.5, target: null };

  function colour(c) { return new THREE.Color(c[0], c[1], c[2]); }

  function geometry(s) {
    const T = THREE, z = s.size;
    let g;
    if (s.kind === 'box') g = new T.BoxGeometry(z[0], z[1], z[2]);
    else if (s.kind === 'sphere') g = new T.SphereGeometry(z[0], 24, 16);
    else if (s.kind === 'capsule') g = new T.CapsuleGeometry(z[0], z[1], 8, 16);
    else if (s.kind === 'cylinder') g = new T.CylinderGeometry(z[0], z[0], z[1], 24);
    else g = new T.PlaneGeometry(2 * z[0], 2 * z[1]);
    // three's capsules and cylinders lie along y, playful's along z
    if (s.kind === 'capsule' || s.kind === 'cylinder') g.rotateX(Math.PI / 2);
    return g;
  }

  function mesh(s) {
    const material = new THREE.MeshPhongMaterial({
      color: colour(s.colour), shininess: 30, transparent: s.colour[3] < 1, opacity: s.colour[3] });
    const m = new THREE.Mesh(geometry(s), material);
    m.castShadow = true;
    m.receiveShadow = true;
    if (s.position) {
      m.position.set(s.position[0], s.position[1], s.position[2]);
      m.quaternion.set(s.quaternion[1], s.quaternion[2], s.quaternion[3], s.quaternion[0]);
    }
    return m;
  }

  // the checkered ground: 1 m tiles in the renderer's two albedos
  function ground() {
    const c = document.createElement('canvas');
    c.width = c.height = 64;
    const g = c.getContext('2d');
    g.fillStyle = '#a8aba1';
    g.fillRect(0, 0, 64, 64);
    g.fillStyle = '#707873';
    g.fillRect(0, 0, 32, 32);
    g.fillRect(32, 32, 32, 32);
    const t = new THREE.CanvasTexture(c);
    t.wrapS = t.wrapT = THREE.RepeatWrapping;
    t.repeat.set(100, 100);
    t.magFilter = THREE.NearestFilter;
    t.anisotropy = 4;
    const m = new THREE.Mesh(new THREE.PlaneGeometry(200, 200),
                             new THREE.MeshLambertMaterial({ map: t }));
    m.receiveShadow = true;
    return m;
  }

  function buildScene(canvas) {
    const T = THREE;
    renderer = new T.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.shadowMap.enabled = true;
    scene = new T.Scene();
    const sky = new T.Color(0.70, 0.79, 0.88);
    scene.background = sky;
    scene.fog = new T.Fog(sky, 15, 60);
    scene.add(new T.HemisphereLight(0xdde6f0, 0x60584c, 1.2));
    const sun = new T.DirectionalLight(0xfff4e0, 2.0);
    sun.position.set(4, 3, 10);
    sun.castShadow = true;
    sun.shadow.mapSize.set(1024, 1024);
    for (const side of ['left', 'bottom']) sun.shadow.camera[side] = -8;
    for (const side of ['right', 'top']) sun.shadow.camera[side] = 8;
    scene.add(sun);
    scene.add(sun.target);
    view.sun = sun;
    if (manifest.ground) scene.add(ground());
    for (const s of manifest.environment) scene.add(mesh(s));
    for (const s of manifest.shapes) {
      const m = mesh(s);
      meshes.push(m);
      scene.add(m);
    }
    camera = new T.PerspectiveCamera(45, 1, 0.05, 200);
    camera.up.set(0, 0, 1);
    // dragging turns the camera, the wheel moves it nearer or farther
    let drag = null;
    canvas.addEventListener('pointerdown', (e) => { drag = [e.clientX, e.clientY]; });
    window.addEventListener('pointerup', () => { drag = null; });
    window.addEventListener('pointermove', (e) => {
      if (!drag) return;
      view.azimuth -= (e.clientX - drag[0]) * 0.01;
      view.elevation = Math.min(1.5, Math.max(0.05, view.elevation + (e.clientY - drag[1]) * 0.01));
      drag = [e.clientX, e.clientY];
      draw();
    });
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      view.distance = Math.min(80, Math.max(0.3, view.distance * Math.exp(e.deltaY * 0.001)));
      draw();
    }, { passive: false });
  }

  // the robot's size, to place the camera
  function robotExtent() {
    let r = 0.2;
    for (const s of manifest.shapes) r = Math.max(r, s.size[0], s.size[1], s.size[2]);
    return r;
  }

  function drawScene(values) {
    const w = renderer.domElement.clientWidth, h = renderer.domElement.clientHeight;
    const size = renderer.getSize(new THREE.Vector2());
    if (size.x !== w || size.y !== h) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(1, h);
      camera.updateProjectionMatrix();
    }
    // the robot shapes' poses (x, y, z, qw, qx, qy, qz)
    for (let i = 0; i < meshes.length; ++i) {
      const v = 7 * i;
      meshes[i].position.set(values[v], values[v + 1], values[v + 2]);
      meshes[i].quaternion.set(values[v + 4], values[v + 5], values[v + 6], values[v + 3]);
      meshes[i].quaternion.normalize();
    }
    // follow: the camera looks at the main body; orbit: at the middle of the scene
    const focus = new THREE.Vector3();
    const body = ['body_x', 'body_y', 'body_z'].map((n) => manifest.columns.indexOf(n));
    if (view.mode === 'follow' && body.every((k) => k >= 0)) {
      const at = manifest.layout.columns;
      focus.set(values[at + body[0]], values[at + body[1]], values[at + body[2]]);
    } else if (view.mode === 'follow' && meshes.length) {
      focus.copy(meshes[0].position);
    }
    const d = view.mode === 'follow' ? view.distance * robotExtent() * 2 : view.distance * 4;
    camera.position.set(focus.x + d * Math.cos(view.elevation) * Math.cos(view.azimuth),
                        focus.y + d * Math.cos(view.elevation) * Math.sin(view.azimuth),
                        focus.z + d * Math.sin(view.elevation));
    camera.lookAt(focus);
    view.sun.position.set(focus.x + 4, focus.y + 3, focus.z + 10);
    view.sun.target.position.copy(focus);
    renderer.render(scene, camera);
  }

  // ---- plots and heat maps

  function fitCanvas(c) {
    const r = window.devicePixelRatio || 1;
    const w = Math.round(c.clientWidth * r), h = Math.round(c.clientHeight * r);
    if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
    const g = c.getContext('2d');
    g.setTransform(r, 0, 0, r, 0, 0);
    return [g, c.clientWidth, c.clientHeight];
  }

  // the series columns of each plot; each plot holds the whole run, the least and the greatest
  // value of each line per pixel column (lo, hi) and their sum (for the mean), filled in as the
  // chunks are read
  const plots = [];
  const absorbed = new Set();    // chunk indices whose frames are in the plots
  function choosePlots() {
    const cols = manifest.columns;
    const pick = (test) => cols.map((n, i) => [n, i]).filter(([n]) => test(n));
    plots.push({ id: 'plot-sensors', lines: pick((n) => n.startsWith('x_')), range: [-1, 1] });
    plots.push({ id: 'plot-motors', lines: pick((n) => n.startsWith('y_')), range: [-1, 1] });
    const brain = pick((n) => ['E', 'xi_norm', 'feedback', 'norming', 'reward',
                               'learning_factor'].includes(n));
    document.getElementById('brain-title').textContent = brain.length
      ? brain.map(([n]) => n).join(', ') + ' (each scaled to its own range over the run)' : 'brain';
    plots.push({ id: 'plot-brain', lines: brain, range: null });
    // as many pixel columns as the canvas is wide, once
    for (const p of plots) {
      fitCanvas(document.getElementById(p.id));
      p.bins = Math.max(1, document.getElementById(p.id).width);
      p.lo = p.lines.map(() => new Float32Array(p.bins).fill(Infinity));
      p.hi = p.lines.map(() => new Float32Array(p.bins).fill(-Infinity));
      p.sum = p.lines.map(() => new Float64Array(p.bins));
      p.count = p.lines.map(() => new Uint32Array(p.bins));
      p.image = document.createElement('canvas');
      p.dirty = true;
    }
  }

  // the series channels the plots draw
  function plotChannels() {
    const at = manifest.layout.columns, set = new Set();
    for (const p of plots) for (const [, k] of p.lines) set.add(at + k);
    return [...set];
  }

  // puts chunk i's frames into the plots' pixel columns, once
  function absorb(i, values) {
    if (absorbed.has(i)) return;
    absorbed.add(i);
    const c = manifest.channels, at = manifest.layout.columns, frames = manifest.frames;
    const first = i * manifest.chunk_frames;
    const n = Math.min(manifest.chunk_frames, frames - first);
    for (const p of plots) {
      p.dirty = true;
      p.lines.forEach(([, k], li) => {
        const lo = p.lo[li], hi = p.hi[li], sum = p.sum[li], count = p.count[li];
        for (let f = 0; f < n; ++f) {
          const v = values[f * c + at + k];
          if (!Number.isFinite(v)) continue;
          const x = Math.floor((first + f) * p.bins / frames);
          if (v < lo[x]) lo[x] = v;
          if (v > hi[x]) hi[x] = v;
          sum[x] += v;
          ++count[x];
        }
      });
    }
  }

  // reads every chunk in turn for the plots, after the first frame is drawn; only the plotted
  // channels are decoded, and nothing is kept but the pixel columns. A paused page redraws its
  // plots once a second meanwhile: each redraw costs the browser a whole page's composition
  async function readRun() {
    const only = plotChannels();
    let shown = performance.now();
    for (let i = 0; i < manifest.chunks; ++i) {
      if (absorbed.has(i)) continue;
      try {
        const v = ready.get(i) || await decode(i, await chunkScript(i), only);
        absorb(i, v);
      } catch (e) {
        message(String(e));
        absorbed.add(i);
      }
      if (!state.playing && state.frame >= 0 && performance.now() - shown > 1000) {
        drawPlots(state.frame);
        shown = performance.now();
      }
    }
    if (!state.playing && state.frame >= 0) drawPlots(state.frame);
    timings.run = performance.now();
  }

  // the plot's picture of the whole run, at the canvas's size in device pixels
  function renderPlot(p, c) {
    const w = c.width, h = c.height, r = window.devicePixelRatio || 1;
    p.image.width = w;
    p.image.height = h;
    const g = p.image.getContext('2d');
    g.fillStyle = '#111';
    g.fillRect(0, 0, w, h);
    g.strokeStyle = '#333';
    g.lineWidth = r;
    g.beginPath();
    g.moveTo(0, h / 2);
    g.lineTo(w, h / 2);
    g.stroke();
    // an empty pixel column between two filled ones is bridged only where a frame is wider than
    // a pixel column; elsewhere it is a chunk not read yet
    const gap = Math.ceil(p.bins / Math.max(1, manifest.frames)) + 1;
    // where a pixel column holds several frames, the span between least and greatest is pale and
    // the mean a line over it, so that many lines stay apart
    const dense = manifest.frames > 2 * p.bins;
    p.lines.forEach(([name, k], li) => {
      const los = p.lo[li], his = p.hi[li], sum = p.sum[li], count = p.count[li];
      let lo = -1, hi = 1;
      if (!p.range) {
        lo = Infinity; hi = -Infinity;
        for (let x = 0; x < p.bins; ++x) { lo = Math.min(lo, los[x]); hi = Math.max(hi, his[x]); }
        if (!(hi > lo)) { lo = (Number.isFinite(lo) ? lo : 0) - 1; hi = lo + 2; }
      }
      const y = (v) => h - 2 * r - (v - lo) / (hi - lo) * (h - 4 * r);
      g.strokeStyle = kPalette[li % kPalette.length];
      g.lineWidth = r;
      g.globalAlpha = dense ? 0.25 : 1;
      g.beginPath();
      let last = -Infinity;
      for (let x = 0; x < p.bins; ++x) {
        if (!(his[x] >= los[x])) continue;
        const px = (x + 0.5) * w / p.bins;
        if (x - last > gap) g.moveTo(px, y(los[x])); else g.lineTo(px, y(los[x]));
        g.lineTo(px, y(his[x]));
        last = x;
      }
      g.stroke();
      g.globalAlpha = 1;
      if (dense) {
        g.beginPath();
        last = -Infinity;
        for (let x = 0; x < p.bins; ++x) {
          if (!count[x]) continue;
          const px = (x + 0.5) * w / p.bins, py = y(sum[x] / count[x]);
          if (x - last > gap) g.moveTo(px, py); else g.lineTo(px, py);
          last = x;
        }
        g.stroke();
      }
      if (p.lines.length <= 6) {
        g.font = `${10 * r}px sans-serif`;
        g.fillStyle = kPalette[li % kPalette.length];
        g.fillText(name, (4 + 70 * li) * r, 11 * r);
      }
    });
    if (absorbed.size < manifest.chunks) {
      g.font = `${10 * r}px sans-serif`;
      g.fillStyle = '#888';
      g.textAlign = 'right';
      g.fillText(`reading the run: ${Math.floor(100 * absorbed.size / manifest.chunks)} %`,
                 w - 4 * r, h - 4 * r);
    }
    p.dirty = false;
  }

  // the run's picture and a cursor at frame f
  function drawPlot(p, frame) {
    const c = document.getElementById(p.id);
    fitCanvas(c);
    if (p.dirty || p.image.width !== c.width || p.image.height !== c.height) renderPlot(p, c);
    const g = c.getContext('2d');
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.drawImage(p.image, 0, 0);
    const r = Math.max(1, Math.round(window.devicePixelRatio || 1));
    const x = Math.floor((Math.floor(frame * p.bins / manifest.frames) + 0.5) * c.width / p.bins);
    g.fillStyle = '#e0e0e0';
    g.fillRect(x - (r >> 1), 0, r, c.height);
  }

  function drawPlots(frame) { for (const p of plots) drawPlot(p, frame); }

  function drawHeat(k, values) {
    const m = manifest.matrices[k];
    const [g, w, h] = fitCanvas(document.getElementById('heat-' + k));
    g.fillStyle = '#111';
    g.fillRect(0, 0, w, h);
    const at = manifest.layout.matrices[k];
    let scale = 1e-12;
    for (let i = 0; i < m.rows * m.cols; ++i) scale = Math.max(scale, Math.abs(values[at + i]));
    const cw = w / m.cols, ch = (h - 14) / m.rows;
    // blue (negative) through white (0) to red (positive), scaled by the largest entry
    for (let i = 0; i < m.rows; ++i) {
      for (let j = 0; j < m.cols; ++j) {
        const x = values[at + i * m.cols + j] / scale;
        const a = Math.round(255 * (1 - Math.abs(x)));
        g.fillStyle = x >= 0 ? `rgb(255,${a},${a})` : `rgb(${a},${a},255)`;
        g.fillRect(j * cw, 14 + i * ch, Math.ceil(cw), Math.ceil(ch));
      }
    }
    g.fillStyle = '#ccc';
    g.fillText(`${m.name} (${m.rows} x ${m.cols}), |max| ${scale.toPrecision(3)}`, 2, 10);
  }

  // the modes along the scrubber, a colour per label
  const modeColours = new Map();
  function modeColour(label) {
    if (!modeColours.has(label)) modeColours.set(label, kPalette[modeColours.size % kPalette.length]);
    return modeColours.get(label);
  }

  function drawModes() {
    const [g, w, h] = fitCanvas(document.getElementById('modes'));
    g.fillStyle = '#333';
    g.fillRect(0, 0, w, h);
    const modes = manifest.modes;
    const t0 = manifest.start_time, t1 = t0 + Math.max(1, manifest.frames - 1) / manifest.fps;
    modes.forEach((m, i) => {
      const end = i + 1 < modes.length ? modes[i + 1].start : t1;
      const x0 = (m.start - t0) / (t1 - t0) * w, x1 = (end - t0) / (t1 - t0) * w;
      g.fillStyle = modeColour(m.label);
      g.fillRect(x0, 0, Math.max(1, x1 - x0), h);
    });
    // the legend: each label's colour and share of the run
    const legend = document.getElementById('legend');
    legend.textContent = modes.length ? 'modes: ' : '';
    const share = new Map();
    modes.forEach((m, i) => {
      const end = i + 1 < modes.length ? modes[i + 1].start : t1;
      share.set(m.label, (share.get(m.label) || 0) + (end - m.start) / (t1 - t0));
    });
    for (const [label, f] of share) {
      const span = document.createElement('span');
      const swatch = document.createElement('i');
      swatch.style.background = modeColour(label);
      span.append(swatch, `${label} ${(100 * f).toFixed(0)} %`);
      legend.append(span);
    }
  }

  function modeAt(t) {
    let label = '';
    for (const m of manifest.modes) if (m.start <= t) label = m.label;
    return label;
  }

  // ---- playing

  const state = { time: 0, playing: false, speed: 1, last: null, frame: -1 };
  let pending = false;

  function lastFrame() { return Math.max(0, manifest.frames - 1); }

  function draw() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(tick);
  }

  function tick(now) {
    pending = false;
    if (!manifest.frames) return;
    const duration = lastFrame() / manifest.fps;
    if (state.playing && state.last !== null) {
      state.time = Math.min(duration, state.time + (now - state.last) / 1000 * state.speed);
      if (state.time >= duration) setPlaying(false);
    }
    state.last = state.playing ? now : null;
    const frame = Math.min(lastFrame(), Math.round(state.time * manifest.fps));
    const values = frameValues(frame);
    if (values) {
      if (renderer) drawScene(values);
      drawPlots(frame);
      manifest.matrices.forEach((m, k) => drawHeat(k, values));
      state.frame = frame;
      // the next chunk ahead of time
      chunkNow(Math.floor(frame / manifest.chunk_frames) + 1);
    }
    const t = manifest.start_time + state.time;
    document.getElementById('time').textContent =
      `t = ${t.toFixed(2)} s of ${(manifest.start_time + duration).toFixed(2)} s, frame ${frame}`;
    const mode = modeAt(t);
    document.getElementById('mode').textContent = mode ? 'mode: ' + mode : '';
    const scrub = document.getElementById('scrub');
    if (document.activeElement !== scrub || state.playing) scrub.value = state.time;
    if (state.playing || !values) draw();
    else if (values) {
      window.replayFrame = frame;
      keepAddress(frame);
    }
  }

  function setPlaying(on) {
    state.playing = on;
    document.getElementById('play').textContent = on ? 'pause' : 'play';
    draw();
  }

  // play from the start again once the end is reached
  function togglePlaying() {
    if (!state.playing && state.time >= lastFrame() / manifest.fps) state.time = 0;
    setPlaying(!state.playing);
  }

  // ---- the address: ?t=SECONDS (simulated time) opens there, ?play=1 plays

  function formatTime(t) { return String(Number(t.toFixed(3))); }

  function fromAddress() {
    const q = new URLSearchParams(window.location.search);
    const out = { time: 0, play: false };
    if (q.has('t')) {
      const t = q.get('t').trim() === '' ? NaN : Number(q.get('t'));
      if (Number.isFinite(t)) out.time = t - manifest.start_time;
      else console.warn(`playful replay: ?t=${q.get('t')} is not a time in seconds; ignored`);
    }
    if (q.has('play')) {
      if (q.get('play') === '1') out.play = true;
      else if (q.get('play') !== '0') console.warn(`playful replay: ?play=${q.get('play')} is not 0 or 1; ignored`);
    }
    return out;
  }

  // while paused the address follows the time shown, a quarter of a second after it settles, so
  // that a copied link opens at the same moment
  const address = { frame: -1, timer: 0 };
  function keepAddress(frame) {
    if (frame === address.frame) return;
    address.frame = frame;
    if (!window.replayReady) return;
    clearTimeout(address.timer);
    address.timer = setTimeout(() => {
      // played meanwhile: the next pause writes it
      if (state.playing) { address.frame = -1; return; }
      const q = new URLSearchParams(window.location.search);
      q.set('t', formatTime(manifest.start_time + frame / manifest.fps));
      q.delete('play');
      try {
        history.replaceState(history.state, '', '?' + q.toString() + window.location.hash);
      } catch (e) {
        // a browser that refuses it for file:// pages keeps the address it opened with
      }
    }, 250);
  }

  // shows simulated time `t` (s since the first frame); resolves once it is drawn (for tests)
  function seek(t) {
    setPlaying(false);
    state.time = Math.max(0, Math.min(lastFrame() / manifest.fps, t));
    const frame = Math.min(lastFrame(), Math.round(state.time * manifest.fps));
    window.replayFrame = -1;
    draw();
    return new Promise((resolve) => {
      const check = () => (window.replayFrame === frame ? resolve(frame) : setTimeout(check, 10));
      check();
    });
  }

  async function start(m) {
    manifest = m;
    timings.manifest = performance.now();
    document.getElementById('title').textContent =
      `${m.program}: ${m.frames} frames at ${m.fps} per simulated second`;
    const heats = document.getElementById('heats');
    // the heat maps side by side: titles in the first row, canvases in the second
    for (const x of m.matrices) {
      const h2 = document.createElement('h2');
      h2.textContent = `matrix ${x.name}`;
      heats.append(h2);
    }
    m.matrices.forEach((x, k) => {
      const c = document.createElement('canvas');
      c.id = 'heat-' + k;
      c.className = 'heat';
      heats.append(c);
    });
    choosePlots();
    if (typeof window.THREE === 'undefined' && window.exports && window.exports.WebGLRenderer)
      window.THREE = window.exports;
    if (typeof window.THREE === 'undefined' || threeMissing) {
      message('three.js is missing next to index.html: the 3-D scene cannot be drawn. Copy ' +
              "three's build/three.cjs here as three.js (scripts/install-web.sh installs it " +
              'for the programs, which then copy it into every replay)');
    } else {
      buildScene(document.getElementById('scene'));
    }
    timings.scene = performance.now();
    const scrub = document.getElementById('scrub');
    scrub.max = lastFrame() / m.fps;
    scrub.step = 1 / m.fps;
    scrub.addEventListener('input', () => { state.time = Number(scrub.value); draw(); });
    document.getElementById('play').addEventListener('click', togglePlaying);
    // space plays and pauses, wherever the focus is but in a list
    window.addEventListener('keydown', (e) => {
      if (e.code !== 'Space' || e.ctrlKey || e.altKey || e.metaKey) return;
      if (e.target instanceof HTMLSelectElement) return;
      e.preventDefault();
      if (!e.repeat) togglePlaying();
    });
    // a button's own space (its click comes on the key's release) is not a second toggle
    window.addEventListener('keyup', (e) => { if (e.code === 'Space') e.preventDefault(); });
    document.getElementById('speed').addEventListener('change', (e) => {
      state.speed = Number(e.target.value);
      e.target.blur();
    });
    document.getElementById('camera').addEventListener('change', (e) => {
      view.mode = e.target.value;
      view.distance = view.mode === 'follow' ? 2.5 : 3;
      e.target.blur();
      draw();
    });
    window.addEventListener('resize', draw);
    drawModes();
    window.replaySeek = seek;
    window.replayTime = () => state.time;
    window.replayManifest = m;
    window.replayRead = () => absorbed.size / Math.max(1, m.chunks);
    const at = fromAddress();
    if (m.frames > 0) await seek(at.time);
    timings.drawn = performance.now();
    window.replayTimings = timings;
    window.replayReady = true;
    if (m.frames > 0 && at.play) togglePlaying();
    if (m.frames > 0) await readRun();
  }

  window.playfulReplay = {
    manifest(m) { start(m).catch((e) => message(String(e))); },
    chunk(i, base64) {
      const resolve = waiting.get(i);
      waiting.delete(i);
      if (resolve) resolve(base64);
    },
    missingThree() { threeMissing = true; },
  };
})();
