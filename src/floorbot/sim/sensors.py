"""Simulated contact sensor (cover, marker, four LDRs) and laser ranging, as numba kernels.

The physics live here; the robot-side interpretation of the LDR readings (resting calibration,
direction and magnitude, direction calibration) is :class:`floorbot.sim.contact.ContactEstimator`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from floorbot.sim.body import S_CANG, S_COMP, S_CONTACT, S_TH, S_VT
from floorbot.sim.collision import MAT_ORDINARY, cast_ray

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
        Number of points written to ``out_pts`` (robot frame, (n, 2)).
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
        n += 1
    return n
