// replay.html, part 4: the controls (play, pause, speed, slider, keys, #t=SECONDS), the side
// panel, the filters, and #replay-state (JSON of what is shown, for tests and scripts).
'use strict';
(() => {
  const $ = (id) => document.getElementById(id);
  const tEnd = Model.tEnd;
  let t = 0, playing = false, speed = 1, lastWall = 0, frames = 0, panelWall = -1e9;
  const opts = { trails: true, odom: false };

  $('title').textContent = D.name;
  $('outcome').textContent = D.outcome;
  $('outcome').className = 'outcome ' + (D.outcome === 'completed' ? 'completed' : 'bad');
  $('subtitle').textContent = `${D.robots.length} robots, ${D.targets.length} targets, ` +
      `${D.allocator}, ${D.planner}${Model.isMission ? ', replan ' + D.replan : ''}, ` +
      `${Model.nMsgs} messages` + (D.reason ? ` - ${D.reason}` : '');
  $('slider').max = String(tEnd);

  const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
  const fmtTarget = (j) => (j === null || j === undefined ? '-' : 't' + j);

  function panel() {
    const rows = D.robots.map((r) => {
      const ph = Model.phase(r.index, t);
      // Small teams: the whole view; large ones: how far it is from the targets as run.
      const view = r.view.length === 0 ? '' : D.robots.length <= 12 ? r.view.map((v, k) => `r${k}:${fmtTarget(v)}`).join(' ')
        : (() => { const d = r.view.filter((v, k) => v !== D.robots[k].target).length;
                   return d === 0 ? 'as run' : `${d} robots differ from the run`; })();
      return `<tr><td>r${r.index}</td><td class="phase-${ph}">${ph}</td>` +
             `<td>${fmtTarget(Model.robotTargets(t)[r.index])}</td><td>${esc(view) || '-'}</td></tr>`;
    }).join('');
    const groups = { open: [], assigned: [], served: [], cancelled: [], hidden: [] };
    for (const g of D.targets) {
      const st = Model.targetState(g.index, t);
      let s = 't' + g.index;
      if (st.s === 'assigned') s += ' (' + st.to.map((i) => 'r' + i).join(',') + ')';
      if (st.s === 'served') s += ` (r${st.by}, ${st.at.toFixed(1)} s)`;
      groups[st.s].push(s);
    }
    const line = (k, label) => `<tr><th>${label}</th><td>${groups[k].length}</td><td>${groups[k].join(', ') || '-'}</td></tr>`;
    $('panel').innerHTML =
      `<h2>Robots at ${t.toFixed(2)} s</h2><table><tr><th>robot</th><th>phase</th><th>target</th>` +
      `<th>its final view of the assignment</th></tr>${rows}</table>` +
      `<h2>Targets</h2><table>${line('served', 'served')}${line('assigned', 'assigned')}` +
      `${line('open', 'open')}${line('cancelled', 'cancelled')}${line('hidden', 'not yet known')}</table>`;
  }

  function writeState() {
    const robots = D.robots.map((r) => {
      const p = Model.pose(r.index, t);
      return { index: r.index, x: p ? p.x : null, y: p ? p.y : null, yaw: p ? p.yaw : null };
    });
    const sh = Timeline.shown();
    const phases = D.robots.map((r) => Model.phase(r.index, t));
    const targets = D.targets.map((g) => Model.targetState(g.index, t).s);
    $('replay-state').textContent = JSON.stringify({ t, robots, messages_total: Model.nMsgs,
      messages_in_view: sh.n, binned: sh.binned, playing, speed, phases, targets });
  }

  function draw(force) {
    Arena.draw(t, opts);
    Timeline.draw(t);
    $('slider').value = String(t);
    $('clock').textContent = `${t.toFixed(2)} / ${tEnd.toFixed(2)} s`;
    const now = performance.now();
    if (force || now - panelWall > 150) { panel(); panelWall = now; }
    writeState();
    ++frames;
  }

  function seek(s) {
    t = Math.max(0, Math.min(tEnd, Number(s) || 0));
    draw(true);
  }

  function tick(now) {
    if (!playing) return;
    t += (now - lastWall) / 1000 * speed;
    lastWall = now;
    if (t >= tEnd) { t = tEnd; playing = false; $('play').textContent = 'Play'; draw(true); return; }
    draw(false);
    requestAnimationFrame(tick);
  }
  function play() {
    if (playing) return;
    if (t >= tEnd) t = 0;
    playing = true; lastWall = performance.now(); $('play').textContent = 'Pause';
    requestAnimationFrame(tick);
  }
  function pause() {
    playing = false; $('play').textContent = 'Play';
    history.replaceState(null, '', '#t=' + t.toFixed(2));
    draw(true);
  }
  function setSpeed(s) {
    speed = s; $('speed').value = String(s);
  }

  // Filters: one checkbox per message type (with its colour), one robot selector.
  const f = $('filters');
  f.innerHTML = '<b>types</b> ' + D.types.map((ty, k) =>
    `<label><input type="checkbox" data-type="${k}" checked><span class="swatch" style="background:${Timeline.typeColour(k)}"></span>${esc(ty)}</label>`).join('') +
    ' <label><b>robot</b> <select id="robot-filter"><option value="-1">all</option>' +
    D.robots.map((r) => `<option value="${r.index}">r${r.index}</option>`).join('') + '</select></label>' +
    ' <span>&#x2716; dropped &#x25A0; rejected &#x25CB; ignored</span>';
  f.addEventListener('change', (e) => {
    const k = e.target.dataset.type;
    if (k !== undefined) Timeline.setType(Number(k), e.target.checked);
    if (e.target.id === 'robot-filter') Timeline.setRobot(Number(e.target.value));
    draw(true);
  });

  $('play').addEventListener('click', () => (playing ? pause() : play()));
  $('speed').addEventListener('change', (e) => setSpeed(Number(e.target.value)));
  $('slider').addEventListener('input', (e) => seek(e.target.value));
  $('show-trails').addEventListener('change', (e) => { opts.trails = e.target.checked; draw(true); });
  $('show-odom').addEventListener('change', (e) => { opts.odom = e.target.checked; draw(true); });
  const speeds = [0.25, 0.5, 1, 2, 4, 8, 16];
  document.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'SELECT' || (e.target.tagName === 'INPUT' && e.target.type !== 'range')) return;
    const step = e.shiftKey ? 0.1 : 1;
    if (e.key === ' ') { playing ? pause() : play(); }
    else if (e.key === 'ArrowRight') seek(t + step);
    else if (e.key === 'ArrowLeft') seek(t - step);
    else if (e.key === 'ArrowUp') setSpeed(speeds[Math.min(speeds.length - 1, speeds.indexOf(speed) + 1)]);
    else if (e.key === 'ArrowDown') setSpeed(speeds[Math.max(0, speeds.indexOf(speed) - 1)]);
    else if (e.key === 'Home') seek(0);
    else if (e.key === 'End') seek(tEnd);
    else return;
    e.preventDefault();
  });

  // Timeline: wheel zooms around the pointer's time, a click on a message shows it, elsewhere seeks.
  const tl = Timeline.canvas;
  const at = (e) => { const b = tl.getBoundingClientRect(); return [e.clientX - b.left, e.clientY - b.top]; };
  tl.addEventListener('wheel', (e) => {
    const [x] = at(e);
    Timeline.zoom(e.deltaY > 0 ? 1.25 : 0.8, Timeline.tOf(x));
    e.preventDefault(); draw(true);
  }, { passive: false });
  let dragging = false;
  tl.addEventListener('mousedown', (e) => {
    const [x, y] = at(e);
    const m = Timeline.pick(x, y);
    if (m !== null) {
      const o = Model.messageFields(m), s = Model.sentFrom[m];
      $('msg-info').textContent = JSON.stringify(o) + (s >= 0 ? `\nsent at ${Model.M.t[s]} s by ${o.src}` : '');
      return;
    }
    dragging = true; seek(Timeline.tOf(x));
  });
  tl.addEventListener('mousemove', (e) => { if (dragging) seek(Timeline.tOf(at(e)[0])); });
  window.addEventListener('mouseup', () => { dragging = false; });

  const fromHash = () => { const m = /t=([0-9.eE+-]+)/.exec(location.hash); return m ? Number(m[1]) : null; };
  window.addEventListener('hashchange', () => { const h = fromHash(); if (h !== null) seek(h); });

  seek(fromHash() ?? 0);
  window.replay = { seek, play, pause, setSpeed, frames: () => frames, tEnd,
                    loadMs: performance.now() };
})();
