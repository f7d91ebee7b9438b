// The dashboard's 3-D view (Fig. 51's "3-D simulation"): the robot from the URDF the kinematics
// read (urdf-loader), the table and the scene's boxes, each arm's rehearsed motion joint by joint
// with the failing via point and link marked, and the MuJoCo execution replayed from its recorded
// trajectory. Base frame of CONTRACT.md (x forward, y left, z up); the scene's centimetres are
// drawn in the URDF's metres.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';

const M = 0.01;  // cm -> m
const FAIL = 0xd01010;

// The rehearsal's link names (src/rehearsal/arms.cpp) to the index of the joint whose child link
// it is in the arm's chain (eqs 77-80: link 2 after joint 2, ...; the end-effector after the last).
const LINK_JOINTS = { 'link 2': [1], 'link 3': [2], 'wrist': [3, 4], 'end-effector': [-1] };

function childLinks(joint) {
  return joint ? joint.children.filter(c => c.isURDFLink) : [];
}

// A cylinder from a link's origin to one of its child joints: every URDF is drawn, also links
// without a <visual> (the dual UR5e's).
function bone(from, to) {
  const length = from.distanceTo(to);
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(0.018, 0.018, Math.max(length, 1e-4), 12),
                              new THREE.MeshStandardMaterial({ color: 0x8090a0 }));
  mesh.position.copy(from).add(to).multiplyScalar(0.5);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), to.clone().sub(from).normalize());
  mesh.userData.bone = true;
  return mesh;
}

function boxMesh(b, kind, table_z) {
  const [dx, dy, dz] = b.size;
  const color = new THREE.Color(b.color || (kind === 'object' ? 'gold' : 'steelblue'));
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(dx * M, dy * M, dz * M),
                              new THREE.MeshStandardMaterial({ color }));
  mesh.name = kind + ':' + b.name;
  mesh.userData = { kind, name: b.name, size: b.size, start: b.position, table_z };
  return mesh;
}

// Position (cm, footprint centre as the scene and the trajectory give it) -> the mesh's centre.
function placeBox(mesh, p) {
  mesh.position.set(p[0] * M, p[1] * M, (p[2] + mesh.userData.size[2] / 2) * M);
}

// The frame in `frames` (sorted by t) in force at time t: the last at or before it.
function frameAt(frames, t) {
  let lo = 0, hi = frames.length - 1;
  if (hi < 0 || t < frames[0].t) return null;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (frames[mid].t <= t) lo = mid; else hi = mid - 1;
  }
  return frames[lo];
}

