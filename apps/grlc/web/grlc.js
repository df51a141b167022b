// grlc: the configuration as a tree of typed parameters. The model is the configuration JSON
// of apps/grlc/api.h (maps, object definitions with "type", lists of objects, and YAML text for
// every other value); the server validates it with the core library after every change.
'use strict';

const state = {
  types: {},        // name -> catalogue entry
  typeNames: [],
  config: {},       // the configuration JSON
  file: '',
  validation: null,
  timer: null,
  seq: 0,           // validation requests sent
  polling: null,
  points: [],
  runTrials: 0,
};

const $ = (id) => document.getElementById(id);

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (k === 'dataset') Object.assign(e.dataset, v);
    else e.setAttribute(k, v);
  }
  for (const c of children) {
    if (c === null || c === undefined) continue;
    e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return e;
}

async function api(path, body) {
  const init = body === undefined ? {} : {
    method: 'POST', headers: {'Content-Type': 'application/json'}, body: JSON.stringify(body)};
  const r = await fetch(path, init);
  return r.json();
}

// --- Catalogue --------------------------------------------------------------------------------

function isA(type, base) { return base === '' || type.startsWith(base); }

function typeInfo(name) {
  if (state.types[name]) return state.types[name];
  for (const t of state.typeNames)
    if (state.types[t].aliases.includes(name)) return state.types[t];
  return null;
}

// The parameters a type declares when requested with `role` (manual 7.2).
function requestOf(type, role) {
  const t = typeInfo(type);
  if (!t) return [];
  return (role && t.roles[role]) || t.parameters;
}

function rangeText(p) {
  if (p.options) return '{' + p.options.join(', ') + '}';
  if (p.min === undefined) return '';
  const lo = p.min, hi = p.max;
  if (p.kind === 'int' && lo === 0 && hi === 2147483647) return '>= 0';
  if (lo === null && hi === null) return '';
  if (hi === null) return '>= ' + lo;
  if (lo === null) return '<= ' + hi;
  return '[' + lo + ', ' + hi + ']';
}

// --- Model helpers ----------------------------------------------------------------------------

function isObjectNode(v) { return v !== null && typeof v === 'object' && !Array.isArray(v) && 'type' in v; }

// Sets node[name] = value keeping "type" first and the parameters in declaration order, so the
// YAML lists them in the order grld builds them (references point backwards).
function setParam(node, name, value, params) {
  const entries = Object.entries(node).filter(([k]) => k !== name);
  if (value !== undefined) entries.push([name, value]);
  const order = ['type', ...params.map((p) => p.name)];
  const rank = (k) => { const i = order.indexOf(k); return i < 0 ? order.length : i; };
  entries.sort((a, b) => rank(a[0]) - rank(b[0]));
  for (const k of Object.keys(node)) delete node[k];
  for (const [k, v] of entries) node[k] = v;
}

function changed(rerender) {
  if (rerender) render();
  scheduleValidation();
}

// --- Rendering --------------------------------------------------------------------------------

// What is defined before the parameter being rendered, in build (document) order: objects with
// the role they were requested with, their provided values, and plain parameters with their
// declared type. Used to offer only fitting choices.
let defined = [];

function render() {
  const scroll = window.scrollY;
  defined = [];
  const tree = $('tree');
  tree.replaceChildren();
  for (const [key, value] of Object.entries(state.config)) {
    if (isObjectNode(value)) {
      tree.append(renderObject(key, value, null, '', true, () => {
        delete state.config[key];
        changed(true);
      }));
    } else {
      tree.append(renderVariable(key, value));
    }
  }
  window.scrollTo(0, scroll);
  applyValidation();
}

function renderVariable(key, value) {
  const input = el('input', {type: 'text', value: typeof value === 'string' ? value : JSON.stringify(value),
                             spellcheck: 'false', oninput: (e) => { state.config[key] = e.target.value; changed(false); }});
  defined.push({kind: 'param', path: key, spec: {base: '', role: ''}});
  return el('div', {class: 'param', dataset: {path: key}},
            el('div', {class: 'line'}, el('span', {class: 'pname'}, key),
               el('span', {class: 'control'}, input), el('span', {class: 'val'}), el('span', {class: 'err'})));
}

