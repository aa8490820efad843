// The studio page: wires the description box, the samples strip, the 3D view, the selection
// panel, the command box and the KB panel to the API. Every call that changes a scene goes
// through one queue, so clicks, drags and commands reach the server in the order they were made.
// window.studio exposes the state and the three.js scene graph for tests and the console.
import { api } from './api.js';
import { Viewer } from './viewer.js';
import { renderStats } from './kbpanel.js';

const $ = (id) => document.getElementById(id);
const state = { sceneId: null, version: 0, undo: 0, redo: 0, busy: 0, samples: [], plan: false };

// --- Status and busy indicator -------------------------------------------------------------

function status(text, bad = false) {
  $('status').textContent = text;
  $('status').classList.toggle('bad', bad);
}

async function busy(fn) {
  state.busy++;
  $('busy').hidden = false;
  try {
    return await fn();
  } finally {
    state.busy--;
    $('busy').hidden = state.busy === 0;
  }
}

let queue = Promise.resolve();
function enqueue(fn) {
  const next = queue.then(() => busy(fn));
  queue = next.catch(() => {});
  return next;
}

// --- Description history -------------------------------------------------------------------

const HISTORY = 'sceneseer.studio.history';
function history() {
  try {
    return JSON.parse(localStorage.getItem(HISTORY) || '[]');
  } catch {
    return [];
  }
}
function remember(text) {
  const h = [text, ...history().filter((t) => t !== text)].slice(0, 20);
  localStorage.setItem(HISTORY, JSON.stringify(h));
  showHistory();
}
function showHistory() {
  $('history').replaceChildren(...history().map((t) => Object.assign(document.createElement('option'), { value: t })));
}

// --- The view ------------------------------------------------------------------------------

const viewer = new Viewer($('canvas'), {
  onSelect: (id) => {
    showSelection(id);
    if (state.sceneId) enqueue(() => api.select(state.sceneId, id ? [id] : [])).catch((e) => status(e.message, true));
  },
  onMove: (id, position, revert) => enqueue(() => step(api.place(state.sceneId, id, position), `drag ${id}`, revert)),
  onTurn: (id, yaw, revert) => enqueue(() => step(api.place(state.sceneId, id, undefined, yaw), `turn ${id}`, revert)),
});

function fmtSize(s) {
  return s ? `${s.map((x) => x.toFixed(2)).join(' x ')} m` : '';
}

function showSelection(id) {
  const d = id ? viewer.describe(id) : null;
  $('nothing-selected').hidden = !!d;
  $('selection-panel').hidden = !d;
  $('selection-actions').hidden = !d;
  if (!d) return;
  $('sel-id').textContent = d.id;
  $('sel-category').textContent = d.label ? `${d.category} ("${d.label}")` : d.category;
  $('sel-model').textContent = d.model_name ? `${d.model_name} (${d.model_id})` : d.model_id || 'a stand-in box';
  $('sel-size').textContent = fmtSize(d.size_m);
  $('sel-support').textContent = d.support + (d.surface !== undefined ? `, surface ${d.surface}` : '');
  $('sel-creator').textContent = d.creator || '—';
  $('sel-license').textContent = d.license || '—';
}

async function reload(reframe) {
  const response = await fetch(api.glbUrl(state.sceneId, state.version));
  if (!response.ok) throw new Error(`the scene's GLB: ${response.status}`);
  await viewer.show(await response.arrayBuffer(), reframe);
  showSelection(viewer.selected);
  const id = state.sceneId, v = state.version;
  for (const [link, url] of [['dl-glb', `${api.sceneUrl(id)}.glb`], ['dl-json', api.sceneUrl(id)], ['dl-png', api.previewUrl(id, v)]]) {
    $(link).href = url;
    $(link).classList.remove('disabled');
  }
  $('dl-glb').download = `scene-${id.slice(0, 8)}.glb`;
  $('dl-json').download = `scene-${id.slice(0, 8)}.json`;
  $('dl-png').download = `scene-${id.slice(0, 8)}.png`;
}

function depths(undo, redo) {
  state.undo = undo;
  state.redo = redo;
  $('undo').disabled = undo === 0;
  $('redo').disabled = redo === 0;
}

// --- Generating and picking samples ----------------------------------------------------------

async function pick(id) {
  state.sceneId = id;
  for (const card of document.querySelectorAll('.sample')) card.classList.toggle('picked', card.dataset.id === id);
  const session = await api.session(id);
  state.version = session.version;
  depths(session.undo_depth, session.redo_depth);
  $('answers').replaceChildren();
  await reload(true);
  const s = state.samples.find((x) => x.id === id);
  status(s ? `sample ${s.sample}: ${s.scene_type}, ${s.objects.length} objects${s.warnings.length ? ' — ' + s.warnings.join('; ') : ''}` : 'scene loaded');
}

async function generate(text) {
  const samples = Math.max(1, Math.min(6, Number($('samples').value) || 1));
  const seed = Number($('seed').value) || 1;
  status(`generating ${samples} sample${samples > 1 ? 's' : ''}...`);
  const out = await api.generate(text, samples, seed);
  remember(text);
  state.samples = out.samples;
  const strip = $('samples-strip');
  strip.replaceChildren(
    ...out.samples.map((s) => {
      const card = Object.assign(document.createElement('button'), { type: 'button', className: 'sample' });
      card.dataset.id = s.id;
      const img = Object.assign(document.createElement('img'), { alt: `sample ${s.sample}`, src: api.previewUrl(s.id, 0, 400, 300) });
      const caption = Object.assign(document.createElement('div'), { className: 'caption', textContent: `${s.sample}. ${s.scene_type}, ${s.objects.length} objects (seed ${s.seed})` });
      card.append(img, caption);
      card.addEventListener('click', () => enqueue(() => pick(s.id)).catch((e) => status(e.message, true)));
      return card;
    }),
  );
  await pick(out.samples[0].id);
}

