// UniAct live viewer: instructions in, the G1 moving in 3D out.
//
// The page speaks the same WebSocket protocol as `uniact client` (docs/STREAMING.md) on the port
// it was served from: JSON control messages, binary 29-DoF frames at 30 fps. The robot is the
// G1 URDF and STL meshes the server serves (/robot/...), posed by urdf-loader's forward
// kinematics from the streamed joint angles. Frames go into a cache that is played back in real
// time like the Python client's (held on underrun, never skipped), and the playhead is reported
// to the server, which paces its lead on it.
//
// Tracked mode connects to /track instead: the server feeds the same stream through a tracker in
// MuJoCo and sends the simulated pose (root + joints) at 50 Hz, which the page draws as is.
//
// Build: see docs/VIEWER.md (npm ci && npm run build in uniact_core/viewer; the bundle is committed).

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import URDFLoader from 'urdf-loader';

const FPS = 30;
const HEADER = 18; // magic "UA", version, flags, uint32 seq, float64 time, uint16 n (protocol.py)
const POSE_HEADER = 18; // magic "UT": the same layout, then root xyz, quat wxyz, joints (viewer/tracked.py)
const PLAYHEAD_PERIOD_MS = 100;

const params = new URLSearchParams(location.search);
const token = params.get('token');

// Everything a test (or a curious user in the console) may read.
const state = window.uniact = {
  robotLoaded: false, connected: false, mode: 'reference', framesReceived: 0, framesShown: 0, posesReceived: 0,
  underruns: 0, joints: null, jointNames: null, events: [], latency: {}, error: null, fell: 0,
};

// -- scene ------------------------------------------------------------------------------------
const view = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
renderer.shadowMap.enabled = true;
renderer.shadowMap.type = THREE.PCFSoftShadowMap;
view.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xc9d3de);
scene.fog = new THREE.Fog(0xc9d3de, 8, 25);
const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 100);
camera.position.set(2.2, 1.25, 1.6);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0.7, 0);
controls.update();
// Draw only when something changed (a new pose, the user moving the camera): an idle page costs nothing,
// and with software WebGL the playback timer is not starved by redundant redraws.
let dirty = true;
controls.addEventListener('change', () => { dirty = true; });

scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 1.4));
const sun = new THREE.DirectionalLight(0xffffff, 2.2);
sun.position.set(2.5, 5, 1.5);
sun.castShadow = true;
sun.shadow.mapSize.set(2048, 2048);
sun.shadow.bias = -0.0005; // no shadow acne on the shell's curved panels
sun.shadow.normalBias = 0.02;
Object.assign(sun.shadow.camera, { left: -2, right: 2, top: 2, bottom: -2, near: 0.5, far: 12 });
scene.add(sun, sun.target);

// A 1 m checker floor (as in the MuJoCo renders), so walking and drifting are visible.
const checker = new THREE.DataTexture(new Uint8Array([222, 222, 218, 255, 190, 192, 190, 255, 190, 192, 190, 255, 222, 222, 218, 255]), 2, 2);
checker.magFilter = THREE.NearestFilter;
checker.wrapS = checker.wrapT = THREE.RepeatWrapping;
checker.repeat.set(30, 30);
checker.colorSpace = THREE.SRGBColorSpace;
checker.needsUpdate = true;
const floor = new THREE.Mesh(new THREE.PlaneGeometry(60, 60), new THREE.MeshStandardMaterial({ map: checker, roughness: 0.9 }));
floor.rotation.x = -Math.PI / 2;
floor.receiveShadow = true;
scene.add(floor);

// URDF is z-up, three.js is y-up: the robot hangs under a frame turned -90 deg about x.
const world = new THREE.Group();
world.rotation.x = -Math.PI / 2;
scene.add(world);