function renderObject(path, node, spec, role, top, remove) {
  const info = typeInfo(node.type);
  const params = requestOf(node.type, role);
  const box = el('div', {class: 'object' + (top ? ' top' : ''), dataset: {path: path, type: node.type}});
  const head = el('div', {class: 'object-head'},
                  el('span', {}, path.split('/').pop() + ': '),
                  el('span', {class: 'tname'}, node.type), ' ',
                  el('span', {class: 'desc'}, info ? info.description : '(unknown type)'), ' ',
                  el('span', {class: 'err'}));
  if (top) head.append(el('button', {type: 'button', class: 'remove', onclick: remove}, 'remove'));
  box.append(head);
  const body = el('div', {class: 'children'});
  for (const p of params) {
    if (p.mutability === 'provided') continue;
    body.append(renderParam(path, node, p, params));
  }
  // Unknown keys stay visible (and are reported by validation).
  for (const k of Object.keys(node)) {
    if (k === 'type' || params.some((p) => p.name === k)) continue;
    body.append(el('div', {class: 'param', dataset: {path: path + '/' + k}},
                   el('div', {class: 'line'}, el('span', {class: 'pname'}, k),
                      el('span', {class: 'ptype'}, 'not a parameter of ' + node.type),
                      el('button', {type: 'button', onclick: () => { delete node[k]; changed(true); }}, 'remove'),
                      el('span', {class: 'err'}))));
  }
  const provided = params.filter((p) => p.mutability === 'provided');
  if (provided.length) {
    const list = el('div', {class: 'provided'}, 'Provides: ');
    for (const p of provided) {
      list.append(el('span', {class: 'param', dataset: {path: path + '/' + p.name}},
                     el('code', {}, p.name), ' ', el('span', {class: 'ptype'}, p.type), ' ',
                     el('span', {class: 'val'}), '  '));
    }
    body.append(list);
  }
  box.append(body);
  // The object exists (and publishes its values) once its parameters are built.
  defined.push({kind: 'object', path: path, type: node.type, role: role});
  for (const p of provided) defined.push({kind: 'provided', path: path + '/' + p.name, spec: p});
  return box;
}

// Previously defined objects that fit an object parameter: type prefix and role prefix; objects
// of the right kind with another role come after them. Objects that earlier objects provide
// (signals such as experiment/environment/state) count as defined.
function objectChoices(spec) {
  const fit = [], other = [];
  for (const d of defined) {
    let type, role;
    if (d.kind === 'object') { type = d.type; role = d.role; }
    else if (d.kind === 'provided' && d.spec.kind === 'object') { type = d.spec.base; role = d.spec.role || ''; }
    else continue;
    if (!isA(type, spec.base)) continue;
    if (role.startsWith(spec.role)) fit.push(d.path); else other.push(d.path);
  }
  return {fit, other};
}

// Provided values and earlier parameters that fit a value parameter ("vector.action_max").
function valueChoices(spec) {
  if (!spec.role) return [];
  const out = [];
  for (const d of defined) {
    if (d.kind !== 'provided' && d.kind !== 'param') continue;
    if (d.spec.base !== spec.base || !d.spec.role || !d.spec.role.startsWith(spec.role)) continue;
    out.push(d);
  }
  return out;
}

function paramLine(path, p, control) {
  const name = el('span', {class: 'pname' + (p.optional ? '' : ' required')}, p.name);
  const flags = [];
  if (p.mutability === 'online' || p.mutability === 'system') flags.push(p.mutability);
  const range = rangeText(p);
  const info = el('span', {class: 'ptype'}, p.type + (range ? ' ' + range : '') +
                  (p.default !== undefined && p.default !== '' ? ' default ' + p.default : '') +
                  (flags.length ? ' (' + flags.join(', ') + ')' : ''));
  return el('div', {class: 'line'}, name, el('span', {class: 'control'}, control), info,
            el('span', {class: 'val'}), el('span', {class: 'auto'}), el('span', {class: 'err'}));
}

function renderParam(objPath, node, p, params) {
  const path = objPath + '/' + p.name;
  const row = el('div', {class: 'param', dataset: {path: path, kind: p.kind}});
  const value = node[p.name];
  if (p.kind === 'object') {
    row.append(...renderObjectParam(path, p, value, (v) => { setParam(node, p.name, v, params); changed(true); }));
  } else if (p.kind === 'object list') {
    row.append(...renderListParam(path, node, p, params));
  } else {
    row.append(...renderValueParam(path, node, p, params));
  }
  defined.push({kind: 'param', path: path, spec: p});
  return row;
}