// --- Commands ------------------------------------------------------------------------------

function logAnswer(command, lines, ids, refused) {
  const li = document.createElement('li');
  li.classList.toggle('refused', refused);
  li.append(Object.assign(document.createElement('div'), { className: 'cmd', textContent: command }));
  for (const line of lines) li.append(Object.assign(document.createElement('div'), { textContent: line }));
  if (ids) li.append(Object.assign(document.createElement('div'), { className: 'ids', textContent: ids }));
  $('answers').append(li);
}

/// Runs one scene-changing call and shows its answer; `revert` undoes a drag shown early.
async function step(promise, label, revert) {
  let answer;
  try {
    answer = await promise;
  } catch (e) {
    revert?.();
    logAnswer(label, [e.body?.error || e.message], '', true);
    status(e.body?.error || e.message, true);
    return null;
  }
  const ids = [
    answer.added.length ? `added ${answer.added.join(', ')}` : '',
    answer.removed.length ? `removed ${answer.removed.join(', ')}` : '',
    answer.changed.length ? `changed ${answer.changed.join(', ')}` : '',
  ].filter(Boolean).join('; ');
  logAnswer(label, answer.messages, ids, false);
  state.version = answer.version;
  depths(answer.undo_depth, answer.redo_depth);
  await reload(false);
  if (answer.selection.length === 1) {
    viewer.select(answer.selection[0], false);
    showSelection(answer.selection[0]);
  }
  if (answer.camera_changed && answer.camera) viewer.flyTo(answer.camera);
  status(answer.messages.join(' '));
  return answer;
}

const commandHistory = [];
let commandAt = 0;
function runCommand(text) {
  if (!state.sceneId || !text.trim()) return Promise.resolve();
  commandHistory.push(text);
  commandAt = commandHistory.length;
  return enqueue(() => step(api.command(state.sceneId, text), text));
}
const undo = () => state.sceneId && enqueue(() => step(api.undo(state.sceneId), 'undo'));
const redo = () => state.sceneId && enqueue(() => step(api.redo(state.sceneId), 'redo'));

// --- Wiring --------------------------------------------------------------------------------

$('describe').addEventListener('submit', (e) => {
  e.preventDefault();
  const text = $('text').value.trim();
  if (text) enqueue(() => generate(text)).catch((err) => status(err.message, true));
});
$('command-form').addEventListener('submit', (e) => {
  e.preventDefault();
  const text = $('command').value;
  $('command').value = '';
  runCommand(text);
});
$('command').addEventListener('keydown', (e) => {
  if (e.key === 'ArrowUp' && commandAt > 0) $('command').value = commandHistory[--commandAt];
  else if (e.key === 'ArrowDown' && commandAt < commandHistory.length) $('command').value = commandHistory[++commandAt] || '';
  else return;
  e.preventDefault();
});
$('undo').addEventListener('click', undo);
$('redo').addEventListener('click', redo);
document.addEventListener('keydown', (e) => {
  if (!(e.ctrlKey || e.metaKey) || e.key.toLowerCase() !== 'z' && e.key.toLowerCase() !== 'y') return;
  const t = e.target;
  if ((t.tagName === 'INPUT' || t.tagName === 'TEXTAREA') && t.value) return; // the field's own undo
  e.preventDefault();
  if (e.shiftKey || e.key.toLowerCase() === 'y') redo();
  else undo();
});
$('plan').addEventListener('click', () => {
  state.plan = viewer.togglePlan();
  $('plan').classList.toggle('on', state.plan);
});
$('reset-view').addEventListener('click', () => viewer.resetView());
$('turn-left').addEventListener('click', () => turn(+Math.PI / 12));
$('turn-right').addEventListener('click', () => turn(-Math.PI / 12));
$('look-at').addEventListener('click', () => runCommand('look at it'));
$('show-priors').addEventListener('click', () => {
  const d = viewer.describe(viewer.selected);
  if (d) showPriors(d.category);
});
$('kb-form').addEventListener('submit', (e) => {
  e.preventDefault();
  showPriors($('kb-category').value.trim());
});

function turn(by) {
  const id = viewer.selected;
  if (!id) return;
  const yaw = viewer.yawOf(id) + by;
  enqueue(() => step(api.place(state.sceneId, id, undefined, yaw), `turn ${id}`));
}

async function showPriors(category) {
  if (!category) return;
  $('kb-category').value = category;
  try {
    renderStats($('kb-panel'), await api.stats(category));
  } catch (e) {
    $('kb-panel').textContent = e.message;
  }
}

showHistory();
window.studio = {
  state,
  viewer,
  get scene() {
    return viewer.three;
  },
  objectIds: () => [...viewer.objects.keys()],
  screenPointOf: (id) => viewer.screenPointOf(id),
  idle: () => state.busy === 0,
  ready: true,
};
status('Describe a room and press Generate.');
