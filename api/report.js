// kbpaint report: the viewer, the maps, the strokes and every pixel's trace, from the data
// the report embeds (api/report.py). The trace repeats kbpaint.engine.fuzzy.explain.trace:
// the same membership functions, rule strengths, aggregation and sampled centroid.
"use strict";

const D = JSON.parse(document.getElementById("data").textContent);
const W = D.width, H = D.height, N = W * H;
const $ = (id) => document.getElementById(id);
const esc = (s) => String(s ?? "").replace(/[&<>"]/g, (c) => ({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;"}[c]));

// -- numbers ------------------------------------------------------------------------------
function clean(v) {                       // explain.clean: 9 decimals at most, no -0
  const r = Math.round(v * 1e9) / 1e9;
  return r === 0 ? 0 : r;
}
const fmt = (v, d = 3) => (v === null || v === undefined) ? "" : Number(v).toFixed(d);
const g4 = (v) => Number(v.toPrecision(4)).toString();

async function inflate(b64) {
  if (!b64) return new Float32Array(0);
  const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
  return new Float32Array(await new Response(stream).arrayBuffer());
}

// -- membership functions (engine/fuzzy/membership.py) ------------------------------------
const rise = (x, a, b) => a === b ? (x >= b ? 1 : 0) : (x - a) / (b - a);
const fall = (x, c, d) => c === d ? (x <= c ? 1 : 0) : (d - x) / (d - c);
const clip01 = (v) => Math.min(1, Math.max(0, v));
const gauss = (x, m, s) => Math.exp(-((x - m) ** 2) / (2 * s * s));
const sig = (x, b, c) => 1 / (1 + Math.exp(-c * (x - b)));
function smf(x, a, b) { const t = clip01((x - a) / (b - a)); return t <= 0.5 ? 2 * t * t : 1 - 2 * (1 - t) ** 2; }
function zmf(x, a, b) { const t = clip01((x - a) / (b - a)); return t < 0.5 ? 1 - 2 * t * t : 2 * (1 - t) ** 2; }
const MF = {
  trimf: (x, [a, b, c]) => clip01(Math.min(rise(x, a, b), fall(x, b, c))),
  trapmf: (x, [a, b, c, d]) => clip01(Math.min(rise(x, a, b), fall(x, c, d))),
  gaussmf: (x, [m, s]) => gauss(x, m, s),
  gauss2mf: (x, [m1, s1, m2, s2]) => x <= m1 ? gauss(x, m1, s1) : (x > m2 ? gauss(x, m2, s2) : 1),
  gbellmf: (x, [a, b, c]) => 1 / (1 + Math.abs((x - c) / a) ** (2 * b)),
  sigmf: (x, [b, c]) => sig(x, b, c),
  dsigmf: (x, [b1, c1, b2, c2]) => sig(x, b1, c1) - sig(x, b2, c2),
  psigmf: (x, [b1, c1, b2, c2]) => sig(x, b1, c1) * sig(x, b2, c2),
  smf: (x, [a, b]) => smf(x, a, b),
  zmf: (x, [a, b]) => zmf(x, a, b),
  pimf: (x, [a, b, c, d]) => Math.min(smf(x, a, b), zmf(x, c, d)),
};
const HEDGES = {very: (m) => m * m, somewhat: Math.sqrt, extremely: (m) => m * m * m};
const AND = {min: Math.min, product: (a, b) => a * b};
const OR = {max: Math.max, probor: (a, b) => a + b - a * b};

// -- the trace of one pixel (explain.trace) ----------------------------------------------
const E = D.engine;
const inputIndex = Object.fromEntries(E.inputs.map((v, i) => [v.name, i]));
let INPUTS = null, EXACT = null;

function inputValue(i, flat) { return INPUTS[i * N + flat]; }

function membership(v, term, x) { const t = v.terms.find((t) => t.name === term); return MF[t.fn](x, t.params); }

