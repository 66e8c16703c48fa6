// The kgrasp 3-D viewer: draws the scene description that view/view_page.cc
// writes into the page (<script id="kg-data" type="application/json">) with
// three.js. esbuild bundles this file with three.js into one script at build
// time (view/CMakeLists.txt); the page needs no network.
//
// Scene description: {title, subtitle, info: [[key, value]...], camera?,
// groups: [{name, visible, items: [item...]}], timeline?: [{name, start, end,
// ok}]}. Arrays of numbers are base64 strings of little-endian Float32,
// Uint32 or Uint8 values; poses are 16 numbers, column-major (frame -> world).
// Item types: mesh, points, boxes, polyline, label, plane, arrow, grasps.
// When the scene is drawn the page logs "kgrasp-view: rendered" and sets
// document.body.dataset.kgRendered (what the browser test looks for).

import * as THREE from 'three';
import {OrbitControls} from 'three/addons/controls/OrbitControls.js';
import {CSS2DObject, CSS2DRenderer} from 'three/addons/renderers/CSS2DRenderer.js';

function decode(b64, Type) {
  const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  return new Type(bytes.buffer, 0, bytes.byteLength / Type.BYTES_PER_ELEMENT);
}

function poseMatrix(pose) {
  const m = new THREE.Matrix4();
  if (pose) m.fromArray(pose);
  return m;
}

function applyPose(object, pose) {
  if (!pose) return object;
  object.matrixAutoUpdate = false;
  object.matrix.copy(poseMatrix(pose));
  return object;
}

function makeMesh(item) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(decode(item.positions, Float32Array), 3));
  g.setIndex(new THREE.BufferAttribute(decode(item.indices, Uint32Array), 1));
  g.computeVertexNormals();
  const transparent = item.opacity < 1;
  const m = new THREE.MeshStandardMaterial({
    color: item.color,
    opacity: item.opacity,
    transparent: transparent,
    depthWrite: !transparent,
    side: THREE.DoubleSide,
    flatShading: !!item.flat,
    roughness: 0.7,
    metalness: 0.0,
  });
  const group = new THREE.Group();
  group.add(new THREE.Mesh(g, m));
  if (item.edges) {
    const e = new THREE.LineSegments(new THREE.EdgesGeometry(g, 30),
                                     new THREE.LineBasicMaterial({color: item.edges}));
    group.add(e);
  }
  return applyPose(group, item.pose);
}

function makePoints(item) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(decode(item.positions, Float32Array), 3));
  const material = new THREE.PointsMaterial({size: item.size, sizeAttenuation: true});
  if (item.colors) {
    g.setAttribute('color', new THREE.BufferAttribute(decode(item.colors, Uint8Array), 3, true));
    material.vertexColors = true;
  } else {
    material.color = new THREE.Color(item.color);
  }
  return applyPose(new THREE.Points(g, material), item.pose);
}

// Oriented boxes as wire frames: centre (3), rotation row-major (9), half sizes (3) each.
function makeBoxes(item) {
  const c = decode(item.centers, Float32Array);
  const r = decode(item.rotations, Float32Array);
  const h = decode(item.half, Float32Array);
  const n = c.length / 3;
  const edges = [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5],
                 [2, 6], [3, 7]];
  const out = new Float32Array(n * edges.length * 6);
  const corner = (b, i) => {
    const s = [(i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1];
    const p = [c[3 * b], c[3 * b + 1], c[3 * b + 2]];
    for (let row = 0; row < 3; ++row) {
      for (let k = 0; k < 3; ++k) p[row] += r[9 * b + 3 * row + k] * s[k] * h[3 * b + k];
    }
    return p;
  };
  let o = 0;
  for (let b = 0; b < n; ++b) {
    for (const [i, j] of edges) {
      out.set(corner(b, i), o);
      out.set(corner(b, j), o + 3);
      o += 6;
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(out, 3));
  const lines = new THREE.LineSegments(
      g, new THREE.LineBasicMaterial({color: item.color, transparent: true, opacity: item.opacity}));
  return applyPose(lines, item.pose);
}

function makePolyline(item) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(decode(item.positions, Float32Array), 3));
  const material = item.dashed ?
      new THREE.LineDashedMaterial({color: item.color, dashSize: item.dash, gapSize: item.dash}) :
      new THREE.LineBasicMaterial({color: item.color});
  const line = new THREE.Line(g, material);
  if (item.dashed) line.computeLineDistances();
  return applyPose(line, item.pose);
}

