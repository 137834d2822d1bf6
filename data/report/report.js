// codrive report: the figures of a run directory, drawn with Chart.js from the data that
// `codrive report` writes into the page (see src/report/report_data.hpp for its layout).
(function () {
  'use strict';

  const DATA = JSON.parse(document.getElementById('codrive-data').textContent);
  const main = document.getElementById('report');
  const figures = [];  // {id, chart}: every chart on the page, for the self-check
  let player = null;   // the replay

  // ---------------------------------------------------------------- style
  const STACK_COLOURS = {full: '#d62728', paper: '#ff7f0e', baseline: '#1f77b4', 'baseline+aids': '#17becf',
                         model: '#9467bd'};
  const STACK_LABELS = {full: 'full stack (paper + aids)', paper: 'paper\'s full stack', baseline: 'baseline',
                        'baseline+aids': 'baseline + aids', model: 'planning model'};
  const STACK_ORDER = ['baseline', 'paper', 'full', 'baseline+aids'];
  const TRO_COLOUR = '#2ca02c';
  const EDGE_COLOUR = '#5b5f66';
  const SURFACE_COLOUR = '#e4e6ea';
  const GRID_COLOUR = '#ebebeb';
  const CONES = {
    blue: {colour: '#1f4fd1', label: 'blue cones (left)'},
    yellow: {colour: '#e3b100', label: 'yellow cones (right)'},
    orange: {colour: '#ff7f0e', label: 'orange cones'},
    big_orange: {colour: '#c2410c', label: 'start/finish cones'},
  };
  // viridis, without its palest yellow (too faint on the light track surface)
  const RAMP = ['#440154', '#482878', '#3e4989', '#31688e', '#26828e', '#1f9e89', '#35b779', '#6ece58', '#b5de2b',
                '#e2e418'];

  // Chart.js draws the datasets of higher order first (below); equal orders by index, the first on top
  const LAYER = {surface: 30, edges: 20, lines: 10, cones: 5, cars: 0};

  Chart.defaults.font.family = "'DejaVu Sans', 'Helvetica Neue', Arial, sans-serif";
  Chart.defaults.font.size = 12;
  Chart.defaults.color = '#333';
  Chart.defaults.animation = false;
  Chart.defaults.responsive = true;
  Chart.defaults.maintainAspectRatio = false;

  const stackColour = (name) => STACK_COLOURS[name] || '#444';
  const stackLabel = (name) => STACK_LABELS[name] || name;
  const fmt = (v, digits = 2) => (v === null || v === undefined || !isFinite(v) ? '-' : Number(v).toFixed(digits));

  // a relative difference as a signed percentage
  function percent(x) {
    const p = Math.round(1000 * x) / 10;
    return `${p > 0 ? '+' : p < 0 ? '−' : ''}${fmt(Math.abs(p), 1)} %`;
  }

  function rgba(hex, a) {
    const n = parseInt(hex.slice(1), 16);
    return `rgba(${(n >> 16) & 255}, ${(n >> 8) & 255}, ${n & 255}, ${a})`;
  }

  function ramp(u) {
    const x = Math.min(1, Math.max(0, isFinite(u) ? u : 0)) * (RAMP.length - 1);
    const i = Math.min(RAMP.length - 2, Math.floor(x));
    const f = x - i;
    const a = parseInt(RAMP[i].slice(1), 16);
    const b = parseInt(RAMP[i + 1].slice(1), 16);
    const mix = (sh) => Math.round(((a >> sh) & 255) * (1 - f) + ((b >> sh) & 255) * f);
    return `rgb(${mix(16)}, ${mix(8)}, ${mix(0)})`;
  }

  // ---------------------------------------------------------------- page building
  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === 'style') e.style.cssText = v;
      else e.setAttribute(k, v);
    }
    for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
    return e;
  }

  function section(id, title, caption) {
    const s = el('section', {id}, el('h2', {}, title));
    if (caption) s.append(el('p', {class: 'caption'}, caption));
    main.append(s);
    return s;
  }

  function canvasIn(parent, cls) {
    const box = el('div', {class: 'plot' + (cls ? ' ' + cls : '')});
    const canvas = el('canvas');
    box.append(canvas);
    parent.append(box);
    return canvas;
  }

  function table(parent, head, rows) {
    const t = el('table');
    t.append(el('tr', {}, ...head.map((h) => el('th', {}, h))));
    for (const r of rows) {
      t.append(el('tr', {}, ...r.map((c) => {
        if (c && c.node) return el('td', c.cls ? {class: c.cls} : {}, c.node);
        if (c && typeof c === 'object' && 'text' in c) return el('td', c.cls ? {class: c.cls} : {}, c.text);
        return el('td', {}, c);
      })));
    }
    parent.append(el('div', {class: 'table'}, t));
    return t;
  }

  const swatch = (colour) => el('span', {class: 'swatch', style: `background:${colour}`});

  // ---------------------------------------------------------------- datasets and charts
  function points(xs, ys) {
    const n = Math.min(xs.length, ys.length);
    const out = new Array(n);
    for (let i = 0; i < n; i++) out[i] = {x: xs[i] === null ? NaN : xs[i], y: ys[i] === null ? NaN : ys[i]};
    return out;
  }

  function line(label, xs, ys, colour, extra) {
    return Object.assign({label, data: points(xs, ys), borderColor: colour, backgroundColor: colour, showLine: true,
                          pointRadius: 0, pointHitRadius: 3, borderWidth: 1.6, pointStyle: 'line', fill: false}, extra);
  }

  function dots(label, xs, ys, colour, extra) {
    return Object.assign({label, data: points(xs, ys), borderColor: colour, backgroundColor: colour, showLine: false,
                          pointRadius: 1.6, pointHoverRadius: 3, borderWidth: 0, pointStyle: 'circle'}, extra);
  }

  function axis(title, extra) {
    return Object.assign({type: 'linear', title: {display: !!title, text: title, font: {size: 12}},
                          grid: {color: GRID_COLOUR}, ticks: {maxTicksLimit: 11}}, extra);
  }

  // Chart.js's legend items, with the dash and width of the dataset's line (it takes the point's)
  function legendLabels(chart) {
    return Chart.defaults.plugins.legend.labels.generateLabels(chart).map((item) => {
      const d = chart.data.datasets[item.datasetIndex];
      if (d.showLine && d.pointStyle === 'line') {
        item.lineDash = d.borderDash || [];
        item.lineWidth = Math.max(1.5, d.borderWidth || 1.5);
        item.strokeStyle = typeof d.borderColor === 'string' ? d.borderColor : item.strokeStyle;
      }
      if (d.legendColour) item.fillStyle = item.strokeStyle = d.legendColour;
      return item;
    });
  }

  function plot(id, canvas, datasets, o) {
    const chart = new Chart(canvas, {
      type: o.type || 'scatter',
      data: o.labels ? {labels: o.labels, datasets} : {datasets},
      options: {
        normalized: true,
        scales: {x: axis(o.x, o.xScale), y: axis(o.y, o.yScale)},
        layout: {padding: {right: 10, top: 2}},
        interaction: {mode: 'nearest', intersect: false, axis: o.hoverAxis || 'xy'},
        plugins: {
          legend: {display: o.legend !== false, align: 'end',
                   labels: {usePointStyle: true, boxHeight: 14, padding: 12, generateLabels: legendLabels,
                            filter: (item, d) => !d.datasets[item.datasetIndex].noLegend}},
          title: {display: !!o.title, text: o.title, align: 'start', font: {size: 13, weight: '600'},
                  padding: {top: 2, bottom: 6}},
          tooltip: {enabled: o.tooltip !== false,
                    filter: (item) => !item.dataset.noTooltip,
                    callbacks: o.tooltipLabel ? {label: o.tooltipLabel} : {
                      label: (c) => `${c.dataset.label}: ${o.x || 'x'} ${fmt(c.parsed.x)}, ${o.y || 'y'} ${fmt(c.parsed.y)}`,
                    }},
        },
      },
      plugins: o.plugins || [],
    });
    figures.push({id, chart});
    if (o.equal) equalAxes(chart, o.equal);
    return chart;
  }

  function extent(series) {
    const b = {xmin: Infinity, xmax: -Infinity, ymin: Infinity, ymax: -Infinity};
    for (const s of series) {
      for (let i = 0; i < s.x.length; i++) {
        const x = s.x[i], y = s.y[i];
        if (x === null || y === null || !isFinite(x) || !isFinite(y)) continue;
        b.xmin = Math.min(b.xmin, x); b.xmax = Math.max(b.xmax, x);
        b.ymin = Math.min(b.ymin, y); b.ymax = Math.max(b.ymax, y);
      }
    }
    return b;
  }

  // Same metres per pixel on both axes (maps, g-g), the data centred in the plot area.
  function equalAxes(chart, b, pad = 0.04) {
    const apply = () => {
      const a = chart.chartArea;
      if (!a || !isFinite(b.xmin)) return;
      const w = a.right - a.left, h = a.bottom - a.top;
      const perPx = Math.max((b.xmax - b.xmin) / w, (b.ymax - b.ymin) / h, 1e-9) * (1 + 2 * pad);
      const cx = (b.xmin + b.xmax) / 2, cy = (b.ymin + b.ymax) / 2;
      Object.assign(chart.options.scales.x, {min: cx - perPx * w / 2, max: cx + perPx * w / 2});
      Object.assign(chart.options.scales.y, {min: cy - perPx * h / 2, max: cy + perPx * h / 2});
      chart.options.scales.x.ticks.includeBounds = false;
      chart.options.scales.y.ticks.includeBounds = false;
      chart.update('none');
    };
    apply();
    apply();  // the tick labels' widths change the plot area once
    chart.options.onResize = () => requestAnimationFrame(() => { apply(); apply(); });
  }

  // A fixed width of the y axis so stacked panels share their x positions.
  const fixedWidth = (px) => ({afterFit: (scale) => { scale.width = px; }});

  // ---------------------------------------------------------------- the track
  function trackDatasets(track, legend) {
    if (!track) return [];
    // the surface: one polygon, the left edge forward and the right edge back (a ring)
    const surface = points(track.left.x.concat(track.right.x.slice().reverse()),
                           track.left.y.concat(track.right.y.slice().reverse()));
    const ds = [
      {label: 'track surface', data: surface, showLine: true, fill: 'shape', backgroundColor: SURFACE_COLOUR,
       borderWidth: 0, pointRadius: 0, noLegend: true, noTooltip: true, order: LAYER.surface},
      line('track edge', track.left.x, track.left.y, EDGE_COLOUR,
           {borderWidth: 1.1, noLegend: !legend, noTooltip: true, order: LAYER.edges}),
      line('right edge', track.right.x, track.right.y, EDGE_COLOUR,
           {borderWidth: 1.1, noLegend: true, noTooltip: true, order: LAYER.edges}),
      line('start/finish', [track.right.x[0], track.left.x[0]], [track.right.y[0], track.left.y[0]], '#111',
           {borderWidth: 3, noLegend: !legend, noTooltip: true, order: LAYER.edges}),
    ];
    for (const [tag, c] of Object.entries(track.cones || {})) {
      const style = CONES[tag] || {colour: '#888', label: tag};
      ds.push(dots(style.label, c.x, c.y, style.colour,
                   {pointRadius: 2.4, borderColor: '#333', borderWidth: 0.4, noLegend: !legend, noTooltip: true,
                    order: LAYER.cones}));
    }
    return ds;
  }

  function trackExtent(track, lines) {
    const series = lines.slice();
    if (track) series.push(track.left, track.right);
    return extent(series);
  }

  function speedLine(label, xs, ys, vs, vmax, width) {
    return {
      label, data: points(xs, ys), showLine: true, pointRadius: 0, pointHitRadius: 3, borderWidth: width || 2.6,
      pointStyle: 'line', borderColor: ramp(0.5), backgroundColor: ramp(0.5), fill: false, noLegend: true, order: LAYER.lines,
      segment: {borderColor: (c) => ramp((vs[c.p0DataIndex] + vs[c.p1DataIndex]) / 2 / vmax)},
    };
  }

  function colourBar(parent, vmax, title) {
    const stops = [];
    for (let i = 0; i <= 20; i++) stops.push(ramp(i / 20));
    const bar = el('div', {class: 'ramp', style: `background:linear-gradient(to right, ${stops.join(',')})`});
    const step = vmax > 30 ? 10 : 5;
    for (let v = 0; v <= vmax + 1e-9; v += step) bar.append(el('span', {class: 'tick', style: `left:${100 * v / vmax}%`}, fmt(v, 0)));
    parent.append(el('div', {class: 'colourbar'}, el('span', {}, title), bar));
  }

  // ---------------------------------------------------------------- runs: figures
  const TRACK = DATA.track;
  const LENGTH = TRACK ? TRACK.length_m : null;
  const TRO = DATA.tro_lines || [];
  const STACKS = DATA.stacks || [];
  const bestTrace = (st) => st.traces.find((t) => t.lap === st.best_lap) || st.traces.reduce(
      (a, b) => (b.s_m.length > a.s_m.length ? b : a), st.traces[0]);
  // the paper's stack tracks the full stack's line when it plans alike (compare draws that line once)
  const troFor = (name) => TRO.find((t) => t.stack === name) ||
      (name === 'full' ? TRO.find((t) => !t.stack) : name === 'paper' ? troFor('full') : null);
  const troStyle = (t) => (t.label === 'TRO' ? {} : {borderDash: [7, 4]});

  function lapTime(st, lap) {
    const l = st.laps.find((x) => x.lap === lap);
    return l ? l.time_s : null;
  }

  function bestLapText(st) {
    const t = lapTime(st, st.best_lap);
    return t === null ? 'no complete lap' : `lap ${st.best_lap}, ${fmt(t)} s`;
  }

  function summaryTable() {
    const s = section('summary', 'Summary',
                      'Lap 1 starts from standstill; best and mean lap are over the flying laps (2 and later); ' +
                      '"vs. TRO" compares the best lap with the TRO lap time of the line the stack tracks; ' +
                      '"beyond edge" is how far the car\'s body went past a track edge; take-overs count the ' +
                      'safety layer\'s interventions; cones hit and off-courses are judged on the world\'s ' +
                      'cones (the rules\' scoring: a cone the body touches, all four wheels outside), the scored ' +
                      'lap adds their penalties.');
    const rows = [];
    for (const t of TRO) {
      rows.push([{node: el('span', {}, swatch(TRO_COLOUR), t.label)}, 'planned offline', '-', fmt(t.lap_time_s), '-',
                 '-', '-', '-', '-', '-', '-', '-', '-']);
    }
    for (const st of STACKS) {
      const sm = st.summary;
      const mpc = sm.mpc || {};
      const tro = sm.tro_lap_time_s;
      const ok = sm.completed && !sm.left_track;
      const status = ok ? 'completed' : (sm.failure || (sm.left_track ? 'left the track' : 'not completed'));
      const gap = sm.best_lap_s > 0 && tro > 0 ? percent(sm.best_lap_s / tro - 1) : '-';
      rows.push([{node: el('span', {}, swatch(stackColour(st.name)), stackLabel(st.name))},
                 {text: status, cls: ok ? 'wrap' : 'wrap bad'}, String(st.laps.length),
                 sm.best_lap_s > 0 ? fmt(sm.best_lap_s) : '-', sm.mean_lap_s > 0 ? fmt(sm.mean_lap_s) : '-',
                 gap, fmt(sm.max_abs_n_excess_m, 3),
                 `${fmt(mpc.median_ms)} / ${fmt(mpc.p99_ms)} / ${fmt(mpc.max_ms)}`, String(mpc.failures ?? '-'),
                 String((sm.emergency || {}).activations ?? '-'),
                 sm.scoring && sm.scoring.cones_scored ? String(sm.scoring.cones_hit) : '-',
                 sm.scoring ? String(sm.scoring.off_courses) : '-',
                 sm.scoring && sm.scoring.best_scored_lap_s > 0 ? fmt(sm.scoring.best_scored_lap_s) : '-']);
    }
    table(s, ['', 'status', 'laps', 'best lap [s]', 'mean lap [s]', 'vs. TRO', 'beyond edge [m]',
              'MPC median / p99 / max [ms]', 'MPC failures', 'take-overs', 'cones hit', 'off-courses',
              'best scored lap [s]'], rows);
  }

  function speedFigure() {
    const stacks = STACKS.filter((st) => st.traces.length);
    if (!stacks.length && !TRO.length) return;
    const s = section('fig-speed', 'Speed along the track',
                      'Longitudinal speed v_x against the distance s along the centre line: the TRO lines ' +
                      '(dashed: without torque vectoring, the line the baseline tracks) and the best lap of each stack.');
    const ds = TRO.map((t) => line(`${t.label} (${fmt(t.lap_time_s)} s)`, t.s_m, t.vx_mps, TRO_COLOUR,
                                   Object.assign({borderWidth: 1.5}, troStyle(t))));
    for (const st of stacks) {
      const b = bestTrace(st);
      ds.push(line(`${stackLabel(st.name)} (${bestLapText(st)})`, b.s_m, b.vx_mps, stackColour(st.name),
                   {borderWidth: 1.8}));
    }
    plot('fig-speed', canvasIn(s), ds, {x: 's [m]', y: 'v_x [m/s]', hoverAxis: 'x',
                                        xScale: LENGTH ? {min: 0, max: Math.ceil(LENGTH)} : {}, yScale: {min: 0}});
  }

  function mapFigure() {
    const panels = [];
    for (const t of TRO) panels.push({title: `${t.label}: planned (${fmt(t.lap_time_s)} s)`, x: t.x_m, y: t.y_m, v: t.vx_mps});
    for (const st of STACKS) {
      const contacts = (st.summary.scoring || {}).contacts || [];
      if (st.line) panels.push({title: `${stackLabel(st.name)}: driven, ${bestLapText(st)}` +
                                       (contacts.length ? `, ${contacts.length} cone(s) hit` : ''),
                                x: st.line.x_m, y: st.line.y_m, v: st.line.vx_mps, contacts});
    }
    if (!panels.length) return;
    const s = section('fig-map', 'Racing lines',
                      'The planned TRO lines and the best lap each stack drove, coloured by speed, between the ' +
                      'track edges' + (TRACK && Object.keys(TRACK.cones).length ? ' and cones' : '') +
                      '; the black bar marks the start/finish line.');
    const grid = el('div', {class: 'grid maps'});
    s.append(grid);
    let vmax = 0;
    for (const p of panels) for (const v of p.v) if (v !== null) vmax = Math.max(vmax, v);
    vmax = Math.max(5, Math.ceil(vmax / 5) * 5);
    const b = trackExtent(TRACK, panels.map((p) => ({x: p.x, y: p.y})));
    panels.forEach((p, i) => {
      const ds = trackDatasets(TRACK, true);
      ds.push(speedLine(p.title, p.x, p.y, p.v, vmax, 3.2));
      if (p.contacts && p.contacts.length)  // the cones the body touched, any lap
        ds.push(dots('cones hit', p.contacts.map((c) => c.cone_m[0]), p.contacts.map((c) => c.cone_m[1]), '#d00000',
                     {pointRadius: 6, pointStyle: 'crossRot', borderColor: '#d00000', borderWidth: 2.2,
                      order: LAYER.cars}));
      plot(`fig-map-${i}`, canvasIn(grid), ds, {x: 'x [m]', y: 'y [m]', title: p.title, equal: b, tooltip: false});
    });
    colourBar(s, vmax, 'speed v_x [m/s]');
  }

  function dynamicsFigure() {
    const stacks = STACKS.filter((st) => st.traces.length);
    if (!stacks.length) return;
    const s = section('fig-dynamics', 'Dynamics of the best lap',
                      'Speed, steering angle, torque-vectoring yaw moment M_tv and the sum of the four wheel torques ' +
                      'against s: the best lap in colour, every other lap in grey behind it, the TRO plan dashed.');
    const controls = el('div', {class: 'controls'}, el('label', {for: 'dynamics-stack'}, 'stack'));
    const pick = el('select', {id: 'dynamics-stack'});
    for (const st of stacks) pick.append(el('option', {value: st.name}, stackLabel(st.name)));
    controls.append(pick);
    s.append(controls);
    const panels = [
      {key: 'vx_mps', y: 'v_x [m/s]'},
      {key: 'delta_deg', y: 'steering δ [deg]'},
      {key: 'mtv_nm', y: 'M_tv [N m]'},
      {key: 'torque_nm', y: 'wheel torque sum [N m]'},
    ];
    const charts = panels.map((p, i) => {
      const last = i === panels.length - 1;
      return plot(`fig-dynamics-${p.key}`, canvasIn(s, 'panel' + (last ? ' last' : '')), [], {
        x: last ? 's [m]' : '', y: p.y, legend: i === 0, hoverAxis: 'x',
        xScale: Object.assign(LENGTH ? {min: 0, max: Math.ceil(LENGTH)} : {}, last ? {} : {ticks: {display: false}}),
        yScale: fixedWidth(78),
      });
    });
    const show = (name) => {
      const st = stacks.find((x) => x.name === name);
      const tro = troFor(name);
      const best = bestTrace(st);
      panels.forEach((p, i) => {
        const ds = [];
        let first = true;
        for (const t of st.traces) {
          if (t === best) continue;
          ds.push(line(first ? 'other laps' : `lap ${t.lap}`, t.s_m, t[p.key], 'rgba(100, 100, 100, 0.32)',
                       {borderWidth: 1, noLegend: !first}));
          first = false;
        }
        if (tro && tro[p.key]) ds.push(line(tro.label, tro.s_m, tro[p.key], TRO_COLOUR, {borderDash: [6, 3], borderWidth: 1.3}));
        ds.push(line(`${stackLabel(name)}, ${bestLapText(st)}`, best.s_m, best[p.key], stackColour(name), {borderWidth: 1.8}));
        charts[i].data.datasets = ds;
        charts[i].update('none');
      });
    };
    pick.addEventListener('change', () => show(pick.value));
    show(stacks[0].name);
  }

  function circle(r) {
    const xs = [], ys = [];
    for (let i = 0; i <= 120; i++) { xs.push(r * Math.cos(2 * Math.PI * i / 120)); ys.push(r * Math.sin(2 * Math.PI * i / 120)); }
    return {x: xs, y: ys};
  }

  function ggFigure() {
    const stacks = STACKS.filter((st) => st.gg && st.gg.ax_mps2.length);
    if (!stacks.length) return;
    const friction = (stacks.find((st) => st.friction) || {}).friction;
    const s = section('fig-gg', 'g-g diagram',
                      'Longitudinal against lateral acceleration of the car (above 3 m/s, 20 Hz samples of every lap)' +
                      (friction ? ', with the peak friction of the plant\'s tyres at two speeds (downforce raises ' +
                                  'the limit with speed).' : '.'));
    const ds = [];
    const series = [];
    for (const st of stacks) {
      ds.push(dots(stackLabel(st.name), st.gg.ay_mps2, st.gg.ax_mps2, rgba(stackColour(st.name), 0.3),
                   {pointRadius: 1.5, legendColour: stackColour(st.name)}));
      series.push({x: st.gg.ay_mps2, y: st.gg.ax_mps2});
    }
    if (friction) {
      friction.v_mps.forEach((v, i) => {
        const c = circle(friction.a_mps2[i]);
        series.push(c);
        ds.push(line(`friction limit at ${fmt(v, 0)} m/s (${fmt(friction.a_mps2[i], 1)} m/s²)`, c.x, c.y, '#222',
                     {borderWidth: 1.3, borderDash: i === 0 ? [2, 3] : [8, 4], noTooltip: true}));
      });
    }
    const b = extent(series);
    const r = Math.max(Math.abs(b.xmin), Math.abs(b.xmax), Math.abs(b.ymin), Math.abs(b.ymax));
    const box = el('div', {style: 'max-width: 760px'});
    s.append(box);
    plot('fig-gg', canvasIn(box, 'tall'), ds, {x: 'lateral acceleration a_y [m/s²]', y: 'longitudinal acceleration a_x [m/s²]',
                                               equal: {xmin: -r, xmax: r, ymin: -r, ymax: r}});
  }

  function boxStats(values) {
    const v = values.filter((x) => x !== null && isFinite(x)).sort((a, b) => a - b);
    if (!v.length) return null;
    const q = (p) => {
      const k = (v.length - 1) * p, lo = Math.floor(k), hi = Math.ceil(k);
      return v[lo] + (v[hi] - v[lo]) * (k - lo);
    };
    return {min: v[0], q1: q(0.25), median: q(0.5), q3: q(0.75), max: v[v.length - 1], mean: v.reduce((a, b) => a + b, 0) / v.length, n: v.length};
  }

  // Box plots with the samples jittered beside them and a reference mark per group.
  function boxChart(id, canvas, groups, o) {
    const ds = [];
    const w = 0.22;
    groups.forEach((g, i) => {
      const st = boxStats(g.values);
      if (!st) return;
      const P = (x, y) => ({x, y});
      const gap = P(NaN, NaN);
      const outline = [P(i - w, st.q1), P(i + w, st.q1), P(i + w, st.q3), P(i - w, st.q3), P(i - w, st.q1), gap,
                       P(i - w, st.median), P(i + w, st.median), gap, P(i, st.q3), P(i, st.max), gap,
                       P(i, st.q1), P(i, st.min), gap, P(i - w / 2, st.max), P(i + w / 2, st.max), gap,
                       P(i - w / 2, st.min), P(i + w / 2, st.min)];
      ds.push({label: `${g.label} (n = ${st.n}, median ${fmt(st.median)} s)`, data: outline, showLine: true,
               spanGaps: false, pointRadius: 0, borderColor: g.colour, backgroundColor: rgba(g.colour, 0.12),
               borderWidth: 1.6, pointStyle: 'rect', noTooltip: true});
      const jitter = g.values.map((_, k) => i + 0.32 + (((k * 0.61803) % 1) - 0.5) * 0.14);
      ds.push(dots(`${g.label} samples`, jitter, g.values, rgba(g.colour, 0.75),
                   {pointRadius: 3, noLegend: true, sample: g.label}));
      if (g.reference !== undefined && g.reference !== null) {
        ds.push(line(g.referenceLabel, [i - 0.42, i + 0.42], [g.reference, g.reference], TRO_COLOUR,
                     {borderDash: [6, 3], borderWidth: 1.6, noLegend: i > 0, noTooltip: true}));
      }
    });
    return plot(id, canvas, ds, {
      x: o.x, y: o.y, legend: true, title: o.title,
      xScale: {min: -0.6, max: groups.length - 0.4, grid: {display: false},
               afterBuildTicks: (scale) => { scale.ticks = groups.map((_, k) => ({value: k})); },
               ticks: {callback: (v) => (groups[v] ? groups[v].label : '')}},
      yScale: Object.assign({grace: '8%'}, o.yScale),
      tooltipLabel: (c) => `${c.dataset.sample || c.dataset.label}: ${fmt(c.parsed.y)} s`,
    });
  }

  function lapsFigure() {
    const stacks = STACKS.filter((st) => st.laps.length);
    if (!stacks.length) return;
    const s = section('fig-laps', 'Lap times',
                      'Each lap of each stack (lap 1 from standstill) and the spread of the flying laps; the dashed ' +
                      'green lines are the TRO lap times.');
    const grid = el('div', {class: 'grid'});
    s.append(grid);
    const n = Math.max(...stacks.map((st) => st.laps.length));
    const ds = [];
    for (const st of stacks) {
      ds.push(line(stackLabel(st.name), st.laps.map((l) => l.lap), st.laps.map((l) => l.time_s), stackColour(st.name),
                   {pointRadius: 4, pointHoverRadius: 6, pointStyle: 'circle', borderWidth: 1.6}));
    }
    for (const t of TRO) {
      ds.push(line(`${t.label} (${fmt(t.lap_time_s)} s)`, [0.5, n + 0.5], [t.lap_time_s, t.lap_time_s], TRO_COLOUR,
                   Object.assign({borderWidth: 1.3, noTooltip: true}, t.label === 'TRO' ? {borderDash: [3, 3]} : {borderDash: [9, 4]})));
    }
    plot('fig-laps-per-lap', canvasIn(grid), ds, {
      x: 'lap', y: 'lap time [s]', title: 'Lap time per lap',
      xScale: {min: 0.5, max: n + 0.5, grid: {display: false},
               afterBuildTicks: (scale) => { scale.ticks = Array.from({length: n}, (_, k) => ({value: k + 1})); }},
      tooltipLabel: (c) => `${c.dataset.label}: lap ${c.parsed.x}, ${fmt(c.parsed.y)} s`,
    });
    const groups = stacks.map((st) => {
      const flying = st.laps.filter((l) => l.lap >= 2).map((l) => l.time_s);
      const tro = troFor(st.name);
      return {label: stackLabel(st.name), colour: stackColour(st.name),
              values: flying.length ? flying : st.laps.map((l) => l.time_s),
              reference: tro ? tro.lap_time_s : st.summary.tro_lap_time_s, referenceLabel: 'TRO lap time of the stack\'s line'};
    });
    boxChart('fig-laps-spread', canvasIn(grid), groups, {y: 'lap time [s]', title: 'Spread of the flying laps'});
  }

  function mpcFigure() {
    const stacks = STACKS.filter((st) => st.mpc && st.mpc.steps > 0);
    if (!stacks.length) return;
    const period = stacks[0].mpc.period_ms;
    const notes = stacks.map((st) => `${stackLabel(st.name)}: ${st.mpc.steps} steps, ${st.mpc.over_budget} over the budget, ` +
                                     `${st.mpc.failures} failed`).join('; ');
    const s = section('fig-mpc', 'MPC-Curv step times',
                      `Measured wall time of each MPC-Curv solve against its real-time budget, the ${fmt(period, 0)} ms ` +
                      `period of the ${fmt(1000 / period, 0)} Hz loop (${notes}). Machine dependent.`);
    const grid = el('div', {class: 'grid'});
    s.append(grid);
    let tmax = 0, ymax = 0;
    const trace = [];
    for (const st of stacks) {
      const m = st.mpc;
      tmax = Math.max(tmax, m.t_s[m.t_s.length - 1] + m.bin_s);
      ymax = Math.max(ymax, ...m.max_ms);
      trace.push(line(`${stackLabel(st.name)} (slowest step per ${fmt(m.bin_s, 2)} s)`, m.t_s, m.max_ms,
                      stackColour(st.name), {borderWidth: 1.1, pointRadius: 1.2, pointStyle: 'circle'}));
    }
    trace.push(line(`budget ${fmt(period, 0)} ms`, [0, tmax], [period, period], '#111',
                    {borderDash: [8, 4], borderWidth: 1.5, noTooltip: true}));
    plot('fig-mpc-trace', canvasIn(grid), trace, {
      x: 't [s]', y: 'solve time [ms]', title: 'Step time over the run', hoverAxis: 'x',
      xScale: {min: 0, max: Math.ceil(tmax)}, yScale: {min: 0, max: 5 * Math.ceil(Math.max(ymax, period) * 1.1 / 5)},
    });
    const hist = [];
    let hmax = 0, xmax = period * 1.2;
    for (const st of stacks) {
      const h = st.mpc.histogram;
      const total = h.counts.reduce((a, b) => a + b, 0) || 1;
      const xs = [], ys = [];
      h.counts.forEach((c, i) => { xs.push(i * h.width_ms); ys.push(100 * c / total); if (c) xmax = Math.max(xmax, (i + 1) * h.width_ms); });
      xs.push(h.counts.length * h.width_ms);
      ys.push(0);
      hmax = Math.max(hmax, ...ys);
      hist.push(line(stackLabel(st.name), xs, ys, stackColour(st.name),
                     {stepped: 'after', fill: 'origin', backgroundColor: rgba(stackColour(st.name), 0.15), borderWidth: 1.4}));
    }
    hist.push(line(`budget ${fmt(period, 0)} ms`, [period, period], [0, hmax * 1.1], '#111',
                   {borderDash: [8, 4], borderWidth: 1.5, noTooltip: true}));
    plot('fig-mpc-histogram', canvasIn(grid), hist, {
      x: 'solve time [ms]', y: 'share of steps [%]', title: 'Distribution of the step times', hoverAxis: 'x',
      xScale: {min: 0, max: 5 * Math.ceil(xmax / 5)}, yScale: {min: 0},
      tooltipLabel: (c) => `${c.dataset.label}: from ${fmt(c.parsed.x, 1)} ms, ${fmt(c.parsed.y, 1)} %`,
    });
  }

  // ---------------------------------------------------------------- the replay
  function replayFigure() {
    const stacks = STACKS.filter((st) => st.replay && st.replay.t_s.length > 1);
    if (!stacks.length) return;
    const s = section('fig-replay', 'Replay',
                      'The cars on the track over time (both start together from standstill), with the last three ' +
                      'seconds of their path, their speed and their inputs.');
    const button = el('button', {id: 'replay-play', type: 'button'}, '▶ play');
    const slider = el('input', {id: 'replay-time', type: 'range', min: '0', step: '0.05', value: '0'});
    const clock = el('span', {id: 'replay-clock', style: 'min-width: 150px; font-variant-numeric: tabular-nums'});
    const speed = el('select', {id: 'replay-speed'});
    for (const f of [0.25, 0.5, 1, 2, 4, 8]) speed.append(el('option', f === 1 ? {value: f, selected: 'selected'} : {value: f}, `${f}×`));
    const follow = el('input', {id: 'replay-follow', type: 'checkbox'});
    s.append(el('div', {class: 'controls'}, button, slider, clock, el('label', {for: 'replay-speed'}, 'speed'), speed,
                el('label', {}, follow, ' follow the lead car')));
    const layout = el('div', {class: 'replay'});
    s.append(layout);
    const canvas = canvasIn(layout);
    const panel = el('div', {class: 'telemetry'});
    layout.append(panel);

    const tEnd = Math.max(...stacks.map((st) => st.replay.t_s[st.replay.t_s.length - 1]));
    slider.max = String(tEnd);
    const cars = stacks.map((st) => {
      const r = st.replay;
      const peak = (key) => Math.max(1e-6, ...r[key].map((v) => Math.abs(v || 0)));
      return {st, r, pts: points(r.x_m, r.y_m), colour: stackColour(st.name),
              peak: {vx: peak('vx_mps'), delta: peak('delta_deg'), torque: peak('torque_nm'), mtv: peak('mtv_nm')}};
    });

    const ds = trackDatasets(TRACK, false);
    const tro = troFor('full') || TRO[0];
    if (tro) {
      ds.push(line(`${tro.label} line`, tro.x_m, tro.y_m, TRO_COLOUR,
                   {borderWidth: 1.2, borderDash: [5, 3], noTooltip: true, order: LAYER.lines}));
    }
    const trailIndex = [], carIndex = [];
    for (const c of cars) {
      trailIndex.push(ds.length);
      ds.push({label: `${stackLabel(c.st.name)} path`, data: [], showLine: true, pointRadius: 0, borderWidth: 2.6,
               borderColor: rgba(c.colour, 0.8), noLegend: true, noTooltip: true, order: LAYER.lines});
      carIndex.push(ds.length);
      ds.push({label: stackLabel(c.st.name), data: [{x: c.r.x_m[0], y: c.r.y_m[0]}], showLine: false,
               pointStyle: 'triangle', pointRadius: 9, pointHoverRadius: 9, pointRotation: 0,
               backgroundColor: c.colour, borderColor: '#fff', borderWidth: 1.5, order: LAYER.cars});
    }
    const b = trackExtent(TRACK, cars.map((c) => ({x: c.r.x_m, y: c.r.y_m})));
    const chart = plot('fig-replay', canvas, ds, {x: 'x [m]', y: 'y [m]', equal: b, tooltip: false});

    // telemetry read-outs, one block per car
    const bar = (colour) => {
      const fill = el('div', {class: 'fill', style: `background:${colour}`});
      return {node: el('div', {class: 'bar'}, el('div', {class: 'zero'}), fill), fill};
    };
    for (const c of cars) {
      c.head = el('span', {});
      c.flag = el('span', {class: 'flag'});
      panel.append(el('h3', {}, swatch(c.colour), stackLabel(c.st.name), ' ', c.head, ' ', c.flag));
      c.rows = {};
      for (const [key, name] of [['vx', 'speed v_x'], ['delta', 'steering δ'], ['torque', 'torque sum'], ['mtv', 'M_tv']]) {
        const bb = bar(c.colour);
        const value = el('span', {class: 'value'});
        panel.append(el('div', {class: 'row'}, el('span', {class: 'name'}, name), bb.node, value));
        c.rows[key] = {fill: bb.fill, value};
      }
    }
    const setBar = (row, v, peak, text) => {
      const w = Math.min(50, 50 * Math.abs(v) / peak);
      row.fill.style.left = `${v >= 0 ? 50 : 50 - w}%`;
      row.fill.style.width = `${w}%`;
      row.value.textContent = text;
    };

    function sample(c, t) {
      const ts = c.r.t_s;
      const n = ts.length;
      if (t <= ts[0]) return {i: 0, f: 0, ended: false};
      if (t >= ts[n - 1]) return {i: n - 2, f: 1, ended: t > ts[n - 1]};
      let lo = 0, hi = n - 1;
      while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (ts[mid] <= t) lo = mid; else hi = mid; }
      return {i: lo, f: (t - ts[lo]) / (ts[hi] - ts[lo]), ended: false};
    }
    const lerp = (a, i, f) => (a[i] === null || a[i + 1] === null ? a[i] : a[i] + (a[i + 1] - a[i]) * f);
    function heading(a, i, f) {
      const d = ((a[i + 1] - a[i] + 540) % 360) - 180;
      return a[i] + d * f;
    }

    let t = 0, playing = false, last = null;
    function render() {
      let lead = null;
      cars.forEach((c, k) => {
        const {i, f, ended} = sample(c, t);
        const x = lerp(c.r.x_m, i, f), y = lerp(c.r.y_m, i, f);
        const car = chart.data.datasets[carIndex[k]];
        car.data = [{x, y}];
        car.pointRotation = 90 - heading(c.r.psi_deg, i, f);
        let j = i;
        while (j > 0 && c.r.t_s[j] > t - 3) j--;
        const trail = c.pts.slice(j, i + 1);
        trail.push({x, y});
        chart.data.datasets[trailIndex[k]].data = trail;
        const vx = lerp(c.r.vx_mps, i, f), delta = lerp(c.r.delta_deg, i, f);
        const torque = lerp(c.r.torque_nm, i, f), mtv = lerp(c.r.mtv_nm, i, f);
        c.head.textContent = `lap ${c.r.lap[i + (f > 0.5 ? 1 : 0)]}`;
        c.flag.textContent = ended ? 'run ended' : (c.r.emergency[i] ? 'safety layer' : '');
        setBar(c.rows.vx, vx, c.peak.vx, `${fmt(vx, 1)} m/s`);
        setBar(c.rows.delta, delta, c.peak.delta, `${fmt(delta, 1)}°`);
        setBar(c.rows.torque, torque, c.peak.torque, `${fmt(torque, 0)} N m`);
        setBar(c.rows.mtv, mtv, c.peak.mtv, `${fmt(mtv, 0)} N m`);
        if (!ended && (!lead || c.r.lap[i] > lead.lap)) lead = {x, y, lap: c.r.lap[i]};
        if (!lead) lead = {x, y, lap: c.r.lap[i]};
      });
      if (follow.checked && lead) {
        const half = 30;
        const a = chart.chartArea;
        const aspect = a ? (a.bottom - a.top) / (a.right - a.left) : 0.7;
        Object.assign(chart.options.scales.x, {min: lead.x - half, max: lead.x + half});
        Object.assign(chart.options.scales.y, {min: lead.y - half * aspect, max: lead.y + half * aspect});
      }
      chart.update('none');
      slider.value = String(t);
      clock.textContent = `t = ${fmt(t, 2)} s / ${fmt(tEnd, 2)} s`;
    }
    // a timer, not requestAnimationFrame: it also runs in a headless browser's virtual time
    const FRAME_MS = 20;
    function frame() {
      if (!playing) return;
      const now = performance.now();
      if (last !== null) t = Math.min(tEnd, t + (now - last) / 1000 * Number(speed.value));
      last = now;
      render();
      if (t >= tEnd) pause();
      else setTimeout(frame, FRAME_MS);
    }
    function play() {
      if (t >= tEnd) t = 0;
      playing = true;
      last = null;
      button.textContent = '❚❚ pause';
      frame();
    }
    function pause() {
      playing = false;
      button.textContent = '▶ play';
    }
    button.addEventListener('click', () => (playing ? pause() : play()));
    slider.addEventListener('input', () => { t = Number(slider.value); render(); });
    follow.addEventListener('change', () => {
      if (!follow.checked) equalAxes(chart, b);
      render();
    });
    const start = /[?&]t=([0-9.]+)/.exec(location.search);
    if (start) t = Math.min(tEnd, Number(start[1]));
    render();
    player = {chart, play, pause, time: () => t, end: () => tEnd,
              seek: (to) => { t = Math.max(0, Math.min(tEnd, to)); render(); },
              car: (k) => chart.data.datasets[carIndex[k]].data[0]};
  }

  // ---------------------------------------------------------------- a study
  function studyPage(study) {
    const rank = (n) => (STACK_ORDER.includes(n) ? STACK_ORDER.indexOf(n) : STACK_ORDER.length);
    const names = Object.keys(study.stacks).slice().sort((a, b) => rank(a) - rank(b));
    const st = study.settings;
    document.getElementById('subtitle').textContent =
        `${st.runs} cars with perturbed plants, ${st.laps} laps each, seed ${st.seed}, sensor noise ` +
        `${st.noise === true ? 'on' : st.noise === false ? 'off' : st.noise}`;
    const s = section('summary', 'Summary',
                      'A run is completed when it drove every lap and never left the track; best laps are over the ' +
                      'flying laps of the completed runs; cones hit and off-courses are summed over all runs, a ' +
                      'clean run completed without either, the scored lap adds the rules\' penalties.');
    table(s, ['stack', 'runs', 'completed', 'completion rate', 'best lap mean [s]', 'std [s]', 'TRO [s]', 'gap to TRO',
              'cones hit', 'off-courses', 'clean runs', 'best scored lap mean [s]'],
          names.map((n) => {
            const x = study.stacks[n];
            const known = (v) => (v === null || v === undefined ? '-' : String(v));
            return [{node: el('span', {}, swatch(stackColour(n)), stackLabel(n))}, String(x.runs), String(x.completed_runs),
                    `${fmt(100 * x.completion_rate, 0)} %`, x.completed_runs ? fmt(x.best_lap_mean_s) : '-',
                    x.completed_runs > 1 ? fmt(x.best_lap_std_s) : '-', fmt(x.tro_lap_time_s),
                    x.completed_runs ? percent(x.best_lap_mean_s / x.tro_lap_time_s - 1) : '-',
                    known(x.cones_hit), known(x.off_courses), known(x.clean_runs),
                    x.best_scored_lap_mean_s ? fmt(x.best_scored_lap_mean_s) : '-'];
          }));

    if (study.ladder && study.ladder.rungs) {
      const ref = study.ladder.reference;
      const iv = (m, scale, digits, unit) => (m ? `${fmt(scale * m.mean, digits)} [${fmt(scale * m.low, digits)}, ` +
                                                   `${fmt(scale * m.high, digits)}]${unit}` : '-');
      const l = section('ladder', 'The ladder',
                        `Each stack against ${stackLabel(ref)} on the same cars: the completion difference over every ` +
                        'car, the best-lap difference over the cars both completed (negative: faster), and the share of ' +
                        `${stackLabel(ref)}'s gap to the stack's own TRO lap it closes; each a paired mean with its 95 % ` +
                        'interval. The paper\'s claim is its full stack against its baseline; codrive\'s aids are the ' +
                        'full stack against the paper\'s.');
      table(l, ['stack', 'completed', 'best lap mean [s]', 'mean lap mean [s]', `completion vs ${ref} [%]`,
                `best lap vs ${ref} [s]`, 'cars', 'gap closed [%]', 'vs the rung below [s]'],
            study.ladder.rungs.map((r) => {
              const v = r.vs_reference, p = r.vs_previous;
              return [{node: el('span', {}, swatch(stackColour(r.stack)), stackLabel(r.stack))},
                      `${r.completed_runs} of ${r.runs}`, fmt(r.best_lap_mean_s, 3), fmt(r.mean_lap_mean_s, 3),
                      v ? iv(v.completion_diff_1, 100, 0, '') : '-', v ? iv(v.best_lap_diff_s, 1, 3, '') : '-',
                      v ? String(v.both_completed) : '-', v ? iv(v.gap_share_closed_1, 100, 0, '') : '-',
                      p ? `${iv(p.best_lap_diff_s, 1, 3, '')} vs ${stackLabel(p.stack)}` : '-'];
            }));
    }

    const f = section('fig-study', 'Completion and lap-time spread',
                      'The share of runs each stack completed, and the best laps of its completed runs (one point a ' +
                      'car) against the TRO lap time of its line.');
    const grid = el('div', {class: 'grid'});
    f.append(grid);
    const rate = names.map((n) => 100 * study.stacks[n].completion_rate);
    const chart = new Chart(canvasIn(grid), {
      type: 'bar',
      data: {labels: names.map((n) => `${stackLabel(n)} (${study.stacks[n].completed_runs} of ${study.stacks[n].runs})`),
             datasets: [{label: 'completed runs', data: rate, backgroundColor: names.map((n) => rgba(stackColour(n), 0.8)),
                         borderColor: names.map(stackColour), borderWidth: 1, maxBarThickness: 90}]},
      options: {
        scales: {y: axis('completed runs [%]', {min: 0, max: 100}), x: {grid: {display: false}}},
        plugins: {legend: {display: false},
                  title: {display: true, text: 'Completion rate', align: 'start', font: {size: 13, weight: '600'}},
                  tooltip: {callbacks: {label: (c) => `${fmt(c.parsed.y, 0)} % completed`}}},
      },
    });
    figures.push({id: 'fig-study-completion', chart});
    const groups = names.map((n) => ({
      label: stackLabel(n), colour: stackColour(n),
      values: study.runs.filter((r) => r.stack === n && r.completed).map((r) => r.best_lap_s),
      reference: study.stacks[n].tro_lap_time_s, referenceLabel: 'TRO lap time of the stack\'s line',
    }));
    boxChart('fig-study-spread', canvasIn(grid), groups, {y: 'best lap [s]', title: 'Best lap of the completed runs'});

    if (names.includes('full') && names.includes('baseline')) {
      const pairs = [];
      for (const r of study.runs) {
        if (r.stack !== 'full' || !r.completed) continue;
        const b = study.runs.find((x) => x.stack === 'baseline' && x.id === r.id && x.completed);
        if (b) pairs.push({id: r.id, full: r.best_lap_s, base: b.best_lap_s});
      }
      if (pairs.length) {
        const p = section('fig-study-paired', 'The same car with both stacks',
                          'Best lap of the full stack against the baseline\'s on each car both completed; below the ' +
                          'diagonal the full stack is faster.');
        const lo = Math.floor(Math.min(...pairs.map((q) => Math.min(q.full, q.base))) - 0.5);
        const hi = Math.ceil(Math.max(...pairs.map((q) => Math.max(q.full, q.base))) + 0.5);
        const box = el('div', {style: 'max-width: 640px'});
        p.append(box);
        plot('fig-study-paired', canvasIn(box, 'tall'), [
          dots('cars', pairs.map((q) => q.base), pairs.map((q) => q.full), rgba(stackColour('full'), 0.8), {pointRadius: 4}),
          line('equal lap times', [lo, hi], [lo, hi], '#777', {borderDash: [6, 4], borderWidth: 1.2, noTooltip: true}),
        ], {x: 'baseline best lap [s]', y: 'full stack best lap [s]', equal: {xmin: lo, xmax: hi, ymin: lo, ymax: hi},
            tooltipLabel: (c) => `car ${pairs[c.dataIndex].id}: baseline ${fmt(c.parsed.x)} s, full ${fmt(c.parsed.y)} s`});
      }
    }

    const failed = study.runs.filter((r) => !r.completed);
    const t = section('runs', 'Runs that did not complete', failed.length ? '' : 'Every run completed.');
    if (failed.length) {
      table(t, ['car', 'stack', 'laps', 'left the track', 'safety take-overs', 'MPC failures', 'why it stopped'],
            failed.map((r) => [String(r.id), {text: stackLabel(r.stack), cls: 'wrap'}, String(r.laps_completed),
                               r.left_track ? 'yes' : 'no', String(r.emergency_activations ?? '-'),
                               String(r.mpc_failures ?? '-'),
                               {text: r.failure || (r.left_track ? 'left the track' : '-'), cls: 'wrap bad'}]));
    }
  }

  // ---------------------------------------------------------------- self-check (?selftest)
  // Counts the coloured pixels in a chart's plot area: data drawn, not only axes and grid.
  function colouredPixels(chart) {
    const a = chart.chartArea;
    if (!a) return 0;
    const r = chart.currentDevicePixelRatio || 1;
    const w = Math.floor((a.right - a.left) * r), h = Math.floor((a.bottom - a.top) * r);
    if (w <= 0 || h <= 0) return 0;
    const px = chart.ctx.getImageData(Math.floor(a.left * r), Math.floor(a.top * r), w, h).data;
    let n = 0;
    for (let i = 0; i < px.length; i += 4) {
      const hi = Math.max(px[i], px[i + 1], px[i + 2]), lo = Math.min(px[i], px[i + 1], px[i + 2]);
      if (px[i + 3] > 0 && hi - lo > 60) n++;
    }
    return n;
  }

  function selfCheck() {
    const out = {kind: DATA.kind, figures: [], replay: null, errors: []};
    for (const f of figures) {
      const pts = f.chart.data.datasets.reduce((k, d) => k + d.data.length, 0);
      out.figures.push({id: f.id, points: pts, coloured_px: colouredPixels(f.chart)});
    }
    const finish = () => {
      out.errors = window.codriveErrors.slice();
      const pre = el('pre', {id: 'codrive-selftest', style: 'display:none'});
      pre.textContent = JSON.stringify(out);
      document.body.append(pre);
    };
    if (!player) return finish();
    const start = Object.assign({}, player.car(0));
    player.play();
    setTimeout(() => {
      player.pause();
      const end = player.car(0);
      out.replay = {t_s: player.time(), moved_m: Math.hypot(end.x - start.x, end.y - start.y)};
      // mid-run, the cars with their trails
      player.seek(Math.min(10, player.end()));
      out.replay.seek_t_s = player.time();
      out.replay.coloured_px = colouredPixels(player.chart);
      finish();
    }, 1500);
  }

  // ---------------------------------------------------------------- the page
  document.getElementById('title').textContent = DATA.title;
  if (DATA.kind === 'study') {
    studyPage(DATA.study);
  } else {
    const first = STACKS[0];
    document.getElementById('subtitle').textContent =
        [TRACK ? `track length ${fmt(LENGTH, 1)} m` : '', first && first.summary.delays_s ?
          `latencies: sensors ${fmt(1000 * first.summary.delays_s.sensors, 0)} ms, steering ${fmt(1000 * first.summary.delays_s.steering, 0)} ms, ` +
          `MPC ${fmt(1000 * first.summary.delays_s.mpc_computation, 1)} ms (${first.summary.mpc_delay_mode})` : '']
            .filter((x) => x).join(' · ');
    summaryTable();
    speedFigure();
    mapFigure();
    dynamicsFigure();
    ggFigure();
    lapsFigure();
    mpcFigure();
    replayFigure();
  }
  main.append(el('footer', {}, 'Written by codrive report; figures drawn with Chart.js ', Chart.version, '.'));
  if (/[?&]selftest\b/.test(location.search)) selfCheck();
})();