function strength(node, ops, x) {
  const kind = node[0];
  if (kind === "is") {
    const v = E.inputs[inputIndex[node[1]]];
    let m = membership(v, node[2], x[node[1]]);
    for (const h of [...node[3]].reverse()) m = HEDGES[h](m);
    return node[4] ? 1 - m : m;
  }
  if (kind === "not") return 1 - strength(node[1], ops, x);
  const fn = kind === "and" ? AND[ops.and] : OR[ops.or];
  let acc = strength(node[1], ops, x);
  for (const item of node.slice(2)) acc = fn(acc, strength(item, ops, x));
  return acc;
}

function reduced(o, acts) {                // defuzzify.reduce_contributions
  const contributions = o.contributions;
  const merge = o.aggregation === "max" ? Math.max : (o.aggregation === "sum" ? (a, b) => a + b : null);
  if (merge === null || (o.aggregation === "sum" && contributions.some((c) => c[2] !== "product"))) {
    return contributions.map((c, k) => [acts[k], c[1], c[2]]);
  }
  const merged = new Map();
  contributions.forEach((c, k) => {
    const key = c[1] + "|" + c[2];
    merged.set(key, merged.has(key) ? [merge(merged.get(key)[0], acts[k]), c[1], c[2]] : [acts[k], c[1], c[2]]);
  });
  return [...merged.values()];
}

function sampledCentroid(o, entries) {
  const n = o.x.length, mu = new Float64Array(n);
  let any = false;
  for (const [act, s, imp] of entries) {
    if (!(act > 0)) continue;
    any = true;
    const table = o.shapes[s].table;
    for (let j = 0; j < n; j++) {
      const c = imp === "min" ? Math.min(act, table[j]) : act * table[j];
      if (o.aggregation === "max") mu[j] = Math.max(mu[j], c);
      else if (o.aggregation === "sum") mu[j] += c;
      else mu[j] += c * (1 - mu[j]);
    }
  }
  let num = 0, den = 0;
  for (let j = 0; j < n; j++) {
    const m = o.aggregation === "sum" ? Math.min(mu[j], 1) : mu[j];
    num += m * o.x[j]; den += m;
  }
  return any && den > 0 ? num / den : o.default;
}

function trace(px, py, allRules = true) {
  const flat = py * W + px;
  const x = {};
  const inputs = E.inputs.map((v, i) => {
    const value = inputValue(i, flat);
    x[v.name] = value;
    const memberships = {};
    for (const t of v.terms) memberships[t.name] = clean(MF[t.fn](value, t.params));
    let best = null;
    for (const t of v.terms) if (best === null || memberships[t.name] > memberships[best]) best = t.name;
    return {name: v.name, value: clean(value), memberships, term: best !== null && memberships[best] >= 0.5 ? best : null};
  });
  const acts = E.rules.map((r) => { const s = strength(r.ante, r.ops, x); return r.weight !== 1 ? s * r.weight : s; });
  const rules = [];
  E.rules.forEach((r, i) => {
    if (allRules || clean(acts[i]) > 0) {
      rules.push({id: r.id, block: r.block, text: r.text, source: r.source, weight: r.weight, activation: clean(acts[i]), why: r.why});
    }
  });
  const outputs = E.outputs.map((o, oi) => {
    const a = o.contributions.map((c) => acts[c[0]]);
    const entries = reduced(o, a);
    const levels = {};
    for (const [act, s] of entries) {
      const label = o.shapes[s].label;
      levels[label] = clean(Math.max(levels[label] ?? 0, act));
    }
    const strongest = clean(a.length ? Math.max(...a) : 0);
    // knowledge_base.dominant_rules: by rule index, the first to reach the highest activation (float32)
    let dominating = null, best = 0;
    const ids = [...new Set(o.contributions.map((c) => c[0]))].sort((p, q) => p - q);
    ids.forEach((r, k) => {
      const act = Math.fround(acts[r]);
      if (k === 0) { best = act; dominating = act > 0 ? E.rules[r].id : null; }
      else if (act > best) { best = act; dominating = E.rules[r].id; }
    });
    const exact = D.exact_outputs.indexOf(o.name);
    const value = exact >= 0 ? EXACT[exact * N + flat] : sampledCentroid(o, entries);
    return {name: o.name, value: clean(value), defuzzify: o.method, aggregation: o.aggregation, term_levels: levels,
            fired: strongest > 0, support: strongest, weak_support: strongest > 0 && strongest < E.weak_support,
            dominating_rule: dominating};
  });
  return {at: {x: px, y: py}, inputs, rules, rules_not_firing: allRules ? 0 : E.rules.length - rules.length,
          disabled: E.disabled, weak_support: E.weak_support, outputs};
}

