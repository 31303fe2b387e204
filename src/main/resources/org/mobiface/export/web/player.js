// mobiface web player: plays the animated glTF beside this page in three.js with the speech WAV.
// The audio element is the clock: every frame, the animation mixer is set to audio.currentTime,
// so play, pause and seek act on the audio and the face follows it.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const body = document.body;
const audio = document.getElementById('audio');
const canvas = document.getElementById('view');
const playButton = document.getElementById('play');
const seek = document.getElementById('seek');
const timeText = document.getElementById('time');
const wordText = document.getElementById('word');
const emotionText = document.getElementById('emotion');
const status = document.getElementById('status');

const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(canvas.width, canvas.height, false);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x2a2f35);
scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 1.2));
const key = new THREE.DirectionalLight(0xffffff, 2.0);
key.position.set(0.3, 0.5, 1.0);
scene.add(key);
const camera = new THREE.PerspectiveCamera(25, canvas.width / canvas.height, 0.01, 100);

const gltf = await new GLTFLoader().loadAsync(body.dataset.glb);
scene.add(gltf.scene);
const clip = gltf.animations[0];
const extras = (gltf.parser.json.animations[0] || {}).extras || {};
const words = extras.words || [];
const expressions = extras.expressions || [];
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true;
action.play();

// Frame the head: look at the centre of its bounds from the front, far enough to fit it.
const box = new THREE.Box3().setFromObject(gltf.scene);
const centre = box.getCenter(new THREE.Vector3());
const size = box.getSize(new THREE.Vector3());
const distance = (size.y * 0.62) / Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
camera.position.set(centre.x, centre.y, centre.z + size.z / 2 + distance);
camera.lookAt(centre);

const morphed = [];
gltf.scene.traverse((o) => { if (o.isMesh && o.morphTargetInfluences) morphed.push(o); });

let frames = 0;
let shownTime = -1;
function labelAt(list, t) {
  for (const item of list) if (t >= item.start && t < item.end) return item;
  return null;
}
function show(t) {
  mixer.setTime(Math.min(t, clip.duration));
  shownTime = t;
  const w = labelAt(words, t);
  wordText.textContent = w ? w.word : '';
  const e = labelAt(expressions, t);
  emotionText.textContent = e && e.emotion !== 'neutral' ? e.emotion : '';
  const d = audio.duration || clip.duration;
  timeText.textContent = t.toFixed(2) + ' s';
  if (!seeking && d > 0) seek.value = String(Math.round((t / d) * 1000));
  renderer.render(scene, camera);
  frames++;
}
let seeking = false;
renderer.setAnimationLoop(() => show(audio.currentTime));

playButton.addEventListener('click', () => { if (audio.paused) audio.play(); else audio.pause(); });
audio.addEventListener('play', () => { playButton.textContent = 'Pause'; });
audio.addEventListener('pause', () => { playButton.textContent = 'Play'; });
audio.addEventListener('ended', () => { playButton.textContent = 'Play'; });
seek.addEventListener('input', () => {
  seeking = true;
  const d = audio.duration || clip.duration;
  audio.currentTime = (Number(seek.value) / 1000) * d;
});
seek.addEventListener('change', () => { seeking = false; });
playButton.disabled = false;
status.textContent = '';

// For scripts and tests: the same state the page shows, nothing the page itself needs.
window.mobiface = {
  clip,
  audio,
  renderer,
  get frames() { return frames; },
  get shownTime() { return shownTime; },
  /** Seeks the audio (the clock) and resolves once the face shows that time. */
  seekTo(t) {
    return new Promise((resolve) => {
      audio.pause();
      const done = () => requestAnimationFrame(() => requestAnimationFrame(() => resolve(audio.currentTime)));
      audio.addEventListener('seeked', done, { once: true });
      audio.currentTime = t;
    });
  },
  /**
   * Renders n frames as fast as the browser can (the animation stepped at 30 fps, each frame
   * read back so the GPU work is counted) and returns frames per second. For benchmarks only.
   */
  bench(n) {
    renderer.setAnimationLoop(null);
    const gl = renderer.getContext();
    const pixel = new Uint8Array(4);
    const t0 = performance.now();
    for (let i = 0; i < n; i++) {
      mixer.setTime((i / 30) % clip.duration);
      renderer.render(scene, camera);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    }
    const seconds = (performance.now() - t0) / 1000;
    renderer.setAnimationLoop(() => show(audio.currentTime));
    return { frames: n, seconds, fps: n / seconds, width: canvas.width, height: canvas.height };
  },
  /**
   * The gap between the inner lips on screen, in pixels: MPEG-4 feature points 2.2 (upper inner
   * lip) and 2.3 (lower) of the mesh's extras, morphed as shown and projected by the camera.
   */
  mouthGap() {
    const fps = ((gltf.parser.json.meshes[0] || {}).extras || {}).mobifaceFeaturePoints || [];
    const vertex = (id) => (fps.find((f) => f.id === id) || {}).vertex;
    const mesh = morphed[0];
    if (!mesh || vertex('2.2') === undefined || vertex('2.3') === undefined) return null;
    const onScreen = (v) => {
      const p = mesh.getVertexPosition(v, new THREE.Vector3());
      mesh.localToWorld(p).project(camera);
      return [(p.x + 1) / 2 * canvas.width, (1 - p.y) / 2 * canvas.height];
    };
    const a = onScreen(vertex('2.2'));
    const b = onScreen(vertex('2.3'));
    return { upper: a, lower: b, pixels: Math.hypot(a[0] - b[0], a[1] - b[1]) };
  },
  /** Every animated mesh's morph target weights by target name. */
  influences() {
    return morphed.map((m) => {
      const byName = {};
      for (const [name, i] of Object.entries(m.morphTargetDictionary)) byName[name] = m.morphTargetInfluences[i];
      return { mesh: m.name, weights: byName };
    });
  },
};
body.dataset.ready = 'true';