function makeLabel(item) {
  const div = document.createElement('div');
  div.className = 'kg-label';
  div.textContent = item.text;
  div.style.color = item.color;
  const label = new CSS2DObject(div);
  label.position.fromArray(item.position);
  return label;
}

// A square of side `size` centred at `center`, normal `normal`.
function makePlane(item) {
  const mesh = new THREE.Mesh(
      new THREE.PlaneGeometry(item.size, item.size),
      new THREE.MeshBasicMaterial({
        color: item.color,
        opacity: item.opacity,
        transparent: true,
        side: THREE.DoubleSide,
        depthWrite: false,
      }));
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1),
                                     new THREE.Vector3().fromArray(item.normal).normalize());
  mesh.position.fromArray(item.center);
  const group = new THREE.Group();
  group.add(mesh);
  const grid = new THREE.GridHelper(item.size, 10, item.color, item.color);
  grid.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0),
                                     new THREE.Vector3().fromArray(item.normal).normalize());
  grid.position.fromArray(item.center);
  group.add(grid);
  return group;
}

function makeArrow(item) {
  const d = new THREE.Vector3().fromArray(item.direction).normalize();
  const arrow = new THREE.ArrowHelper(d, new THREE.Vector3().fromArray(item.origin), item.length,
                                      item.color, 0.15 * item.length, 0.06 * item.length);
  return applyPose(arrow, item.pose);
}

// Score in [0, 1] to a colour from red (0) through yellow to green (1).
function scoreColor(s) {
  return new THREE.Color().setHSL(0.33 * Math.min(Math.max(s, 0), 1), 0.85, 0.45);
}

// The WSG 50 at each grasp: palm and two fingers, one instanced mesh per part,
// best grasp first, so that showing the best k is drawing k instances.
function makeGrasps(item) {
  const poses = decode(item.poses, Float32Array);  // (N x 7): p, quaternion xyzw, grasp frame
  const widths = decode(item.widths, Float32Array);
  const scores = decode(item.scores, Float32Array);
  const n = scores.length;
  const box = (half) => new THREE.BoxGeometry(2 * half[0], 2 * half[1], 2 * half[2]);
  const material = new THREE.MeshStandardMaterial(
      {roughness: 0.6, transparent: true, opacity: 0.7, depthWrite: false});
  const parts = [
    {geometry: box(item.palm.half), x: () => item.palm.center[0], z: item.palm.center[2]},
    {geometry: box(item.finger.half), x: (w) => -0.5 * w - item.finger.half[0], z: item.finger.z},
    {geometry: box(item.finger.half), x: (w) => 0.5 * w + item.finger.half[0], z: item.finger.z},
  ];
  const group = applyPose(new THREE.Group(), item.pose);
  const meshes = [];
  const m = new THREE.Matrix4();
  const local = new THREE.Matrix4();
  const q = new THREE.Quaternion();
  const p = new THREE.Vector3();
  for (const part of parts) {
    const mesh = new THREE.InstancedMesh(part.geometry, material, Math.max(n, 1));
    for (let i = 0; i < n; ++i) {
      p.fromArray(poses, 7 * i);
      q.fromArray(poses, 7 * i + 3);
      m.compose(p, q, new THREE.Vector3(1, 1, 1));
      local.makeTranslation(part.x(widths[i]), 0, part.z);
      mesh.setMatrixAt(i, m.clone().multiply(local));
      mesh.setColorAt(i, scoreColor(scores[i]));
    }
    mesh.count = n;
    group.add(mesh);
    meshes.push(mesh);
  }
  group.userData.grasps = {meshes: meshes, scores: scores, widths: widths, n: n, item: item};
  return group;
}