// Software WebGL (SwiftShader, llvmpipe: headless browsers, no GPU): fewer pixels, a smaller shadow map.
const gl = renderer.getContext();
const debugInfo = gl.getExtension('WEBGL_debug_renderer_info');
state.gpu = debugInfo ? gl.getParameter(debugInfo.UNMASKED_RENDERER_WEBGL) : 'unknown';
if (/swiftshader|llvmpipe|software/i.test(state.gpu)) {
  renderer.setPixelRatio(1);
  sun.shadow.mapSize.set(1024, 1024);
}

function resize() {
  dirty = true;
  renderer.setSize(view.clientWidth, view.clientHeight);
  camera.aspect = view.clientWidth / Math.max(1, view.clientHeight);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

// -- robot ------------------------------------------------------------------------------------
let robot = null;
let feet = [];
const box = new THREE.Box3();
const shell = new THREE.MeshStandardMaterial({ color: 0xd0d0d0, metalness: 0.2, roughness: 0.5 });
const dark = new THREE.MeshStandardMaterial({ color: 0x333333, metalness: 0.1, roughness: 0.6 });

function loadMesh(path, manager, material, done) {
  // The STL's own facet normals: smoothing the simplified meshes (merged vertices) leaves folded-back
  // facets with cancelled normals, which show as dark speckles.
  new STLLoader(manager).load(path, (geometry) => {
    const colour = material && material.color ? material.color.r : 0.7;
    const mesh = new THREE.Mesh(geometry, colour < 0.4 ? dark : shell);
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    done(mesh);
  }, null, (error) => done(null, error));
}

async function loadRobot() {
  const meta = await (await fetch('robot/joints.json')).json();
  state.jointNames = meta.joint_names;
  state.defaultPos = meta.default_pos;
  const manager = new THREE.LoadingManager();
  const loader = new URDFLoader(manager);
  loader.loadMeshCb = loadMesh;
  const loaded = await loader.loadAsync('robot/g1.urdf');
  await new Promise((resolve) => {
    if (manager.itemsLoaded >= manager.itemsTotal) resolve();
    manager.onLoad = resolve;
  });
  robot = loaded;
  world.add(robot);
  feet = meta.foot_links.map((name) => robot.links[name]);
  poseReference(Float32Array.from(meta.default_pos));
  state.robotLoaded = true;
  setStatus('robot loaded; connecting…');
}

function setJoints(q) {
  dirty = true;
  const names = state.jointNames;
  for (let i = 0; i < names.length; i++) robot.joints[names[i]].setJointValue(q[i]);
  state.joints = Array.from(q);
}

// A reference has no root: pelvis upright, lowest sole point on the floor (as G1Kinematics.ground_root).
function poseReference(q) {
  setJoints(q);
  robot.position.set(0, 0, 1);
  robot.quaternion.identity();
  robot.updateMatrixWorld(true);
  let lowest = Infinity;
  for (const foot of feet) lowest = Math.min(lowest, box.setFromObject(foot).min.y);
  robot.position.z = 1 - lowest;
  follow(0, 0, robot.position.z);
}

function poseTracked(root, quat, q) {
  setJoints(q);
  robot.position.set(root[0], root[1], root[2]);
  robot.quaternion.set(quat[1], quat[2], quat[3], quat[0]); // wxyz -> three's xyzw
  follow(root[0], root[1], root[2]);
}

// The orbit target (and the sun's shadow box) follow the pelvis, so a walking robot stays in view.
const lastTarget = new THREE.Vector3(0, 0.7, 0);
function follow(x, y, z) {
  const target = new THREE.Vector3(x, Math.min(0.8, z), -y); // z-up (x, y) -> y-up (x, -y)
  const shift = target.clone().sub(lastTarget);
  if (shift.lengthSq() < 1e-10) return;
  camera.position.add(shift);
  controls.target.add(shift);
  sun.position.add(shift);
  sun.target.position.add(shift);
  lastTarget.copy(target);
}

// -- stream cache and playback ------------------------------------------------------------------
const frames = []; // {seq, t, q, first}, oldest first
let cursor = null; // stream seconds
let lastPosed = null;
let lastTick = null;
let instruction = null; // {sent, firstRecv, firstShown, id}
const poses = [];

function pushFrame(seq, t, q, first, cut) {
  // A cut (protocol v2, instruct "cut": true): this frame replaces every frame held from its seq
  // on; the server cuts ahead of the playhead, so only unplayed frames go (never behind the cursor).
  if (cut) while (frames.length && frames[frames.length - 1].seq >= seq && (cursor === null || frames[frames.length - 1].t > cursor)) frames.pop();
  if (frames.length && t <= frames[frames.length - 1].t) return; // a late cut's past frames: times stay increasing
  frames.push({ seq, t, q, first });
  state.framesReceived++;
  if (first && instruction && instruction.firstRecv === undefined) {
    instruction.firstRecv = performance.now();
    instruction.firstSeq = seq;
    state.latency.first_frame_received_ms = instruction.firstRecv - instruction.sent;
  }
  if (cursor === null) cursor = t;
  while (frames.length > 2 * 60 * FPS) frames.shift();
}

function tick() {
  const now = performance.now();
  const dt = lastTick === null ? 0 : (now - lastTick) / 1000;
  lastTick = now;
  if (state.mode === 'tracked') {
    const pose = poses.shift();
    if (pose) {
      poseTracked(pose.root, pose.quat, pose.q);
      state.framesShown++;
      if (poses.length > 10) poses.splice(0, poses.length - 2); // never let a backlog build up
    }
    return;
  }
  if (cursor === null || frames.length === 0 || !robot) return;
  const newest = frames[frames.length - 1].t;
  if (cursor + dt > newest) {
    if (cursor < newest) cursor = newest; else if (dt > 0 && frames.length) state.underruns++;
  } else {
    cursor += dt;
  }
  if (cursor === lastPosed) return; // held (nothing new to show): no redraw
  lastPosed = cursor;
  // interpolate between the two frames around the cursor
  let i = frames.length - 1;
  while (i > 0 && frames[i - 1].t > cursor) i--;
  const b = frames[i];
  const a = i > 0 ? frames[i - 1] : b;
  const w = b.t > a.t ? Math.min(1, Math.max(0, (cursor - a.t) / (b.t - a.t))) : 1;
  const q = new Float32Array(a.q.length);
  for (let k = 0; k < q.length; k++) q[k] = a.q[k] + w * (b.q[k] - a.q[k]);
  poseReference(q);
  state.framesShown++;
  state.cursor = cursor;
  state.bufferedMs = Math.max(0, (newest - cursor) * 1000);
  if (instruction && instruction.firstSeq !== undefined && instruction.firstShown === undefined && cursor >= frames.find((f) => f.seq === instruction.firstSeq)?.t) {
    instruction.firstShown = performance.now();
    state.latency.first_frame_shown_ms = instruction.firstShown - instruction.sent;
  }
}
setInterval(tick, 20);

// -- socket -------------------------------------------------------------------------------------
let socket = null;
let reportTimer = null;
let pingTimer = null;

function socketUrl(path) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  const base = location.pathname.replace(/[^/]*$/, '');
  const tracker = document.getElementById('tracker').value;
  return `${scheme}//${location.host}${base}${path}${path === 'track' ? `?tracker=${encodeURIComponent(tracker)}` : ''}`;
}