function showTrace(t) {
  const rows = [];
  rows.push(`<h3>at x=${t.at.x}, y=${t.at.y}</h3><h3>inputs</h3><table>`);
  for (const i of t.inputs) {
    const ms = Object.entries(i.memberships).map(([k, v]) => `${esc(k)} ${fmt(v)}`).join(", ");
    rows.push(`<tr><td>${esc(i.name)}</td><td class="num">${g4(i.value)}${i.term ? " (" + esc(i.term) + ")" : ""}</td><td class="dim">${ms}</td></tr>`);
  }
  rows.push("</table><h3>rules (activation = condition × weight)</h3><table>");
  for (const r of [...t.rules].sort((a, b) => b.activation - a.activation)) {
    rows.push(`<tr><td class="num">${fmt(r.activation)}</td><td><b>${esc(r.id)}</b>: ${esc(r.text)}${r.source ? ` <span class="dim">[${esc(r.source)}]</span>` : ""}</td></tr>`);
  }
  rows.push("</table>");
  if (t.rules_not_firing) rows.push(`<p class="note">${t.rules_not_firing} rules do not fire here.</p>`);
  for (const r of t.disabled) rows.push(`<p class="dim">disabled ${esc(r.id)}: ${esc(r.text)}</p>`);
  rows.push("<h3>outputs</h3><table>");
  for (const o of t.outputs) {
    const levels = Object.entries(o.term_levels).map(([k, v]) => `${esc(k)} ${fmt(v)}`).join(", ");
    const state = o.fired ? `dominated by ${esc(o.dominating_rule)}` : "no rule fired: default";
    const warn = o.weak_support ? `<div class="warn">weak support: its strongest rule fires at ${g4(o.support)}, below ${t.weak_support}, yet it sets the value</div>` : "";
    rows.push(`<tr><td>${esc(o.name)}</td><td class="num">${g4(o.value)}</td><td>${o.defuzzify}; ${state}<div class="dim">${o.aggregation}: ${levels}</div>${warn}</td></tr>`);
  }
  rows.push("</table>");
  $("trace").innerHTML = rows.join("");
}

// -- the viewer ---------------------------------------------------------------------------
const LUT = D.lut;
const images = {};
const mapGrey = {};
let zoom = 2, chosenMap = "", hovered = null, clicked = null;

function loadImage(uri) {
  return new Promise((resolve, reject) => { const im = new Image(); im.onload = () => resolve(im); im.onerror = reject; im.src = uri; });
}

function sizeCanvases() {
  for (const id of ["base-canvas", "map-canvas", "mark-canvas"]) {
    const c = $(id);
    c.width = W; c.height = H;
    c.style.width = W * zoom + "px"; c.style.height = H * zoom + "px";
  }
  $("viewer").style.width = W * zoom + "px"; $("viewer").style.height = H * zoom + "px";
  $("legend").style.width = $("stroke-info").style.maxWidth = Math.max(W * zoom, 400) + "px";
}

function drawBase() {
  const c = $("base-canvas").getContext("2d");
  const base = $("base").value;
  c.clearRect(0, 0, W, H);
  if (base === "layers") {
    c.fillStyle = D.ground; c.fillRect(0, 0, W, H);
    images.layers.forEach((im, k) => { if ($("layer-" + k).checked) c.drawImage(im, 0, 0, W, H); });
  } else {
    c.drawImage(images[base], 0, 0, W, H);
  }
}

async function greyOf(map) {
  if (!mapGrey[map.name + map.group]) {
    const im = await loadImage(map.png);
    const c = document.createElement("canvas"); c.width = W; c.height = H;
    const g = c.getContext("2d"); g.drawImage(im, 0, 0);
    mapGrey[map.name + map.group] = g.getImageData(0, 0, W, H).data;
  }
  return mapGrey[map.name + map.group];
}

