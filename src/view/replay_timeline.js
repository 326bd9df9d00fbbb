// replay.html, part 3: the message timeline on #timeline: a lane per endpoint (robots' lanes
// tinted by phase), an arrow per delivered record from sender to receiver coloured by type,
// dropped / rejected / ignored records marked, binned when a window holds too many to draw.
'use strict';
const Timeline = (() => {
  const canvas = document.getElementById('timeline');
  const ctx = canvas.getContext('2d');
  const M = Model.M;
  const lanes = D.lanes;  // [{ep, label, robot}] in drawing order
  const laneOf = new Int32Array(D.endpoints.length).fill(-1);
  lanes.forEach((l, k) => { laneOf[l.ep] = k; });
  const gutter = 64, axis = 22;
  const laneH = Math.max(5, Math.min(18, Math.floor(420 / Math.max(1, lanes.length))));
  canvas.width = Math.max(600, document.documentElement.clientWidth - 20);
  canvas.height = axis + lanes.length * laneH + 4;
  const palette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b',
                   '#e377c2', '#7f7f7f', '#bcbd22', '#393b79', '#637939', '#843c39', '#7b4173'];
  const typeColour = (k) => palette[k % palette.length];
  const V = (name) => D.verdicts.indexOf(name);
  const vSent = V('sent'), vDropped = V('dropped'), vRejected = V('rejected'), vIgnored = V('ignored'),
        vFailed = V('send_failed'), vOwn = V('own');
  const maxArrows = 4000;  // more records than this in the window: drawn as per-pixel bins

  let v0 = 0, v1 = Math.max(Model.tEnd, 1e-3);  // visible time window
  const typeOn = D.types.map(() => true);
  let robotFilter = -1;  // -1: every robot
  let cache = null, cacheKey = '', hits = [];
  const phaseTint = { driving: 'rgba(46,160,80,0.16)', serving: 'rgba(40,100,200,0.18)',
                      failed: 'rgba(200,40,30,0.25)', deciding: 'rgba(220,160,0,0.18)', idle: null };

  const xOf = (t) => gutter + (t - v0) / (v1 - v0) * (canvas.width - gutter - 4);
  const tOf = (x) => v0 + (x - gutter) / (canvas.width - gutter - 4) * (v1 - v0);
  const yOf = (lane) => axis + lane * laneH + laneH / 2;

  function visible(m) {
    if (!typeOn[M.type[m]] || M.verdict[m] === vOwn) return false;
    if (robotFilter < 0) return true;
    const ep = D.robot_endpoint[robotFilter];
    return M.src[m] === ep || M.at[m] === ep;
  }

  function drawBackground(c) {
    c.fillStyle = '#fff'; c.fillRect(0, 0, canvas.width, canvas.height);
    for (let k = 0; k < lanes.length; ++k) {
      if (k % 2) { c.fillStyle = '#f6f7f9'; c.fillRect(gutter, axis + k * laneH, canvas.width, laneH); }
    }
    // Robot lanes tinted by phase, one time per 3 pixels (all robots at that time together).
    for (let x = gutter; x < canvas.width; x += 3) {
      const t = tOf(x + 1.5);
      for (let k = 0; k < lanes.length; ++k) {
        const r = lanes[k].robot;
        if (r < 0) continue;
        const tint = phaseTint[Model.phase(r, t)];
        if (tint) { c.fillStyle = tint; c.fillRect(x, axis + k * laneH, 3, laneH); }
      }
    }
    if (laneH >= 8) {
      c.fillStyle = '#333'; c.font = `${Math.min(11, laneH - 1)}px sans-serif`; c.textAlign = 'right';
      for (let k = 0; k < lanes.length; ++k) c.fillText(lanes[k].label, gutter - 4, axis + (k + 1) * laneH - 2);
    }
    // Time axis.
    c.fillStyle = '#333'; c.font = '10px sans-serif'; c.textAlign = 'center';
    const span = v1 - v0, steps = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 30, 60, 120, 300, 600];
    const step = steps.find((s) => span / s <= 12) || 1200;
    c.strokeStyle = '#ddd';
    for (let t = Math.ceil(v0 / step) * step; t <= v1; t += step) {
      const x = xOf(t);
      c.beginPath(); c.moveTo(x, axis - 4); c.lineTo(x, canvas.height); c.stroke();
      c.fillText(t.toFixed(step < 1 ? 1 : 0) + ' s', x, 12);
    }
  }

  function mark(c, x, y, v) {
    c.lineWidth = 1.5;
    if (v === vDropped || v === vFailed) {
      c.strokeStyle = '#d01010';
      c.beginPath(); c.moveTo(x - 3, y - 3); c.lineTo(x + 3, y + 3); c.moveTo(x + 3, y - 3); c.lineTo(x - 3, y + 3); c.stroke();
    } else if (v === vRejected) {
      c.fillStyle = '#e07000'; c.fillRect(x - 3, y - 3, 6, 6);
    } else if (v === vIgnored) {
      c.strokeStyle = '#777'; c.beginPath(); c.arc(x, y, 3, 0, 2 * Math.PI); c.stroke();
    }
  }

  function drawMessages(c) {
    hits = [];
    const i0 = Model.floorIndex(M.t, v0 - 1e-9) + 1, i1 = Model.floorIndex(M.t, v1);
    let n = 0;
    for (let m = i0; m <= i1; ++m) if (visible(m)) ++n;
    const binned = n > maxArrows;
    if (binned) {  // density per lane and 2-pixel column; failures still marked one by one
      const cols = Math.ceil((canvas.width - gutter) / 2), bins = new Uint32Array(cols * lanes.length);
      for (let m = i0; m <= i1; ++m) {
        if (!visible(m)) continue;
        const lane = laneOf[M.at[m]];
        if (lane < 0) continue;
        const col = Math.floor((xOf(M.t[m]) - gutter) / 2);
        if (col >= 0 && col < cols) bins[lane * cols + col]++;
      }
      let top = 1;
      for (const b of bins) top = Math.max(top, b);
      c.fillStyle = '#1f4e99';
      for (let lane = 0; lane < lanes.length; ++lane) {
        for (let col = 0; col < cols; ++col) {
          const b = bins[lane * cols + col];
          if (!b) continue;
          c.globalAlpha = 0.15 + 0.85 * Math.log1p(b) / Math.log1p(top);
          c.fillRect(gutter + col * 2, axis + lane * laneH + 1, 2, laneH - 2);
        }
      }
      c.globalAlpha = 1;
    }
    for (let m = i0; m <= i1; ++m) {
      if (!visible(m)) continue;
      const v = M.verdict[m], at = laneOf[M.at[m]], x = xOf(M.t[m]);
      if (at < 0) continue;
      const y = yOf(at);
      const failure = v === vDropped || v === vRejected || v === vIgnored || v === vFailed;
      if (binned && !failure) continue;
      if (!binned && v !== vSent) {
        const s = Model.sentFrom[m], from = laneOf[M.src[m]];
        if (s >= 0 && from >= 0 && from !== at) {
          const xs = xOf(M.t[s]), ys = yOf(from);
          c.strokeStyle = typeColour(M.type[m]); c.lineWidth = 1; c.globalAlpha = 0.8;
          c.beginPath(); c.moveTo(xs, ys); c.lineTo(x, y); c.stroke();
          const a = Math.atan2(y - ys, x - xs);
          c.beginPath(); c.moveTo(x, y);
          c.lineTo(x - 5 * Math.cos(a - 0.4), y - 5 * Math.sin(a - 0.4));
          c.lineTo(x - 5 * Math.cos(a + 0.4), y - 5 * Math.sin(a + 0.4));
          c.closePath(); c.fillStyle = typeColour(M.type[m]); c.fill();
          c.globalAlpha = 1;
        }
      } else if (!binned) {
        c.fillStyle = typeColour(M.type[m]);
        c.fillRect(x - 1.5, y - 1.5, 3, 3);
      }
      if (failure) mark(c, x, y, v);
      if (hits.length < 20000) hits.push([x, y, m]);
    }
    return { n, binned };
  }

  let lastInfo = { n: 0, binned: false };
  function render() {
    const key = [v0, v1, robotFilter, typeOn.join()].join('|');
    if (key !== cacheKey) {
      cache = cache || document.createElement('canvas');
      cache.width = canvas.width; cache.height = canvas.height;
      const c = cache.getContext('2d');
      drawBackground(c);
      lastInfo = drawMessages(c);
      cacheKey = key;
    }
  }

  function draw(t) {
    render();
    ctx.drawImage(cache, 0, 0);
    const x = xOf(t);
    ctx.strokeStyle = '#c00'; ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(x, 0); ctx.lineTo(x, canvas.height); ctx.stroke();
  }

  function pick(x, y) {
    let best = null, bd = 7 * 7;
    for (const [hx, hy, m] of hits) {
      const d = (hx - x) ** 2 + (hy - y) ** 2;
      if (d < bd) { bd = d; best = m; }
    }
    return best;
  }

  function zoom(factor, aroundT) {
    const span = Math.min(Math.max(Model.tEnd, 1e-3), Math.max(0.05, (v1 - v0) * factor));
    let a = aroundT - (aroundT - v0) * span / (v1 - v0);
    a = Math.max(0, Math.min(a, Math.max(Model.tEnd, 1e-3) - span));
    v0 = a; v1 = a + span;
  }

  function setType(k, on) { typeOn[k] = on; }
  function setRobot(r) { robotFilter = r; }
  function shown() { return lastInfo; }

  return { canvas, draw, pick, zoom, tOf, setType, setRobot, typeColour, shown };
})();