function connect(mode) {
  if (socket) { socket.onclose = null; socket.close(); }
  clearInterval(reportTimer);
  clearInterval(pingTimer);
  state.mode = mode;
  state.connected = false;
  frames.length = 0; poses.length = 0; cursor = null;
  socket = new WebSocket(socketUrl(mode === 'tracked' ? 'track' : ''));
  socket.binaryType = 'arraybuffer';
  socket.onopen = () => {
    if (token) socket.send(JSON.stringify({ type: 'auth', token }));
    state.connected = true;
    setStatus(`connected (${mode === 'tracked' ? 'tracked robot' : 'reference motion'}); type an instruction`);
    reportTimer = setInterval(() => {
      if (cursor !== null && state.mode === 'reference') socket.send(JSON.stringify({ type: 'playhead', t: cursor }));
    }, PLAYHEAD_PERIOD_MS);
    pingTimer = setInterval(() => socket.send(JSON.stringify({ type: 'ping', t: performance.now() })), 2000);
  };
  socket.onclose = (event) => {
    state.connected = false;
    clearInterval(reportTimer);
    clearInterval(pingTimer);
    // 1008: the server refused us (token); retrying would only be refused again.
    if (event.code === 1008) { setStatus(`refused by the server: ${event.reason || 'policy'}`, true); return; }
    setStatus(`disconnected (${event.code}${event.reason ? ': ' + event.reason : ''}); reconnecting…`, true);
    setTimeout(() => connect(state.mode), 1500);
  };
  socket.onmessage = (event) => (typeof event.data === 'string' ? onEvent(JSON.parse(event.data)) : onBinary(event.data));
}

