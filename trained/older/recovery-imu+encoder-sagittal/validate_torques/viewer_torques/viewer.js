// ExoGuard motion viewer: plays motion_bodies files (format exoguard_motion_bodies, version 1,
// validation/viewer/README.md) with three.js. A classic script, not a module, so that the page
// works from file://. URL parameters:
//   motion=A.js,B.js  the motion scripts to show side by side (default motion_bodies.js), relative
//                     to the page; each is a motion_bodies.json wrapped by `exoguard simulate`
//   t=SECONDS         start paused at this time (play=1 to play from it)
//   play=0|1          play on opening (default 1, or 0 when t is given)
//   speed=X           playback speed (default 1)
(function () {
  'use strict';

  const FORMAT = 'exoguard_motion_bodies';
  const FORMAT_VERSION = 1;
  const GRF_M_PER_N = 1 / 1000;   // a body weight (750 N) is a 0.75 m arrow
  const PUSH_M_PER_N = 1 / 250;   // pushes are smaller: a 150 N push is a 0.6 m arrow
  const SIDE_BY_SIDE_M = 1.5;     // lateral (z) spacing of motions shown together
  const COLOURS = [0x4f7fc9, 0xe0893a, 0x4caf7a, 0x9b59b6];
  const EXO_COLOUR = 0x2b2f36;

  const params = new URLSearchParams(window.location.search);
  const status = document.getElementById('status');
  const messageBox = document.getElementById('message');
  let errorCount = 0;

  function showError(text) {
    errorCount += 1;
    status.dataset.errors = String(errorCount);
    status.dataset.state = 'error';
    status.textContent = text;
    messageBox.textContent = (messageBox.textContent ? messageBox.textContent + '\n' : '') + text;
    messageBox.style.display = 'block';
  }
  window.addEventListener('error', function (e) { showError('Error: ' + e.message); });
  // three.js reports failures (a shader that does not compile, a lost context) by console.error:
  // counted in the status too, so that a script reading the page sees them.
  const consoleError = console.error.bind(console);
  console.error = function () {
    errorCount += 1;
    status.dataset.errors = String(errorCount);
    consoleError.apply(null, arguments);
  };

  // Motions are scripts that push their data onto window.EXOGUARD_MOTIONS; loaded one after the
  // other so that the order is the URL's.
  function loadScripts(files, done) {
    if (files.length === 0) { done(); return; }
    const el = document.createElement('script');
    el.src = files[0];
    el.onload = function () { loadScripts(files.slice(1), done); };
    el.onerror = function () {
      showError('Cannot load the motion ' + files[0] + ' (next to this page? exoguard simulate --out DIR writes ' +
                'DIR/motion_bodies.js beside DIR/viewer.html).');
    };
    document.head.appendChild(el);
  }

  function checkMotion(m, file) {
    if (!m || m.format !== FORMAT) throw new Error(file + ': not an ' + FORMAT + ' file');
    if (m.format_version !== FORMAT_VERSION)
      throw new Error(file + ': format_version ' + m.format_version + ', this viewer reads ' + FORMAT_VERSION);
    const n = m.time_s.length;
    if (n === 0 || m.X_GB.length !== n || m.grf.length !== n || m.push.length !== n)
      throw new Error(file + ': time_s, X_GB, grf and push must have one row per frame');
    for (let f = 0; f < n; ++f)
      if (m.X_GB[f].length !== 7 * m.bodies.length)
        throw new Error(file + ': X_GB frame ' + f + ' has ' + m.X_GB[f].length + ' numbers, expected 7 x ' +
                        m.bodies.length + ' bodies');
  }

  // The last frame at or before t (times increase).
  function frameAt(times, t) {
    let lo = 0, hi = times.length - 1;
    if (t <= times[0]) return 0;
    if (t >= times[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  }

  function shade(colour, factor) {
    return new THREE.Color(colour).multiplyScalar(factor);
  }

  // A body's shape in its own frame B (box or capsule, as motion_bodies.json describes it).
  function makeBodyMesh(body, colour) {
    const material = new THREE.MeshStandardMaterial({ color: colour, roughness: 0.7, metalness: 0.05 });
    const group = new THREE.Group();
    if (body.shape === 'capsule') {
      const a = new THREE.Vector3().fromArray(body.p_BA_m), b = new THREE.Vector3().fromArray(body.p_BB_m);
      const axis = new THREE.Vector3().subVectors(b, a);
      const mesh = new THREE.Mesh(new THREE.CapsuleGeometry(body.radius_m, axis.length(), 6, 12), material);
      mesh.position.addVectors(a, b).multiplyScalar(0.5);
      mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.clone().normalize());
      group.add(mesh);
    } else {
      const s = body.size_m;
      const mesh = new THREE.Mesh(new THREE.BoxGeometry(s[0], s[1], s[2]), material);
      mesh.position.fromArray(body.center_m);
      group.add(mesh);
    }
    return group;
  }

  // An arrow along +y of its group, from the group's origin: a shaft and a cone, thick enough to
  // see from afar (three.js's ArrowHelper draws a one-pixel line).
  function makeArrow(colour) {
    const material = new THREE.MeshStandardMaterial({ color: colour, roughness: 0.5 });
    const group = new THREE.Group();
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(0.012, 0.012, 1, 10), material);
    const head = new THREE.Mesh(new THREE.ConeGeometry(0.035, 1, 14), material);
    group.add(shaft);
    group.add(head);
    group.userData = { shaft: shaft, head: head };
    group.visible = false;
    return group;
  }

  // Points an arrow at F [N], `scale` m per N, from p (its tail) or, with `tip`, ending at p.
  function setArrow(arrow, F, p, scale, offsetZ, tip) {
    if (!F || !p || p[0] === null) { arrow.visible = false; return; }
    const f = new THREE.Vector3(F[0], F[1], F[2]);
    const length = f.length() * scale;
    if (length < 0.01) { arrow.visible = false; return; }
    const dir = f.normalize();
    const at = new THREE.Vector3(p[0], p[1], p[2] + offsetZ);
    if (tip) at.addScaledVector(dir, -length);
    const headLength = Math.min(0.1, 0.3 * length);
    const shaft = arrow.userData.shaft, head = arrow.userData.head;
    shaft.scale.set(1, length - headLength, 1);
    shaft.position.set(0, (length - headLength) / 2, 0);
    head.scale.set(1, headLength, 1);
    head.position.set(0, length - headLength / 2, 0);
    arrow.position.copy(at);
    arrow.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), dir);
    arrow.visible = true;
  }

  function start(files) {
    const motions = window.EXOGUARD_MOTIONS || [];
    if (motions.length !== files.length) {
      showError('Expected ' + files.length + ' motions, the scripts defined ' + motions.length);
      return;
    }
    motions.forEach(function (m, k) { checkMotion(m, files[k]); });
    if (typeof THREE === 'undefined') {
      showError('three.js did not load (vendor/three/three.min.js beside this page)');
      return;
    }
    const canvas = document.getElementById('view');
    let renderer;
    try {
      renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
    } catch (e) {
      showError('This browser gives the page no WebGL: ' + e.message);
      return;
    }
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xdfe6ec);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, 5, 3);
    scene.add(sun);
    scene.add(sun.target);
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(400, 400),
                                  new THREE.MeshStandardMaterial({ color: 0xc9cfc2, roughness: 1 }));
    ground.rotation.x = -Math.PI / 2;  // the plane's normal +z onto G's up, +y
    scene.add(ground);
    const grid = new THREE.GridHelper(30, 30, 0x7a8070, 0x9aa090);  // 1 m cells, moved with the view
    grid.position.y = 0.001;
    scene.add(grid);
    const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 200);

    // Scene objects of every motion: a group per body, two ground-force arrows and a push arrow.
    const shown = motions.map(function (m, k) {
      const colour = COLOURS[k % COLOURS.length];
      const offsetZ = (k - (motions.length - 1) / 2) * SIDE_BY_SIDE_M;
      const bodies = m.bodies.map(function (b) {
        const c = b.group === 'exo' ? EXO_COLOUR : /_l$/.test(b.name) ? shade(colour, 1.25) : colour;
        const g = makeBodyMesh(b, c);
        scene.add(g);
        return g;
      });
      const grf = [makeArrow(0x1f8a3a), makeArrow(0x1f8a3a)];
      const push = makeArrow(0xd62828);
      grf.forEach(function (a) { scene.add(a); });
      scene.add(push);
      const pelvis = m.bodies.findIndex(function (b) { return b.name === 'pelvis'; });
      return { motion: m, offsetZ: offsetZ, bodies: bodies, grf: grf, push: push, pelvis: Math.max(pelvis, 0) };
    });

    const legend = document.getElementById('legend');
    shown.forEach(function (s, k) {
      const row = document.createElement('div');
      const sw = document.createElement('span');
      sw.className = 'swatch';
      sw.style.background = '#' + new THREE.Color(COLOURS[k % COLOURS.length]).getHexString();
      row.appendChild(sw);
      row.appendChild(document.createTextNode(s.motion.label || files[k]));
      legend.appendChild(row);
    });
    const scales = document.createElement('div');
    scales.textContent = 'green: ground forces, 1 m per ' + 1 / GRF_M_PER_N + ' N; red: push on the pelvis, 1 m per ' +
                         1 / PUSH_M_PER_N + ' N; exo in dark grey';
    legend.appendChild(scales);

    const t0 = Math.min.apply(null, motions.map(function (m) { return m.time_s[0]; }));
    const t1 = Math.max.apply(null, motions.map(function (m) { return m.time_s[m.time_s.length - 1]; }));
    const slider = document.getElementById('time');
    slider.min = String(Math.round(t0 * 1000));
    slider.max = String(Math.round(t1 * 1000));
    const clock = document.getElementById('clock');
    const follow = document.getElementById('follow');
    const target = new THREE.Vector3(0, 0.9, 0);
    const view = { azimuth: 0.35, elevation: 0.18, distance: 3.5 + SIDE_BY_SIDE_M * (motions.length - 1) };
    let time = t0;

    function placeCamera() {
      camera.position.set(target.x + view.distance * Math.cos(view.elevation) * Math.sin(view.azimuth),
                          target.y + view.distance * Math.sin(view.elevation),
                          target.z + view.distance * Math.cos(view.elevation) * Math.cos(view.azimuth));
      camera.lookAt(target);
      grid.position.x = Math.round(target.x);
      grid.position.z = Math.round(target.z);
    }

    function resize() {
      const w = canvas.clientWidth, h = canvas.clientHeight;
      if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) ||
          canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
        renderer.setSize(w, h, false);
        camera.aspect = w / Math.max(h, 1);
        camera.updateProjectionMatrix();
      }
    }

    function render() {
      resize();
      placeCamera();
      renderer.render(scene, camera);
    }

    // Poses every motion at time t [s] and draws.
    function setTime(t) {
      time = Math.min(Math.max(t, t0), t1);
      const pelvisMean = new THREE.Vector3();
      shown.forEach(function (s) {
        const m = s.motion;
        const f = frameAt(m.time_s, time);
        const X = m.X_GB[f];
        s.bodies.forEach(function (g, b) {
          const i = 7 * b;
          g.position.set(X[i], X[i + 1], X[i + 2] + s.offsetZ);
          g.quaternion.set(X[i + 4], X[i + 5], X[i + 6], X[i + 3]);  // file (w, x, y, z), three.js (x, y, z, w)
        });
        const r = m.grf[f];
        setArrow(s.grf[0], r.slice(0, 3), r.slice(3, 6), GRF_M_PER_N, s.offsetZ, false);
        setArrow(s.grf[1], r.slice(6, 9), r.slice(9, 12), GRF_M_PER_N, s.offsetZ, false);
        const p = m.push[f];
        setArrow(s.push, p && p.slice(0, 3), p && p.slice(3, 6), PUSH_M_PER_N, s.offsetZ, true);
        const ip = 7 * s.pelvis;
        pelvisMean.add(new THREE.Vector3(X[ip], X[ip + 1], X[ip + 2] + s.offsetZ));
      });
      pelvisMean.divideScalar(shown.length);
      if (follow.checked) target.set(pelvisMean.x, 0.9, pelvisMean.z);
      slider.value = String(Math.round(time * 1000));
      clock.textContent = time.toFixed(2) + ' s';
      const m0 = shown[0].motion, X0 = m0.X_GB[frameAt(m0.time_s, time)], ip0 = 7 * shown[0].pelvis;
      status.dataset.time = time.toFixed(4);
      status.dataset.pelvis = [X0[ip0], X0[ip0 + 1], X0[ip0 + 2]].join(',');
      render();
    }

    // Playback.
    const playButton = document.getElementById('play');
    const speedSelect = document.getElementById('speed');
    if (params.has('speed')) speedSelect.value = params.get('speed');
    let playing = params.has('play') ? params.get('play') !== '0' : !params.has('t');
    let last = null;
    function tick(now) {
      if (!playing) { last = null; return; }
      if (last !== null) {
        let t = time + (now - last) / 1000 * Number(speedSelect.value || 1);
        if (t > t1) t = t0;  // loop
        setTime(t);
      }
      last = now;
      window.requestAnimationFrame(tick);
    }
    function setPlaying(on) {
      playing = on;
      playButton.textContent = on ? 'Pause' : 'Play';
      if (on) window.requestAnimationFrame(tick);
    }
    playButton.addEventListener('click', function () { setPlaying(!playing); });
    slider.addEventListener('input', function () { setTime(Number(slider.value) / 1000); });
    follow.addEventListener('change', function () { setTime(time); });
    window.addEventListener('resize', render);

    // Orbit by dragging, zoom by the wheel.
    let drag = null;
    canvas.addEventListener('pointerdown', function (e) { drag = { x: e.clientX, y: e.clientY }; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener('pointerup', function () { drag = null; });
    canvas.addEventListener('pointermove', function (e) {
      if (!drag) return;
      view.azimuth -= (e.clientX - drag.x) * 0.01;
      view.elevation = Math.min(1.45, Math.max(-0.1, view.elevation + (e.clientY - drag.y) * 0.01));
      drag = { x: e.clientX, y: e.clientY };
      render();
    });
    canvas.addEventListener('wheel', function (e) {
      e.preventDefault();
      view.distance = Math.min(40, Math.max(1, view.distance * Math.exp(e.deltaY * 0.001)));
      render();
    }, { passive: false });

    status.dataset.motions = String(motions.length);
    status.dataset.frames = motions.map(function (m) { return m.time_s.length; }).join(',');
    status.dataset.bodies = motions.map(function (m) { return m.bodies.length; }).join(',');
    let startTime = t0;
    if (params.has('t')) {
      startTime = Number(params.get('t'));
      if (!isFinite(startTime)) {
        showError('t=' + params.get('t') + ': expected a time in seconds');
        startTime = t0;
      }
    }
    setTime(startTime);
    if (errorCount === 0) {
      status.dataset.state = 'ready';
      status.textContent = 'ready';
    }
    setPlaying(playing);
  }

  const files = (params.get('motion') || 'motion_bodies.js').split(',').filter(function (f) { return f.length > 0; });
  loadScripts(files, function () {
    try {
      start(files);
    } catch (e) {
      showError(e.message);
    }
  });
})();