const makers = {
  mesh: makeMesh,
  points: makePoints,
  boxes: makeBoxes,
  polyline: makePolyline,
  label: makeLabel,
  plane: makePlane,
  arrow: makeArrow,
  grasps: makeGrasps,
};

function addPanel(data, groups, graspGroup) {
  const panel = document.getElementById('kg-panel');
  const h = document.createElement('h1');
  h.textContent = data.title;
  panel.appendChild(h);
  if (data.subtitle) {
    const p = document.createElement('p');
    p.textContent = data.subtitle;
    panel.appendChild(p);
  }
  const table = document.createElement('table');
  for (const [k, v] of data.info || []) {
    const row = table.insertRow();
    row.insertCell().textContent = k;
    row.insertCell().textContent = v;
  }
  panel.appendChild(table);
  for (const {spec, object} of groups) {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = spec.visible;
    object.visible = spec.visible;
    box.addEventListener('change', () => {
      object.visible = box.checked;
    });
    label.appendChild(box);
    label.appendChild(document.createTextNode(' ' + spec.name));
    panel.appendChild(label);
  }
  if (graspGroup && graspGroup.userData.grasps.n > 1) {
    addGraspSlider(panel, graspGroup.userData.grasps);
  }
}

function addGraspSlider(panel, g) {
  const div = document.createElement('div');
  div.className = 'kg-slider';
  const text = document.createElement('div');
  const slider = document.createElement('input');
  slider.type = 'range';
  slider.min = g.n > 0 ? 1 : 0;
  slider.max = g.n;
  slider.value = Math.min(g.n, g.item.shown);
  const only = document.createElement('input');
  only.type = 'checkbox';
  // Best k: instances 0..k-1 as built. Only rank k: instance k-1 copied into slot 0.
  const saved = g.meshes.map((mesh) => ({
    matrix: mesh.instanceMatrix.array.slice(0, 16),
    color: mesh.instanceColor ? mesh.instanceColor.array.slice(0, 3) : null,
  }));
  const update = () => {
    const k = Number(slider.value);
    g.meshes.forEach((mesh, part) => {
      const from = only.checked && k > 0 ? k - 1 : 0;
      const matrices = mesh.instanceMatrix.array;
      matrices.set(from === 0 ? saved[part].matrix : matrices.slice(16 * from, 16 * from + 16), 0);
      mesh.instanceMatrix.needsUpdate = true;
      if (mesh.instanceColor) {
        const colors = mesh.instanceColor.array;
        colors.set(from === 0 ? saved[part].color : colors.slice(3 * from, 3 * from + 3), 0);
        mesh.instanceColor.needsUpdate = true;
      }
      mesh.count = only.checked ? Math.min(k, 1) : k;
    });
    if (k === 0) {
      text.textContent = 'no grasps';
    } else {
      const what = only.checked ? 'grasp of rank ' + k : 'best ' + k + ' of ' + g.n + ' grasps';
      text.textContent = what + '; rank ' + k + ': score ' + g.scores[k - 1].toFixed(3) +
          ', width ' + (1000 * g.widths[k - 1]).toFixed(1) + ' mm';
    }
  };
  slider.addEventListener('input', update);
  only.addEventListener('change', update);
  div.appendChild(document.createTextNode('Grasps by rank (colour: score, red 0 to green 1)'));
  div.appendChild(slider);
  const onlyLabel = document.createElement('label');
  onlyLabel.appendChild(only);
  onlyLabel.appendChild(document.createTextNode(' only the grasp of this rank'));
  div.appendChild(onlyLabel);
  div.appendChild(text);
  panel.appendChild(div);
  update();
}