function renderObjectParam(path, p, value, set) {
  const select = el('select', {class: 'objsel'});
  select.append(el('option', {value: ''}, p.optional ? '(none)' : '(choose)'));
  const current = isObjectNode(value) ? 'new:' + value.type : typeof value === 'string' && value !== '' ? 'ref:' + value : '';
  const {fit, other} = objectChoices(p);
  const groups = [['Defined objects', fit], ['Other defined objects of this kind', other]];
  for (const [label, paths] of groups) {
    if (!paths.length) continue;
    const g = el('optgroup', {label});
    for (const d of paths) g.append(el('option', {value: 'ref:' + d}, d));
    select.append(g);
  }
  if (current.startsWith('ref:') && !fit.includes(value) && !other.includes(value))
    select.append(el('option', {value: current}, value));
  const g = el('optgroup', {label: 'New object'});
  for (const t of state.typeNames)
    if (isA(t, p.base)) g.append(el('option', {value: 'new:' + t, title: state.types[t].description}, t));
  if (current.startsWith('new:') && !state.types[value.type])
    g.append(el('option', {value: current}, value.type));
  select.append(g);
  select.value = current;
  select.addEventListener('change', () => {
    const v = select.value;
    if (v === '') set(undefined);
    else if (v.startsWith('ref:')) set(v.slice(4));
    else set({type: v.slice(4)});
  });
  const out = [paramLine(path, p, select), el('div', {class: 'desc'}, p.description)];
  if (isObjectNode(value)) {
    out.push(renderObject(path, value, p, p.role, false, null));
  }
  return out;
}

function renderListParam(path, node, p, params) {
  const items = Array.isArray(node[p.name]) ? node[p.name] : [];
  const add = el('button', {type: 'button', class: 'add-item', onclick: () => {
    setParam(node, p.name, [...items, ''], params);
    changed(true);
  }}, 'add item');
  const out = [paramLine(path, p, add), el('div', {class: 'desc'}, p.description)];
  items.forEach((item, i) => {
    const itemSpec = Object.assign({}, p, {name: String(i), kind: 'object', optional: false});
    const box = el('div', {class: 'list-item param', dataset: {path: path + '/' + i}});
    box.append(...renderObjectParam(path + '/' + i, itemSpec, item, (v) => {
      const copy = items.slice();
      if (v === undefined) copy.splice(i, 1); else copy[i] = v;
      setParam(node, p.name, copy.length ? copy : undefined, params);
      changed(true);
    }));
    out.push(box);
  });
  return out;
}

function renderValueParam(path, node, p, params) {
  const value = typeof node[p.name] === 'string' ? node[p.name] : '';
  let control;
  const set = (v) => { setParam(node, p.name, v === '' ? undefined : v, params); changed(false); };
  if (p.options) {
    control = el('select', {class: 'optsel'});
    control.append(el('option', {value: ''}, '(default: ' + p.default + ')'));
    for (const o of p.options) control.append(el('option', {value: o}, o));
    if (value && !p.options.includes(value)) control.append(el('option', {value}, value));
    control.value = value;
    control.addEventListener('change', () => set(control.value));
  } else {
    control = el('input', {type: 'text', value: value, placeholder: p.default || '', spellcheck: 'false'});
    control.addEventListener('input', () => set(control.value));
  }
  const out = [paramLine(path, p, control), el('div', {class: 'desc'}, p.description)];
  const choices = valueChoices(p);
  if (choices.length) {
    const box = el('div', {class: 'choices'}, 'Choices: ');
    for (const c of choices) {
      box.append(el('button', {type: 'button', class: 'choice', dataset: {value: c.path},
                               title: c.kind === 'provided' ? 'provided value' : 'parameter',
                               onclick: () => { control.value = c.path; set(c.path); }}, c.path));
    }
    out.push(box);
  }
  // A system parameter left empty takes the one value provided under its role (manual 7.2).
  const provided = choices.filter((c) => c.kind === 'provided');
  if (p.mutability === 'system' && !value && provided.length === 1) {
    out[0].querySelector('.auto').textContent = 'auto: ' + provided[0].path;
  }
  return out;
}

// --- Validation -------------------------------------------------------------------------------

// Every change gets a new sequence number at once, so that the answer to a request sent before
// it (still on its way) is not shown as the state of the changed configuration.
function scheduleValidation() {
  clearTimeout(state.timer);
  const seq = ++state.seq;
  setStatus('validating...', '');
  state.timer = setTimeout(() => validateNow(seq), 250);
}

async function validateNow(seq) {
  const result = await api('/api/validate', {config: state.config});
  if (seq !== state.seq) return;  // the configuration changed since
  state.validation = result;
  applyValidation();
}

function setStatus(text, cls) {
  const s = $('status');
  s.textContent = text;
  s.className = 'status ' + cls;
}

