// The map canvas: draws map, labels, path, goal and robot in true metric scale, and turns a click
// (goal) or a drag (goal + heading) into a world pose. Geometry follows docs/ui-protocol.md: the map
// PNG's row 0 is the grid's last row (+y up); the grid origin may be rotated by origin.yaw.
"use strict";

const ROBOT_RADIUS_M = 0.177;   // Kobuki base radius, so the robot is drawn to scale
const DRAG_THRESHOLD_PX = 8;    // below this a press is a click, above it a heading drag
const ZOOM_OUT_LIMIT = 0.5;     // relative to the fitted scale
const ZOOM_IN_LIMIT = 64;       // relative to the fitted scale: a few cells fill a phone screen
const WHEEL_ZOOM_PER_PX = 0.0015;

class MapView {
  constructor(canvas, onGoal) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.onGoal = onGoal;
    this.map = null;      // {image, width, height, resolution, origin:{x,y,yaw}, frame_id}
    this.pose = null;     // {x, y, yaw, frame_id}
    this.path = null;     // {points: [[x,y],...], goal}
    this.labels = [];
    this.goal = null;     // the goal last sent from this page {x, y, yaw}
    this.press = null;    // pointer press in progress
    this.pointers = new Map();  // active pointers (id -> canvas point), for two-finger zoom
    this.pinch = null;    // two-finger zoom/pan in progress
    this.fitScale = 1;
    this.scale = 1;       // canvas px per image px
    this.offset = {x: 0, y: 0};
    this.dirty = true;
    new ResizeObserver(() => this.resize()).observe(canvas);
    canvas.addEventListener("pointerdown", (e) => this.pointerDown(e));
    canvas.addEventListener("pointermove", (e) => this.pointerMove(e));
    canvas.addEventListener("pointerup", (e) => this.pointerUp(e));
    canvas.addEventListener("pointercancel", (e) => {
      this.pointers.delete(e.pointerId);
      this.press = null; this.pinch = null; this.invalidate();
    });
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      this.zoomAt(this.eventToCanvas(e), Math.exp(-e.deltaY * WHEEL_ZOOM_PER_PX));
    }, {passive: false});
    this.resize();
    const loop = () => { if (this.dirty) this.draw(); requestAnimationFrame(loop); };
    requestAnimationFrame(loop);
  }

  invalidate() { this.dirty = true; }

  resize() {
    const ratio = window.devicePixelRatio || 1;
    const rect = this.canvas.getBoundingClientRect();
    this.canvas.width = Math.max(1, Math.round(rect.width * ratio));
    this.canvas.height = Math.max(1, Math.round(rect.height * ratio));
    this.fit();
  }

  // Fit the whole map into the canvas, keeping its aspect ratio.
  fit() {
    if (!this.map) { this.invalidate(); return; }
    const sx = this.canvas.width / this.map.width, sy = this.canvas.height / this.map.height;
    this.scale = this.fitScale = Math.min(sx, sy);
    this.offset = {x: (this.canvas.width - this.map.width * this.scale) / 2,
                   y: (this.canvas.height - this.map.height * this.scale) / 2};
    this.invalidate();
  }

  // Scales by `factor` keeping the image point under canvas point `p` in place.
  zoomAt(p, factor) {
    if (!this.map) return;
    const scale = Math.min(this.fitScale * ZOOM_IN_LIMIT,
                           Math.max(this.fitScale * ZOOM_OUT_LIMIT, this.scale * factor));
    const ix = (p.x - this.offset.x) / this.scale, iy = (p.y - this.offset.y) / this.scale;
    this.scale = scale;
    this.offset = {x: p.x - ix * scale, y: p.y - iy * scale};
    this.invalidate();
  }

  setMap(msg, image) {
    const changedSize = !this.map || this.map.width !== msg.width || this.map.height !== msg.height;
    this.map = {image, width: msg.width, height: msg.height, resolution: msg.resolution,
                origin: msg.origin, frame_id: msg.frame_id};
    if (changedSize) this.fit(); else this.invalidate();
  }

  // World point [m] -> canvas device pixel.
  worldToCanvas(x, y) {
    const m = this.map, o = m.origin, c = Math.cos(o.yaw), s = Math.sin(o.yaw);
    const dx = x - o.x, dy = y - o.y;
    const u = (c * dx + s * dy) / m.resolution, v = (-s * dx + c * dy) / m.resolution;
    return {x: this.offset.x + u * this.scale, y: this.offset.y + (m.height - v) * this.scale};
  }

  // Canvas device pixel -> world point [m].
  canvasToWorld(px, py) {
    const m = this.map, o = m.origin, c = Math.cos(o.yaw), s = Math.sin(o.yaw);
    const u = (px - this.offset.x) / this.scale, v = m.height - (py - this.offset.y) / this.scale;
    const gx = u * m.resolution, gy = v * m.resolution;
    return {x: o.x + c * gx - s * gy, y: o.y + s * gx + c * gy};
  }

  // World point [m] -> CSS pixel in the viewport (what a mouse event reports); used by tests too.
  worldToClient(x, y) {
    const p = this.worldToCanvas(x, y), rect = this.canvas.getBoundingClientRect();
    const ratio = this.canvas.width / rect.width;
    return {x: rect.left + p.x / ratio, y: rect.top + p.y / ratio};
  }

  eventToCanvas(e) {
    const rect = this.canvas.getBoundingClientRect(), ratio = this.canvas.width / rect.width;
    return {x: (e.clientX - rect.left) * ratio, y: (e.clientY - rect.top) * ratio};
  }

  pointerDown(e) {
    if (!this.map || e.button > 0) return;
    this.canvas.setPointerCapture(e.pointerId);
    const p = this.eventToCanvas(e);
    this.pointers.set(e.pointerId, p);
    if (this.pointers.size === 2) {
      // A second finger turns the gesture into zoom/pan; no goal is sent for it.
      this.press = null;
      const [a, b] = [...this.pointers.values()];
      this.pinch = {distance: Math.hypot(a.x - b.x, a.y - b.y) || 1,
                    mid: {x: (a.x + b.x) / 2, y: (a.y + b.y) / 2},
                    scale: this.scale, offset: {...this.offset}};
    } else if (this.pointers.size === 1) {
      this.press = {start: p, now: p, world: this.canvasToWorld(p.x, p.y)};
    }
    this.invalidate();
  }

  pointerMove(e) {
    if (!this.pointers.has(e.pointerId)) return;
    const p = this.eventToCanvas(e);
    this.pointers.set(e.pointerId, p);
    if (this.pinch && this.pointers.size === 2) {
      const [a, b] = [...this.pointers.values()], g = this.pinch;
      const mid = {x: (a.x + b.x) / 2, y: (a.y + b.y) / 2};
      const scale = Math.min(this.fitScale * ZOOM_IN_LIMIT, Math.max(this.fitScale * ZOOM_OUT_LIMIT,
                             g.scale * Math.hypot(a.x - b.x, a.y - b.y) / g.distance));
      const ix = (g.mid.x - g.offset.x) / g.scale, iy = (g.mid.y - g.offset.y) / g.scale;
      this.scale = scale;
      this.offset = {x: mid.x - ix * scale, y: mid.y - iy * scale};
    } else if (this.press) {
      this.press.now = p;
    }
    this.invalidate();
  }

  pointerUp(e) {
    this.pointers.delete(e.pointerId);
    if (this.pinch) {
      if (this.pointers.size === 0) this.pinch = null;
      return;
    }
    if (!this.press) return;
    const press = this.press;
    this.press = null;
    press.now = this.eventToCanvas(e);
    const goal = press.world;
    let yaw;
    if (Math.hypot(press.now.x - press.start.x, press.now.y - press.start.y) > DRAG_THRESHOLD_PX) {
      const end = this.canvasToWorld(press.now.x, press.now.y);
      yaw = Math.atan2(end.y - goal.y, end.x - goal.x);
    } else if (this.pose && this.pose.frame_id === this.map.frame_id) {
      // A plain click: face the way the robot will be driving.
      yaw = Math.atan2(goal.y - this.pose.y, goal.x - this.pose.x);
    } else {
      yaw = 0;
    }
    this.goal = {x: goal.x, y: goal.y, yaw};
    this.invalidate();
    this.onGoal(this.goal);
  }

  draw() {
    this.dirty = false;
    const ctx = this.ctx, ratio = window.devicePixelRatio || 1;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    if (!this.map) return;
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.map.image, this.offset.x, this.offset.y,
                  this.map.width * this.scale, this.map.height * this.scale);
    const pxPerM = this.scale / this.map.resolution;

    for (const label of this.labels) {
      const p = this.worldToCanvas(label.x, label.y);
      ctx.fillStyle = "#6a1b9a";
      ctx.beginPath(); ctx.arc(p.x, p.y, 4 * ratio, 0, 2 * Math.PI); ctx.fill();
      ctx.font = `${12 * ratio}px system-ui, sans-serif`;
      ctx.fillText(label.text, p.x + 6 * ratio, p.y - 4 * ratio);
    }

    if (this.path && this.path.points.length > 1 && this.path.frame_id === this.map.frame_id) {
      ctx.strokeStyle = "#1565c0"; ctx.lineWidth = 2 * ratio;
      ctx.beginPath();
      this.path.points.forEach(([x, y], i) => {
        const p = this.worldToCanvas(x, y);
        if (i === 0) ctx.moveTo(p.x, p.y); else ctx.lineTo(p.x, p.y);
      });
      ctx.stroke();
    }
    const goal = (this.path && this.path.goal) || this.goal;
    if (goal) this.drawArrow(goal, "#e65100", Math.max(0.4 * pxPerM, 14 * ratio));

    if (this.press) {
      const s = this.press.start, n = this.press.now;
      ctx.strokeStyle = "#e65100"; ctx.lineWidth = 2 * ratio;
      ctx.beginPath(); ctx.moveTo(s.x, s.y); ctx.lineTo(n.x, n.y); ctx.stroke();
    }

    if (this.pose) {
      const p = this.worldToCanvas(this.pose.x, this.pose.y);
      // In the odom fallback the pose is not in map coordinates: draw it, but faded.
      ctx.globalAlpha = this.pose.frame_id === this.map.frame_id ? 1 : 0.4;
      const r = Math.max(ROBOT_RADIUS_M * pxPerM, 5 * ratio);
      ctx.fillStyle = "#2e7d32"; ctx.strokeStyle = "#fff"; ctx.lineWidth = 1.5 * ratio;
      ctx.beginPath(); ctx.arc(p.x, p.y, r, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      // Heading: canvas y grows downward, world y upward (unless the map origin is rotated).
      const ahead = this.worldToCanvas(this.pose.x + Math.cos(this.pose.yaw) * ROBOT_RADIUS_M,
                                       this.pose.y + Math.sin(this.pose.yaw) * ROBOT_RADIUS_M);
      const len = Math.hypot(ahead.x - p.x, ahead.y - p.y) || 1;
      ctx.beginPath(); ctx.moveTo(p.x, p.y);
      ctx.lineTo(p.x + (ahead.x - p.x) / len * r * 1.6, p.y + (ahead.y - p.y) / len * r * 1.6);
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
  }

  drawArrow(pose, colour, length) {
    const ctx = this.ctx, ratio = window.devicePixelRatio || 1;
    const p = this.worldToCanvas(pose.x, pose.y);
    const q = this.worldToCanvas(pose.x + Math.cos(pose.yaw), pose.y + Math.sin(pose.yaw));
    const a = Math.atan2(q.y - p.y, q.x - p.x);
    const tip = {x: p.x + Math.cos(a) * length, y: p.y + Math.sin(a) * length};
    ctx.strokeStyle = colour; ctx.fillStyle = colour; ctx.lineWidth = 2.5 * ratio;
    ctx.beginPath(); ctx.arc(p.x, p.y, 4 * ratio, 0, 2 * Math.PI); ctx.fill();
    ctx.beginPath(); ctx.moveTo(p.x, p.y); ctx.lineTo(tip.x, tip.y); ctx.stroke();
    ctx.beginPath(); ctx.moveTo(tip.x, tip.y);
    ctx.lineTo(tip.x - Math.cos(a - 0.5) * 8 * ratio, tip.y - Math.sin(a - 0.5) * 8 * ratio);
    ctx.lineTo(tip.x - Math.cos(a + 0.5) * 8 * ratio, tip.y - Math.sin(a + 0.5) * 8 * ratio);
    ctx.closePath(); ctx.fill();
  }
}
