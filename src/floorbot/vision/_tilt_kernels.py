"""Numba kernels of :mod:`floorbot.vision.tilt` (single pass over the pixels, no temporaries).

Private: the public functions in :mod:`floorbot.vision.tilt` validate inputs and document the
equations; these kernels only compute.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray


@numba.njit(cache=True, nogil=True)
def select_edge_pixels(
    gx: NDArray[np.int16],
    gy: NDArray[np.int16],
    band_index: NDArray[np.intp],
    threshold_sq: float,
    row0: int,
    col0: int,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """(u, v, g_x, g_y) of the band pixels with ``g_x² + g_y² >= threshold_sq``.

    ``band_index`` holds the flat (row-major) indices into the C-contiguous gradient images of
    the pixels inside the elevation band, in increasing order; one pass, row-major output.
    """
    n = band_index.shape[0]
    width = gx.shape[1]
    gxf = gx.ravel()
    gyf = gy.ravel()
    u = np.empty(n)
    v = np.empty(n)
    ox = np.empty(n)
    oy = np.empty(n)
    j = 0
    for t in range(n):
        k = band_index[t]
        a = np.float64(gxf[k])
        b = np.float64(gyf[k])
        if a * a + b * b >= threshold_sq:
            r = k // width
            u[j] = k - r * width + col0
            v[j] = r + row0
            ox[j] = a
            oy[j] = b
            j += 1
    return u[:j].copy(), v[:j].copy(), ox[:j].copy(), oy[:j].copy()


@numba.njit(cache=True, nogil=True)
def edge_offsets(
    u: NDArray[np.float64],
    v: NDArray[np.float64],
    gx: NDArray[np.float64],
    gy: NDArray[np.float64],
    pcx: float,
    pcy: float,
    max_offset: float,
    gain: NDArray[np.float64],
) -> tuple[
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.float64],
]:
    """Equations (4.16)-(4.17) and the ``|s_k| <= s_max`` prefilter in one pass.

    Returns ``(κ cos φ, κ sin φ, s, u - p_c,x, v - p_c,y)`` of the pixels that pass, with the
    per-pixel gain ``κ = gain[k]`` (all ones for the dissertation's Equation (4.19)).
    """
    n = u.shape[0]
    c = np.empty(n)
    s = np.empty(n)
    y = np.empty(n)
    du = np.empty(n)
    dv = np.empty(n)
    k = 0
    for i in range(n):
        a = gx[i]
        b = gy[i]
        if b < 0.0 or (b == 0.0 and a < 0.0):
            a = -a
            b = -b
        norm = math.sqrt(a * a + b * b)
        if norm == 0.0:
            continue
        a /= norm
        b /= norm
        x = u[i] - pcx
        z = v[i] - pcy
        off = a * x + b * z
        if abs(off) <= max_offset:
            c[k] = a * gain[i]
            s[k] = b * gain[i]
            y[k] = off
            du[k] = x
            dv[k] = z
            k += 1
    return c[:k], s[:k], y[:k], du[:k], dv[:k]


@numba.njit(cache=True, nogil=True)
def fit_cosine(
    c: NDArray[np.float64], s: NDArray[np.float64], y: NDArray[np.float64], keep: NDArray[np.bool_]
) -> tuple[bool, float, float, int]:
    """Least squares of Equation (4.19) on the kept pixels: (ok, A, B, n_kept)."""
    scc = 0.0
    sss = 0.0
    scs = 0.0
    scy = 0.0
    ssy = 0.0
    n = 0
    for i in range(c.shape[0]):
        if keep[i]:
            a = c[i]
            b = s[i]
            t = y[i]
            scc += a * a
            sss += b * b
            scs += a * b
            scy += a * t
            ssy += b * t
            n += 1
    det = scc * sss - scs * scs
    if n < 2 or not det > 1e-6 * n * n:
        return False, 0.0, 0.0, n
    return True, (sss * scy - scs * ssy) / det, (scc * ssy - scs * scy) / det, n


@numba.njit(cache=True, nogil=True)
def reject_refit(
    c: NDArray[np.float64],
    s: NDArray[np.float64],
    y: NDArray[np.float64],
    z: float,
    max_rounds: int,
    convergence: float,
    min_pixels: int,
) -> tuple[bool, float, float, int, int]:
    """The reject-refit scheme of Equations (4.33)-(4.35): (ok, A, B, |F_n|, fits run).

    Fit ``F_0 = F``; then repeatedly reject ``|δ_k,n| > z σ_δ,n`` and refit, until
    ``|l_n - l_(n-1)| < convergence`` or ``max_rounds`` fits. A rejection that would leave fewer
    than ``min_pixels`` pixels (or a degenerate set) ends the iteration with the current fit.
    """
    n = c.shape[0]
    keep = np.ones(n, dtype=np.bool_)
    ok, a, b, n_keep = fit_cosine(c, s, y, keep)
    if not ok:
        return False, 0.0, 0.0, n_keep, 1
    fits = 1
    l_prev = math.sqrt(a * a + b * b)
    nxt = np.empty(n, dtype=np.bool_)
    while fits < max_rounds:
        ss = 0.0
        for i in range(n):
            if keep[i]:
                d = a * c[i] + b * s[i] - y[i]
                ss += d * d
        thr = z * math.sqrt(ss / n_keep)
        m = 0
        for i in range(n):
            if keep[i] and abs(a * c[i] + b * s[i] - y[i]) <= thr:
                nxt[i] = True
                m += 1
            else:
                nxt[i] = False
        if m < min_pixels:
            break
        ok2, a2, b2, n2 = fit_cosine(c, s, y, nxt)
        if not ok2:
            break
        keep[:] = nxt
        a, b, n_keep = a2, b2, n2
        fits += 1
        l_now = math.sqrt(a * a + b * b)
        if abs(l_now - l_prev) < convergence:
            break
        l_prev = l_now
    return True, a, b, n_keep, fits


@numba.njit(cache=True, nogil=True)
def _scaramuzza_ray(
    pu: float,
    pv: float,
    minv: NDArray[np.float64],
    centre: NDArray[np.float64],
    poly: NDArray[np.float64],
) -> tuple[float, float, float]:
    """Unit camera-frame ray of a pixel, Equations (4.3)-(4.5) (as ScaramuzzaCamera.unproject)."""
    x = pu - centre[0]
    y = pv - centre[1]
    su = minv[0, 0] * x + minv[0, 1] * y
    sv = minv[1, 0] * x + minv[1, 1] * y
    rho = math.sqrt(su * su + sv * sv)
    f = 0.0
    for k in range(poly.shape[0] - 1, -1, -1):
        f = f * rho + poly[k]
    norm = math.sqrt(su * su + sv * sv + f * f)
    return su / norm, sv / norm, f / norm


@numba.njit(cache=True, nogil=True)
def scaramuzza_plane_normals(
    u: NDArray[np.float64],
    v: NDArray[np.float64],
    gx: NDArray[np.float64],
    gy: NDArray[np.float64],
    minv: NDArray[np.float64],
    centre: NDArray[np.float64],
    poly: NDArray[np.float64],
    step: float,
    tangent: bool,
) -> NDArray[np.float64]:
    """Unit plane normals m_k (N, 3) for a Scaramuzza camera (see ``tilt.plane_normals``)."""
    n = u.shape[0]
    out = np.empty((n, 3))
    for i in range(n):
        a = gx[i]
        b = gy[i]
        g = math.sqrt(a * a + b * b)
        a /= g
        b /= g
        if tangent:
            a, b = -b, a
        v0, v1, v2 = _scaramuzza_ray(u[i], v[i], minv, centre, poly)
        w0, w1, w2 = _scaramuzza_ray(u[i] + step * a, v[i] + step * b, minv, centre, poly)
        if tangent:
            m0 = v1 * w2 - v2 * w1
            m1 = v2 * w0 - v0 * w2
            m2 = v0 * w1 - v1 * w0
        else:
            d = v0 * w0 + v1 * w1 + v2 * w2
            m0 = w0 - v0 * d
            m1 = w1 - v1 * d
            m2 = w2 - v2 * d
        norm = math.sqrt(m0 * m0 + m1 * m1 + m2 * m2)
        if norm == 0.0:
            norm = 1.0
        out[i, 0] = m0 / norm
        out[i, 1] = m1 / norm
        out[i, 2] = m2 / norm
    return out