function onBinary(buffer) {
  const view = new DataView(buffer);
  const magic = String.fromCharCode(view.getUint8(0), view.getUint8(1));
  const flags = view.getUint8(3);
  const seq = view.getUint32(4, true);
  const t = view.getFloat64(8, true);
  const n = view.getUint16(16, true);
  if (magic === 'UA') {
    pushFrame(seq, t, new Float32Array(buffer.slice(HEADER, HEADER + 4 * n)), (flags & 1) !== 0, (flags & 2) !== 0);
  } else if (magic === 'UT') {
    const values = new Float32Array(buffer.slice(POSE_HEADER, POSE_HEADER + 4 * n));
    poses.push({ root: values.subarray(0, 3), quat: values.subarray(3, 7), q: values.subarray(7) });
    state.posesReceived++;
    if (flags & 2) state.fell++;
    if ((flags & 1) && instruction && instruction.firstRecv === undefined) {
      instruction.firstRecv = instruction.firstShown = performance.now();
      state.latency.first_frame_received_ms = state.latency.first_frame_shown_ms = instruction.firstRecv - instruction.sent;
    }
  }
}

function onEvent(event) {
  state.events.push(event);
  if (state.events.length > 200) state.events.shift();
  if (event.type === 'pong' && typeof event.t === 'number') state.latency.round_trip_ms = performance.now() - event.t;
  if (event.type === 'started') {
    if (instruction && instruction.id === undefined) instruction.id = event.id; // the one we sent last
    setStatus(`generating (instruction ${event.id})…`);
  }
  // Timings of a preempted earlier instruction must not be shown as this one's.
  if (event.type === 'done' && instruction && event.id === instruction.id) {
    const timing = event.timing || {};
    state.latency.server_first_token_ms = timing.first_token_ms;
    state.latency.server_first_frame_ms = timing.first_frame_ms;
    state.latency.decode_ms_per_chunk = timing.decode_ms_per_chunk;
    setStatus(`done: ${timing.frames} frames (${event.reason})`);
  }
  if (event.type === 'fell') setStatus('the tracked robot fell; it restarts from the reference', true);
  if (event.type === 'error') { state.error = event.message; setStatus(event.message, true); }
}

// -- form ---------------------------------------------------------------------------------------
function setStatus(text, error = false) {
  const el = document.getElementById('status');
  el.textContent = text;
  el.className = error ? 'error' : '';
}

function readFile(input, asText) {
  const file = input.files && input.files[0];
  if (!file) return Promise.resolve(null);
  return new Promise((resolve, reject) => {
    const reader = new FileReader();
    reader.onerror = () => reject(reader.error);
    reader.onload = () => resolve(asText ? reader.result : reader.result.split(',', 2)[1]);
    if (asText) reader.readAsText(file); else reader.readAsDataURL(file);
  });
}

