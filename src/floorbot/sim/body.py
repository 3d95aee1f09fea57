"""Differential-drive body, wheel encoders, cover compression and swept coverage (one kernel).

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
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from floorbot.sim.collision import move_disc, nearest_obstacle, sweep_segment_raster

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
