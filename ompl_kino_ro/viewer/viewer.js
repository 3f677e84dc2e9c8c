// The 3-D tab of the `ompl_kino_ro view` page. Reads the JSON of <script id="okr-data"> (written
// by view_scene_data.cpp; arrays are base64 strings of little-endian typed arrays), draws it with
// three.js (r111, inlined before this script), and writes into <script id="okr-probe"> where the
// trajectory, obstacles and vehicle landed on screen, for the browser test
// (tests/integration/viewer_browser_test.cpp). The world is z-up; lengths are metres.
(function () {
  'use strict';

  var BACKGROUND = 0xf2f3f5;
  var TRAJECTORY_WIDTH_PX = 4;
  var SECOND_WIDTH_PX = 2;
  var XRAY_OPACITY = 0.3;
  var TREE_WIDTH_PX = 1;
  var TREE_OPACITY = 0.6;
  var TRAIL_WIDTH_PX = 1.5;
  var SECOND_COLOR = 0x8a8f96;
  var TREE_COLOR = 0x9aa5b1;
  var TRAIL_COLOR = 0x202020;
  var OBSTACLE_COLOR = 0x8d9399;
  // Low-saturation greens to sands, low to high: voxel maps shaded by height, never mistaken for
  // the saturated speed colours of the trajectory.
  var HEIGHT_BANDS = [0x5f6f62, 0x6d7c6d, 0x7c8a78, 0x8b9884, 0x9aa590, 0xa9b29d, 0xb8bfab, 0xc7cbba];
  var START_COLOR = 0x22aa22;
  var GOAL_COLOR = 0xdd2222;
  var MARKER_FRACTION = 0.006;  // start/goal marker radius as a share of the scene diagonal
  var DRONE_FRACTION = 0.025;   // smallest drawn vehicle span as a share of the scene diagonal
  var FIT_MARGIN = 0.92;        // the bounds fill this share of the view's half-height / half-width
  var MAX_PROBES = 200;  // screen points reported per kind
  // Voxel boxes drawn as cubes at most; the smaller rest as squares (voxel_map.js).
  var CUBE_BUDGET = 60000;
  // The vehicle's front arms: magenta, a hue the speed colours never take.
  var DRONE_FRONT_COLOR = 0xd020d0;
  // Beyond this many obstacles the canvas is drawn without multisampling: with software WebGL the
  // first frame of the 100 x 100 x 10 m map came 0.5-1.8 s sooner (benchmarks/viewer/README.md).
  var MSAA_MAX_OBSTACLES = 10000;

  var data = JSON.parse(document.getElementById('okr-data').textContent);
  var stage = document.getElementById('okr-stage');
  var stats = { script_start_ms: Math.round(performance.now()) };

  function decode(b64, Type) {
    var bin = atob(b64 || '');
    var bytes = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    return new Type(bytes.buffer);
  }
  function v3(a) { return new THREE.Vector3(a[0], a[1], a[2]); }

  THREE.Object3D.DefaultUp.set(0, 0, 1);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  var hemi = new THREE.HemisphereLight(0xffffff, 0x707070, 0.75);
  hemi.position.set(0, 0, 1);
  scene.add(hemi);
  var sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(-0.4, -0.7, 1.0);
  scene.add(sun);

  // ---- the scene's extent: its bounds, else the trajectory's
  var box = new THREE.Box3();
  if (data.bounds) {
    box.set(v3(data.bounds.min), v3(data.bounds.max));
  } else {
    box.makeEmpty();
    var tr = decode(data.trajectory.f32, Float32Array);
    for (var i = 0; i + 4 < tr.length; i += 5) box.expandByPoint(new THREE.Vector3(tr[i + 1], tr[i + 2], tr[i + 3]));
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 2));
    box.expandByScalar(1);
  }
  var diagonal = box.getSize(new THREE.Vector3()).length();
  var probeSources = [];  // instanced meshes whose instance centres are probed

  // ---- obstacles, instanced: one InstancedMesh per shape and colour
  // Each mesh gets its own copy of the geometry: three.js r111 does not re-bind the instance
  // matrices between two draws that share a geometry and a shader program.
  function instanced(geometry, color, matrices, count) {
    var mesh = new THREE.InstancedMesh(geometry.clone(), new THREE.MeshLambertMaterial({ color: color }), count);
    mesh.instanceMatrix.array.set(matrices.subarray(0, 16 * count));
    mesh.instanceMatrix.needsUpdate = true;
    mesh.frustumCulled = false;  // the bounding sphere is the unit shape's, not the instances'
    scene.add(mesh);
    probeSources.push(mesh);
    return mesh;
  }
  // Column-major 4x4 of translate(c) * rotateZ(yaw) * scale(s), written into m at offset o.
  function writeMatrix(m, o, cx, cy, cz, sx, sy, sz, yaw) {
    var c = Math.cos(yaw), s = Math.sin(yaw);
    m[o] = c * sx; m[o + 1] = s * sx; m[o + 2] = 0; m[o + 3] = 0;
    m[o + 4] = -s * sy; m[o + 5] = c * sy; m[o + 6] = 0; m[o + 7] = 0;
    m[o + 8] = 0; m[o + 9] = 0; m[o + 10] = sz; m[o + 11] = 0;
    m[o + 12] = cx; m[o + 13] = cy; m[o + 14] = cz; m[o + 15] = 1;
  }
  var unitBox = new THREE.BoxBufferGeometry(1, 1, 1);
  var unitCylinder = new THREE.CylinderBufferGeometry(1, 1, 1, 24).rotateX(Math.PI / 2);
  var unitSphere = new THREE.IcosahedronBufferGeometry(1, 1);  // 80 faces: a forest has thousands
  var obstacleCount = 0, voxels = null;
  if (data.obstacles) {
    var ob = data.obstacles, k, n, m;
    n = ob.boxes.count;
    if (n > 0) {
      var b = decode(ob.boxes.f32, Float32Array);
      m = new Float32Array(16 * n);
      for (k = 0; k < n; ++k)
        writeMatrix(m, 16 * k, b[7 * k], b[7 * k + 1], b[7 * k + 2], b[7 * k + 3], b[7 * k + 4], b[7 * k + 5], b[7 * k + 6]);
      instanced(unitBox, OBSTACLE_COLOR, m, n);
    }
    n = ob.cylinders.count;
    if (n > 0) {
      var cy = decode(ob.cylinders.f32, Float32Array);
      m = new Float32Array(16 * n);
      for (k = 0; k < n; ++k)
        writeMatrix(m, 16 * k, cy[5 * k], cy[5 * k + 1], cy[5 * k + 2], cy[5 * k + 3], cy[5 * k + 3], cy[5 * k + 4], 0);
      instanced(unitCylinder, OBSTACLE_COLOR, m, n);
    }
    n = ob.spheres.count;
    if (n > 0) {
      var sp = decode(ob.spheres.f32, Float32Array);
      m = new Float32Array(16 * n);
      for (k = 0; k < n; ++k)
        writeMatrix(m, 16 * k, sp[4 * k], sp[4 * k + 1], sp[4 * k + 2], sp[4 * k + 3], sp[4 * k + 3], sp[4 * k + 3], 0);
      instanced(unitSphere, OBSTACLE_COLOR, m, n);
    }
    if (ob.voxel_boxes && ob.voxel_boxes.count > 0) {
      voxels = okrVoxelMap.draw(scene, ob.voxel_boxes, decode(ob.voxel_boxes.u16, Uint16Array), box.min.z, box.max.z,
                                HEIGHT_BANDS, CUBE_BUDGET, function (matrices, count, color) {
                                  return instanced(unitBox, color, matrices, count);
                                }, writeMatrix);
      stats.voxel_cubes = voxels.cubes;
      stats.voxel_points = voxels.points ? voxels.points.geometry.attributes.position.count : 0;
    }
    obstacleCount = ob.boxes.count + ob.cylinders.count + ob.spheres.count + (ob.voxel_boxes ? ob.voxel_boxes.count : 0);
  }
  stats.obstacles = obstacleCount;

  // ---- lines, all with one shader program (three.js's screen-space-width lines with vertex
  // colours; each program costs a software renderer a noticeable compile): the trajectory coloured
  // by speed, the second trajectory, the tree, the flown trail.
  var fatLines = [];
  // `colors`: per-vertex RGB in [0, 1], or one hex colour for all.
  function lineOf(positions, colors, width, options) {
    options = options || {};
    var g = options.segments ? new THREE.LineSegmentsGeometry() : new THREE.LineGeometry();
    g.setPositions(positions);
    if (typeof colors === 'number') {
      var c = new THREE.Color(colors), all = new Float32Array(positions.length);
      for (var i = 0; i < all.length; i += 3) { all[i] = c.r; all[i + 1] = c.g; all[i + 2] = c.b; }
      colors = all;
    }
    g.setColors(colors);
    var mat = new THREE.LineMaterial({ color: 0xffffff, linewidth: width, vertexColors: THREE.VertexColors,
                                       transparent: options.opacity !== undefined, opacity: options.opacity === undefined ? 1 : options.opacity,
                                       depthTest: options.depthTest !== false });
    var line = options.segments ? new THREE.LineSegments2(g, mat) : new THREE.Line2(g, mat);
    scene.add(line);
    fatLines.push(mat);
    return line;
  }
  var traj = decode(data.trajectory.f32, Float32Array), trajRgb = decode(data.trajectory.rgb, Uint8Array);
  var trajCount = data.trajectory.count, trajPoints = [];
  if (trajCount >= 2) {
    var pos = new Float32Array(3 * trajCount), col = new Float32Array(3 * trajCount);
    for (var t = 0; t < trajCount; ++t) {
      pos[3 * t] = traj[5 * t + 1]; pos[3 * t + 1] = traj[5 * t + 2]; pos[3 * t + 2] = traj[5 * t + 3];
      for (var a = 0; a < 3; ++a) col[3 * t + a] = trajRgb[3 * t + a] / 255;
      trajPoints.push(new THREE.Vector3(pos[3 * t], pos[3 * t + 1], pos[3 * t + 2]));
    }
    lineOf(pos, col, TRAJECTORY_WIDTH_PX);
    // Faintly also where obstacles hide it, so that the whole path can be followed.
    lineOf(pos, col, TRAJECTORY_WIDTH_PX / 2, { opacity: XRAY_OPACITY, depthTest: false });
  }
  if (data.second && data.second.count >= 2) lineOf(decode(data.second.f32, Float32Array), SECOND_COLOR, SECOND_WIDTH_PX);
  if (data.tree && data.tree.count > 0)
    lineOf(decode(data.tree.f32, Float32Array), TREE_COLOR, TREE_WIDTH_PX, { segments: true, opacity: TREE_OPACITY });

  // ---- start, goal and the vehicle: single-instance meshes, to share the obstacles' program
  var identity = new THREE.Matrix4();
  function single(geometry, material) {
    var mesh = new THREE.InstancedMesh(geometry, material, 1);
    mesh.setMatrixAt(0, identity);
    return mesh;
  }
  var lambert = function (color, extra) { return new THREE.MeshLambertMaterial(Object.assign({ color: color }, extra || {})); };
  var markerRadius = Math.max(data.robot_radius || 0.3, MARKER_FRACTION * diagonal);
  [['start', START_COLOR], ['goal', GOAL_COLOR]].forEach(function (e) {
    if (!data[e[0]]) return;
    var s = single(new THREE.SphereBufferGeometry(markerRadius, 20, 14), lambert(e[1]));
    s.position.copy(v3(data[e[0]]));
    scene.add(s);
  });

  // A quadrotor in an X layout, body x forward (the magenta arms), sized by the robot radius R and
  // enlarged in big scenes so that it stays visible; the translucent sphere is the true R.
  var R = data.robot_radius || 0.3;
  var drone = new THREE.Group(), body = new THREE.Group();
  // The body is drawn over everything (no depth test, last): it marks where the vehicle is and must
  // not disappear behind a tree or the trajectory line.
  var overlay = { depthTest: false, depthWrite: false };
  var dark = lambert(0x333a40, overlay), nose = lambert(DRONE_FRONT_COLOR, overlay), grey = lambert(0x9aa0a6, overlay);
  body.add(single(new THREE.BoxBufferGeometry(0.5 * R, 0.5 * R, 0.2 * R), dark));
  for (var arm = 0; arm < 4; ++arm) {
    var ang = Math.PI / 4 + arm * Math.PI / 2, front = arm === 0 || arm === 3;
    var am = single(new THREE.BoxBufferGeometry(R, 0.12 * R, 0.08 * R), front ? nose : dark);
    am.position.set(0.5 * R * Math.cos(ang), 0.5 * R * Math.sin(ang), 0);
    am.rotation.z = ang;
    body.add(am);
    var rotor = single(new THREE.CylinderBufferGeometry(0.38 * R, 0.38 * R, 0.03 * R, 20).rotateX(Math.PI / 2), front ? nose : grey);
    rotor.position.set(R * Math.cos(ang), R * Math.sin(ang), 0.06 * R);
    body.add(rotor);
  }
  body.scale.setScalar(Math.max(1, DRONE_FRACTION * diagonal / (2 * R)));
  body.traverse(function (o) { if (o.isMesh) o.renderOrder = 10; });
  drone.add(body);
  drone.add(single(new THREE.SphereBufferGeometry(R, 20, 14), lambert(0x4080ff, { transparent: true, opacity: 0.18, depthWrite: false })));
  scene.add(drone);

  // Poses over time: the flight log (t, x, y, z, roll, pitch, yaw), else the planned trajectory
  // with the heading of its horizontal velocity.
  var poses = [], flown = !!(data.flight && data.flight.count > 0);
  if (flown) {
    var f = decode(data.flight.f32, Float32Array);
    for (var q = 0; q < data.flight.count; ++q)
      poses.push({ t: f[7 * q], p: new THREE.Vector3(f[7 * q + 1], f[7 * q + 2], f[7 * q + 3]), rpy: [f[7 * q + 4], f[7 * q + 5], f[7 * q + 6]] });
  } else {
    var yaw = 0;
    for (var s = 0; s < trajCount; ++s) {
      var nx = Math.min(s + 1, trajCount - 1), px = Math.max(nx - 1, 0);
      var dx = traj[5 * nx + 1] - traj[5 * px + 1], dy = traj[5 * nx + 2] - traj[5 * px + 2];
      if (dx * dx + dy * dy > 1e-12) yaw = Math.atan2(dy, dx);
      poses.push({ t: traj[5 * s], p: trajPoints[s], rpy: [0, 0, yaw] });
    }
  }
  var trail = null;  // the flown path up to the current time
  if (flown && poses.length >= 2) {
    var trailPos = new Float32Array(3 * poses.length);
    poses.forEach(function (p, i) { trailPos[3 * i] = p.p.x; trailPos[3 * i + 1] = p.p.y; trailPos[3 * i + 2] = p.p.z; });
    trail = lineOf(trailPos, TRAIL_COLOR, TRAIL_WIDTH_PX);
  }
  function angleLerp(a, b, w) {
    var d = b - a;
    while (d > Math.PI) d -= 2 * Math.PI;
    while (d < -Math.PI) d += 2 * Math.PI;
    return a + w * d;
  }
  function placeDrone(time) {
    drone.visible = poses.length > 0;
    if (!poses.length) return;
    var lo = 0, hi = poses.length - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (poses[mid].t <= time) lo = mid; else hi = mid; }
    var a = poses[lo], b = poses[hi], span = b.t - a.t;
    var w = span > 0 ? Math.min(1, Math.max(0, (time - a.t) / span)) : 0;
    drone.position.copy(a.p).lerp(b.p, w);
    body.rotation.set(angleLerp(a.rpy[0], b.rpy[0], w), angleLerp(a.rpy[1], b.rpy[1], w), angleLerp(a.rpy[2], b.rpy[2], w), 'ZYX');
    if (trail) {
      trail.visible = lo > 0;
      trail.geometry.maxInstancedCount = Math.max(lo, 1);  // segments 0 .. lo - 1
    }
  }

  stats.scene_built_ms = Math.round(performance.now());  // data decoded, meshes made

  // ---- renderer, camera, orbit controls
  var antialias = obstacleCount <= MSAA_MAX_OBSTACLES;
  stats.antialias = antialias;
  var renderer = new THREE.WebGLRenderer({ antialias: antialias, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  stage.insertBefore(renderer.domElement, stage.firstChild);
  var gl = renderer.getContext(), pixel = new Uint8Array(4);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);  // waits for the GPU process to be up
  stats.context_ready_ms = Math.round(performance.now());
  var camera = new THREE.PerspectiveCamera(45, 1, diagonal / 2000, diagonal * 20);
  var size = box.getSize(new THREE.Vector3()), centre = box.getCenter(new THREE.Vector3());
  // Look across the longer horizontal side, from above at 50 degrees.
  var azimuth = size.y >= size.x ? Math.PI + 0.35 : -Math.PI / 2 - 0.35, elevation = 50 * Math.PI / 180;
  var viewDir = new THREE.Vector3(Math.cos(elevation) * Math.cos(azimuth), Math.cos(elevation) * Math.sin(azimuth), Math.sin(elevation));
  var corners = [];
  for (var ci = 0; ci < 8; ++ci)
    corners.push(new THREE.Vector3(ci & 1 ? box.max.x : box.min.x, ci & 2 ? box.max.y : box.min.y, ci & 4 ? box.max.z : box.min.z));
  function fitsAt(distance) {
    camera.position.copy(centre).addScaledVector(viewDir, distance);
    camera.lookAt(centre);
    camera.updateMatrixWorld();
    var p = new THREE.Vector3();
    return corners.every(function (c) {
      p.copy(c).project(camera);
      return p.z < 1 && Math.abs(p.x) <= FIT_MARGIN && Math.abs(p.y) <= FIT_MARGIN;
    });
  }
  function fitCamera() {
    var lo = 0, hi = diagonal * 10;
    for (var it = 0; it < 40; ++it) { var mid = (lo + hi) / 2; if (fitsAt(mid)) hi = mid; else lo = mid; }
    fitsAt(hi);
  }
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);

  var drawing = false;  // no frame before the first one is due (controls.update() asks for one)
  function render() {
    if (drawing) renderer.render(scene, camera);
  }
  // Canvas size, camera aspect, the lines' and squares' pixel scales; the camera is re-framed
  // until the user moves it.
  function layout(w, h) {
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    fatLines.forEach(function (mat) { mat.resolution.set(w, h); });
    if (voxels) voxels.resize(h, camera.fov);
    if (!userMoved) { fitCamera(); controls.update(); }
  }
  function resize() {
    var w = stage.clientWidth, h = stage.clientHeight;
    if (w === 0 || h === 0) return;  // the tab is hidden
    layout(w, h);
    render();
    if (stats.first_frame_ms) publishProbe();
  }
  var userMoved = false;  // until the user moves the camera, a resize re-frames the scene
  controls.addEventListener('start', function () { userMoved = true; });
  controls.addEventListener('change', render);
  window.addEventListener('resize', resize);

  // ---- time slider and play/pause
  var slider = document.getElementById('okr-time'), label = document.getElementById('okr-time-label');
  var play = document.getElementById('okr-play');
  var tEnd = poses.length ? poses[poses.length - 1].t : 0, playing = false, lastFrame = 0;
  slider.max = String(tEnd);
  slider.step = String(Math.max(tEnd / 1000, 0.001));
  var currentTime = 0;  // s; the slider shows it rounded to its step
  function showTime(time) {
    currentTime = time;
    slider.value = String(time);
    label.textContent = time.toFixed(2) + ' / ' + tEnd.toFixed(2) + ' s' + (flown ? ' (flown)' : ' (planned, not flown)');
    placeDrone(time);
    render();
  }
  function tick(now) {
    if (!playing) return;
    var time = Math.min(tEnd, currentTime + (now - lastFrame) / 1000);
    lastFrame = now;
    showTime(time);
    if (time >= tEnd) { playing = false; play.textContent = 'play'; return; }
    requestAnimationFrame(tick);
  }
  play.addEventListener('click', function () {
    playing = !playing;
    play.textContent = playing ? 'pause' : 'play';
    if (playing) {
      if (currentTime >= tEnd) currentTime = 0;
      lastFrame = performance.now();
      requestAnimationFrame(tick);
    }
  });
  slider.addEventListener('input', function () { playing = false; play.textContent = 'play'; showTime(parseFloat(slider.value)); });
  play.disabled = slider.disabled = poses.length < 2;

  // ---- tabs
  // The 2-D views' markup arrives as inert text (view_page.cpp): made into elements on first show.
  function fillTwoDTab() {
    var markup = document.getElementById('okr-2d-markup');
    if (!markup) return;
    document.getElementById('okr-2d').innerHTML = markup.textContent;
    markup.parentNode.removeChild(markup);
  }
  function showTab(name) {
    if (name === '2d') fillTwoDTab();
    document.getElementById('okr-3d').hidden = name !== '3d';
    document.getElementById('okr-2d').hidden = name !== '2d';
    document.getElementById('okr-tab-3d').className = name === '3d' ? 'on' : '';
    document.getElementById('okr-tab-2d').className = name === '2d' ? 'on' : '';
    if (name === '3d') resize();
  }
  document.getElementById('okr-tab-3d').addEventListener('click', function () { showTab('3d'); });
  document.getElementById('okr-tab-2d').addEventListener('click', function () { showTab('2d'); });

  // ---- first frame, then where things landed on screen (for the browser test)
  layout(stage.clientWidth, stage.clientHeight);
  renderer.compile(scene, camera);  // the shader programs, timed apart from drawing
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  stats.shaders_compiled_ms = Math.round(performance.now());
  var initial = /(?:^#|&)t=([0-9.]+)/.exec(location.hash);  // view.html#t=12.5 opens at 12.5 s
  drawing = true;
  showTime(initial ? Math.min(tEnd, parseFloat(initial[1])) : 0);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);  // waits until the frame is drawn
  stats.first_frame_ms = Math.round(performance.now());

  // Where things landed on screen: written into the page and logged, after the first frame and
  // after every resize (the test reads the last one).
  var projected = new THREE.Vector3(), mat4 = new THREE.Matrix4(), centreOf = new THREE.Vector3();
  function publishProbe() {
    var rect = renderer.domElement.getBoundingClientRect();
    function onScreen(v) {
      projected.copy(v).project(camera);
      if (projected.z < -1 || projected.z > 1 || Math.abs(projected.x) > 1 || Math.abs(projected.y) > 1) return null;
      var round = function (v) { return Math.round(10 * v) / 10; };  // 0.1 px
      return [round(rect.left + (projected.x + 1) / 2 * rect.width), round(rect.top + (1 - projected.y) / 2 * rect.height)];
    }
    var probe = { canvas: [rect.left, rect.top, rect.width, rect.height],
                  background: new THREE.Color(BACKGROUND).toArray().map(function (c) { return Math.round(255 * c); }),
                  trajectory: [], obstacles: [], drone: null, stats: stats };
    var stride = Math.max(1, Math.ceil(trajCount / MAX_PROBES));
    for (var ti = 0; ti < trajCount; ti += stride) {
      var at = onScreen(trajPoints[ti]);
      if (at) probe.trajectory.push([at[0], at[1], trajRgb[3 * ti], trajRgb[3 * ti + 1], trajRgb[3 * ti + 2]]);
    }
    var totalInstances = probeSources.reduce(function (acc, mesh) { return acc + mesh.count; }, 0);
    var ostride = Math.max(1, Math.ceil(totalInstances / MAX_PROBES));
    probeSources.forEach(function (mesh) {
      for (var ii = 0; ii < mesh.count; ii += ostride) {
        mesh.getMatrixAt(ii, mat4);
        var oat = onScreen(centreOf.setFromMatrixPosition(mat4));
        if (oat) probe.obstacles.push(oat);
      }
    });
    if (voxels && voxels.points) {
      var cloud = voxels.points.geometry.attributes.position, pstride = Math.max(1, Math.ceil(cloud.count / MAX_PROBES));
      for (var pi = 0; pi < cloud.count; pi += pstride) {
        var pat = onScreen(centreOf.fromBufferAttribute(cloud, pi));
        if (pat) probe.obstacles.push(pat);
      }
    }
    if (poses.length && drone.visible) probe.drone = onScreen(drone.position);
    probe.time_s = currentTime;
    document.getElementById('okr-probe').textContent = JSON.stringify(probe);
    // Also in the browser's log (--enable-logging), one line a key: the log cuts long lines.
    Object.keys(probe).forEach(function (key) { console.log('okr-probe ' + key + ' ' + JSON.stringify(probe[key])); });
    console.log('okr-probe end');
  }
  publishProbe();
  document.getElementById('okr-stats').textContent = obstacleCount + ' obstacles drawn' +
      (stats.voxel_points ? ' (' + stats.voxel_points + ' small voxel boxes as squares)' : '') + ', ' + trajCount + ' trajectory samples' +
      (data.tree ? ', ' + data.tree.count + ' tree edges' : '') + (flown ? ', ' + poses.length + ' flight samples' : '') +
      '; first frame after ' + stats.first_frame_ms + ' ms. Drag to orbit, right-drag to pan, wheel to zoom.';
  document.body.setAttribute('data-okr-ready', '1');
})();
