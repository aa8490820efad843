// The 3D view: a three.js scene showing one studio scene's GLB (scene_glb.h's node tree),
// orbit/pan/zoom, walls between the camera and the room cut away, shadows and image-based
// light, click to select (the outline of its box, drawn over everything), drag to move over
// the support, a ring to turn, a top-down plan view, and camera moves for "look at".
//
// Frames: the GLB is +Y up; the scene's JSON is +Z up; scene (x, y, z) = three (x, -z, y) and a
// scene yaw is a turn about three's +Y by the same angle.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { RoomEnvironment } from 'three/addons/environments/RoomEnvironment.js';

export const toThree = (p) => new THREE.Vector3(p[0], p[2], -p[1]);
export const toScene = (v) => [v.x, -v.z, v.y];
const SNAP_M = 0.05;
const snap = (x) => Math.round(x / SNAP_M) * SNAP_M;

export class Viewer {
  constructor(canvas, hooks) {
    this.canvas = canvas;
    this.hooks = hooks; // onSelect(id|null), onMove(id, [x, y]), onTurn(id, yaw)
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    this.renderer.toneMappingExposure = 1.0;

    this.three = new THREE.Scene();
    this.three.background = new THREE.Color(0xe9e4dc);
    const pmrem = new THREE.PMREMGenerator(this.renderer);
    this.three.environment = pmrem.fromScene(new RoomEnvironment(), 0.04).texture;
    this.three.environmentIntensity = 0.6;
    this.hemi = new THREE.HemisphereLight(0xfffaf0, 0x8a7a66, 1.1);
    this.three.add(this.hemi);
    this.sun = new THREE.DirectionalLight(0xffffff, 1.8);
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(2048, 2048);
    this.sun.shadow.bias = -0.0004;
    this.sun.shadow.normalBias = 0.02;
    this.three.add(this.sun, this.sun.target);

    this.perspective = new THREE.PerspectiveCamera(60, 4 / 3, 0.05, 200);
    this.plan = new THREE.OrthographicCamera(-5, 5, 5, -5, 0.05, 200);
    this.camera = this.perspective;
    this.orbit = new OrbitControls(this.perspective, canvas);
    this.orbit.enableDamping = true;
    this.orbit.dampingFactor = 0.12;
    this.orbit.screenSpacePanning = true;
    this.planOrbit = new OrbitControls(this.plan, canvas);
    this.planOrbit.enableRotate = false;
    this.planOrbit.screenSpacePanning = true;
    this.planOrbit.enabled = false;
    // Frames are drawn only when something changed: software GL (and laptops) thank us.
    this.dirty = true;
    for (const c of [this.orbit, this.planOrbit]) c.addEventListener('change', () => this.invalidate());

    this.turner = new TransformControls(this.perspective, canvas);
    this.turner.setMode('rotate');
    this.turner.setSpace('world');
    this.turner.showX = false;
    this.turner.showZ = false;
    this.turner.setRotationSnap(THREE.MathUtils.degToRad(15));
    this.turner.size = 0.8;
    this.turner.addEventListener('dragging-changed', (e) => this.onTurnDrag(e.value));
    this.turner.addEventListener('change', () => this.invalidate());
    this.three.add(this.turner.getHelper());

    // The selection's outline: the edges of its box, a child of its node, drawn on top.
    this.outline = new THREE.LineSegments(
      new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1)),
      new THREE.LineBasicMaterial({ color: 0xff6a00, depthTest: false, transparent: true, opacity: 0.95 }),
    );
    this.outline.renderOrder = 10;
    this.outline.name = 'selection-outline';

    this.loader = new GLTFLoader();
    this.root = null;       // the loaded gltf.scene
    this.objects = new Map(); // object id -> its placing node
    this.walls = [];        // {node, point: Vector3, inward: Vector3}
    this.selected = null;
    this.drag = null;
    this.raycaster = new THREE.Raycaster();
    this.sceneCamera = null; // {position, target} of the GLB's camera (three frame)

    canvas.addEventListener('pointerdown', (e) => this.onPointerDown(e));
    canvas.addEventListener('pointermove', (e) => this.onPointerMove(e));
    canvas.addEventListener('pointerup', (e) => this.onPointerUp(e));
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
    this.renderer.setAnimationLoop(() => this.frame());
  }

  invalidate() {
    this.dirty = true;
  }

  resize() {
    const w = this.canvas.clientWidth || 800, h = this.canvas.clientHeight || 600;
    this.renderer.setSize(w, h, false);
    this.perspective.aspect = w / h;
    this.perspective.updateProjectionMatrix();
    this.fitPlan();
    this.invalidate();
  }

  /// Loads a GLB (an ArrayBuffer) in place of the current scene; keeps the view unless `reframe`.
  async show(buffer, reframe) {
    const gltf = await new Promise((resolve, reject) => this.loader.parse(buffer, '', resolve, reject));
    const keep = this.selected;
    this.clearSelection(false);
    if (this.root) {
      this.three.remove(this.root);
      this.root.traverse((n) => {
        if (n.isMesh) {
          n.geometry.dispose();
          for (const m of [].concat(n.material)) {
            for (const key of ['map', 'normalMap', 'roughnessMap', 'metalnessMap']) m[key]?.dispose();
            m.dispose();
          }
        }
      });
    }
    this.root = gltf.scene;
    this.objects.clear();
    this.walls = [];
    this.root.updateMatrixWorld(true);
    this.root.traverse((n) => {
      const name = n.userData.name;
      if (n.isMesh) {
        n.castShadow = true;
        n.receiveShadow = true;
      }
      if (n.userData.role === 'wall') {
        const mesh = n.isMesh ? n : n.children.find((c) => c.isMesh);
        if (mesh) {
          const pos = mesh.geometry.attributes.position, nor = mesh.geometry.attributes.normal;
          const point = new THREE.Vector3().fromBufferAttribute(pos, 0).applyMatrix4(mesh.matrixWorld);
          const inward = nor ? new THREE.Vector3().fromBufferAttribute(nor, 0) : new THREE.Vector3(0, 0, 1);
          this.walls.push({ node: n, point, inward });
          mesh.castShadow = false;
        }
      }
      if (n.userData.role === 'floor') n.traverse((m) => { if (m.isMesh) m.castShadow = false; });
      if (name && n.userData.category !== undefined && n.userData.mesh_of === undefined) this.objects.set(name, n);
    });
    this.three.add(this.root);
    const cameraNode = this.root.getObjectByProperty('type', 'PerspectiveCamera')?.parent;
    const camNode = this.findNode('camera');
    if (camNode) {
      const position = new THREE.Vector3().setFromMatrixPosition(camNode.matrixWorld);
      const target = camNode.userData.target ? new THREE.Vector3(...camNode.userData.target) : new THREE.Vector3();
      this.sceneCamera = { position, target };
    } else if (cameraNode) {
      this.sceneCamera = null;
    }
    this.placeSun();
    if (reframe || !this.framed) this.resetView();
    this.fitPlan();
    if (keep && this.objects.has(keep)) this.select(keep, false);
    this.invalidate();
  }

  findNode(name) {
    let found = null;
    this.root?.traverse((n) => { if (!found && n.userData.name === name) found = n; });
    return found;
  }

  /// The room's box in three's frame.
  roomBox() {
    const box = new THREE.Box3();
    for (const w of this.walls) box.expandByObject(w.node);
    if (box.isEmpty() && this.root) box.setFromObject(this.root);
    return box;
  }

  placeSun() {
    const box = this.roomBox();
    const c = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
    const r = Math.max(size.x, size.z, 2);
    this.sun.position.set(c.x + r * 0.35, c.y + r * 2.2, c.z + r * 0.6);
    this.sun.target.position.copy(c);
    const s = this.sun.shadow.camera;
    s.left = -r; s.right = r; s.top = r; s.bottom = -r; s.near = 0.1; s.far = r * 6;
    s.updateProjectionMatrix();
  }

  resetView() {
    this.framed = true;
    if (this.sceneCamera) {
      this.perspective.position.copy(this.sceneCamera.position);
      this.orbit.target.copy(this.sceneCamera.target);
    } else {
      const box = this.roomBox(), c = box.getCenter(new THREE.Vector3());
      this.perspective.position.set(c.x + 4, c.y + 4, c.z + 4);
      this.orbit.target.copy(c);
    }
    this.orbit.update();
    this.invalidate();
  }

  /// Moves the camera smoothly to a scene-frame camera {position, target} (the "look at" answer).
  flyTo(camera) {
    const to = { position: toThree(camera.position), target: toThree(camera.target) };
    const from = { position: this.perspective.position.clone(), target: this.orbit.target.clone() };
    if (this.camera !== this.perspective) this.togglePlan();
    const start = performance.now(), ms = 600;
    this.flight = (now) => {
      const t = Math.min(1, (now - start) / ms), k = t * t * (3 - 2 * t);
      this.perspective.position.lerpVectors(from.position, to.position, k);
      this.orbit.target.lerpVectors(from.target, to.target, k);
      if (t >= 1) this.flight = null;
    };
  }

  fitPlan() {
    const box = this.roomBox();
    if (box.isEmpty()) return;
    const c = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
    const aspect = this.perspective.aspect || 4 / 3;
    const half = Math.max(size.z / 2, size.x / 2 / aspect) * 1.12;
    Object.assign(this.plan, { left: -half * aspect, right: half * aspect, top: half, bottom: -half });
    this.plan.position.set(c.x, c.y + 20, c.z);
    this.plan.up.set(0, 0, -1);
    this.planOrbit.target.set(c.x, c.y, c.z);
    this.plan.lookAt(c.x, c.y, c.z);
    this.plan.updateProjectionMatrix();
  }

  /// Plan view on or off; returns whether it is on.
  togglePlan() {
    const plan = this.camera === this.perspective;
    this.camera = plan ? this.plan : this.perspective;
    this.orbit.enabled = !plan;
    this.planOrbit.enabled = plan;
    this.turner.camera = this.camera;
    if (plan) this.fitPlan();
    this.invalidate();
    return plan;
  }

  /// Walls whose inside faces away from the camera are between it and the room: hide them.
  cutWalls() {
    const eye = this.camera === this.plan ? this.planOrbit.target.clone().setY(50) : this.perspective.position;
    for (const w of this.walls) {
      const toEye = new THREE.Vector3().subVectors(eye, w.point);
      w.node.visible = this.camera === this.plan ? true : toEye.dot(w.inward) > 0;
    }
  }

  frame() {
    const flying = !!this.flight;
    if (this.flight) this.flight(performance.now());
    const moved = (this.camera === this.plan ? this.planOrbit : this.orbit).update();
    if (!this.dirty && !moved && !flying) return;
    this.dirty = false;
    this.cutWalls();
    this.renderer.render(this.three, this.camera);
  }

  // --- Selection, drag and turn ------------------------------------------------------------

  pick(event) {
    const r = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    const targets = [...this.objects.values()];
    const hits = this.raycaster.intersectObjects(targets, true);
    for (const hit of hits) {
      if (!hit.object.visible) continue;
      let n = hit.object;
      while (n && !(n.userData.category !== undefined && n.userData.mesh_of === undefined)) n = n.parent;
      if (n) return { id: n.userData.name, point: hit.point };
    }
    return null;
  }

  select(id, notify = true) {
    const node = id ? this.objects.get(id) : null;
    this.selected = node ? id : null;
    this.outline.removeFromParent();
    if (node) {
      // size_m is the scene's (width, depth, height): three's (x, z, y) in the node's frame.
      const [w, d, h] = node.userData.size_m || [0.2, 0.2, 0.2];
      this.outline.scale.set(w + 0.02, h + 0.02, d + 0.02);
      this.outline.position.set(0, h / 2, 0);
      node.add(this.outline);
    }
    this.invalidate();
    if (node && node.userData.support !== 'wall' && node.userData.support !== 'ceiling') this.turner.attach(node);
    else this.turner.detach();
    if (notify) this.hooks.onSelect?.(this.selected);
  }

  clearSelection(notify = true) {
    this.select(null, notify);
  }

  /// What the selection panel shows about an object, from the GLB's extras.
  describe(id) {
    const n = this.objects.get(id);
    return n ? { id, ...n.userData } : null;
  }

  onPointerDown(event) {
    if (event.button !== 0 || this.turner.dragging || this.turner.axis) return;
    this.down = { x: event.clientX, y: event.clientY };
    const hit = this.pick(event);
    const node = hit && this.objects.get(hit.id);
    if (hit && hit.id === this.selected && node && !['wall', 'ceiling'].includes(node.userData.support)) {
      // Drag over the support: a horizontal plane through the object's bottom.
      const base = new THREE.Vector3().setFromMatrixPosition(node.matrixWorld);
      const plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), -base.y);
      const start = new THREE.Vector3();
      this.raycaster.ray.intersectPlane(plane, start);
      this.drag = { id: hit.id, node, plane, start, base, local: node.position.clone(), moved: false };
      this.orbit.enabled = false;
      this.planOrbit.enabled = false;
      this.canvas.setPointerCapture(event.pointerId);
    }
  }

  onPointerMove(event) {
    if (!this.drag) return;
    const r = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    const at = new THREE.Vector3();
    if (!this.raycaster.ray.intersectPlane(this.drag.plane, at)) return;
    const world = this.drag.base.clone().add(at.sub(this.drag.start));
    const s = toScene(world);
    world.copy(toThree([snap(s[0]), snap(s[1]), s[2]]));
    this.drag.target = world;
    this.drag.moved = true;
    const parent = this.drag.node.parent;
    this.drag.node.position.copy(parent.worldToLocal(world.clone()));
    this.invalidate();
  }

  onPointerUp(event) {
    const drag = this.drag;
    this.drag = null;
    this.orbit.enabled = this.camera === this.perspective;
    this.planOrbit.enabled = this.camera === this.plan;
    if (drag) {
      this.canvas.releasePointerCapture(event.pointerId);
      if (drag.moved && drag.target) {
        const s = toScene(drag.target);
        this.hooks.onMove?.(drag.id, [s[0], s[1]], () => {
          drag.node.position.copy(drag.local);
          this.invalidate();
        });
        return;
      }
    }
    if (!this.down || Math.hypot(event.clientX - this.down.x, event.clientY - this.down.y) > 4) return;
    const hit = this.pick(event);
    this.select(hit ? hit.id : null);
  }

  onTurnDrag(dragging) {
    this.orbit.enabled = !dragging && this.camera === this.perspective;
    this.planOrbit.enabled = !dragging && this.camera === this.plan;
    const node = this.turner.object;
    if (!node) return;
    if (dragging) {
      this.turnStart = node.quaternion.clone();
      return;
    }
    const q = new THREE.Quaternion();
    node.getWorldQuaternion(q);
    const yaw = new THREE.Euler().setFromQuaternion(q, 'YXZ').y;
    const start = this.turnStart;
    this.hooks.onTurn?.(node.userData.name, yaw, () => {
      node.quaternion.copy(start);
      this.invalidate();
    });
  }

  /// A point of the canvas (client coordinates) where a click picks object `id`, or null: the
  /// centre of its box and points around it, as the current camera sees them. For tests.
  screenPointOf(id) {
    const node = this.objects.get(id);
    if (!node) return null;
    const box = new THREE.Box3().setFromObject(node);
    const r = this.canvas.getBoundingClientRect();
    const c = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
    for (const f of [[0, 0, 0], [0, 0.3, 0], [0.25, 0, 0.25], [-0.25, 0, -0.25], [0.25, 0.3, -0.25], [-0.25, 0.3, 0.25]]) {
      const p = new THREE.Vector3(c.x + f[0] * size.x, c.y + f[1] * size.y, c.z + f[2] * size.z).project(this.camera);
      if (Math.abs(p.x) > 0.95 || Math.abs(p.y) > 0.95 || p.z > 1) continue;
      const x = r.left + ((p.x + 1) / 2) * r.width, y = r.top + ((1 - p.y) / 2) * r.height;
      const hit = this.pick({ clientX: x, clientY: y });
      if (hit && hit.id === id) return { x, y };
    }
    return null;
  }

  /// The world yaw (scene frame) of an object.
  yawOf(id) {
    const node = this.objects.get(id);
    if (!node) return 0;
    const q = new THREE.Quaternion();
    node.getWorldQuaternion(q);
    return new THREE.Euler().setFromQuaternion(q, 'YXZ').y;
  }
}