async function drawMap() {
  const c = $("map-canvas").getContext("2d");
  c.clearRect(0, 0, W, H);
  $("legend").innerHTML = "";
  if (!chosenMap) return;
  const map = D.maps[Number(chosenMap)];
  const grey = await greyOf(map);
  const out = c.createImageData(W, H);
  for (let p = 0; p < N; p++) {
    const v = grey[4 * p], rgb = LUT[v];
    out.data[4 * p] = rgb[0]; out.data[4 * p + 1] = rgb[1]; out.data[4 * p + 2] = rgb[2]; out.data[4 * p + 3] = 255;
  }
  c.putImageData(out, 0, 0);
  $("map-canvas").style.opacity = $("opacity").value;
  legend(map);
}

function legend(map) {
  const stops = [0, 32, 64, 96, 128, 160, 192, 224, 255].map((i) => `rgb(${LUT[i].join(",")}) ${(100 * i / 255).toFixed(1)}%`);
  const span = map.hi - map.lo || 1;
  const terms = map.terms.map(([name, at]) => `<span style="left:${100 * (at - map.lo) / span}%">${esc(name)}</span>`);
  $("legend").innerHTML = `<b>${esc(map.name)}</b> <span class="dim">(${esc(map.group)})</span> ${esc(map.doc)}` +
    `<div class="bar" style="background: linear-gradient(to right, ${stops.join(",")})">${terms.join("")}` +
    `<span class="end" style="left:0">${g4(map.lo)}</span><span class="end" style="left:100%">${g4(map.hi)}</span></div>`;
}

// strokes: a grid of the cells each stroke's segments pass, for hover
const CELL = 8;
const grid = new Map();
function indexStrokes() {
  D.strokes.forEach((s, k) => {
    const n = s.nodes, r = s.width / 2 + 1;
    for (let i = 0; i + 1 < n.length; i += 2) {
      const x0 = n[i], y0 = n[i + 1], x1 = n[i + 2] ?? x0, y1 = n[i + 3] ?? y0;
      const cx0 = Math.floor((Math.min(x0, x1) - r) / CELL), cx1 = Math.floor((Math.max(x0, x1) + r) / CELL);
      const cy0 = Math.floor((Math.min(y0, y1) - r) / CELL), cy1 = Math.floor((Math.max(y0, y1) + r) / CELL);
      for (let cx = cx0; cx <= cx1; cx++) for (let cy = cy0; cy <= cy1; cy++) {
        const key = cx + "," + cy;
        if (!grid.has(key)) grid.set(key, new Set());
        grid.get(key).add(k);
      }
    }
  });
}

function segmentDistance(px, py, x0, y0, x1, y1) {
  const dx = x1 - x0, dy = y1 - y0, len = dx * dx + dy * dy;
  const t = len ? Math.max(0, Math.min(1, ((px - x0) * dx + (py - y0) * dy) / len)) : 0;
  return Math.hypot(px - x0 - t * dx, py - y0 - t * dy);
}

function strokeAt(px, py) {                // the topmost stroke of a shown layer under the point
  const cell = grid.get(Math.floor(px / CELL) + "," + Math.floor(py / CELL));
  if (!cell) return null;
  const shown = (s) => $("base").value !== "layers" || $("layer-" + s.layer).checked;
  let best = null;
  for (const k of cell) {
    const s = D.strokes[k];
    if (!shown(s) || (best !== null && k < best)) continue;
    const n = s.nodes;
    for (let i = 0; i + 1 < n.length; i += 2) {
      const d = n.length > 2 && i + 3 < n.length ? segmentDistance(px, py, n[i], n[i + 1], n[i + 2], n[i + 3])
                                                  : Math.hypot(px - n[i], py - n[i + 1]);
      if (d <= s.width / 2) { best = k; break; }
    }
  }
  return best === null ? null : D.strokes[best];
}