export class View3D {
  constructor(container) {
    this.container = container;
    this.scene = new THREE.Scene();
    this.scene.name = 'cogil';
    this.scene.background = new THREE.Color(0xf4f4f4);
    const w = container.clientWidth || 640, h = container.clientHeight || 420;
    this.camera = new THREE.PerspectiveCamera(45, w / h, 0.01, 20);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(1.9, -1.1, 0.9);
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setSize(w, h);
    container.appendChild(this.renderer.domElement);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);  // orbit, pan, zoom
    this.controls.target.set(0.45, 0, -0.3);
    this.controls.update();
    this.dirty = true;  // drawn only when something changed: SwiftShader's frames are costly
    this.controls.addEventListener('change', () => { this.dirty = true; });
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(1, -1, 2);
    this.scene.add(sun);
    this.world = new THREE.Group();
    this.world.name = 'world';
    this.markers = new THREE.Group();
    this.markers.name = 'markers';
    this.scene.add(this.world, this.markers);
    this.clip = null;
    this.time = 0;
    this.playing = false;
    this.onTime = () => {};
    let last = performance.now();
    this.renderer.setAnimationLoop(() => {
      const now = performance.now();
      if (this.playing && this.clip) {
        const t = this.time + (now - last) / 1000;
        this.seek(Math.min(t, this.clip.duration));
        if (t >= this.clip.duration) this.playing = false;
      }
      last = now;
      if (!this.dirty) return;
      this.dirty = false;
      this.renderer.render(this.scene, this.camera);
    });
  }

  // `info` and `urdf`: /api/robot's answer and the URDF's text (or promises of them), when the page
  // asked for them before the modules arrived.
  async loadRobot(info = fetch('/api/robot').then(r => r.json()),
                  urdf = Promise.resolve(info).then(i => fetch(i.urdf)).then(r => r.text())) {
    this.info = await info;
    urdf = await urdf;
    const robot = new URDFLoader().parse(urdf);
    robot.traverse(o => {
      if (o.isMesh && !o.userData.bone) o.material = new THREE.MeshStandardMaterial({ color: 0xb8c0c8 });
    });
    for (const link of Object.values(robot.links))
      for (const joint of link.children.filter(c => c.isURDFJoint))
        if (joint.position.length() > 1e-4) link.add(bone(new THREE.Vector3(), joint.position.clone()));
    this.robot = robot;
    this.scene.add(robot);
    this.home();
    return robot;
  }

  arm(name) { return this.info.arms[name]; }

  setArm(arm, q) {
    this.dirty = true;
    this.arm(arm).joints.forEach((j, i) => this.robot.setJointValue(j, q[i]));
  }

  home() {
    for (const arm of Object.keys(this.info.arms)) this.setArm(arm, this.arm(arm).home);
  }

  setScene(s) {
    this.dirty = true;
    this.sceneJson = s;
    this.world.clear();
    const table = new THREE.Mesh(new THREE.BoxGeometry(1.2, 2.0, 0.04),
                                 new THREE.MeshStandardMaterial({ color: 0xc8b090 }));
    table.name = 'table';
    table.position.set(0.6, 0, (s.table_z ?? -46) * M - 0.02);
    this.world.add(table);
    this.boxes = {};
    for (const [kind, list] of [['object', s.objects || []], ['obstacle', s.obstacles || []]])
      for (const b of list) {
        const mesh = boxMesh(b, kind, s.table_z);
        placeBox(mesh, b.position);
        this.world.add(mesh);
        this.boxes[b.name] = mesh;
      }
  }

  resetBoxes() {
    for (const mesh of Object.values(this.boxes || {})) placeBox(mesh, mesh.userData.start);
  }

  // The link meshes (visuals and bones, not the links after it) of the rehearsal's `label` on `arm`.
  linkMeshes(arm, label) {
    const joints = this.arm(arm).joints;
    const links = (LINK_JOINTS[label] || []).flatMap(i =>
      childLinks(this.robot.joints[joints[i < 0 ? joints.length + i : i]]));
    const meshes = [];
    const collect = o => {
      if (o.isMesh) meshes.push(o);
      for (const c of o.children) if (!c.isURDFJoint) collect(c);
    };
    links.forEach(collect);
    return { links, meshes };
  }

  clearMarks() {
    this.markers.clear();
    this.robot.traverse(o => { if (o.isMesh && o.material.emissive) o.material.emissive.setHex(0); });
    this.failedLinks = [];
  }

  // Each rehearsed arm's clip: its joint path at its via points' times; a failed attempt stops at
  // the failing via point, which is marked with a red sphere, and its failing link turns red.
  showRehearsal(plan) {
    this.clips = {};
    for (const a of plan.attempts) {
      const view = (plan.rehearsal || {})[a.arm];
      if (!view || !this.info.arms[a.arm]) continue;
      const frames = view.joint_path.map((q, k) => ({ t: view.times[k], arms: { [a.arm]: q } }));
      this.clips[a.arm + ' rehearsal'] = {
        kind: 'rehearsal', arm: a.arm, attempt: a, view, frames: { [a.arm]: frames }, boxes: {},
        duration: frames.length ? frames[frames.length - 1].t : 0 };
    }
    // Both arms at once (a command with two goals): each goal's arm on the shared clock.
    const both = (plan.rehearsal || {}).both;
    if (both) {
      const frames = {};
      let duration = 0;
      for (const [arm, v] of Object.entries(both)) {
        if (!this.info.arms[arm]) continue;
        frames[arm] = v.joint_path.map((q, k) => ({ t: v.times[k], arms: { [arm]: q } }));
        if (frames[arm].length) duration = Math.max(duration, frames[arm][frames[arm].length - 1].t);
      }
      this.clips['both rehearsal'] = { kind: 'both', views: both, frames, boxes: {}, duration };
    }
    return Object.keys(this.clips);
  }

  // The recorded MuJoCo trajectory (`cogil execute --save`'s "trajectory"): each sample's arm
  // angles (degrees) and its target's footprint centre; the other arm holds its home.
  showExecution(doc) {
    const ex = doc.execution;
    if (!ex || !ex.trajectory) return null;
    const targetOf = {};
    for (const g of ex.goals || [{ arm: ex.arm, target: ex.target }]) targetOf[g.arm] = g.target;
    const frames = {}, boxes = {};
    for (const s of ex.trajectory) {
      (frames[s.arm] ||= []).push({ t: s.t, arms: { [s.arm]: s.q.map(d => d * Math.PI / 180) } });
      const name = targetOf[s.arm] || ex.target;
      (boxes[name] ||= []).push({ t: s.t, p: s.target });
    }
    const last = ex.trajectory.length ? ex.trajectory[ex.trajectory.length - 1].t : 0;
    this.clips['execution (MuJoCo)'] = { kind: 'execution', frames, boxes, duration: last, doc };
    return 'execution (MuJoCo)';
  }

  select(name) {
    this.clip = (this.clips || {})[name] || null;
    this.playing = false;
    this.clearMarks();
    const c = this.clip;
    if (c && c.kind === 'rehearsal' && c.attempt.verdict !== 'ok') {
      const p = c.view.hand_path[c.attempt.via_point];
      if (p) {
        const ball = new THREE.Mesh(new THREE.SphereGeometry(0.025, 16, 12),
                                    new THREE.MeshStandardMaterial({ color: FAIL, transparent: true, opacity: 0.6 }));
        ball.name = 'failing via point';
        ball.position.set(p[0] * M, p[1] * M, p[2] * M);
        this.markers.add(ball);
      }
      const { links, meshes } = this.linkMeshes(c.arm, c.attempt.link);
      for (const m of meshes) {
        m.material = m.material.clone();
        m.material.emissive.setHex(FAIL);
      }
      this.failedLinks = links.map(l => l.name);
    }
    const views = !c ? [] : c.kind === 'rehearsal' ? [[c.view, c.attempt.verdict === 'ok']] :
      c.kind === 'both' ? Object.values(c.views).map(v => [v, true]) : [];
    for (const [v, ok] of views) {
      const path = v.hand_path.map(p => new THREE.Vector3(p[0] * M, p[1] * M, p[2] * M));
      const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(path),
                                  new THREE.LineBasicMaterial({ color: ok ? 0x008800 : FAIL }));
      line.name = 'hand path';
      this.markers.add(line);
    }
    this.seek(0);
  }

  seek(t) {
    this.time = t;
    this.home();
    this.resetBoxes();
    const c = this.clip;
    if (c) {
      for (const [arm, frames] of Object.entries(c.frames)) {
        const f = frameAt(frames, t) || (c.kind !== 'execution' ? frames[0] : null);
        if (f) this.setArm(arm, f.arms[arm]);
      }
      for (const [name, samples] of Object.entries(c.boxes)) {
        const s = frameAt(samples, t);
        if (s && this.boxes[name]) placeBox(this.boxes[name], s.p);
      }
    }
    this.dirty = true;
    this.onTime(t);
  }

  play() {
    if (!this.clip) return;
    if (this.time >= this.clip.duration) this.seek(0);
    this.playing = true;
  }
  pause() { this.playing = false; }

  // What the tests read of the scene graph: the robot's links, each box's footprint centre (cm)
  // as drawn, the marks, the clip and its time.
  state() {
    const boxes = {};
    for (const [name, mesh] of Object.entries(this.boxes || {})) {
      const p = new THREE.Vector3();
      mesh.getWorldPosition(p);
      boxes[name] = { kind: mesh.userData.kind, size: mesh.userData.size,
                      position: [p.x / M, p.y / M, p.z / M - mesh.userData.size[2] / 2] };
    }
    const links = [];
    this.robot.traverse(o => { if (o.isURDFLink) links.push(o.urdfName || o.name); });
    const markers = this.markers.children.map(m => ({ name: m.name, position: [m.position.x / M, m.position.y / M, m.position.z / M] }));
    const tools = {};  // each arm's tool link in the base frame (cm)
    for (const [arm, a] of Object.entries(this.info.arms)) {
      const p = new THREE.Vector3();
      const tool = this.robot.links[a.tool];
      if (tool) { tool.getWorldPosition(p); tools[arm] = [p.x / M, p.y / M, p.z / M]; }
    }
    return { links, boxes, markers, failed_links: this.failedLinks || [], tools,
             clips: Object.keys(this.clips || {}), time: this.time,
             duration: this.clip ? this.clip.duration : 0 };
  }
}
