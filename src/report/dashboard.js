// The campaign dashboard's script (embedded into dashboard.html by src/report/dashboard.cpp):
// draws every view as inline SVG markup from the JSON blob in #dash-data; no network, no library.
(function () {
  'use strict';
  var D = JSON.parse(document.getElementById('dash-data').textContent);
  var E = D.evals || { n: 0, index: [], phase: [], iteration: [], cost: [], status: [], params: [], failure: {} };
  var N = E.n || 0;
  var P = (D.parameters || []).length;
  var S = { log: false, hover: -1, brush: {}, fx: 0, fy: 1 };
  var PAL = ['#1f5fbf', '#2e9e5b', '#8a4fc7', '#d0682c', '#0aa3a3', '#b8336a', '#6b7a00'];
  var FAILBAND = 14;

  function $(id) { return document.getElementById(id); }
  function esc(s) {
    return String(s).replace(/[&<>"']/g, function (c) {
      return { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c];
    });
  }
  function fmt(v) {
    if (v === null || v === undefined || !isFinite(v)) return 'n/a';
    var a = Math.abs(v);
    if (a !== 0 && (a >= 1e5 || a < 1e-3)) return v.toExponential(3);
    return String(+v.toPrecision(5));
  }
  function statusOf(i) { return (D.statuses || [])[E.status[i]] || 'ok'; }
  function failed(i) { return statusOf(i) !== 'ok' || E.cost[i] === null; }
  function infeasible(i) { return !failed(i) && !!E.violation && E.violation[i] !== null && E.violation[i] > 0; }
  function kind(i) { return failed(i) ? 'fail' : infeasible(i) ? 'infeas' : 'ok'; }
  function param(k, i) { var c = E.params[k]; return c ? c[i] : null; }

  // ---- scales and axes ----
  function extent(vals, log) {
    var lo = Infinity, hi = -Infinity;
    for (var i = 0; i < vals.length; ++i) {
      var v = vals[i];
      if (v === null || !isFinite(v) || (log && v <= 0)) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    if (lo > hi) return log ? [1, 10] : [0, 1];
    if (lo === hi) return log ? [lo / 2, hi * 2] : [lo - (Math.abs(lo) || 1) * 0.5, hi + (Math.abs(hi) || 1) * 0.5];
    if (log) { var f = Math.pow(hi / lo, 0.04); return [lo / f, hi * f]; }
    return [lo - 0.04 * (hi - lo), hi + 0.04 * (hi - lo)];
  }
  function scale(dom, r0, r1, log) {
    var d0 = log ? Math.log10(dom[0]) : dom[0], d1 = log ? Math.log10(dom[1]) : dom[1];
    var f = function (v) {
      var x = log ? Math.log10(Math.max(v, dom[0])) : v;
      return r0 + (x - d0) / (d1 - d0) * (r1 - r0);
    };
    f.inv = function (p) { var x = d0 + (p - r0) / (r1 - r0) * (d1 - d0); return log ? Math.pow(10, x) : x; };
    f.dom = dom; f.log = log; f.r = [r0, r1];
    return f;
  }
  function ticks(s) {
    var out = [], d0 = s.dom[0], d1 = s.dom[1], e, v;
    if (s.log) {
      for (e = Math.floor(Math.log10(d0)); e <= Math.ceil(Math.log10(d1)); ++e) {
        v = Math.pow(10, e);
        if (v >= d0 * 0.999 && v <= d1 * 1.001) out.push(v);
      }
      if (out.length < 2) { out = [d0, d1]; }
      return out;
    }
    var span = d1 - d0, step = Math.pow(10, Math.floor(Math.log10(span / 5)));
    if (span / step > 10) step *= 2;
    if (span / step > 10) step *= 2.5;
    for (v = Math.ceil(d0 / step) * step; v <= d1 + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return out;
  }
  function axes(xs, ys, xl, yl) {
    var s = '<g class="ax">', x0 = xs.r[0], x1 = xs.r[1], y0 = ys.r[0], y1 = ys.r[1];
    ticks(xs).forEach(function (t) {
      var x = xs(t);
      s += '<line class="gridl" x1="' + x + '" x2="' + x + '" y1="' + y0 + '" y2="' + y1 + '"/>' +
        '<text x="' + x + '" y="' + (y0 + 14) + '" text-anchor="middle">' + fmt(t) + '</text>';
    });
    ticks(ys).forEach(function (t) {
      var y = ys(t);
      s += '<line class="gridl" x1="' + x0 + '" x2="' + x1 + '" y1="' + y + '" y2="' + y + '"/>' +
        '<text x="' + (x0 - 4) + '" y="' + (y + 4) + '" text-anchor="end">' + fmt(t) + '</text>';
    });
    s += '<path d="M' + x0 + ' ' + y1 + 'V' + y0 + 'H' + x1 + '"/>';
    s += '<text x="' + (x0 + x1) / 2 + '" y="' + (y0 + 30) + '" text-anchor="middle">' + esc(xl) + '</text>';
    s += '<text transform="translate(12 ' + (y0 + y1) / 2 + ') rotate(-90)" text-anchor="middle">' + esc(yl) + '</text>';
    return s + '</g>';
  }
  function svg(w, h, body, cls) {
    return '<svg width="' + w + '" height="' + h + '" viewBox="0 0 ' + w + ' ' + h + '"' +
      (cls ? ' class="' + cls + '"' : '') + '>' + body + '</svg>';
  }
  function mark(i, x, y, colour, failY) {
    var k = kind(i);
    if (k === 'fail') {
      var fy = failY;
      return '<path class="mk fail" data-i="' + i + '" d="M' + (x - 3) + ' ' + (fy - 3) + 'L' + (x + 3) + ' ' + (fy + 3) +
        'M' + (x - 3) + ' ' + (fy + 3) + 'L' + (x + 3) + ' ' + (fy - 3) + '"/>';
    }
    if (k === 'infeas') return '<circle class="mk infeas" data-i="' + i + '" cx="' + x + '" cy="' + y + '" r="3.2"/>';
    return '<circle class="mk ok" data-i="' + i + '" cx="' + x + '" cy="' + y + '" r="3" fill="' + colour + '"/>';
  }
  function costScale(y0, y1) {
    var c = [];
    for (var i = 0; i < N; ++i) if (!failed(i)) c.push(E.cost[i]);
    return scale(extent(c, S.log), y0, y1, S.log);
  }
  function failBand(x0, x1, top) {
    return '<rect class="failband" x="' + x0 + '" y="' + top + '" width="' + (x1 - x0) + '" height="' + FAILBAND + '"/>' +
      '<text x="' + (x1 - 2) + '" y="' + (top + 10) + '" text-anchor="end">failed</text>';
  }
  function legendPhases() {
    var s = '<div class="legend">';
    (D.phases || []).forEach(function (p, k) {
      s += '<span><i class="sw" style="background:' + PAL[k % PAL.length] + '"></i>' + esc(p || 'run') + '</span>';
    });
    return s + '<span><i class="sw" style="border:1.5px solid #e08a00"></i>infeasible (open)</span>' +
      '<span><i class="sw" style="color:#c00">&#x2715;</i>failed (top band, no cost)</span></div>';
  }

  // ---- views ----
  function order() {
    var o = [];
    for (var i = 0; i < N; ++i) o.push(i);
    o.sort(function (a, b) { return E.index[a] - E.index[b]; });
    return o;
  }
  function viewHistory() {
    var el = $('history');
    if (!N) { el.innerHTML = '<p class="msg">No evaluations in the journal.</p>'; return; }
    var w = 900, h = 340, l = 64, r = 16, t = 8, b = 44;
    var xs = scale([1, Math.max(2, N)], l, w - r, false), ys = costScale(h - b, t + FAILBAND + 6);
    var s = failBand(l, w - r, t) + axes(xs, ys, 'evaluation', S.log ? 'cost (log)' : 'cost');
    var o = order(), best = {}, path = {};
    o.forEach(function (i, n) {
      var ph = E.phase[i], x = xs(n + 1);
      s += mark(i, x, failed(i) ? 0 : ys(E.cost[i]), PAL[ph % PAL.length], t + FAILBAND / 2);
      if (kind(i) !== 'ok') return;
      if (best[ph] === undefined || E.cost[i] < best[ph]) {
        var y = ys(E.cost[i]);
        path[ph] = (path[ph] ? path[ph] + 'H' + x : 'M' + x + ' ' + y) + 'V' + y;
        best[ph] = E.cost[i];
      }
    });
    Object.keys(path).forEach(function (ph) {
      s += '<path class="best" stroke="' + PAL[ph % PAL.length] + '" d="' + path[ph] + 'H' + (w - r) + '"/>';
    });
    el.innerHTML = svg(w, h, s) + legendPhases() +
      '<p class="msg">Line: best so far per phase (finished' + (E.violation ? ', feasible' : '') + ' evaluations).</p>';
  }

  function paramLog(k) {
    var c = E.params[k] || [], lo = Infinity, hi = -Infinity;
    for (var i = 0; i < c.length; ++i) if (c[i] !== null) { lo = Math.min(lo, c[i]); hi = Math.max(hi, c[i]); }
    return lo > 0 && hi / lo > 100;
  }
  var PLOG = [];
  for (var pk = 0; pk < P; ++pk) PLOG.push(paramLog(pk));

  function costColour(c, lo, hi) {
    // blue (low cost) -> yellow -> red (high cost), on log cost when positive
    var u = (c - lo) / ((hi - lo) || 1);
    u = Math.max(0, Math.min(1, u));
    var r = Math.round(u < 0.5 ? 40 + 400 * u : 240), g = Math.round(u < 0.5 ? 90 + 250 * u : 215 - 330 * (u - 0.5)),
      bl = Math.round(u < 0.5 ? 200 - 300 * u : 50 - 60 * (u - 0.5));
    return 'rgb(' + r + ',' + g + ',' + Math.max(0, bl) + ')';
  }
  function colourRange() {
    var lo = Infinity, hi = -Infinity, pos = true;
    for (var i = 0; i < N; ++i) if (!failed(i)) { lo = Math.min(lo, E.cost[i]); hi = Math.max(hi, E.cost[i]); if (E.cost[i] <= 0) pos = false; }
    var f = pos ? Math.log : function (v) { return v; };
    return { f: f, lo: f(lo), hi: f(hi) };
  }
  var PC = null;
  function viewParcoords() {
    var el = $('parcoords');
    if (!N || !P) { el.innerHTML = '<p class="msg">No parameters in the journal.</p>'; return; }
    var axesN = P + 1, w = Math.max(600, 150 * axesN), h = 380, l = 90, r = 60, t = 44, b = 30;
    var gap = (w - l - r) / Math.max(1, axesN - 1), sc = [], k, s = '';
    for (k = 0; k < P; ++k) sc.push(scale(extent(E.params[k] || [], PLOG[k]), h - b, t, PLOG[k]));
    var cs = costScale(h - b, t + FAILBAND + 4);
    sc.push(cs);
    var cr = colourRange();
    for (var i = 0; i < N; ++i) {
      var pts = [], kd = kind(i);
      for (k = 0; k < P; ++k) { var v = param(k, i); if (v !== null) pts.push((l + gap * k) + ',' + sc[k](v)); }
      pts.push((l + gap * P) + ',' + (kd === 'fail' ? t + FAILBAND / 2 : cs(E.cost[i])));
      var col = kd === 'fail' ? '' : ' stroke="' + costColour(cr.f(E.cost[i]), cr.lo, cr.hi) + '"';
      s += '<polyline class="ln ' + kd + '" data-i="' + i + '"' + col + ' points="' + pts.join(' ') + '"/>';
    }
    for (k = 0; k < axesN; ++k) {
      var x = l + gap * k, name = k < P ? D.parameters[k] + (PLOG[k] ? ' (log)' : '') : 'cost' + (S.log ? ' (log)' : '');
      s += '<g class="ax"><line x1="' + x + '" x2="' + x + '" y1="' + t + '" y2="' + (h - b) + '"/>';
      ticks(sc[k]).forEach(function (tv) {
        s += '<text x="' + (x - 4) + '" y="' + (sc[k](tv) + 4) + '" text-anchor="end">' + fmt(tv) + '</text>';
      });
      s += '<text x="' + x + '" y="' + (t - (k % 2 ? 24 : 10)) + '" text-anchor="middle">' + esc(name) + '</text></g>';
      if (k < P) {
        var br = S.brush[k];
        if (br) {
          var ya = sc[k](br[1]), yb = sc[k](br[0]);
          s += '<rect class="brushsel" x="' + (x - 8) + '" y="' + ya + '" width="16" height="' + Math.max(1, yb - ya) + '"/>';
        }
        s += '<rect class="brush" data-k="' + k + '" x="' + (x - 10) + '" y="' + t + '" width="20" height="' + (h - b - t) + '"/>';
      }
    }
    el.innerHTML = svg(w, h, s, 'pcsvg') +
      '<p class="msg">Drag along a parameter axis to keep only the evaluations inside (all views); click an axis to clear its range. Colour: cost, blue low to red high. Dashed: infeasible; red dashed: failed.</p>';
    PC = { sc: sc, t: t, b: h - b };
  }
  function keep(i) {
    for (var k in S.brush) {
      var v = param(+k, i), br = S.brush[k];
      if (v === null || v < br[0] || v > br[1]) return false;
    }
    return true;
  }
  function applyFilter() {
    var els = document.querySelectorAll('[data-i]');
    for (var j = 0; j < els.length; ++j) {
      var i = +els[j].getAttribute('data-i');
      if (keep(i)) els[j].classList.remove('dim'); else els[j].classList.add('dim');
    }
    var shown = 0;
    for (var i2 = 0; i2 < N; ++i2) if (keep(i2)) ++shown;
    $('filter').textContent = Object.keys(S.brush).length ? shown + ' of ' + N + ' evaluations inside the brushed ranges' : '';
  }

  function viewSlices() {
    var el = $('slices');
    if (!N || !P) { el.innerHTML = '<p class="msg">No parameters in the journal.</p>'; return; }
    var w = 320, h = 240, l = 56, r = 10, t = 6, b = 40, out = '';
    var ys = costScale(h - b, t + FAILBAND + 4);
    for (var k = 0; k < P; ++k) {
      var xs = scale(extent(E.params[k] || [], PLOG[k]), l, w - r, PLOG[k]);
      var s = failBand(l, w - r, t) + axes(xs, ys, D.parameters[k] + (PLOG[k] ? ' (log)' : ''), S.log ? 'cost (log)' : 'cost');
      for (var i = 0; i < N; ++i) {
        var v = param(k, i);
        if (v === null) continue;
        s += mark(i, xs(v), failed(i) ? 0 : ys(E.cost[i]), PAL[E.phase[i] % PAL.length], t + FAILBAND / 2);
      }
      out += svg(w, h, s, 'slice');
    }
    el.innerHTML = '<div class="grid">' + out + '</div>';
  }

  function bestOfPhase(ph) {
    var b = -1;
    for (var i = 0; i < N; ++i) {
      if (E.phase[i] !== ph || kind(i) !== 'ok') continue;
      if (b < 0 || E.cost[i] < E.cost[b]) b = i;
    }
    return b;
  }
  function bars(groups, series, title) {
    // groups: names; series: [{name, colour, values[]}]; null value = failed scenario
    var w = Math.max(420, 60 + groups.length * (24 * series.length + 30)), h = 260, l = 60, r = 10, t = 10, b = 60;
    var vals = [];
    series.forEach(function (se) { se.values.forEach(function (v) { if (v !== null) vals.push(v); }); });
    var ext = extent(vals, false), ys = scale([Math.min(0, ext[0]), ext[1] * 1.05], h - b, t, false);
    var gw = (w - l - r) / Math.max(1, groups.length), bw = Math.min(22, (gw - 10) / Math.max(1, series.length));
    var s = '<g class="ax"><path d="M' + l + ' ' + t + 'V' + (h - b) + 'H' + (w - r) + '"/>';
    ticks(ys.dom ? ys : ys).forEach(function (tv) {
      s += '<text x="' + (l - 4) + '" y="' + (ys(tv) + 4) + '" text-anchor="end">' + fmt(tv) + '</text>';
    });
    s += '<text transform="translate(12 ' + (h - b + t) / 2 + ') rotate(-90)" text-anchor="middle">' + esc(title) + '</text></g>';
    groups.forEach(function (g, gi) {
      var x0 = l + gi * gw + 5;
      series.forEach(function (se, si) {
        var v = se.values[gi], x = x0 + si * bw;
        if (v === null || v === undefined)
          s += '<rect class="bar failed" x="' + x + '" y="' + t + '" width="' + (bw - 2) + '" height="' + (h - b - t) + '"><title>failed</title></rect>';
        else
          s += '<rect class="bar" x="' + x + '" y="' + Math.min(ys(v), ys(0)) + '" width="' + (bw - 2) + '" height="' + Math.abs(ys(0) - ys(v)) +
            '" fill="' + se.colour + '"><title>' + esc(se.name + ': ' + fmt(v)) + '</title></rect>';
      });
      s += '<text transform="translate(' + (x0 + 4) + ' ' + (h - b + 12) + ') rotate(20)">' + esc(g.length > 28 ? g.slice(0, 27) + '…' : g) + '</text>';
    });
    var lg = '<div class="legend">';
    series.forEach(function (se) { lg += '<span><i class="sw" style="background:' + se.colour + '"></i>' + esc(se.name) + '</span>'; });
    return svg(w, h, s, 'bars') + lg + '<span><i class="sw" style="border:1px dashed #c00"></i>failed</span></div>';
  }
  function viewBreakdown() {
    var el = $('breakdown'), out = '';
    var sc = E.scenario_cost, groups = D.scenarios || [];
    if (sc && groups.length) {
      var series = [];
      (D.phases || []).forEach(function (p, ph) {
        var b = bestOfPhase(ph);
        if (b < 0) return;
        series.push({ name: 'best of ' + (p || 'run') + ' (#' + E.index[b] + ')', colour: PAL[ph % PAL.length],
          values: groups.map(function (g, k) { return sc[k][b]; }) });
      });
      if (S.hover >= 0) {
        var hv = S.hover;
        series.push({ name: 'hovered #' + E.index[hv] + ' (' + statusOf(hv) + ')', colour: '#555',
          values: groups.map(function (g, k) { return sc[k][hv]; }) });
      }
      if (series.length) out += bars(groups, series, 'cost per scenario');
      else out += '<p class="msg">No finished evaluation to break down.</p>';
      out += '<p class="msg">Hover a point in any view to add its breakdown.</p>';
    } else {
      out += '<p class="msg">The journal holds no per-scenario costs: no breakdown of the evaluations (hovered points included).</p>';
    }
    var tuned = D.best && D.best.tuned;
    if (tuned && tuned.length) {
      out += '<h3>Tuned controller on each campaign scenario (best.json)</h3><table><tr><th>scenario</th><th>status</th><th>cost (both planes)</th>' +
        '<th>ST h [s]</th><th>OV h [%]</th><th>IAE h</th><th>ST v [s]</th><th>OV v [%]</th><th>IAE v</th></tr>';
      tuned.forEach(function (s) {
        var bad = s.status !== 'ok', c = function (v) { return '<td class="num">' + (bad ? '(' + fmt(v) + ')' : fmt(v)) + '</td>'; };
        out += '<tr' + (bad ? ' class="bad"' : '') + '><td>' + esc(s.file) + '</td><td>' + esc(s.status) + '</td>' + c(s.cost) +
          c(s.horizontal.st) + c(s.horizontal.ov) + c(s.horizontal.iae) + c(s.vertical.st) + c(s.vertical.ov) + c(s.vertical.iae) + '</tr>';
      });
      out += '</table>';
    }
    el.innerHTML = out;
  }

  function viewFeasibility() {
    var el = $('feasibility');
    if (!N) { el.innerHTML = '<p class="msg">No evaluations.</p>'; return; }
    var n = { ok: 0, infeas: 0, fail: 0 };
    for (var i = 0; i < N; ++i) n[kind(i)]++;
    var w = 700, h = 46, x = 0, s = '', parts = [['ok', 'feas', 'feasible'], ['infeas', 'infeas', 'infeasible'], ['fail', 'fail', 'failed']];
    parts.forEach(function (p) {
      var ww = w * n[p[0]] / N;
      if (ww > 0) s += '<rect class="seg ' + p[1] + '" x="' + x + '" y="8" width="' + ww + '" height="30"><title>' + p[2] + ': ' + n[p[0]] + '</title></rect>';
      x += ww;
    });
    var out = svg(w, h, s, 'feasbar') + '<div class="legend">';
    parts.forEach(function (p) {
      out += '<span><i class="sw seg ' + p[1] + '" style="background:' + ({ feas: '#3a9a4a', infeas: '#e08a00', fail: '#c00' })[p[1]] + '"></i>' +
        p[2] + ' ' + n[p[0]] + ' (' + (100 * n[p[0]] / N).toFixed(1) + ' %)</span>';
    });
    out += '</div>';
    if (E.violation) {
      var names = D.requirement_names || [], counts = names.map(function () { return 0; });
      for (var j = 0; j < N; ++j) (E.violated[j] || []).forEach(function (r) { counts[r]++; });
      if (names.length) {
        out += '<h3>Evaluations violating each requirement</h3><table><tr><th>requirement</th><th>evaluations</th><th>share</th></tr>';
        names.forEach(function (nm, k) {
          out += '<tr><td>' + esc(nm) + '</td><td class="num">' + counts[k] + '</td><td class="num">' + (100 * counts[k] / N).toFixed(1) + ' %</td></tr>';
        });
        out += '</table>';
      } else out += '<p class="msg">No evaluation violated a requirement.</p>';
      ((D.best && D.best.phases) || []).forEach(function (p) {
        if (!p.requirements) return;
        out += '<p>' + esc(p.phase) + ': best is ' + (p.feasible ? 'feasible' : '<span class="bad">infeasible (violation ' + fmt(p.violation) + ')</span>') +
          '; ' + p.feasible_evaluations + ' of ' + p.evaluations + ' evaluations feasible' +
          (p.most_violated ? '; violated most often: ' + esc(p.most_violated) : '') + '.</p>';
      });
    } else {
      out += '<p class="msg">The campaign states no requirements: every finished evaluation counts as feasible; only failed runs are marked.</p>';
    }
    var fails = Object.keys(E.failure || {});
    if (fails.length) {
      out += '<h3>Failures (first 10 of ' + fails.length + ')</h3><ul>';
      fails.slice(0, 10).forEach(function (k) { out += '<li>#' + E.index[+k] + ': ' + esc(E.failure[k]) + '</li>'; });
      out += '</ul>';
    }
    el.innerHTML = out;
  }

  function viewFront() {
    var el = $('front'), F = D.front;
    if (!F) { el.innerHTML = '<p class="msg">No front.json in this run: a single-objective campaign has no Pareto front.</p>'; return; }
    var obj = F.objectives, sel = '';
    if (obj.length > 2) {
      var opts = function (v) { return obj.map(function (o, k) { return '<option value="' + k + '"' + (k === v ? ' selected' : '') + '>' + esc(o) + '</option>'; }).join(''); };
      sel = '<p>x <select id="fx">' + opts(S.fx) + '</select> y <select id="fy">' + opts(S.fy) + '</select></p>';
    }
    var w = 640, h = 380, l = 64, r = 16, t = 10, b = 44, fx = S.fx, fy = S.fy;
    var xs = scale(extent(F.points.map(function (p) { return p.f[fx]; }), false), l, w - r, false);
    var ys = scale(extent(F.points.map(function (p) { return p.f[fy]; }), false), h - b, t, false);
    var s = axes(xs, ys, obj[fx], obj[fy]);
    F.points.forEach(function (p, k) {
      if (p.f[fx] === null || p.f[fy] === null) return;
      s += '<circle class="fp' + (p.violation > 0 ? ' infeas' : '') + '" data-f="' + k + '" cx="' + xs(p.f[fx]) + '" cy="' + ys(p.f[fy]) + '" r="3.5"/>';
    });
    if (F.picked >= 0) {
      var pp = F.points[F.picked];
      s += '<circle class="picked" cx="' + xs(pp.f[fx]) + '" cy="' + ys(pp.f[fy]) + '" r="8"/>';
    }
    el.innerHTML = sel + svg(w, h, s, 'frontsvg') + '<p class="msg">' + F.points.length + ' points' +
      (F.picked >= 0 ? '; ring: the picked point (#' + F.picked + ', rule ' + esc(F.pick_rule || '?') + ')' : '; none picked') +
      '; open orange: infeasible.</p>';
    if (obj.length > 2) {
      $('fx').onchange = function () { S.fx = +this.value; viewFront(); };
      $('fy').onchange = function () { S.fy = +this.value; viewFront(); };
    }
  }

  function line(t, v, xs, ys, cls) {
    if (!v || !t) return '';
    var d = '', pen = false;
    for (var i = 0; i < t.length && i < v.length; ++i) {
      if (v[i] === null) { pen = false; continue; }
      d += (pen ? 'L' : 'M') + xs(t[i]).toFixed(1) + ' ' + ys(v[i]).toFixed(1);
      pen = true;
    }
    return '<path class="' + cls + '" d="' + d + '"/>';
  }
  function viewResponses() {
    var el = $('responses'), runs = D.runs || [];
    if (!runs.length) { el.innerHTML = '<p class="msg">No response runs (best/ or evaluation/ with traces.csv) in this run.</p>'; return; }
    var out = '';
    runs.forEach(function (R) {
      var bad = [];
      if (R.failed) bad.push('run failed' + (R.failure ? ': ' + R.failure : ''));
      ['horizontal', 'vertical'].forEach(function (p) { if (R[p] && R[p].verdict) bad.push(p + ': ' + R[p].verdict); });
      out += '<h3>' + esc(R.label) + (bad.length ? '<span class="badge">not a result</span>' : '') + '</h3>';
      if (bad.length) out += '<p class="bad">' + esc(bad.join('; ')) + '</p>';
      var w = 440, h = 200, l = 56, r = 10, tp = 8, b = 40, figs = '';
      var xs = scale(extent(R.t || [], false), l, w - r, false);
      ['h', 'v'].forEach(function (p, pi) {
        var ys = scale(extent((R['r_' + p] || []).concat(R['alpha_' + p] || []), false), h - b, tp, false);
        var s = axes(xs, ys, 't [s]', 'α_' + p + ' [rad]') + line(R.t, R['r_' + p], xs, ys, 'ref') + line(R.t, R['alpha_' + p], xs, ys, 'out');
        figs += svg(w, h, s, 'resp');
        var ps = R[pi ? 'vertical' : 'horizontal'];
        void ps;
      });
      ['h', 'v'].forEach(function (p) {
        var ys = scale(extent(R['u_' + p] || [], false), h - b, tp, false);
        figs += svg(w, h, axes(xs, ys, 't [s]', 'u_' + p + ' (±1 = ±24 V)') + line(R.t, R['u_' + p], xs, ys, 'ctl'), 'resp');
      });
      out += '<div class="grid">' + figs + '</div>';
      var row = function (p) {
        var m = R[p];
        return m ? '<tr' + (m.verdict || R.failed ? ' class="bad"' : '') + '><td>' + p + '</td><td class="num">' + fmt(m.st) + '</td><td class="num">' + fmt(m.ov) +
          '</td><td class="num">' + fmt(m.iae) + '</td><td class="num">' + fmt(100 * m.sat_fraction) + ' %</td></tr>' : '';
      };
      if (R.horizontal || R.vertical)
        out += '<table><tr><th>plane</th><th>ST [s]</th><th>OV [%]</th><th>IAE</th><th>saturated</th></tr>' + row('horizontal') + row('vertical') + '</table>';
      out += '<p class="msg">' + R.samples + ' samples' + (R.t && R.t.length < R.samples ? ', drawn ' + R.t.length : '') + '; dashed grey: reference, blue: output, brown: control at the plant.</p>';
    });
    el.innerHTML = out;
  }

  function viewTables() {
    var el = $('tables'), T = D.tables || [];
    if (!T.length) { el.innerHTML = '<p class="msg">No assessment (tables.json) in this run.</p>'; return; }
    var out = '';
    T.forEach(function (tb) {
      out += '<h3>' + esc(tb.title) + '</h3><table><tr><th>controller</th><th>plane</th>' + tb.keys.map(function (k) { return '<th>' + esc(k) + '</th>'; }).join('') + '</tr>';
      var why = [];
      tb.rows.forEach(function (r) {
        out += '<tr' + (r.result ? '' : ' class="bad"') + '><td>' + esc(r.controller) + (r.result ? '' : ' *') + '</td><td>' + esc(r.plane) + '</td>' +
          r.ours.map(function (v) { return '<td class="num">' + (r.result ? fmt(v) : '(' + fmt(v) + ')') + '</td>'; }).join('') + '</tr>';
        if (!r.result) why.push(r.controller + ' ' + r.plane + ': ' + r.why);
      });
      out += '</table>';
      if (why.length) out += '<p class="bad">* not a result: ' + esc(why.join('; ')) + '</p>';
    });
    el.innerHTML = out;
  }

  // ---- interaction ----
  function tipText(i) {
    var s = '<b>evaluation #' + E.index[i] + '</b> (' + esc((D.phases || [])[E.phase[i]] || 'run') + ', batch ' + E.iteration[i] + ')<br>';
    s += failed(i) ? '<span class="bad">' + esc(statusOf(i)) + (E.failure && E.failure[i] ? ': ' + esc(E.failure[i]) : '') + ' (no cost)</span><br>'
      : 'cost ' + fmt(E.cost[i]) + '<br>';
    if (E.violation && E.violation[i] > 0)
      s += '<span class="bad">infeasible: violation ' + fmt(E.violation[i]) + ' (' + esc((E.violated[i] || []).map(function (r) { return D.requirement_names[r]; }).join(', ')) + ')</span><br>';
    for (var k = 0; k < P; ++k) if (param(k, i) !== null) s += esc(D.parameters[k]) + ' = ' + fmt(param(k, i)) + '<br>';
    return s;
  }
  function frontTip(k) {
    var p = D.front.points[k], s = '<b>front point ' + k + (k === D.front.picked ? ' (picked)' : '') + '</b><br>';
    D.front.objectives.forEach(function (o, j) { s += esc(o) + ' = ' + fmt(p.f[j]) + '<br>'; });
    D.front.parameters.forEach(function (o, j) { if (p.x[j] !== undefined) s += esc(o) + ' = ' + fmt(p.x[j]) + '<br>'; });
    if (p.violation > 0) s += '<span class="bad">infeasible: violation ' + fmt(p.violation) + '</span>';
    return s;
  }
  var hovered = [];
  function onOver(ev) {
    var tg = ev.target, tip = $('tip'), html = '';
    if (tg.hasAttribute && tg.hasAttribute('data-i')) {
      var i = +tg.getAttribute('data-i');
      html = tipText(i);
      hovered.forEach(function (e) { e.classList.remove('hov'); });
      hovered = Array.prototype.slice.call(document.querySelectorAll('[data-i="' + i + '"]'));
      hovered.forEach(function (e) { e.classList.add('hov'); });
      if (S.hover !== i) { S.hover = i; viewBreakdown(); }
    } else if (tg.hasAttribute && tg.hasAttribute('data-f')) {
      html = frontTip(+tg.getAttribute('data-f'));
    }
    if (!html) { tip.style.display = 'none'; return; }
    tip.innerHTML = html;
    tip.style.display = 'block';
    tip.style.left = Math.min(ev.clientX + 14, window.innerWidth - 440) + 'px';
    tip.style.top = (ev.clientY + 14) + 'px';
  }
  var drag = null;
  function svgY(ev, el) { var r = el.ownerSVGElement.getBoundingClientRect(); return ev.clientY - r.top; }
  function onDown(ev) {
    var tg = ev.target;
    if (!tg.classList || !tg.classList.contains('brush')) return;
    drag = { k: +tg.getAttribute('data-k'), y0: svgY(ev, tg), el: tg };
    ev.preventDefault();
  }
  function onUp(ev) {
    if (!drag) return;
    var y1 = svgY(ev, drag.el), sc = PC.sc[drag.k];
    if (Math.abs(y1 - drag.y0) < 3) delete S.brush[drag.k];
    else {
      var ya = Math.max(PC.t, Math.min(PC.b, Math.min(drag.y0, y1))), yb = Math.max(PC.t, Math.min(PC.b, Math.max(drag.y0, y1)));
      S.brush[drag.k] = [sc.inv(yb), sc.inv(ya)];
    }
    drag = null;
    viewParcoords();
    applyFilter();
  }

  function count(sel) { return document.querySelectorAll(sel).length; }
  function render() {
    viewHistory(); viewParcoords(); viewSlices(); viewBreakdown(); viewFeasibility(); viewFront(); viewResponses(); viewTables();
    applyFilter();
  }
  try {
    var meta = [D.campaign && 'campaign ' + D.campaign, D.run && 'run ' + D.run, D.tuner && 'tuner ' + D.tuner,
      D.mode && 'mode ' + D.mode, D.seed !== undefined && 'seed ' + D.seed, D.budget !== undefined && 'budget ' + D.budget,
      N + ' evaluations'].filter(Boolean);
    $('meta').textContent = meta.join(' · ');
    $('notes').innerHTML = (D.notes || []).map(function (n) { return '<li>' + esc(n) + '</li>'; }).join('');
    $('logscale').onchange = function () { S.log = this.checked; viewHistory(); viewParcoords(); viewSlices(); applyFilter(); };
    document.addEventListener('mouseover', onOver);
    document.addEventListener('mousedown', onDown);
    document.addEventListener('mouseup', onUp);
    render();
    $('dash-status').textContent = 'DASH-OK evaluations=' + N + ' history=' + count('#history .mk') +
      ' best_lines=' + count('#history .best') + ' parcoords=' + count('#parcoords .ln') + ' axes=' + count('#parcoords .brush') +
      ' slices=' + count('#slices svg') + ' slice_marks=' + count('#slices .mk') + ' bars=' + count('#breakdown .bar') +
      ' feasibility=' + count('#feasibility rect.seg') + ' front=' + count('#front .fp') + ' picked=' + count('#front .picked') +
      ' runs=' + count('#responses .resp') / 4 + ' traces=' + count('#responses path.out') + ' tables=' + count('#tables table');
  } catch (e) {
    $('dash-status').textContent = 'DASH-ERROR ' + e.message;
    throw e;
  }
})();