function marks() {
  const c = $("mark-canvas").getContext("2d");
  c.clearRect(0, 0, W, H);
  c.lineWidth = 1 / zoom;
  if (hovered) {
    c.strokeStyle = "rgba(255,255,255,0.9)";
    c.beginPath();
    const n = hovered.nodes;
    c.moveTo(n[0], n[1]);
    for (let i = 2; i < n.length; i += 2) c.lineTo(n[i], n[i + 1]);
    c.stroke();
  }
  if (clicked) {
    c.strokeStyle = "#e33";
    c.strokeRect(clicked[0] - 2, clicked[1] - 2, 5, 5);
  }
}

function showStroke(s) {
  if (!s) { $("stroke-info").innerHTML = "<span class='note'>No stroke here.</span>"; return; }
  const rules = s.rules.map((i) => `<li><b>${esc(E.rules[i].id)}</b>: ${esc(E.rules[i].text)}</li>`).join("");
  $("stroke-info").innerHTML = `<b>stroke ${s.id}</b>, layer ${s.layer + 1}, ${esc(s.brush)} brush, ${fmt(s.width, 1)} px wide, ` +
    `<span class="swatch" style="background:${s.colour};width:14px;height:14px"></span>${s.colour}` +
    `<div>driven by:</div><ul class="stroke-rules">${rules || "<li class='dim'>no rule recorded</li>"}</ul>`;
}

function pixelOf(ev) {
  const r = $("mark-canvas").getBoundingClientRect();
  return [Math.min(W - 1, Math.max(0, Math.floor((ev.clientX - r.left) / zoom))),
          Math.min(H - 1, Math.max(0, Math.floor((ev.clientY - r.top) / zoom)))];
}

function pick(px, py) {
  clicked = [px, py];
  const t = trace(px, py, $("all-rules").checked);
  window.kbpaint.lastTrace = trace(px, py, true);
  $("trace-json").textContent = JSON.stringify(window.kbpaint.lastTrace);
  showTrace(t);
  selectTab("trace");
  marks();
}

// -- the side panel -----------------------------------------------------------------------
function selectTab(name) {
  document.querySelectorAll("nav button").forEach((b) => b.classList.toggle("on", b.dataset.tab === name));
  document.querySelectorAll(".tab").forEach((t) => t.classList.toggle("on", t.id === "tab-" + name));
}

let sortKey = "share", sortDown = true;
function rulesTable() {
  const rows = D.maps.map((m, i) => [m, i]).filter(([m]) => m.group === "rules");
  rows.sort(([a], [b]) => {
    const va = a[sortKey === "name" ? "name" : sortKey], vb = b[sortKey === "name" ? "name" : sortKey];
    const c = typeof va === "string" ? va.localeCompare(vb) : va - vb;
    return sortDown ? -c : c;
  });
  document.querySelector("#rules-table tbody").innerHTML = rows.map(([m, i]) =>
    `<tr data-map="${i}" class="${String(i) === chosenMap ? "chosen" : ""}"><td>${esc(m.name)}</td><td>${esc(m.block)}</td>` +
    `<td class="num">${(100 * m.share).toFixed(1)}%</td><td class="num">${fmt(m.mean, 2)}</td><td class="num">${fmt(m.max, 2)}</td></tr>`).join("");
}

function ruleDetail(map) {
  $("rule-detail").innerHTML = `<h2>${esc(map.name)}</h2><p>${esc(map.doc)}</p>` +
    (map.source ? `<p class="dim">source: ${esc(map.source)}</p>` : "") + (map.why ? `<p>${esc(map.why)}</p>` : "");
}

function compareTab() {
  if (!D.compare) return;
  $("compare-button").hidden = false;
  $("tab-compare").innerHTML = `<p>a: <b>${esc(D.compare.a)}</b> · b: <b>${esc(D.compare.b)}</b> (this report)</p>` +
    D.compare.images.map((src) => `<img src="${src}" style="max-width:100%">`).join("") +
    `<pre>${esc(D.compare.summary)}</pre>`;
}