function addTimeline(timeline) {
  if (!timeline || timeline.length === 0) return;
  const bar = document.getElementById('kg-timeline');
  bar.style.display = 'flex';
  const t0 = timeline[0].start;
  const t1 = Math.max(...timeline.map((s) => s.end));
  const span = Math.max(t1 - t0, 1e-9);
  for (const s of timeline) {
    const cell = document.createElement('div');
    cell.className = 'kg-stage ' + (s.ok ? 'kg-ok' : 'kg-failed');
    cell.style.flexGrow = Math.max((s.end - s.start) / span, 0.02);
    cell.title = s.name + ': ' + (s.end - s.start).toFixed(3) + ' s';
    cell.textContent = s.name;
    bar.appendChild(cell);
  }
}

function fitCamera(camera, controls, scene, spec) {
  const up = new THREE.Vector3().fromArray(spec && spec.up ? spec.up : [0, 0, 1]).normalize();
  camera.up.copy(up);
  const box = new THREE.Box3().setFromObject(scene);
  const center = box.isEmpty() ? new THREE.Vector3() : box.getCenter(new THREE.Vector3());
  const radius = box.isEmpty() ? 1 : Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-3);
  let position;
  if (spec && spec.position) {
    position = new THREE.Vector3().fromArray(spec.position);
  } else {
    // Looking down at 30 degrees, from the front-left.
    const side = new THREE.Vector3(1, 0, 0);
    if (Math.abs(side.dot(up)) > 0.9) side.set(0, 1, 0);
    side.addScaledVector(up, -side.dot(up)).normalize();
    const front = new THREE.Vector3().crossVectors(up, side);
    const dir = front.multiplyScalar(-0.8).addScaledVector(side, 0.5).addScaledVector(up, 0.6);
    position = center.clone().addScaledVector(dir.normalize(), 2.4 * radius);
  }
  const target = spec && spec.target ? new THREE.Vector3().fromArray(spec.target) : center;
  camera.position.copy(position);
  camera.near = radius / 100;
  camera.far = radius * 100 + position.distanceTo(target);
  camera.updateProjectionMatrix();
  controls.target.copy(target);
  controls.update();
}

function main() {
  const data = JSON.parse(document.getElementById('kg-data').textContent);
  const view = document.getElementById('kg-view');
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(view.clientWidth, view.clientHeight);
  renderer.setClearColor(0xffffff);
  view.appendChild(renderer.domElement);
  const labels = new CSS2DRenderer();
  labels.setSize(view.clientWidth, view.clientHeight);
  labels.domElement.className = 'kg-labels';
  view.appendChild(labels.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x555555, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  scene.add(sun);

  const groups = [];
  let graspGroup = null;
  let drawn = 0;
  for (const spec of data.groups) {
    const object = new THREE.Group();
    for (const item of spec.items) {
      const made = makers[item.type](item);
      if (item.type === 'grasps' && !graspGroup) graspGroup = made;
      object.add(made);
      ++drawn;
    }
    scene.add(object);
    groups.push({spec: spec, object: object});
  }

  const camera = new THREE.PerspectiveCamera(40, view.clientWidth / view.clientHeight, 0.001, 100);
  const controls = new OrbitControls(camera, labels.domElement);
  fitCamera(camera, controls, scene, data.camera);
  addPanel(data, groups, graspGroup);
  addTimeline(data.timeline);

  const render = () => {
    sun.position.copy(camera.position);
    renderer.render(scene, camera);
    labels.render(scene, camera);
  };
  controls.addEventListener('change', render);
  window.addEventListener('resize', () => {
    camera.aspect = view.clientWidth / view.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(view.clientWidth, view.clientHeight);
    labels.setSize(view.clientWidth, view.clientHeight);
    render();
  });
  document.getElementById('kg-panel').addEventListener('input', render);
  document.getElementById('kg-panel').addEventListener('change', render);
  render();
  document.body.dataset.kgRendered = String(drawn);
  console.log('kgrasp-view: rendered ' + drawn + ' items in ' + groups.length + ' groups');
}

main();