// The row for a path, or the nearest enclosing one.
function rowFor(path) {
  let p = path;
  while (p) {
    const e = document.querySelector('[data-path="' + CSS.escape(p) + '"]');
    if (e) return e;
    p = p.includes('/') ? p.slice(0, p.lastIndexOf('/')) : '';
  }
  return null;
}

function applyValidation() {
  const v = state.validation;
  document.querySelectorAll('.param.error').forEach((e) => e.classList.remove('error'));
  document.querySelectorAll('.err').forEach((e) => { e.textContent = ''; });
  document.querySelectorAll('.val').forEach((e) => { e.textContent = ''; });
  if (!v) return;
  $('yaml').textContent = v.yaml;
  for (const [path, value] of Object.entries(v.values || {})) {
    const e = document.querySelector('[data-path="' + CSS.escape(path) + '"]');
    const slot = e && e.querySelector('.val');
    if (!slot) continue;
    const input = e.querySelector(':scope > .line input');
    const sel = e.querySelector(':scope > .line select');
    const typed = input ? input.value : sel ? sel.value.replace(/^(ref|new):/, '') : '';
    if (value !== typed && value !== path && !(sel && sel.value.startsWith('new:'))) slot.textContent = '= ' + value;
  }
  if (v.ok) {
    setStatus('valid' + (v.warnings.length ? ' (' + v.warnings.length + ' warnings)' : ''), 'ok');
    return;
  }
  const err = v.error;
  const row = rowFor(err.path);
  if (row) {
    if (row.classList.contains('param')) row.classList.add('error');
    const slot = row.querySelector('.err');
    if (slot) slot.textContent = err.message + (err.hint ? ' ' + err.hint : '');
  }
  setStatus((err.path ? err.path + ': ' : '') + err.message + (err.hint ? ' ' + err.hint : ''), 'bad');
}

// --- Save and run -----------------------------------------------------------------------------

async function save() {
  const r = await api('/api/save', {file: $('file').value, config: state.config});
  if (r.saved) setStatus('saved ' + r.file + (r.ok ? '' : ' (not valid yet: ' + r.error.message + ')'), r.ok ? 'ok' : 'bad');
  else setStatus('not saved: ' + r.message, 'bad');
}

async function run() {
  const r = await api('/api/run', {file: $('file').value, config: state.config});
  if (!r.started) {
    if (r.error) { state.validation = r; applyValidation(); }
    setStatus('not started: ' + (r.message || (r.error && r.error.message) || ''), 'bad');
    return;
  }
  setStatus('saved ' + r.file + ' and started grld', 'ok');
  state.points = [];
  $('stop').disabled = false;
  clearInterval(state.polling);
  state.polling = setInterval(poll, 400);
  poll();
}

async function stop() { await api('/api/stop', {}); }

async function poll() {
  const s = await api('/api/status?from=' + state.points.length);
  state.points.push(...s.points);
  // s.trial: learning trials before the last reported episode; s.trials: learning trials per run.
  const total = s.trials > 0 ? s.trials * s.runs : 0;
  const done = s.trial >= 0 ? s.run * s.trials + s.trial : 0;
  const pct = s.state === 'finished' ? 100 : total > 0 ? Math.min(100, 100 * done / total) : 0;
  $('progress').style.width = pct.toFixed(1) + '%';
  let text = s.state;
  if (s.state === 'running' || s.count) {
    text += ' | run ' + (s.run + 1) + '/' + s.runs + ' | learning trial ' + Math.max(0, s.trial) +
            (s.trials ? '/' + s.trials : '') + ' | ' + s.count + ' reported episodes';
  }
  if (s.state !== 'running' && s.state !== 'idle') text += ' (exit code ' + s.exit_code + ')';
  $('run-state').textContent = text;
  $('run-state').dataset.state = s.state;
  $('run-log').textContent = s.stderr;
  drawCurve();
  showPictures(s.pictures || []);
  if (s.state !== 'running') {
    clearInterval(state.polling);
    state.polling = null;
    $('stop').disabled = true;
  }
}