function planTab() {
  $("value-plan").textContent = D.value_plan || "(no value plan)";
  $("palettes").innerHTML = Object.entries(D.palettes).map(([name, cols]) =>
    `<div>${esc(name)}: ${cols.map((c) => `<span class="swatch" title="${c}" style="background:${c}"></span>`).join("")}</div>`).join("");
  document.querySelector("#critique tbody").innerHTML = D.critique.map((c) =>
    `<tr><td>${esc(c.name)}</td><td>${esc(c.checks)}</td><td class="num">${c.photo ?? ""}</td><td class="num">${c.painting}</td>` +
    `<td>${esc(c.target)}</td><td class="${c.ok ? "" : "warn"}">${c.ok ? "ok" : "NOT MET"}</td></tr>`).join("");
  $("perception").innerHTML = D.perception.map((l) => `<li>${esc(l)}</li>`).join("");
  const weak = D.outputs_summary.filter((o) => o.weak_samples > 0);
  $("weak").innerHTML = weak.length ? weak.map((o) =>
    `<li><b>${esc(o.name)}</b>: ${o.weak_samples.toLocaleString()} pixels (${(100 * o.weak_samples / N).toFixed(1)}%) where its strongest rule fires below ${E.weak_support}</li>`).join("")
    : "<li class='dim'>none</li>";
}

async function start() {
  $("subtitle").textContent = `${W}×${H} working size · style ${D.style} · ${D.strokes.length.toLocaleString()} strokes in ${D.layers.length} layers · ${E.rules.length} rules`;
  [INPUTS, EXACT] = await Promise.all([inflate(D.inputs), inflate(D.exact)]);
  images.photo = await loadImage(D.photo);
  images.painting = await loadImage(D.painting);
  images.layers = await Promise.all(D.layers.map(loadImage));
  $("layers").innerHTML = "layers: " + D.layers.map((_, k) =>
    `<label><input type="checkbox" id="layer-${k}" checked> ${k + 1}</label>`).join(" ");
  const select = $("map");
  for (const group of ["percepts", "annotations", "rules"]) {
    const og = document.createElement("optgroup");
    og.label = group;
    D.maps.forEach((m, i) => { if (m.group === group) og.appendChild(new Option(m.name, String(i))); });
    select.appendChild(og);
  }
  indexStrokes();
  sizeCanvases(); drawBase(); planTab(); compareTab(); rulesTable();
  $("base").onchange = () => { drawBase(); };
  $("layers").onchange = () => { if ($("base").value !== "layers") $("base").value = "layers"; drawBase(); };
  $("map").onchange = async () => { chosenMap = select.value; await drawMap(); rulesTable(); };
  $("opacity").oninput = () => { $("map-canvas").style.opacity = $("opacity").value; };
  $("zoom").onchange = () => { zoom = Number($("zoom").value); sizeCanvases(); drawBase(); drawMap(); marks(); };
  $("all-rules").onchange = () => { if (clicked) pick(...clicked); };
  const viewer = $("viewer");
  viewer.onmousemove = (ev) => {
    if ($("base").value === "photo") return;
    const [px, py] = pixelOf(ev);
    const s = strokeAt(px + 0.5, py + 0.5);
    if (s !== hovered) { hovered = s; showStroke(s); marks(); }
  };
  viewer.onclick = (ev) => pick(...pixelOf(ev));
  document.querySelectorAll("nav button").forEach((b) => { b.onclick = () => selectTab(b.dataset.tab); });
  document.querySelectorAll("#rules-table th").forEach((th) => {
    th.onclick = () => { sortDown = sortKey === th.dataset.key ? !sortDown : th.dataset.key !== "name"; sortKey = th.dataset.key; rulesTable(); };
  });
  document.querySelector("#rules-table tbody").onclick = async (ev) => {
    const tr = ev.target.closest("tr");
    if (!tr) return;
    chosenMap = tr.dataset.map; select.value = chosenMap;
    ruleDetail(D.maps[Number(chosenMap)]);
    await drawMap(); rulesTable();
  };
  window.kbpaint.ready = true;
}

window.kbpaint = {trace, strokeAt: (x, y) => strokeAt(x, y), lastTrace: null, ready: false};
start();
