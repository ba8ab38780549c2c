#include "run_report_script.h"

namespace groundhog::app {

const std::string_view kRunReportStyle = R"css(
.overview { display: flex; gap: 40px; align-items: flex-start; flex-wrap: wrap; }
.overview img { max-width: 760px; }
.viewer { display: flex; gap: 18px; align-items: flex-start; flex-wrap: wrap; }
.map { position: relative; flex: 1 1 760px; min-width: 320px; }
.map img { display: block; width: 100%; cursor: crosshair; border: 1px solid var(--line); }
#cell-box { position: absolute; border: 2px solid #e0218a; pointer-events: none; display: none; }
aside { flex: 0 1 340px; min-width: 240px; background: var(--panel); padding: 8px 12px; border-radius: 6px; }
aside ol { margin: 0; padding-left: 22px; max-height: 420px; overflow-y: auto; font-size: 13px; }
.controls { display: flex; gap: 20px; align-items: center; flex-wrap: wrap; margin-bottom: 8px; }
.controls label { display: flex; gap: 6px; align-items: center; }
.controls input[type=range] { width: 220px; }
#shown { font-weight: 600; min-width: 260px; }
button.link { background: none; border: none; color: var(--accent); cursor: pointer; padding: 0; font: inherit;
              text-decoration: underline; }
table.hours button { width: 26px; height: 18px; border: 1px solid var(--line); background: #fff; padding: 0;
                     cursor: pointer; }
table.hours button.has { background: #9fc3f5; }
table.hours button[aria-current=true] { background: var(--accent); }
table.hours button:disabled { background: #eee; cursor: default; }
table.hours td, table.hours th { padding: 1px 3px; font-size: 12px; text-align: center; }
#trace svg { background: #fff; border: 1px solid var(--line); max-width: 100%; height: auto; }
#trace .legend span { display: inline-block; margin-right: 12px; font-size: 13px; }
#trace .legend i { display: inline-block; width: 14px; height: 3px; vertical-align: middle; margin-right: 4px; }
)css";

const std::string_view kRunReportScript = R"js(
'use strict';
(function () {
  const D = JSON.parse(document.getElementById('report-data').textContent);
  const $ = (id) => document.getElementById(id);
  const SVG = 'http://www.w3.org/2000/svg';
  const pad = (n) => String(n).padStart(2, '0');
  const hoursText = (h) => pad(h) + ':00-' + pad(h + 1) + ':00';
  const clock = (s) => pad(Math.floor(s / 3600)) + ':' + pad(Math.floor(s / 60) % 60) + ':' + pad(Math.floor(s) % 60);
  const maps = D.maps;
  const days = D.days.map((d) => d.day);
  const hours = Array.from(new Set(maps.map((m) => m.hour))).sort((a, b) => a - b);
  const state = { day: days.length ? days[0] : 1, hour: hours.length ? hours[0] : 0, cell: null };

  function mapAt(day, hour) { return maps.find((m) => m.day === day && m.hour === hour) || null; }
  function weekdayOf(day) { const d = D.days.find((x) => x.day === day); return d ? d.weekday : ''; }

  // The hour shown on `day` nearest to `hour`, or `hour` when the day has no V-map.
  function nearestHour(day, hour) {
    let best = null;
    for (const m of maps)
      if (m.day === day && (best === null || Math.abs(m.hour - hour) < Math.abs(best - hour))) best = m.hour;
    return best === null ? hour : best;
  }

  function go(day, hour) {
    state.day = day;
    state.hour = nearestHour(day, hour);
    render();
  }

  // One V-map further in time (dir +1) or back (-1), across days.
  function stepHour(dir) {
    const i = maps.findIndex((m) => m.day === state.day && m.hour === state.hour);
    let j;
    if (i >= 0) j = i + dir;
    else j = dir > 0 ? maps.findIndex((m) => m.day > state.day) : maps.map((m) => m.day < state.day).lastIndexOf(true);
    if (j >= 0 && j < maps.length) { state.day = maps[j].day; state.hour = maps[j].hour; render(); }
  }

  function stepDay(dir) {
    const k = days.indexOf(state.day) + dir;
    if (k >= 0 && k < days.length) go(days[k], state.hour);
  }

  function worldToPixel(m, x, y) {
    const [minX, maxY, ppm, left, top] = m.view;
    return [left + (x - minX) * ppm, top + (maxY - y) * ppm];
  }

  // The grid cell under a point of the shown picture [its pixels], or null off the plot or grid.
  function cellAt(m, px, py) {
    const [px0, py0, pw, ph] = m.plot;
    if (px < px0 || py < py0 || px >= px0 + pw || py >= py0 + ph) return null;
    const [minX, maxY, ppm, left, top] = m.view;
    const x = minX + (px - left) / ppm, y = maxY - (py - top) / ppm;
    const g = D.grid;
    const cx = Math.floor((x - g.origin_x) / g.cell_size_m), cy = Math.floor((y - g.origin_y) / g.cell_size_m);
    if (cx < 0 || cy < 0 || cx >= g.cols || cy >= g.rows) return null;
    return [cx, cy];
  }

  function placeCellBox() {
    const box = $('cell-box'), img = $('vmap');
    const m = mapAt(state.day, state.hour);
    if (!m || !state.cell || !img.naturalWidth) { box.style.display = 'none'; return; }
    const g = D.grid, s = img.clientWidth / m.w;
    const x0 = g.origin_x + state.cell[0] * g.cell_size_m, y1 = g.origin_y + (state.cell[1] + 1) * g.cell_size_m;
    const [px, py] = worldToPixel(m, x0, y1);
    const side = g.cell_size_m * m.view[2] * s;
    Object.assign(box.style, { display: 'block', left: px * s + 'px', top: py * s + 'px', width: side + 'px', height: side + 'px' });
  }

  function listEvents() {
    const list = $('events');
    list.replaceChildren();
    const shown = D.events.filter((e) => e[0] === state.day && e[1] === state.hour);
    $('events-title').textContent = shown.length + (shown.length === 1 ? ' event' : ' events') + ', ' +
        hoursText(state.hour) + ' of day ' + state.day;
    for (const e of shown) {
      const li = document.createElement('li');
      li.append(clock(e[2]) + ' ' + e[3] + ' ');
      if (e[4] === null) li.append('(off the grid)');
      else {
        const b = document.createElement('button');
        b.className = 'link';
        b.textContent = 'cell ' + e[4] + ',' + e[5];
        b.addEventListener('click', () => selectCell([e[4], e[5]]));
        li.append(b);
      }
      list.append(li);
    }
  }

  function render() {
    const m = mapAt(state.day, state.hour);
    const img = $('vmap');
    if (m) {
      if (img.getAttribute('src') !== m.src) img.setAttribute('src', m.src);
      img.hidden = false;
      img.dataset.day = m.day;
      img.dataset.hour = m.hour;
    } else {
      img.hidden = true;
    }
    $('shown').textContent = 'day ' + state.day + ' (' + weekdayOf(state.day) + '), ' + hoursText(state.hour) +
        (m ? '' : ': no V-map');
    $('day-slider').value = Math.max(0, days.indexOf(state.day));
    $('hour-slider').value = Math.max(0, hours.indexOf(state.hour));
    for (const b of document.querySelectorAll('table.hours button'))
      b.setAttribute('aria-current', String(+b.dataset.day === state.day && +b.dataset.hour === state.hour));
    listEvents();
    placeCellBox();
    drawTrace();
    const hash = '#day=' + state.day + '&hour=' + state.hour + (state.cell ? '&cell=' + state.cell.join(',') : '');
    if (location.hash !== hash) history.replaceState(null, '', hash);
  }

  function selectCell(cell) {
    state.cell = cell;
    render();
    $('trace').scrollIntoView({ block: 'nearest' });
  }

  function layerName(u) {
    if (u[1] < 0) return 'every hour';
    return (u[2] >= 0 ? D.weekday_names[u[2]] + ' ' : '') + hoursText(u[1]);
  }

  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.append(e);
    return e;
  }

  // V of the selected cell after every update, one line per layer; the shown hour's layer drawn bold.
  function drawTrace() {
    const box = $('trace');
    box.replaceChildren();
    const title = document.createElement('h3');
    box.append(title);
    if (!state.cell) { title.textContent = 'Click a cell of the V-map to see its V over the run.'; return; }
    const key = state.cell.join(',');
    const ups = D.updates[key] || [];
    const counts = [0, 0, 0];
    for (const u of ups) counts[u[3]]++;
    const layers = new Map();
    for (const u of ups) {
      const name = layerName(u);
      if (!layers.has(name)) layers.set(name, { hour: u[1], weekday: u[2], points: [] });
      layers.get(name).points.push(u);
    }
    title.id = 'trace-title';
    const some = (n, what) => n + ' ' + what + (n === 1 ? '' : 's');
    title.textContent = 'Cell ' + key + ': ' + some(ups.length, 'update') + ' in ' + some(layers.size, 'layer') +
        ' (' + some(counts[0], 'increase') + ', ' + some(counts[1], 'decrease') + ', ' + some(counts[2], 'erase') + ')';
    box.dataset.cell = key;
    box.dataset.updates = ups.length;
    const W = 900, H = 300, L = 48, R = 14, T = 12, B = 34;
    const svg = el('svg', { width: W, height: H, viewBox: '0 0 ' + W + ' ' + H, role: 'img' }, box);
    const d0 = days.length ? days[0] - 1 : 0, d1 = days.length ? days[days.length - 1] : 1;
    const sx = (t) => L + (t / 86400 - d0) / (d1 - d0) * (W - L - R);
    const sy = (v) => H - B - v / D.top * (H - T - B);
    for (let v = 0; v <= D.top; v += D.top / 4) {
      el('line', { x1: L, x2: W - R, y1: sy(v), y2: sy(v), stroke: '#eceff3' }, svg);
      el('text', { x: L - 6, y: sy(v) + 4, 'text-anchor': 'end', 'font-size': 11, fill: '#5b6472' }, svg).textContent = v;
    }
    const every = Math.max(1, Math.ceil((d1 - d0) / 20));
    for (let d = d0; d <= d1; ++d) {
      const x = sx(d * 86400);
      el('line', { x1: x, x2: x, y1: T, y2: H - B, stroke: d === state.day ? '#e0218a' : '#d8dce3' }, svg);
      if (d < d1 && (d - d0) % every === 0)
        el('text', { x: sx((d + 0.5) * 86400), y: H - B + 16, 'text-anchor': 'middle', 'font-size': 11, fill: '#5b6472' }, svg)
            .textContent = 'day ' + (d + 1);
    }
    el('text', { x: 12, y: T + (H - T - B) / 2, 'font-size': 11, fill: '#5b6472', transform: 'rotate(-90 12 ' + (T + (H - T - B) / 2) + ')', 'text-anchor': 'middle' }, svg).textContent = 'V';
    const legend = document.createElement('div');
    legend.className = 'legend';
    const shownWeekday = D.keyed_by_weekday ? D.weekday_names.indexOf(weekdayOf(state.day)) : -1;
    for (const [name, layer] of layers) {
      const colour = layer.hour < 0 ? '#444' : 'hsl(' + ((layer.hour * 47) % 360) + ',70%,42%)';
      const current = layer.hour === state.hour && layer.weekday === shownWeekday;
      let path = '';
      for (const u of layer.points) path += (path ? 'L' : 'M') + sx(u[0]) + ' ' + sy(u[4]) + 'L' + sx(u[0]) + ' ' + sy(u[5]);
      path += 'L' + sx(d1 * 86400) + ' ' + sy(layer.points[layer.points.length - 1][5]);
      el('path', { d: path, fill: 'none', stroke: colour, 'stroke-width': current ? 3 : 1.5 }, svg);
      for (const u of layer.points) {
        const x = sx(u[0]), y = sy(u[5]);
        const shape = u[3] === 0 ? [x - 4, y + 3, x + 4, y + 3, x, y - 4] : u[3] === 1 ? [x - 4, y - 3, x + 4, y - 3, x, y + 4] : null;
        if (shape) el('polygon', { points: shape.join(' '), fill: colour }, svg);
        else el('circle', { cx: x, cy: y, r: 3, fill: 'none', stroke: colour }, svg);
      }
      const item = document.createElement('span');
      const swatch = document.createElement('i');
      swatch.style.background = colour;
      item.append(swatch, name + (current ? ' (shown)' : ''));
      legend.append(item);
    }
    box.append(legend);
    const note = document.createElement('p');
    note.className = 'muted';
    note.append('▲ increase, ▼ decrease, ○ erase; the pink line is the end of the day shown, when its V-map was drawn. ',
        'As CSV and PNG: ');
    const code = document.createElement('code');
    // The folder this page is in, wherever the run's folder was moved.
    const folder = decodeURIComponent(location.pathname.replace(/\/[^/]*$/, '')) || '.';
    code.textContent = 'groundhog trace ' + folder + ' --cell ' + key;
    note.append(code);
    box.append(note);
  }

  function buildGrid() {
    const table = $('hours');
    const head = document.createElement('tr');
    head.append(document.createElement('th'));
    for (const h of hours) { const th = document.createElement('th'); th.textContent = pad(h); head.append(th); }
    table.append(head);
    for (const d of days) {
      const tr = document.createElement('tr');
      const th = document.createElement('th');
      th.textContent = d + ' ' + weekdayOf(d);
      tr.append(th);
      for (const h of hours) {
        const td = document.createElement('td');
        const b = document.createElement('button');
        b.dataset.day = d;
        b.dataset.hour = h;
        b.title = 'day ' + d + ', ' + hoursText(h);
        if (mapAt(d, h)) { b.className = 'has'; b.addEventListener('click', () => go(d, h)); } else b.disabled = true;
        td.append(b);
        tr.append(td);
      }
      table.append(tr);
    }
  }

  function start() {
    if (!maps.length) { $('viewer').hidden = true; $('no-maps').hidden = false; }
    $('day-slider').max = Math.max(0, days.length - 1);
    $('hour-slider').max = Math.max(0, hours.length - 1);
    $('day-slider').addEventListener('input', (e) => go(days[+e.target.value], state.hour));
    $('hour-slider').addEventListener('input', (e) => go(state.day, hours[+e.target.value]));
    $('vmap').addEventListener('load', placeCellBox);
    window.addEventListener('resize', placeCellBox);
    $('vmap').addEventListener('click', (e) => {
      const m = mapAt(state.day, state.hour), img = e.currentTarget, r = img.getBoundingClientRect();
      const cell = m && cellAt(m, (e.clientX - r.left) * m.w / r.width, (e.clientY - r.top) * m.h / r.height);
      if (cell) selectCell(cell);
    });
    $('cell-form').addEventListener('submit', (e) => {
      e.preventDefault();
      const parts = $('cell-input').value.split(',').map((s) => parseInt(s, 10));
      if (parts.length === 2 && parts.every(Number.isInteger)) selectCell(parts);
    });
    document.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement || e.altKey || e.ctrlKey || e.metaKey) return;
      const moves = { ArrowRight: () => stepHour(1), ArrowLeft: () => stepHour(-1), ArrowDown: () => stepDay(1),
                      ArrowUp: () => stepDay(-1), PageDown: () => stepDay(1), PageUp: () => stepDay(-1) };
      if (moves[e.key]) { e.preventDefault(); moves[e.key](); }
    });
    buildGrid();
    // The view a link names: #day=D&hour=H&cell=X,Y.
    const asked = new URLSearchParams(location.hash.slice(1));
    if (asked.has('cell')) {
      const c = asked.get('cell').split(',').map((s) => parseInt(s, 10));
      if (c.length === 2 && c.every(Number.isInteger)) state.cell = c;
    }
    if (maps.length) { state.day = maps[0].day; state.hour = maps[0].hour; }
    const day = parseInt(asked.get('day'), 10), hour = parseInt(asked.get('hour'), 10);
    if (days.includes(day)) go(day, Number.isInteger(hour) ? hour : state.hour);
    else render();
  }

  start();
})();
)js";

}  // namespace groundhog::app