// The learning curve: return of each reported episode against its trial, one line per run.
function drawCurve() {
  const c = $('curve');
  const g = c.getContext('2d');
  const w = c.width, h = c.height, m = {l: 48, r: 8, t: 8, b: 24};
  g.clearRect(0, 0, w, h);
  const pts = state.points;
  c.dataset.points = pts.length;
  g.strokeStyle = '#888';
  g.strokeRect(m.l, m.t, w - m.l - m.r, h - m.t - m.b);
  if (!pts.length) return;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const [, x, y] of pts) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
  if (x1 === x0) x1 = x0 + 1;
  if (y1 === y0) { y1 += 1; y0 -= 1; }
  const X = (x) => m.l + (x - x0) / (x1 - x0) * (w - m.l - m.r);
  const Y = (y) => h - m.b - (y - y0) / (y1 - y0) * (h - m.t - m.b);
  const colours = ['#2d6bb3', '#c0392b', '#27ae60', '#8e44ad', '#d68910'];
  let run = -1;
  g.lineWidth = 1.5;
  for (const [r, x, y] of pts) {
    if (r !== run) {
      if (run >= 0) g.stroke();
      run = r;
      g.strokeStyle = colours[r % colours.length];
      g.beginPath();
      g.moveTo(X(x), Y(y));
    } else {
      g.lineTo(X(x), Y(y));
    }
  }
  g.stroke();
  g.fillStyle = '#333';
  g.font = '11px sans-serif';
  g.fillText(y1.toFixed(1), 2, m.t + 10);
  g.fillText(y0.toFixed(1), 2, h - m.b);
  g.fillText('return', 2, m.t + (h - m.t - m.b) / 2);
  g.fillText('trial ' + x0, m.l, h - 6);
  const last = 'trial ' + x1;
  g.fillText(last, w - m.r - g.measureText(last).width, h - 6);
}

// The pictures the run's visualizer/file objects write, newest per visualization. A new version is
// loaded off-screen and swapped in when complete, so a refresh never shows a half-loaded picture.
function showPictures(list) {
  const box = $('pictures');
  const seen = new Set();
  for (const p of list) {
    const key = p.visualizer + ':' + p.title;
    seen.add(key);
    let fig = [...box.querySelectorAll('figure')].find((f) => f.dataset.key === key);
    if (!fig) {
      fig = el('figure', {class: 'picture', dataset: {key: key, title: p.title, loaded: '0'}},
               el('img', {alt: p.title}), el('figcaption', {}));
      box.append(fig);
    }
    fig.querySelector('figcaption').textContent =
        p.title + (p.frame ? ' #' + p.frame : '') + (list.some((q) => q.visualizer !== p.visualizer) ? ' (' + p.visualizer + ')' : '');
    if (fig.dataset.version === p.version) continue;
    fig.dataset.version = p.version;
    const next = new Image();
    next.alt = p.title;
    next.title = p.visualizer + ': ' + p.file;
    next.addEventListener('load', () => {
      if (fig.dataset.version !== p.version) return;  // a newer one is on its way
      fig.querySelector('img').replaceWith(next);
      fig.dataset.loaded = String(Number(fig.dataset.loaded) + 1);
    });
    next.src = p.url;
  }
  for (const fig of [...box.querySelectorAll('figure')]) if (!seen.has(fig.dataset.key)) fig.remove();
  box.dataset.count = String(box.querySelectorAll('figure').length);
  $('pictures-none').hidden = box.querySelector('figure') !== null;
}

// --- Start ------------------------------------------------------------------------------------

function fillAddTypes() {
  const select = $('add-type');
  const groups = {};
  for (const t of state.typeNames) {
    const kind = t.split('/')[0];
    if (!groups[kind]) groups[kind] = el('optgroup', {label: kind});
    groups[kind].append(el('option', {value: t}, t));
  }
  for (const kind of Object.keys(groups).sort((a, b) => (a === 'experiment' ? -1 : b === 'experiment' ? 1 : a.localeCompare(b))))
    select.append(groups[kind]);
  select.value = state.types['experiment/online_learning'] ? 'experiment/online_learning' : state.typeNames[0];
  const describe = () => { const t = state.types[select.value]; $('add-desc').textContent = t ? t.description : ''; };
  select.addEventListener('change', describe);
  describe();
  $('add-btn').addEventListener('click', () => {
    const name = $('add-name').value.trim();
    if (!name || name.includes('/')) { setStatus('a top-level name is a plain word, e.g. experiment', 'bad'); return; }
    state.config[name] = {type: select.value};
    changed(true);
  });
}

async function main() {
  const catalogue = await api('/api/catalogue');
  for (const t of catalogue) state.types[t.name] = t;
  state.typeNames = catalogue.map((t) => t.name);
  fillAddTypes();
  const cfg = await api('/api/config');
  state.config = cfg.config || {};
  $('file').value = cfg.file || 'grlc.yaml';
  $('save').addEventListener('click', save);
  $('run').addEventListener('click', run);
  $('stop').addEventListener('click', stop);
  render();
  if (cfg.message) setStatus(cfg.message, '');
  if (Object.keys(state.config).length) scheduleValidation();
  else setStatus((cfg.message ? cfg.message + '; ' : '') + 'add an experiment to start', '');
  poll();
}

main();
