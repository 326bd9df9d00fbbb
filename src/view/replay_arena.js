// replay.html, part 2: the top-down arena at time t on #arena: the static layer (floor, grid,
// blocked cells hatched, walls and obstacles) drawn once, then targets, trails, robots.
'use strict';
const Arena = (() => {
  const canvas = document.getElementById('arena');
  const ctx = canvas.getContext('2d');
  const g = D.grid;
  const margin = 24;
  // World extent: the grid plus every geom (walls sit just outside the grid).
  let minX = g.x0, maxX = g.x0 + g.cols * g.square, minY = g.y0 - g.rows * g.square, maxY = g.y0;
  for (const o of D.geoms) {
    const r = Math.max(o.hx || 0, o.hy || 0, o.r || 0);
    minX = Math.min(minX, o.x - r); maxX = Math.max(maxX, o.x + r);
    minY = Math.min(minY, o.y - r); maxY = Math.max(maxY, o.y + r);
  }
  const scale = Math.min((canvas.width - 2 * margin) / (maxX - minX),
                         (canvas.height - 2 * margin) / (maxY - minY));
  const px = (x) => margin + (x - minX) * scale;
  const py = (y) => canvas.height - margin - (y - minY) * scale;

  // One colour per robot, hues spread by the golden angle.
  const colour = (i) => `hsl(${(i * 137.508) % 360}, 70%, 42%)`;

  const stat = document.createElement('canvas');
  stat.width = canvas.width; stat.height = canvas.height;
  (function drawStatic() {
    const c = stat.getContext('2d');
    c.fillStyle = '#d9d8cf'; c.fillRect(0, 0, stat.width, stat.height);
    // Blocked cells, hatched.
    c.save();
    c.strokeStyle = 'rgba(120, 60, 40, 0.55)'; c.lineWidth = 1;
    for (const [r, col] of D.blocked) {
      const x0 = px(g.x0 + col * g.square), y0 = py(g.y0 - r * g.square), s = g.square * scale;
      c.save(); c.beginPath(); c.rect(x0, y0, s, s); c.clip();
      c.fillStyle = 'rgba(160, 90, 60, 0.18)'; c.fillRect(x0, y0, s, s);
      for (let d = -s; d < s; d += 6) { c.beginPath(); c.moveTo(x0 + d, y0 + s); c.lineTo(x0 + d + s, y0); c.stroke(); }
      c.restore();
    }
    c.restore();
    // Grid lines and row/column numbers.
    c.strokeStyle = 'rgba(40, 40, 40, 0.45)'; c.lineWidth = 1;
    for (let r = 0; r <= g.rows; ++r) {
      const y = py(g.y0 - r * g.square);
      c.beginPath(); c.moveTo(px(g.x0), y); c.lineTo(px(g.x0 + g.cols * g.square), y); c.stroke();
    }
    for (let col = 0; col <= g.cols; ++col) {
      const x = px(g.x0 + col * g.square);
      c.beginPath(); c.moveTo(x, py(g.y0)); c.lineTo(x, py(g.y0 - g.rows * g.square)); c.stroke();
    }
    if (g.square * scale >= 14) {
      c.fillStyle = '#555'; c.font = '10px sans-serif'; c.textAlign = 'center';
      for (let col = 0; col < g.cols; ++col) c.fillText(String(col), px(g.x0 + (col + 0.5) * g.square), py(g.y0) - 4);
      c.textAlign = 'right';
      for (let r = 0; r < g.rows; ++r) c.fillText(String(r), px(g.x0) - 4, py(g.y0 - (r + 0.5) * g.square) + 3);
    }
    // Walls and obstacles from the arena model.
    for (const o of D.geoms) {
      c.save();
      c.translate(px(o.x), py(o.y)); c.rotate(-o.yaw);
      c.fillStyle = o.rgb; c.strokeStyle = '#333'; c.lineWidth = 0.8;
      c.beginPath();
      if (o.shape === 'box') c.rect(-o.hx * scale, -o.hy * scale, 2 * o.hx * scale, 2 * o.hy * scale);
      else c.arc(0, 0, o.r * scale, 0, 2 * Math.PI);
      c.fill(); c.stroke();
      c.restore();
    }
  })();

  const stateColour = { open: '#e08a00', assigned: '#2f6fd0', served: '#2e8b57', cancelled: '#888', hidden: 'rgba(120,120,120,0.35)' };

  function drawTargets(t) {
    const s = g.square * scale;
    ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
    for (const tg of D.targets) {
      const st = Model.targetState(tg.index, t);
      const x = px(tg.x), y = py(tg.y), r = Math.max(5, s * 0.28);
      ctx.lineWidth = 2; ctx.strokeStyle = stateColour[st.s];
      ctx.fillStyle = st.s === 'served' ? 'rgba(46,139,87,0.25)' : 'rgba(255,255,255,0.6)';
      ctx.setLineDash(st.s === 'hidden' ? [3, 3] : []);
      ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      ctx.setLineDash([]);
      if (st.s === 'cancelled') {
        ctx.beginPath(); ctx.moveTo(x - r, y - r); ctx.lineTo(x + r, y + r);
        ctx.moveTo(x + r, y - r); ctx.lineTo(x - r, y + r); ctx.stroke();
      }
      ctx.fillStyle = st.s === 'hidden' ? '#999' : '#222';
      ctx.font = `bold ${Math.max(9, Math.min(14, r))}px sans-serif`;
      ctx.fillText(String(tg.index), x, y);
    }
    ctx.textBaseline = 'alphabetic';
  }

  // Trails are drawn into their own canvas and only extended while time moves forward: a
  // frame adds each robot's new samples; a seek backwards (or a toggle) redraws them, with at
  // most ~400 points per robot (every k-th sample).
  const trails = document.createElement('canvas');
  trails.width = canvas.width; trails.height = canvas.height;
  const tctx = trails.getContext('2d');
  let trailKey = '', drawnTo = [];
  function trailSegments(i, from, to, step, odom) {
    const tr = D.traj[i], xs = odom ? tr.ox : tr.x, ys = odom ? tr.oy : tr.y;
    tctx.beginPath(); tctx.moveTo(px(xs[from]), py(ys[from]));
    for (let k = from + step; k < to; k += step) tctx.lineTo(px(xs[k]), py(ys[k]));
    tctx.lineTo(px(xs[to]), py(ys[to]));
    tctx.strokeStyle = colour(i); tctx.lineWidth = odom ? 1 : 1.6;
    tctx.setLineDash(odom ? [4, 3] : []); tctx.globalAlpha = odom ? 0.7 : 0.85;
    tctx.stroke();
    tctx.setLineDash([]); tctx.globalAlpha = 1;
  }
  function updateTrails(t, opts) {
    const n = D.robots.length, key = `${opts.trails}|${opts.odom}`;
    const ks = D.robots.map((r) => { const p = Model.pose(r.index, t); return p ? p.k : -1; });
    const back = ks.some((k, i) => drawnTo[i] !== undefined && k < drawnTo[i]);
    if (key !== trailKey || back) {
      tctx.clearRect(0, 0, trails.width, trails.height);
      drawnTo = ks.map(() => 0);
      trailKey = key;
      for (let i = 0; i < n; ++i) {
        if (ks[i] <= 0) continue;
        const step = Math.max(1, Math.ceil(ks[i] / 400));
        if (opts.trails) trailSegments(i, 0, ks[i], step, false);
        if (opts.odom) trailSegments(i, 0, ks[i], step, true);
        drawnTo[i] = ks[i];
      }
      return;
    }
    for (let i = 0; i < n; ++i) {
      if (ks[i] <= drawnTo[i]) continue;
      if (opts.trails) trailSegments(i, drawnTo[i], ks[i], 1, false);
      if (opts.odom) trailSegments(i, drawnTo[i], ks[i], 1, true);
      drawnTo[i] = ks[i];
    }
  }

  // A robot: the Garcia's footprint (about 0.28 m x 0.18 m) as an arrow-nosed shape on its pose.
  function drawRobot(i, x, y, yaw, ghost, failed) {
    const L = Math.max(6, 0.14 * scale), W = Math.max(4, 0.09 * scale);
    ctx.save();
    ctx.translate(px(x), py(y)); ctx.rotate(-yaw);
    ctx.beginPath();
    ctx.moveTo(L, 0); ctx.lineTo(L * 0.45, W); ctx.lineTo(-L, W); ctx.lineTo(-L, -W); ctx.lineTo(L * 0.45, -W);
    ctx.closePath();
    if (ghost) { ctx.strokeStyle = colour(i); ctx.setLineDash([3, 2]); ctx.lineWidth = 1.2; ctx.stroke(); }
    else {
      ctx.fillStyle = failed ? '#777' : colour(i); ctx.fill();
      ctx.strokeStyle = failed ? '#b3261e' : '#111'; ctx.lineWidth = failed ? 2 : 1; ctx.stroke();
    }
    ctx.restore();
    if (!ghost && scale * g.square >= 18) {
      ctx.fillStyle = '#111'; ctx.font = '10px sans-serif'; ctx.textAlign = 'left';
      ctx.fillText('r' + i, px(x) + L * 0.7, py(y) - L * 0.7);
    }
  }

  function draw(t, opts) {
    ctx.drawImage(stat, 0, 0);
    drawTargets(t);
    const n = D.robots.length;
    updateTrails(t, opts);
    ctx.drawImage(trails, 0, 0);
    for (let i = 0; i < n; ++i) {
      const p = Model.pose(i, t);
      if (!p) continue;
      if (opts.odom) drawRobot(i, p.ox, p.oy, p.oyaw, true, false);
      drawRobot(i, p.x, p.y, p.yaw, false, Model.phase(i, t) === 'failed');
    }
  }

  return { draw, colour };
})();
