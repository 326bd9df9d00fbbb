// replay.html, part 1: the episode's data (embedded as JSON by `arena view`) and what holds at a
// time t: each robot's pose (interpolated between trajectory samples), its phase and target,
// each target's state. No drawing here (replay_draw.js).
'use strict';
const D = JSON.parse(document.getElementById('replay-data').textContent);

const Model = (() => {
  const robots = D.robots;
  const traj = D.traj;
  const M = D.msgs;
  const nMsgs = M.t.length;
  const tEnd = D.t_end;

  // Last index i with a[i] <= t (-1 when t is before a[0]).
  function floorIndex(a, t) {
    let lo = 0, hi = a.length - 1, best = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (a[mid] <= t) { best = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    return best;
  }

  function lerpAngle(a, b, f) {
    let d = b - a;
    while (d > Math.PI) d -= 2 * Math.PI;
    while (d < -Math.PI) d += 2 * Math.PI;
    return a + d * f;
  }

  // Robot i's pose at t: ground truth (x, y, yaw) and odometry (ox, oy, oyaw). At a sample's
  // own time it is that sample exactly; between samples, linear (yaw the short way round).
  function pose(i, t) {
    const tr = traj[i];
    if (!tr || tr.t.length === 0) return null;
    let k = floorIndex(tr.t, t);
    if (k < 0) k = 0;
    const n = tr.t.length;
    if (k >= n - 1 || tr.t[k] === t) {
      return { k, x: tr.x[k], y: tr.y[k], yaw: tr.yaw[k], ox: tr.ox[k], oy: tr.oy[k], oyaw: tr.oyaw[k] };
    }
    const f = (t - tr.t[k]) / (tr.t[k + 1] - tr.t[k]);
    const l = (a) => a[k] + (a[k + 1] - a[k]) * f;
    return { k, x: l(tr.x), y: l(tr.y), yaw: lerpAngle(tr.yaw[k], tr.yaw[k + 1], f),
             ox: l(tr.ox), oy: l(tr.oy), oyaw: lerpAngle(tr.oyaw[k], tr.oyaw[k + 1], f) };
  }

  // Speed of robot i around t (m/s), from the neighbouring samples.
  function speed(i, t) {
    const tr = traj[i];
    if (!tr || tr.t.length < 2) return 0;
    let k = Math.max(0, Math.min(floorIndex(tr.t, t), tr.t.length - 2));
    const dt = tr.t[k + 1] - tr.t[k];
    return dt > 0 ? Math.hypot(tr.x[k + 1] - tr.x[k], tr.y[k + 1] - tr.y[k]) / dt : 0;
  }

  const isMission = D.replan !== 'none';
  const targets = D.targets;

  // What a target is at t: hidden (not yet appeared), open, assigned, served or cancelled.
  function targetState(j, t) {
    const g = targets[j];
    if (g.served_s !== null && t >= g.served_s) return { s: 'served', by: g.served_by, at: g.served_s };
    if (g.cancelled_s !== null && t >= g.cancelled_s) return { s: 'cancelled', at: g.cancelled_s };
    if (t < g.appear_s) return { s: 'hidden' };
    const who = [];
    for (const r of robots) if (robotTargets(t)[r.index] === j) who.push(r.index);
    if (who.length > 0) return { s: 'assigned', to: who };
    return { s: 'open' };
  }

  // The target robot i is after at t, or null. One-shot: its decided target from the decision
  // on. Missions: its tasks in order; a task ends when the robot served it, or when another
  // robot served it or it was cancelled; it starts once first assigned and the previous ended.
  function robotTarget(i, t) {
    const r = robots[i];
    if (r.failed_s !== null && t >= r.failed_s) return null;
    if (!isMission) return (r.target !== null && t >= D.decision_s) ? r.target : null;
    let start = 0;
    for (const task of r.tasks) {
      const g = targets[task];
      if (!g) continue;
      const begin = Math.max(start, g.assigned_s === null ? Infinity : g.assigned_s);
      let end = Infinity;
      if (g.served_s !== null) end = g.served_s;
      if (g.cancelled_s !== null) end = Math.min(end, g.cancelled_s);
      if (end <= begin) continue;  // served by someone else or cancelled before this robot began
      if (t < begin) return null;
      if (t < end) return task;
      start = end;
    }
    return null;
  }

  // Every robot's target at t, computed once per time.
  let cacheT = NaN, cacheTargets = [];
  function robotTargets(t) {
    if (t !== cacheT) {
      cacheTargets = robots.map((r) => robotTarget(r.index, t));
      cacheT = t;
    }
    return cacheTargets;
  }

  // Robot i's phase at t: failed, deciding, driving, serving or idle (derived from the recorded
  // times and poses: docs/replay.md).
  function phase(i, t) {
    const r = robots[i];
    if (r.failed_s !== null && t >= r.failed_s) return 'failed';
    const target = robotTargets(t)[i];
    if (target === null) {
      if (t < D.decision_s) return 'deciding';  // before the team's first decision
      return 'idle';
    }
    const p = pose(i, t);
    const g = targets[target];
    const near = p && Math.hypot(p.x - g.x, p.y - g.y) <= D.serve_radius_m;
    if (near && speed(i, t) < 0.02) return 'serving';
    return 'driving';
  }

  // The messages.jsonl record m as its JSON line's fields (wall_s aside).
  function messageFields(m) {
    const o = { sim_s: M.t[m], at: D.endpoints[M.at[m]], src: D.endpoints[M.src[m]],
                dst: D.endpoints[M.dst[m]], transport: M.tr[m] ? 'tcp' : 'udp', bytes: M.bytes[m],
                type: D.types[M.type[m]], verdict: D.verdicts[M.verdict[m]] };
    if (M.reason[m] >= 0) o.reason = D.reasons[M.reason[m]];
    return o;
  }

  // For each record that is not a send, the index of the send it answers (the latest record
  // with verdict sent from the same sender and of the same type at or before it), else -1.
  const sentFrom = new Int32Array(nMsgs).fill(-1);
  (() => {
    const sentV = D.verdicts.indexOf('sent');
    const last = new Map();
    for (let m = 0; m < nMsgs; ++m) {
      const key = M.src[m] * 65536 + M.type[m];
      if (M.verdict[m] === sentV) last.set(key, m);
      else if (last.has(key)) sentFrom[m] = last.get(key);
    }
  })();

  return { D, robots, targets, traj, M, nMsgs, tEnd, floorIndex, pose, speed, targetState,
           robotTarget, robotTargets, phase, messageFields, sentFrom, isMission };
})();
