"""All numba kernels of the simulator, in one module.

numba's on-disk cache (``cache=True``) is keyed by the source file of each function, and a cached
kernel is not recompiled when a kernel it calls changes in another file. Keeping every kernel in
this one file makes any edit invalidate all of them together.

Sections: segment geometry (nearest segment, swept-disc contact, ray casting), coverage
rasterisation, the body cycle (:func:`advance_body`), the contact sensor
(:func:`contact_sensor`) and the lasers (:func:`cast_beams`). Coordinates are world-frame metres
unless a name says otherwise; grid cells are addressed as documented in
:mod:`floorbot.sim.collision` and :mod:`floorbot.sim.coverage`.

Body cycle
----------
:func:`advance_body` integrates one main-loop cycle (Section 2.5.1) in sub-steps. Per sub-step:

1. each wheel's speed moves towards its command by at most ``a_max dt`` (acceleration limit)
   and is clipped to ``+-v_max``;
2. the differential-drive kinematics give the forward speed ``v = (v_l + v_r) / 2`` and the yaw
   rate ``omega = (v_r - v_l) / (2 r_w)`` (main wheels at ``(0, +-r_w)``, Figure 4.19); the chord
   of the exact arc is the commanded displacement;
3. the circular body (radius ``r_r``; rotation never collides since the disc is centred on the
   robot origin) moves along the chord until contact and slides along the obstacle
   (:func:`floorbot.sim.collision.move_disc`); it never ends inside an obstacle;
4. the cover compression accumulates the commanded motion towards the touching obstacle that was
   blocked (and relaxes when moving away or losing contact);
5. the cleaning orifice (a segment of ``cleaning_width_m`` through the centre, perpendicular to
   the heading; Chapter 1 footnote 1) is rasterised over the area it swept.

Encoders measure each wheel's travel over the cycle (ground distance of the wheel contact point
plus a fraction of any blocked commanded travel) with multiplicative Gaussian noise and slip.

Sensors
-------
Simulated contact sensor (cover, marker, four LDRs) and laser ranging, as numba kernels.

The physics live here; the robot-side interpretation of the LDR readings (resting calibration,
direction and magnitude, direction calibration) is :class:`floorbot.sim.contact.ContactEstimator`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

#: Material codes of segments. ``MAT_ORDINARY`` is seen by the lasers, ``MAT_GLASS`` lets the
#: beam pass (it continues to whatever lies behind), ``MAT_ABSORB`` (chrome deflects, velvet
#: absorbs) ends the beam without a reading (Section 2.3.2.3).
MAT_ORDINARY = 0
MAT_GLASS = 1
MAT_ABSORB = 2


# ---------------------------------------------------------------------- numba kernels
@njit(cache=True)
def _cell_range(lo: float, hi: float, origin: float, cell: float, n: int) -> tuple[int, int]:
    i0 = math.floor((lo - origin) / cell)
    i1 = math.floor((hi - origin) / cell)
    i0 = min(max(i0, 0), n - 1)
    i1 = min(max(i1, 0), n - 1)
    return i0, i1


@njit(cache=True)
def _point_segment(
    px: float, py: float, ax: float, ay: float, bx: float, by: float
) -> tuple[float, float, float]:
    """Distance from p to segment ab and the closest point."""
    ex, ey = bx - ax, by - ay
    ll = ex * ex + ey * ey
    t = ((px - ax) * ex + (py - ay) * ey) / ll if ll > 0.0 else 0.0
    t = min(max(t, 0.0), 1.0)
    cx, cy = ax + t * ex, ay + t * ey
    return math.hypot(px - cx, py - cy), cx, cy


@njit(cache=True)
def nearest_obstacle(
    px: float,
    py: float,
    search_m: float,
    segs: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
) -> tuple[float, float, float]:
    """Distance from a point to the nearest segment within ``search_m``, and its closest point.

    Returns ``(search_m, nan, nan)`` if no segment lies within ``search_m`` (a lower bound).
    """
    x0, y0, cell = meta[0], meta[1], meta[2]
    nx, ny = int(meta[3]), int(meta[4])
    ix0, ix1 = _cell_range(px - search_m, px + search_m, x0, cell, nx)
    iy0, iy1 = _cell_range(py - search_m, py + search_m, y0, cell, ny)
    best, bx, by = search_m, math.nan, math.nan
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            c = iy * nx + ix
            for k in range(cell_start[c], cell_start[c + 1]):
                s = cell_items[k]
                d, cx, cy = _point_segment(px, py, segs[s, 0], segs[s, 1], segs[s, 2], segs[s, 3])
                if d < best:
                    best, bx, by = d, cx, cy
    return best, bx, by


@njit(cache=True)
def _circle_entry(px: float, py: float, dx: float, dy: float, cx: float, cy: float, r: float):
    """Smallest t >= 0 at which p + t d enters the disc (c, r); inf if never."""
    fx, fy = px - cx, py - cy
    a = dx * dx + dy * dy
    b = fx * dx + fy * dy
    c = fx * fx + fy * fy - r * r
    if b >= 0.0 or a == 0.0:
        return math.inf
    disc = b * b - a * c
    if disc < 0.0:
        return math.inf
    t = (-b - math.sqrt(disc)) / a
    return max(t, 0.0)


@njit(cache=True)
def _capsule_entry(
    px: float,
    py: float,
    dx: float,
    dy: float,
    ax: float,
    ay: float,
    bx: float,
    by: float,
    r: float,
) -> float:
    """Smallest t in [0, inf) at which the disc centre p + t d comes within r of segment ab.

    Only approaching motion counts: a disc already within r that moves away (or parallel) is
    not blocked; one that moves closer is blocked at t = 0.
    """
    d0, qx, qy = _point_segment(px, py, ax, ay, bx, by)
    if d0 < r:
        # Already inside the inflated segment (only by floating-point drift): block approach.
        if d0 <= 0.0:
            return 0.0
        if (px - qx) * dx + (py - qy) * dy < -1e-9 * d0 * math.hypot(dx, dy):
            return 0.0
        return math.inf
    ex, ey = bx - ax, by - ay
    length = math.hypot(ex, ey)
    best = math.inf
    if length > 0.0:
        mx, my = -ey / length, ex / length
        s0 = (px - ax) * mx + (py - ay) * my
        ds = dx * mx + dy * my
        if s0 < 0.0:
            s0, ds = -s0, -ds
        if ds < 0.0:
            # s0 < r here only by rounding (d0 >= r) or beyond the segment's ends (u check)
            t = max(s0 - r, 0.0) / (-ds)
            hx, hy = px + t * dx - ax, py + t * dy - ay
            u = (hx * ex + hy * ey) / length
            if 0.0 <= u <= length:
                best = t
    ta = _circle_entry(px, py, dx, dy, ax, ay, r)
    tb = _circle_entry(px, py, dx, dy, bx, by, r)
    return min(best, ta, tb)


@njit(cache=True)
def sweep_circle(
    px: float,
    py: float,
    dx: float,
    dy: float,
    r: float,
    segs: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
) -> float:
    """Fraction ``t`` in [0, 1] of the displacement ``d`` a disc of radius r can travel freely."""
    length = math.hypot(dx, dy)
    if length == 0.0:
        return 1.0
    x0, y0, cell = meta[0], meta[1], meta[2]
    nx, ny = int(meta[3]), int(meta[4])
    ix0, ix1 = _cell_range(min(px, px + dx) - r, max(px, px + dx) + r, x0, cell, nx)
    iy0, iy1 = _cell_range(min(py, py + dy) - r, max(py, py + dy) + r, y0, cell, ny)
    tmin = 1.0
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            c = iy * nx + ix
            for k in range(cell_start[c], cell_start[c + 1]):
                s = cell_items[k]
                t = _capsule_entry(
                    px, py, dx, dy, segs[s, 0], segs[s, 1], segs[s, 2], segs[s, 3], r
                )
                if t < tmin:
                    tmin = t
    return tmin


@njit(cache=True)
def move_disc(
    px: float,
    py: float,
    dx: float,
    dy: float,
    r: float,
    skin: float,
    slide: float,
    segs: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
) -> tuple[float, float, bool]:
    """Move a disc by ``d`` until contact, then slide along the obstacle.

    The disc (radius ``r``) moves along ``d`` until it comes within ``r + skin`` of a segment;
    the remaining displacement's tangential part, scaled by ``slide`` in [0, 1], is then tried
    once more. A final check guarantees that the disc never ends closer than ``r`` to any
    segment: if it would (floating-point corner cases), it stays where it was.

    Returns
    -------
    (x, y, blocked)
        New centre and whether any part of the motion was blocked.
    """
    rc = r + skin
    length = math.hypot(dx, dy)
    if length == 0.0:
        return px, py, False
    t = sweep_circle(px, py, dx, dy, rc, segs, meta, cell_start, cell_items)
    if t >= 1.0:
        nx_, ny_ = px + dx, py + dy
        blocked = False
    else:
        blocked = True
        nx_, ny_ = px + t * dx, py + t * dy
        rem_x, rem_y = (1.0 - t) * dx * slide, (1.0 - t) * dy * slide
        d, qx, qy = nearest_obstacle(nx_, ny_, rc + 1e-3, segs, meta, cell_start, cell_items)
        if slide > 0.0 and not math.isnan(qx) and d > 0.0:
            nnx, nny = (nx_ - qx) / d, (ny_ - qy) / d
            dot = rem_x * nnx + rem_y * nny
            if dot < 0.0:
                rem_x -= dot * nnx
                rem_y -= dot * nny
            t2 = sweep_circle(nx_, ny_, rem_x, rem_y, rc, segs, meta, cell_start, cell_items)
            nx_, ny_ = nx_ + t2 * rem_x, ny_ + t2 * rem_y
    dfin, _, _ = nearest_obstacle(nx_, ny_, r, segs, meta, cell_start, cell_items)
    if dfin < r:
        return px, py, True
    return nx_, ny_, blocked


@njit(cache=True)
def cast_ray(
    ox: float,
    oy: float,
    ux: float,
    uy: float,
    max_len: float,
    segs: np.ndarray,
    material: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
) -> tuple[float, int]:
    """First hit of the ray ``o + t u`` (unit ``u``, ``0 < t <= max_len``) on a non-glass segment.

    Glass segments are transparent (skipped). Returns ``(t, material)``; ``(inf, -1)`` if nothing
    is hit within ``max_len``.
    """
    x0, y0, cell = meta[0], meta[1], meta[2]
    nx, ny = int(meta[3]), int(meta[4])
    ex_, ey_ = ox + ux * max_len, oy + uy * max_len
    ix0, ix1 = _cell_range(min(ox, ex_), max(ox, ex_), x0, cell, nx)
    iy0, iy1 = _cell_range(min(oy, ey_), max(oy, ey_), y0, cell, ny)
    best, best_mat = math.inf, -1
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            c = iy * nx + ix
            for k in range(cell_start[c], cell_start[c + 1]):
                s = cell_items[k]
                if material[s] == MAT_GLASS:
                    continue
                ax, ay = segs[s, 0], segs[s, 1]
                sx, sy = segs[s, 2] - ax, segs[s, 3] - ay
                den = ux * sy - uy * sx
                if den == 0.0:
                    continue
                wx, wy = ax - ox, ay - oy
                t = (wx * sy - wy * sx) / den
                v = (wx * uy - wy * ux) / den
                if 0.0 < t <= max_len and 0.0 <= v <= 1.0 and t < best:
                    best, best_mat = t, material[s]
    return best, best_mat


# ---------------------------------------------------------------------- rasterisation
@njit(cache=True)
def _fill_triangle(
    grid: np.ndarray,
    ax: float,
    ay: float,
    bx: float,
    by: float,
    cx: float,
    cy: float,
    gx0: float,
    gy0: float,
    cell: float,
) -> None:
    """Set every grid cell whose centre lies in triangle abc (edges inclusive) to 1."""
    nrow, ncol = grid.shape
    area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    if area == 0.0:
        return
    if area < 0.0:
        bx, by, cx, cy = cx, cy, bx, by
        area = -area
    eps = -1e-9 * area
    c0 = max(math.floor((min(ax, bx, cx) - gx0) / cell - 0.5), 0)
    c1 = min(math.ceil((max(ax, bx, cx) - gx0) / cell - 0.5), ncol - 1)
    r0 = max(math.floor((min(ay, by, cy) - gy0) / cell - 0.5), 0)
    r1 = min(math.ceil((max(ay, by, cy) - gy0) / cell - 0.5), nrow - 1)
    for row in range(r0, r1 + 1):
        py = gy0 + (row + 0.5) * cell
        for col in range(c0, c1 + 1):
            px = gx0 + (col + 0.5) * cell
            w0 = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
            w1 = (cx - bx) * (py - by) - (cy - by) * (px - bx)
            w2 = (ax - cx) * (py - cy) - (ay - cy) * (px - cx)
            if w0 >= eps and w1 >= eps and w2 >= eps:
                grid[row, col] = 1


@njit(cache=True)
def sweep_segment_raster(
    grid: np.ndarray,
    ax0: float,
    ay0: float,
    bx0: float,
    by0: float,
    ax1: float,
    ay1: float,
    bx1: float,
    by1: float,
    gx0: float,
    gy0: float,
    cell: float,
) -> None:
    """Mark the cells swept by a line segment moving from ``a0 b0`` to ``a1 b1``.

    The swept region is the quadrilateral ``a0 b0 b1 a1`` (two triangles) unless the two
    segment positions cross (a turn on the spot), in which case it is the two triangles that
    meet at the crossing point. Grid rows index y, columns index x; cell ``(row, col)`` has its
    centre at ``(gx0 + (col + 0.5) cell, gy0 + (row + 0.5) cell)``.
    """
    ex0, ey0 = bx0 - ax0, by0 - ay0
    ex1, ey1 = bx1 - ax1, by1 - ay1
    den = ex0 * ey1 - ey0 * ex1
    if den != 0.0:
        wx, wy = ax1 - ax0, ay1 - ay0
        s = (wx * ey1 - wy * ex1) / den
        u = (wx * ey0 - wy * ex0) / den
        if 0.0 < s < 1.0 and 0.0 < u < 1.0:
            xx, xy = ax0 + s * ex0, ay0 + s * ey0
            _fill_triangle(grid, xx, xy, bx0, by0, bx1, by1, gx0, gy0, cell)
            _fill_triangle(grid, xx, xy, ax0, ay0, ax1, ay1, gx0, gy0, cell)
            return
    _fill_triangle(grid, ax0, ay0, bx0, by0, bx1, by1, gx0, gy0, cell)
    _fill_triangle(grid, ax0, ay0, bx1, by1, ax1, ay1, gx0, gy0, cell)


# ---------------------------------------------------------------------- body cycle
# State vector layout (float64).
S_X, S_Y, S_TH, S_VL, S_VR = 0, 1, 2, 3, 4
S_COMP = 5  # cover compression c (m)
S_CANG = 6  # world direction from the centre to the touched obstacle
S_ENC_L, S_ENC_R = 7, 8  # fractional tick accumulators
S_VT = 9  # tangential slip speed of the cover surface against the obstacle (m/s)
S_CONTACT = 10  # 1.0 while touching
S_DIST = 11  # total path length driven (m)
STATE_SIZE = 12

# Parameter vector layout.
P_R, P_RW, P_DT, P_NSUB, P_AMAX, P_VMAX, P_SKIN, P_SLIDE, P_TOL = 0, 1, 2, 3, 4, 5, 6, 7, 8
P_HALFW, P_SPIN, P_CCAP, P_TPM, P_NOISE, P_SLIP, P_RC = 9, 10, 11, 12, 13, 14, 15
PARAM_SIZE = 16

# Output vector layout.
O_TICKS_L, O_TICKS_R, O_BLOCKED, O_NEWCONTACT, O_DIST, O_ROUGH, O_V = 0, 1, 2, 3, 4, 5, 6
OUT_SIZE = 7


@njit(cache=True)
def _height_at(hgrid: np.ndarray, x: float, y: float, gx0: float, gy0: float, cell: float):
    col = math.floor((x - gx0) / cell)
    row = math.floor((y - gy0) / cell)
    if 0 <= row < hgrid.shape[0] and 0 <= col < hgrid.shape[1]:
        return hgrid[row, col]
    return 0.0


@njit(cache=True)
def _contact_heights(
    hgrid: np.ndarray, x: float, y: float, th: float, rw: float, rc: float, gmeta: np.ndarray
) -> tuple[float, float, float]:
    c, s = math.cos(th), math.sin(th)
    gx0, gy0, cell = gmeta[0], gmeta[1], gmeta[2]
    hl = _height_at(hgrid, x - s * rw, y + c * rw, gx0, gy0, cell)
    hr = _height_at(hgrid, x + s * rw, y - c * rw, gx0, gy0, cell)
    hc = _height_at(hgrid, x - c * rc, y - s * rc, gx0, gy0, cell)
    return hl, hr, hc


@njit(cache=True)
def advance_body(
    state: np.ndarray,
    cmd_l: float,
    cmd_r: float,
    p: np.ndarray,
    noise: np.ndarray,
    segs: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
    cov: np.ndarray,
    hgrid: np.ndarray,
    gmeta: np.ndarray,
    out: np.ndarray,
) -> None:
    """Advance the body by one main-loop cycle in place (see the module docstring).

    Parameters
    ----------
    state : (STATE_SIZE,) float64
        Body state, updated in place.
    cmd_l, cmd_r : float
        Commanded wheel speeds (m/s).
    p : (PARAM_SIZE,) float64
        Packed parameters (see ``P_*``).
    noise : (>= 2,) float64
        Standard normal draws for the two encoders.
    segs, meta, cell_start, cell_items
        Body-band segment index (:class:`floorbot.sim.collision.SegmentIndex`).
    cov : (rows, cols) uint8
        Coverage grid, updated in place (row = y, col = x).
    hgrid : (rows, cols) float64
        Floor-feature heights on the same grid.
    gmeta : (3,) float64
        ``(x0, y0, cell)`` of the coverage/height grid.
    out : (OUT_SIZE,) float64
        Per-cycle outputs (see ``O_*``).
    """
    r, rw, dt = p[P_R], p[P_RW], p[P_DT]
    nsub = int(p[P_NSUB])
    amax, vmax = p[P_AMAX], p[P_VMAX]
    skin, slide, tol = p[P_SKIN], p[P_SLIDE], p[P_TOL]
    halfw, spin, ccap = p[P_HALFW], p[P_SPIN], p[P_CCAP]
    gx0, gy0, gcell = gmeta[0], gmeta[1], gmeta[2]
    search = r + skin + tol + 0.05

    x, y, th = state[S_X], state[S_Y], state[S_TH]
    vl, vr = state[S_VL], state[S_VR]
    comp = state[S_COMP]
    was_contact = state[S_CONTACT] > 0.5
    h0l, h0r, h0c = _contact_heights(hgrid, x, y, th, rw, p[P_RC], gmeta)
    cmd_l = min(max(cmd_l, -vmax), vmax)
    cmd_r = min(max(cmd_r, -vmax), vmax)
    wl_tot, wr_tot = 0.0, 0.0
    dist_cycle = 0.0
    n_blocked = 0
    in_contact = was_contact
    dv = amax * dt
    # free distance known from the previous query (lower bound of the gap)
    dprev, _, _ = nearest_obstacle(x, y, search, segs, meta, cell_start, cell_items)
    for _ in range(nsub):
        vl += min(max(cmd_l - vl, -dv), dv)
        vr += min(max(cmd_r - vr, -dv), dv)
        v = 0.5 * (vl + vr)
        om = (vr - vl) / (2.0 * rw)
        dth = om * dt
        chord = v * dt if abs(dth) < 1e-12 else 2.0 * (v / om) * math.sin(0.5 * dth)
        hm = th + 0.5 * dth
        cdx, cdy = chord * math.cos(hm), chord * math.sin(hm)
        if abs(chord) < dprev - r - skin:
            nx_, ny_, blocked = x + cdx, y + cdy, False
        else:
            nx_, ny_, blocked = move_disc(
                x, y, cdx, cdy, r, skin, slide, segs, meta, cell_start, cell_items
            )
        adx, ady = nx_ - x, ny_ - y
        # coverage: orifice segment before and after
        c0, s0 = math.cos(th), math.sin(th)
        th_new = th + dth
        c1, s1 = math.cos(th_new), math.sin(th_new)
        sweep_segment_raster(
            cov,
            x + s0 * halfw,
            y - c0 * halfw,
            x - s0 * halfw,
            y + c0 * halfw,
            nx_ + s1 * halfw,
            ny_ - c1 * halfw,
            nx_ - s1 * halfw,
            ny_ + c1 * halfw,
            gx0,
            gy0,
            gcell,
        )
        # wheel travel: achieved forward motion along the mid heading, plus the rotation
        s_act = adx * math.cos(hm) + ady * math.sin(hm)
        s_cmd = chord
        wl_act, wr_act = s_act - rw * dth, s_act + rw * dth
        wl_cmd, wr_cmd = s_cmd - rw * dth, s_cmd + rw * dth
        wl_tot += wl_act + spin * (wl_cmd - wl_act)
        wr_tot += wr_act + spin * (wr_cmd - wr_act)
        dist_cycle += math.hypot(adx, ady)
        if blocked:
            n_blocked += 1
        # cover compression
        d, qx, qy = nearest_obstacle(nx_, ny_, search, segs, meta, cell_start, cell_items)
        dprev = d
        if d - r <= tol and not math.isnan(qx):
            ux, uy = (qx - nx_) / d, (qy - ny_) / d
            u_cmd = cdx * ux + cdy * uy
            u_act = adx * ux + ady * uy
            if u_cmd > 0.0:
                comp += u_cmd - u_act
            else:
                comp += u_cmd
            comp = min(max(comp, 0.0), ccap)
            state[S_CANG] = math.atan2(uy, ux)
            # tangential speed of the cover surface relative to the obstacle (CCW positive)
            tx, ty = -uy, ux
            state[S_VT] = (adx * tx + ady * ty) / dt + om * r
            if not in_contact:
                in_contact = True
        else:
            comp = 0.0
            in_contact = False
            state[S_VT] = 0.0
        x, y, th = nx_, ny_, th_new
    th = math.atan2(math.sin(th), math.cos(th))
    # encoders
    tpm, nf, slip = p[P_TPM], p[P_NOISE], p[P_SLIP]
    meas_l = wl_tot * (1.0 + slip) + nf * abs(wl_tot) * noise[0]
    meas_r = wr_tot * (1.0 + slip) + nf * abs(wr_tot) * noise[1]
    acc_l0, acc_r0 = state[S_ENC_L], state[S_ENC_R]
    acc_l1, acc_r1 = acc_l0 + meas_l * tpm, acc_r0 + meas_r * tpm
    out[O_TICKS_L] = math.floor(acc_l1) - math.floor(acc_l0)
    out[O_TICKS_R] = math.floor(acc_r1) - math.floor(acc_r0)
    h1l, h1r, h1c = _contact_heights(hgrid, x, y, th, rw, p[P_RC], gmeta)
    rough = (h1l > 0.0 or h1r > 0.0 or h1c > 0.0) or (h1l != h0l or h1r != h0r or h1c != h0c)
    out[O_BLOCKED] = n_blocked
    out[O_NEWCONTACT] = 1.0 if (in_contact and not was_contact) else 0.0
    out[O_DIST] = dist_cycle
    out[O_ROUGH] = 1.0 if rough else 0.0
    out[O_V] = 0.5 * (vl + vr)
    state[S_X], state[S_Y], state[S_TH] = x, y, th
    state[S_VL], state[S_VR] = vl, vr
    state[S_COMP] = comp
    state[S_ENC_L], state[S_ENC_R] = acc_l1, acc_r1
    state[S_CONTACT] = 1.0 if in_contact else 0.0
    state[S_DIST] += dist_cycle


# ---------------------------------------------------------------------- sensors
# Contact parameter vector layout.
C_MAXSHIFT, C_BIAS, C_DRAG, C_SPOT, C_NOISE, C_ADC = 0, 1, 2, 3, 4, 5
C_FALSE, C_VIBP, C_VIBS, C_VIBV, C_VMAX = 6, 7, 8, 9, 10
CPARAM_SIZE = 11

# Laser parameter vector layout.
L_RANGE, L_SIG0, L_SIGQ, L_MISS, L_SPUR, L_MOUNT = 0, 1, 2, 3, 4, 5
LPARAM_SIZE = 6


@njit(cache=True)
def contact_sensor(
    state: np.ndarray,
    cp: np.ndarray,
    ldr_pos: np.ndarray,
    gains: np.ndarray,
    offsets: np.ndarray,
    nrm: np.ndarray,
    uni: np.ndarray,
    rough: bool,
    v_fwd: float,
    out_ldr: np.ndarray,
    out_disp: np.ndarray,
) -> None:
    """Marker displacement and the four LDR readings for the current body state.

    The cover is pushed away from the touched obstacle by ``max_shift tanh(c / max_shift)``
    along the contact direction ``phi`` (robot frame) rotated by the friction bias
    ``bias sin(2 phi)``, and dragged against the sliding direction of its surface. Vibration on
    rough ground (a wheel contact point on a floor feature, or crossing one) jolts the cover
    forward with probability ``vib_prob`` per cycle when driving faster than ``vib_speed``,
    which reads as a rearward contact (Section 2.5.3). LDR ``i`` at ``ldr_pos[i]`` reads
    ``offsets[i] + gains[i] exp(-|ldr_pos[i] - D|^2 / (2 w^2)) + noise``, clipped to the ADC.

    Parameters
    ----------
    state : (STATE_SIZE,) float64
        Body state after the cycle.
    cp : (CPARAM_SIZE,) float64
        Packed contact parameters (``C_*``).
    ldr_pos : (4, 2) float64
        LDR positions around the LED, robot frame.
    gains, offsets : (4,) float64
        Per-sensor gain and resting offset (counts).
    nrm : (>= 4,) float64
        Standard normal draws (reading noise).
    uni : (>= 2,) float64
        Uniform draws (vibration trigger and amplitude).
    rough : bool
        Whether the robot is on or crossing a floor feature.
    v_fwd : float
        Forward speed (m/s).
    out_ldr : (4,) float64
        Readings (counts), written.
    out_disp : (2,) float64
        True marker displacement in the robot frame (m), written.
    """
    dx, dy = 0.0, 0.0
    comp = state[S_COMP]
    if state[S_CONTACT] > 0.5 and comp > 0.0:
        smax = cp[C_MAXSHIFT]
        phi = state[S_CANG] - state[S_TH]
        shift = smax * math.tanh(comp / smax)
        ang = phi + cp[C_BIAS] * math.sin(2.0 * phi)
        drag = cp[C_DRAG] * min(max(state[S_VT] / cp[C_VMAX], -1.0), 1.0)
        dx = shift * (-math.cos(ang) + drag * math.sin(phi))
        dy = shift * (-math.sin(ang) - drag * math.cos(phi))
    if cp[C_FALSE] > 0.5 and rough and v_fwd > cp[C_VIBV] and uni[0] < cp[C_VIBP]:
        dx += cp[C_VIBS] * (0.5 + 0.5 * uni[1])
    out_disp[0], out_disp[1] = dx, dy
    w2 = 2.0 * cp[C_SPOT] * cp[C_SPOT]
    for i in range(4):
        ex, ey = ldr_pos[i, 0] - dx, ldr_pos[i, 1] - dy
        val = offsets[i] + gains[i] * math.exp(-(ex * ex + ey * ey) / w2) + cp[C_NOISE] * nrm[i]
        out_ldr[i] = min(max(val, 0.0), cp[C_ADC])


@njit(cache=True)
def cast_beams(
    x: float,
    y: float,
    th: float,
    beams: np.ndarray,
    mount: np.ndarray,
    beam_dir: np.ndarray,
    lp: np.ndarray,
    nrm: np.ndarray,
    uni: np.ndarray,
    segs: np.ndarray,
    material: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
    out_pts: np.ndarray,
) -> int:
    """One obstacle-detection image: cast the active beams, return the number of points.

    Each beam ``k`` starts at ``mount[k]`` (robot frame) and points along ``beam_dir[k]``
    (robot-frame angle). It is traced to the first laser-band segment that is not glass (glass
    is transparent) but only as far as the point stays within ``max_range`` of the robot centre.
    A hit on a chrome/velvet segment gives no reading; a hit on an ordinary surface is lost with
    probability ``miss`` and otherwise reported at the true beam length plus Gaussian noise of
    ``sigma0 + sigq t^2``. With probability ``spur`` a beam instead reports a spurious point at
    a uniformly random length. Draws per beam slot are fixed (three uniforms, one normal), so
    the random stream does not depend on what the beams hit.

    Returns
    -------
    int
        Number of rows written to ``out_pts`` ((n, 4), robot frame): each point and the
        origin of its beam (``mount[k]``).
    """
    c, s = math.cos(th), math.sin(th)
    rmax = lp[L_RANGE]
    n = 0
    for j in range(beams.shape[0]):
        k = beams[j]
        mx, my = mount[k, 0], mount[k, 1]
        ux, uy = math.cos(beam_dir[k]), math.sin(beam_dir[k])
        mu = mx * ux + my * uy
        disc = mu * mu - (mx * mx + my * my) + rmax * rmax
        if disc <= 0.0:
            continue
        tmax = -mu + math.sqrt(disc)
        if tmax <= 0.0:
            continue
        u_miss, u_spur, u_range = uni[3 * j], uni[3 * j + 1], uni[3 * j + 2]
        if u_spur < lp[L_SPUR]:
            t = u_range * tmax
        else:
            ox, oy = x + c * mx - s * my, y + s * mx + c * my
            wx, wy = c * ux - s * uy, s * ux + c * uy
            t, mat = cast_ray(ox, oy, wx, wy, tmax, segs, material, meta, cell_start, cell_items)
            if mat != MAT_ORDINARY or u_miss < lp[L_MISS]:
                continue
            t = t + (lp[L_SIG0] + lp[L_SIGQ] * t * t) * nrm[j]
            if t <= 0.0:
                continue
        px, py = mx + t * ux, my + t * uy
        if px * px + py * py > rmax * rmax:
            continue
        out_pts[n, 0], out_pts[n, 1] = px, py
        out_pts[n, 2], out_pts[n, 3] = mx, my
        n += 1
    return n
