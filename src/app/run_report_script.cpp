#include "run_report_script.h"

namespace groundhog::app {

const std::string_view kRunReportStyle = R"css(
.overview { display: flex; gap: 40px; align-items: flex-start; flex-wrap: wrap; }
.overview img { max-width: 760px; }
.viewer { display: flex; gap: 18px; align-items: flex-start; flex-wrap: wrap; }
.map { flex: 1 1 600px; min-width: 320px; }
.frame { position: relative; overflow: auto; max-height: 85vh; border: 1px solid var(--line); }
.frame img { display: block; max-width: 100%; cursor: crosshair; }
.frame img.zoomed { max-width: none; }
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
#cell-form { display: flex; gap: 8px; align-items: center; flex-wrap: wrap; }
.events-table { max-height: 420px; overflow-y: auto; }
.events-table table, #busiest { font-size: 13px; }
tr.current td { background: #fdf1f7; }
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
  const some = (n, what) => n + ' ' + what + (n === 1 ? '' : 's');
  const KINDS = ['increase', 'decrease', 'erase'];
  // Tell layers apart by their order in the legend (Okabe-Ito, then darker tones).
  const PALETTE = ['#0072b2', '#d55e00', '#009e73', '#cc79a7', '#e69f00', '#56b4e9', '#000000', '#8c564b',
                   '#7f7f7f', '#bcbd22', '#17becf', '#9467bd'];
  const maps = D.maps;
  const days = D.days.map((d) => d.day);
  const hours = Array.from(new Set(maps.map((m) => m.hour))).sort((a, b) => a - b);
  const state = { day: days.length ? days[0] : 1, hour: hours.length ? hours[0] : 0, cell: null, note: '' };

  function mapAt(day, hour) { return maps.find((m) => m.day === day && m.hour === hour) || null; }
  function weekdayOf(day) { const d = D.days.find((x) => x.day === day); return d ? d.weekday : ''; }
  function dayText(day) {
    const d = D.days.find((x) => x.day === day);
    return 'day ' + day + ' (' + weekdayOf(day) + (d && d.cut_short ? ', cut short' : '') + ')';
  }
  function element(tag, text, className) {
    const e = document.createElement(tag);
    if (text !== undefined) e.textContent = text;
    if (className) e.className = className;
    return e;
  }
  function cellButton(cell) {
    const b = element('button', 'cell ' + cell[0] + ',' + cell[1], 'link');
    b.addEventListener('click', () => selectCell(cell));
    return b;
  }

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

  function onGrid(cell) {
    return cell[0] >= 0 && cell[1] >= 0 && cell[0] < D.grid.cols && cell[1] < D.grid.rows;
  }

  // The grid cell under a point of the shown picture [its pixels], or null off the plot or grid.
  function cellAt(m, px, py) {
    const [px0, py0, pw, ph] = m.plot;
    if (px < px0 || py < py0 || px >= px0 + pw || py >= py0 + ph) return null;
    const [minX, maxY, ppm, left, top] = m.view;
    const x = minX + (px - left) / ppm, y = maxY - (py - top) / ppm;
    const g = D.grid;
    const cell = [Math.floor((x - g.origin_x) / g.cell_size_m), Math.floor((y - g.origin_y) / g.cell_size_m)];
    return onGrid(cell) ? cell : null;
  }

  // The cell under the mouse of a pointer event on the shown picture, or null.
  function cellUnder(e) {
    const m = mapAt(state.day, state.hour), r = e.currentTarget.getBoundingClientRect();
    return m && cellAt(m, (e.clientX - r.left) * m.w / r.width, (e.clientY - r.top) * m.h / r.height);
  }

  function offGridNote(cell) {
    return 'Cell ' + cell.join(',') + ' is off the grid, which has ' + D.grid.cols + ' × ' + D.grid.rows +
        ' cells (0,0 to ' + (D.grid.cols - 1) + ',' + (D.grid.rows - 1) + ').';
  }

  // V of a cell in the layer the shown V-map draws, as that V-map has it: after the last update before the
  // end of its day; null where no update reached it.
  function shownV(cell, m) {
    const ups = D.updates[cell.join(',')] || [];
    const weekday = D.keyed_by_weekday ? D.weekday_names.indexOf(m.weekday) : -1;
    let v = null;
    for (const u of ups)
      if (u[0] < m.day * 86400 && u[1] === m.hour && u[2] === weekday) v = u[5];
    return v;
  }

  function applyZoom() {
    const img = $('vmap'), m = mapAt(state.day, state.hour), z = $('zoom').value;
    img.classList.toggle('zoomed', z !== 'fit');
    img.style.width = z === 'fit' || !m ? '' : m.w * Number(z) + 'px';
    placeCellBox();
  }

  function placeCellBox() {
    const box = $('cell-box'), img = $('vmap');
    const m = mapAt(state.day, state.hour);
    if (!m || !state.cell || !onGrid(state.cell) || !img.naturalWidth) { box.style.display = 'none'; return; }
    const g = D.grid, s = img.clientWidth / m.w;
    const x0 = g.origin_x + state.cell[0] * g.cell_size_m, y1 = g.origin_y + (state.cell[1] + 1) * g.cell_size_m;
    const [px, py] = worldToPixel(m, x0, y1);
    const side = g.cell_size_m * m.view[2] * s;
    Object.assign(box.style, { display: 'block', left: px * s + 'px', top: py * s + 'px', width: side + 'px', height: side + 'px' });
  }

  function eventItem(e, withDay) {
    const li = element('li', (withDay ? 'day ' + e[0] + ' ' : '') + clock(e[2]) + ' ' + e[3] + ' ');
    if (e[4] === null) li.append('(off the grid)');
    else li.append(cellButton([e[4], e[5]]));
    return li;
  }

  function listHourEvents() {
    const list = $('events');
    list.replaceChildren();
    const shown = D.events.filter((e) => e[0] === state.day && e[1] === state.hour);
    $('events-title').textContent = some(shown.length, 'event') + ', ' + hoursText(state.hour) + ' of day ' + state.day;
    for (const e of shown) list.append(eventItem(e, false));
  }

  // Every event of the run, or those of the day or hour shown, of one type or any.
  function listAllEvents() {
    const scope = $('event-scope').value, type = $('event-type').value;
    const rows = D.events.filter((e) => (!type || e[3] === type) && (scope === 'all' || e[0] === state.day) &&
                                       (scope !== 'hour' || e[1] === state.hour));
    const limit = 2000;
    $('event-count').textContent = rows.length > limit
        ? 'the first ' + limit + ' of ' + rows.length + ' events; choose a day, hour or type to see the others'
        : some(rows.length, 'event') + ' of ' + D.events.length;
    const table = $('event-table');
    table.replaceChildren();
    const head = element('tr');
    for (const name of ['day', 'weekday', 'sensed', 'V-map hour', 'event', 'cell']) head.append(element('th', name));
    table.append(head);
    for (const e of rows.slice(0, limit)) {
      const tr = element('tr');
      if (e[0] === state.day && e[1] === state.hour) tr.className = 'current';
      tr.append(element('td', e[0], 'num'), element('td', weekdayOf(e[0])), element('td', clock(e[2])),
                element('td', pad(e[1])), element('td', e[3]));
      const td = element('td');
      if (e[4] === null) td.textContent = 'off the grid'; else td.append(cellButton([e[4], e[5]]));
      tr.append(td);
      table.append(tr);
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
    $('shown').textContent = dayText(state.day) + ', ' + hoursText(state.hour) + (m ? '' : ': no V-map');
    $('day-slider').value = Math.max(0, days.indexOf(state.day));
    $('hour-slider').value = Math.max(0, hours.indexOf(state.hour));
    for (const b of document.querySelectorAll('table.hours button'))
      b.setAttribute('aria-current', String(+b.dataset.day === state.day && +b.dataset.hour === state.hour));
    listHourEvents();
    listAllEvents();
    placeCellBox();
    drawTrace();
    $('cell-note').textContent = state.note;
    const hash = '#day=' + state.day + '&hour=' + state.hour + (state.cell ? '&cell=' + state.cell.join(',') : '');
    if (location.hash !== hash) history.replaceState(null, '', hash);
  }

  function selectCell(cell) {
    state.cell = cell;
    state.note = onGrid(cell) ? '' : offGridNote(cell);
    render();
    $('trace').scrollIntoView({ block: 'nearest' });
  }

  // "X,Y" or "X Y" as integers, or null.
  function parseCell(text) {
    const parts = text.trim().split(/[\s,]+/).map((s) => Number(s));
    return parts.length === 2 && parts.every(Number.isInteger) ? parts : null;
  }

  function layerName(u) {
    if (u[1] < 0) return 'every hour';
    return (u[2] >= 0 ? D.weekday_names[u[2]] + ' ' : '') + hoursText(u[1]);
  }

  function svg(name, attrs, parent) {
    const e = document.createElementNS(SVG, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.append(e);
    return e;
  }

  // A shell word: the path as it is when it needs no quotes, else in single quotes.
  function shellWord(text) {
    return /^[A-Za-z0-9_.\/+-]+$/.test(text) ? text : "'" + text.replace(/'/g, "'\\''") + "'";
  }

  // Ticks of a time axis [s] from t0 to t1: whole days over long spans, round clock steps over short ones.
  function timeTicks(t0, t1) {
    const span = t1 - t0;
    if (span > 1.5 * 86400) {
      const every = Math.max(1, Math.ceil(span / 86400 / 20));
      const ticks = [];
      for (let d = Math.ceil(t0 / 86400); d * 86400 < t1; d += every) ticks.push({ t: d * 86400, label: 'day ' + (d + 1), day: true });
      return ticks;
    }
    const steps = [10, 30, 60, 300, 600, 1800, 3600, 7200, 10800, 21600];
    const step = steps.find((s) => span / s <= 10) || 43200;
    const ticks = [];
    for (let t = Math.ceil(t0 / step) * step; t <= t1; t += step)
      ticks.push({ t: t, label: 'day ' + (Math.floor(t / 86400) + 1) + ' ' + clock(t % 86400).slice(0, step < 60 ? 8 : 5) });
    return ticks;
  }

  // V of the selected cell after every update, one line per layer; the shown hour's layer drawn bold.
  function drawTrace() {
    const box = $('trace');
    box.replaceChildren();
    delete box.dataset.cell;
    const title = element('h3');
    box.append(title);
    if (!state.cell) {
      title.textContent = (maps.length ? 'Click a cell of the V-map, an event\'s cell or' : 'Pick an event\'s cell or') +
          ' one of the cells most updated, or type X,Y, to see its V over the run.';
      return;
    }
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
    title.textContent = 'Cell ' + key + ': ' + some(ups.length, 'update') + ' in ' + some(layers.size, 'layer') +
        ' (' + some(counts[0], 'increase') + ', ' + some(counts[1], 'decrease') + ', ' + some(counts[2], 'erase') + ')';
    box.dataset.cell = key;
    box.dataset.updates = ups.length;
    if (!ups.length) return;
    const W = 900, H = 300, L = 48, R = 14, T = 12, B = 34;
    const chart = svg('svg', { width: W, height: H, viewBox: '0 0 ' + W + ' ' + H, role: 'img' }, box);
    const runStart = (days.length ? days[0] - 1 : 0) * 86400, runEnd = (days.length ? days[days.length - 1] : 1) * 86400;
    let t0 = runStart, t1 = runEnd;
    if ($('trace-fit').checked) {
      const first = ups[0][0], last = ups[ups.length - 1][0];
      const margin = Math.max(60, 0.05 * (last - first));
      t0 = Math.max(runStart, first - margin);
      t1 = Math.min(runEnd, last + margin);
    }
    const sx = (t) => L + (t - t0) / (t1 - t0) * (W - L - R);
    const sy = (v) => H - B - v / D.top * (H - T - B);
    svg('clipPath', { id: 'plot-area' }, chart).append(svg('rect', { x: L, y: 0, width: W - L - R, height: H }));
    for (let v = 0; v <= D.top; v += D.top / 4) {
      svg('line', { x1: L, x2: W - R, y1: sy(v), y2: sy(v), stroke: '#eceff3' }, chart);
      svg('text', { x: L - 6, y: sy(v) + 4, 'text-anchor': 'end', 'font-size': 11, fill: '#5b6472' }, chart).textContent = v;
    }
    // Day boundaries, and the end of the day shown, when its V-map was drawn.
    for (let d = Math.ceil(t0 / 86400); d * 86400 <= t1; ++d) {
      const line = { x1: sx(d * 86400), x2: sx(d * 86400), y1: T, y2: H - B, stroke: '#c9ced6' };
      if (d === state.day) Object.assign(line, { stroke: '#1d2430', 'stroke-dasharray': '5 4' });
      svg('line', line, chart);
    }
    for (const tick of timeTicks(t0, t1)) {
      const x = tick.day ? sx(Math.min(tick.t + 43200, t1)) : sx(tick.t);
      if (!tick.day) svg('line', { x1: x, x2: x, y1: H - B, y2: H - B + 4, stroke: '#5b6472' }, chart);
      svg('text', { x: x, y: H - B + 16, 'text-anchor': 'middle', 'font-size': 11, fill: '#5b6472' }, chart).textContent = tick.label;
    }
    svg('text', { x: 12, y: T + (H - T - B) / 2, 'font-size': 11, fill: '#5b6472', transform: 'rotate(-90 12 ' + (T + (H - T - B) / 2) + ')', 'text-anchor': 'middle' }, chart).textContent = 'V';
    const plot = svg('g', { 'clip-path': 'url(#plot-area)' }, chart);
    const legend = element('div', undefined, 'legend');
    const shownWeekday = D.keyed_by_weekday ? D.weekday_names.indexOf(weekdayOf(state.day)) : -1;
    let index = 0;
    for (const [name, layer] of layers) {
      const colour = PALETTE[index++ % PALETTE.length];
      const current = layer.hour === state.hour && layer.weekday === shownWeekday;
      let path = '';
      for (const u of layer.points) path += (path ? 'L' : 'M') + sx(u[0]) + ' ' + sy(u[4]) + 'L' + sx(u[0]) + ' ' + sy(u[5]);
      path += 'L' + sx(runEnd) + ' ' + sy(layer.points[layer.points.length - 1][5]);
      svg('path', { d: path, fill: 'none', stroke: colour, 'stroke-width': current ? 3 : 1.5 }, plot);
      for (const u of layer.points) {
        const x = sx(u[0]), y = sy(u[5]);
        const shape = u[3] === 0 ? [x - 4, y + 3, x + 4, y + 3, x, y - 4] : u[3] === 1 ? [x - 4, y - 3, x + 4, y - 3, x, y + 4] : null;
        const mark = shape ? svg('polygon', { points: shape.join(' '), fill: colour }, plot)
                           : svg('circle', { cx: x, cy: y, r: 3, fill: '#fff', stroke: colour }, plot);
        svg('title', {}, mark).textContent = 'day ' + (Math.floor(u[0] / 86400) + 1) + ' ' + clock(u[0] % 86400) + ', ' +
            name + ': ' + KINDS[u[3]] + (u[6] >= 0 ? ' (' + D.event_names[u[6]] + ')' : '') + ', V ' + u[4] + ' → ' + u[5];
      }
      const item = element('span');
      const swatch = element('i');
      swatch.style.background = colour;
      item.append(swatch, name + (current ? ' (shown)' : ''));
      legend.append(item);
    }
    box.append(legend);
    const note = element('p', undefined, 'muted');
    note.append('▲ increase, ▼ decrease, ○ erase (hover for each one); the dashed line is the end of the day shown, ' +
        'when its V-map was drawn. As CSV and PNG: ');
    // The folder this page is in, wherever the run's folder was moved.
    const folder = decodeURIComponent(location.pathname.replace(/\/[^/]*$/, '')) || '.';
    note.append(element('code', 'groundhog trace ' + shellWord(folder) + ' --cell ' + key));
    box.append(note);
  }

  // The cells with the most updates, with their highest V.
  function listBusiest() {
    const cells = Object.entries(D.updates).map(([key, ups]) => ({
      cell: key.split(',').map(Number), n: ups.length, top: Math.max(...ups.map((u) => Math.max(u[4], u[5]))) }));
    cells.sort((a, b) => b.n - a.n || a.cell[0] - b.cell[0] || a.cell[1] - b.cell[1]);
    const table = $('busiest');
    const head = element('tr');
    for (const name of ['cell', 'updates', 'highest V']) head.append(element('th', name));
    table.append(head);
    for (const c of cells.slice(0, 10)) {
      const tr = element('tr');
      const td = element('td');
      td.append(cellButton(c.cell));
      tr.append(td, element('td', c.n, 'num'), element('td', c.top.toFixed(1), 'num'));
      table.append(tr);
    }
    if (!cells.length) table.append(element('tr')).append(element('td', 'no cell was updated'));
  }

  function buildGrid() {
    const table = $('hours');
    const head = element('tr');
    head.append(element('th'));
    for (const h of hours) head.append(element('th', pad(h)));
    table.append(head);
    for (const d of days) {
      const tr = element('tr');
      tr.append(element('th', d + ' ' + weekdayOf(d)));
      for (const h of hours) {
        const td = element('td');
        const b = element('button');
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

  // The view a link names: #day=D&hour=H&cell=X,Y.
  function followHash() {
    const asked = new URLSearchParams(location.hash.slice(1));
    const notes = [];
    state.cell = null;
    if (asked.has('cell')) {
      const cell = parseCell(asked.get('cell'));
      if (cell) state.cell = cell; else notes.push('The link\'s cell "' + asked.get('cell') + '" is not X,Y.');
    }
    if (state.cell && !onGrid(state.cell)) notes.push(offGridNote(state.cell));
    const day = Number(asked.get('day')), hour = Number(asked.get('hour'));
    if (asked.has('day') && !days.includes(day)) notes.push('The run has no day ' + asked.get('day') + '.');
    state.note = notes.join(' ');
    if (days.includes(day)) { state.day = day; state.hour = nearestHour(day, Number.isInteger(hour) ? hour : state.hour); }
    render();
  }

  function start() {
    if (!maps.length) {
      $('viewer').hidden = true;
      $('no-maps').hidden = false;
      $('event-scope').value = 'all';
    }
    for (const name of D.event_names) $('event-type').append(new Option(name, name));
    $('day-slider').max = Math.max(0, days.length - 1);
    $('hour-slider').max = Math.max(0, hours.length - 1);
    $('day-slider').addEventListener('input', (e) => go(days[+e.target.value], state.hour));
    $('hour-slider').addEventListener('input', (e) => go(state.day, hours[+e.target.value]));
    $('event-scope').addEventListener('change', listAllEvents);
    $('event-type').addEventListener('change', listAllEvents);
    $('trace-fit').checked = days.length === 1;
    $('trace-fit').addEventListener('change', drawTrace);
    $('vmap').addEventListener('load', applyZoom);
    $('zoom').addEventListener('change', applyZoom);
    $('vmap').addEventListener('mousemove', (e) => {
      const cell = cellUnder(e);
      const v = cell && D.v_from_updates ? shownV(cell, mapAt(state.day, state.hour)) : null;
      $('hover').textContent = !cell ? '\u00a0' : 'cell ' + cell.join(',') +
          (!D.v_from_updates ? '' : v === null ? ', no V' : ', V ' + v.toFixed(1));
    });
    window.addEventListener('resize', placeCellBox);
    window.addEventListener('hashchange', followHash);
    $('vmap').addEventListener('click', (e) => {
      const cell = cellUnder(e);
      if (cell) selectCell(cell);
    });
    $('cell-form').addEventListener('submit', (e) => {
      e.preventDefault();
      const cell = parseCell($('cell-input').value);
      if (cell) selectCell(cell);
      else { state.note = 'Give a cell as X,Y (two whole numbers, as updates.csv\'s cell_x and cell_y).'; $('cell-note').textContent = state.note; }
    });
    // ← → and ↑ ↓ step the V-maps; Page Up, Page Down and Space still scroll the page.
    document.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.altKey || e.ctrlKey || e.metaKey) return;
      const moves = { ArrowRight: () => stepHour(1), ArrowLeft: () => stepHour(-1), ArrowDown: () => stepDay(1),
                      ArrowUp: () => stepDay(-1) };
      if (maps.length && moves[e.key]) { e.preventDefault(); moves[e.key](); }
    });
    buildGrid();
    listBusiest();
    if (maps.length) { state.day = maps[0].day; state.hour = maps[0].hour; }
    followHash();
  }

  start();
})();
)js";

}  // namespace groundhog::app