// A trajectory file as the server's trajectory field: JSON as is; CSV "t,x,y" -> positions + fps.
function trajectoryField(text, name) {
  if (/\.json$/i.test(name)) return JSON.parse(text);
  const rows = text.trim().split(/\r?\n/).map((line) => line.split(',').map((v) => v.trim()));
  const header = rows[0].map((v) => v.toLowerCase());
  const col = (key) => header.indexOf(key);
  if (col('t') < 0 || col('x') < 0 || col('y') < 0) throw new Error('trajectory CSV needs a t,x,y header (or send JSON)');
  const data = rows.slice(1).map((r) => r.map(Number));
  const duration = data[data.length - 1][col('t')] - data[0][col('t')];
  return { positions: data.map((r) => [r[col('x')], r[col('y')]]), fps: (data.length - 1) / duration };
}

async function send(event) {
  event.preventDefault();
  try {
    // cut: preempt in place, the new motion replaces what is buffered beyond the server's cut
    const message = { type: 'instruct', seed: Number(document.getElementById('seed').value) || 0,
                      seconds: Number(document.getElementById('seconds').value) || 8, cut: true };
    const text = document.getElementById('text').value.trim();
    if (text) message.text = text;
    const music = await readFile(document.getElementById('music'), false);
    if (music) message.music = { base64: music };
    const trajInput = document.getElementById('trajectory');
    const traj = await readFile(trajInput, true);
    if (traj) message.trajectory = trajectoryField(traj, trajInput.files[0].name);
    if (!message.text && !message.music && !message.trajectory) { setStatus('type an instruction or pick a file', true); return; }
    instruction = { sent: performance.now() };
    state.latency = { round_trip_ms: state.latency.round_trip_ms };
    state.error = null;
    socket.send(JSON.stringify(message));
    setStatus('sent…');
  } catch (error) {
    setStatus(String(error), true);
  }
}

document.getElementById('panel').addEventListener('submit', send);
document.getElementById('stop').addEventListener('click', () => socket && socket.send(JSON.stringify({ type: 'stop' })));
document.getElementById('tracked').addEventListener('change', (e) => connect(e.target.checked ? 'tracked' : 'reference'));
document.getElementById('tracker').addEventListener('change', () => state.mode === 'tracked' && connect('tracked'));

// -- latency table --------------------------------------------------------------------------------
const rows = [
  ['round trip', 'round_trip_ms'], ['server: first token', 'server_first_token_ms'],
  ['server: first frame', 'server_first_frame_ms'], ['page: first frame received', 'first_frame_received_ms'],
  ['page: first frame shown', 'first_frame_shown_ms'], ['decode per chunk', 'decode_ms_per_chunk'],
];
function showLatency() {
  const fmt = (v) => (typeof v === 'number' ? `${v.toFixed(1)} ms` : '–');
  const lines = rows.map(([label, key]) => `<tr><td>${label}</td><td>${fmt(state.latency[key])}</td></tr>`);
  lines.push(`<tr><td>buffered ahead</td><td>${fmt(state.bufferedMs)}</td></tr>`);
  lines.push(`<tr><td>frames received / shown</td><td>${state.mode === 'tracked' ? state.posesReceived : state.framesReceived} / ${state.framesShown}</td></tr>`);
  document.getElementById('latency').innerHTML = lines.join('');
}
setInterval(showLatency, 250);

function animate() {
  requestAnimationFrame(animate);
  if (!dirty) return;
  dirty = false;
  renderer.render(scene, camera);
  state.redraws = (state.redraws || 0) + 1;
}

loadRobot().then(() => { connect('reference'); animate(); }).catch((error) => {
  state.error = String(error);
  setStatus(`cannot load the robot: ${error}`, true);
});
