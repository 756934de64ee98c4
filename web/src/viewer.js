// Interactive 3D view of meshes (three.js): rotate by dragging, zoom with the wheel. Loaded on demand.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { PLYLoader } from "three/addons/loaders/PLYLoader.js";
import { STLLoader } from "three/addons/loaders/STLLoader.js";

const stl = new STLLoader();
const ply = new PLYLoader();

// A BufferGeometry from the bytes of an STL or PLY file.
export function parseMesh(bytes, format) {
  const geometry = format === "ply" ? ply.parse(bytes) : stl.parse(bytes);
  if (!geometry.getAttribute("normal")) geometry.computeVertexNormals();
  return geometry;
}

export class Viewer {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(0xf4f1ea);
    container.replaceChildren(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 1, 1e-4, 1e3);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a7f6a, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(1, 1.5, 2);
    this.camera.add(sun);
    this.scene.add(this.camera);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.render());
    this.group = new THREE.Group();
    this.scene.add(this.group);
    this.resize = () => {
      const w = container.clientWidth || 400, h = container.clientHeight || 400;
      this.renderer.setSize(w, h);
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
      this.render();
    };
    window.addEventListener("resize", this.resize);
    this.resize();
  }

  // Draw one frame (on demand: after a change of view, not in a loop).
  render() {
    if (this.renderer) this.renderer.render(this.scene, this.camera);
  }

  // Show geometries (mm), centred, the camera fitted to their bounding sphere.
  show(geometries, color = 0xc8a46e) {
    this.group.clear();
    const material = new THREE.MeshStandardMaterial({ color, roughness: 0.85, metalness: 0.0 });
    for (const g of geometries) this.group.add(new THREE.Mesh(g, material));
    const box = new THREE.Box3().setFromObject(this.group);
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    this.group.position.sub(sphere.center);
    const r = sphere.radius || 1;
    this.camera.near = r / 100;
    this.camera.far = r * 100;
    this.camera.position.set(r * 1.3, r * 1.0, r * 2.1);
    this.camera.updateProjectionMatrix();
    this.controls.target.set(0, 0, 0);
    this.controls.minDistance = r * 0.5;
    this.controls.maxDistance = r * 20;
    this.controls.update();
    this.render();
  }

  dispose() {
    window.removeEventListener("resize", this.resize);
    this.controls.dispose();
    this.group.traverse((o) => o.geometry && o.geometry.dispose());
    this.renderer.dispose();
    this.renderer.forceContextLoss();
    this.renderer = null;
    this.container.replaceChildren();
  }
}
