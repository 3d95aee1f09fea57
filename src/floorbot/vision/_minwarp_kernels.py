"""Compiled small-integer kernels of min-warping (private; see :mod:`floorbot.vision.minwarp`).

All kernels are ``@njit(cache=True, nogil=True)`` single-threaded loops over ``int16`` / ``uint8`` /
``uint16`` / ``int32`` data, written so that LLVM vectorizes the innermost loop (contiguous
arrays, no negative indices, one absolute difference per statement).

Index conventions (shared with ``minwarp.py``):

* ``w`` image columns; snapshot column ``i``, current-view column ``j``; ``delta = (j - i) mod w``.
* Scale-plane stack in *diagonal* layout: ``sps[k, delta, i] = d_k(i, (i + delta) mod w)``, uint8.
* Shuffled stack for the vectorized search (built with numpy in ``minwarp.py``):
  ``shuf[k, delta, res, q] = sps[k, delta, res + step * (q mod n_alpha)]`` for
  ``res < step = w // n_alpha`` and ``q < n_alpha + 96``, so that the snapshot columns
  ``i = x + step * a`` of consecutive alpha indices ``a`` are contiguous for every template
  column x; planes ``j K + k`` hold minima over windows of ``2**j`` consecutive deltas.
* Template in CSR form: entries ``t_start[x] .. t_start[x] + t_len[x] - 1`` of ``t_y`` (parallax in
  columns, signed) and ``t_k`` (scale plane) for relative column ``x = (i - j_alpha) mod w``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

UINT8_MAX = 255
SEARCH_LANES = (48, 96)  # lane counts of the compiled search kernels (row padding: max)
# (a constant 32-lane loop gets fully unrolled and then not re-vectorized: 48 and 96 vectorize)


@njit(cache=True, nogil=True, boundscheck=False)
def column_distances(s_pm, s_sums, c_pm2, c_sums2, plane_s, plane_c, post_scale, sps):
    """Fill the scale-plane stack ``sps`` (K, w, w) uint8 in diagonal layout.

    ``s_pm`` (M, 2R, w) uint8 holds, per magnification, the positive parts ``e+ = max(e, 0)`` of
    the R edge rows followed by the negative parts ``e- = max(-e, 0)``; ``c_pm2`` (M, 2R, 2w) the
    same for the current view, repeated twice along columns so that column ``i + delta`` of it is
    column ``(i + delta) mod w``. ``s_sums`` (M, w) and ``c_sums2`` (M, 2w) float32 are the column
    sums of ``|e|``. Plane k compares magnification ``plane_s[k]`` of the snapshot with
    ``plane_c[k]`` of the current view.

    Per row, ``|a - b| + ||a| - |b|| = 2 max(|a+ - b+|, |a- - b-|)``, so the uint8 value
    ``max(|a+ - b+|, |a- - b-|)`` summed in uint16 (at most R * 255) is ``(SAD + SADA) / 2``, and
    the stored distance is ``min(255, round(post_scale * (SAD + SADA) / (2 (sum|a| + sum|b|))))``
    -- the post-scaled mean of NSAD and NSADA; 0 for two edge-free columns.
    """
    n_planes = plane_s.shape[0]
    rows = s_pm.shape[1] // 2
    w = s_pm.shape[2]
    acc = np.empty(w, np.uint16)
    one = np.float32(1.0)
    half = np.float32(0.5)
    top = np.float32(255.0)
    for k in range(n_planes):
        a_img = s_pm[plane_s[k]]
        b_img = c_pm2[plane_c[k]]
        sa = s_sums[plane_s[k]]
        sb = c_sums2[plane_c[k]]
        for delta in range(w):
            acc[:] = 0
            for r in range(rows):
                ap_row = a_img[r]
                an_row = a_img[r + rows]
                bp_row = b_img[r]
                bn_row = b_img[r + rows]
                for i in range(w):
                    ap = ap_row[i]
                    bp = bp_row[i + delta]
                    an = an_row[i]
                    bn = bn_row[i + delta]
                    u = np.uint8(max(ap, bp) - min(ap, bp))
                    v = np.uint8(max(an, bn) - min(an, bn))
                    acc[i] += np.uint16(max(u, v))
            out = sps[k, delta]
            for i in range(w):
                den = max(sa[i] + sb[i + delta], one)
                val = np.float32(acc[i]) * post_scale / den + half
                out[i] = np.uint8(min(val, top))


@njit(cache=True, nogil=True, boundscheck=False)
def swap_stack(sps, sps_swapped):
    """Stack of the exchanged pair: ``d'_k'(i', j') = d_{K-1-k'}(j', i')`` (Section 3.2.2.1).

    With the symmetric scale factors of the stack, the distance of snapshot' column i' (current
    column) and current' column j' (snapshot column) at factor s_k' is the original distance at the
    reciprocal factor s_{K-1-k'}; in diagonal layout
    ``sps'[k', delta', i'] = sps[K-1-k', (-delta') mod w, (i' + delta') mod w]``.
    """
    n_planes = sps.shape[0]
    w = sps.shape[1]
    for kp in range(n_planes):
        k = n_planes - 1 - kp
        for dp in range(w):
            d = (w - dp) % w
            src = sps[k, d]
            dst = sps_swapped[kp, dp]
            for ip in range(w):
                j = ip + dp
                if j >= w:
                    j -= w
                dst[ip] = src[j]


@njit(cache=True, nogil=True, boundscheck=False)
def compass(sps, psi_cols, out):
    """Visual compass: ``out[p] = sum_i min_k sps[k, (-psi_cols[p]) mod w, i]`` (zero parallax)."""
    n_planes = sps.shape[0]
    w = sps.shape[1]
    col_min = np.empty(w, np.uint8)
    for p in range(psi_cols.shape[0]):
        delta = (w - psi_cols[p] % w) % w
        col_min[:] = UINT8_MAX
        for k in range(n_planes):
            row = sps[k, delta]
            for i in range(w):
                v = row[i]
                if v < col_min[i]:
                    col_min[i] = v
        total = 0
        for i in range(w):
            total += int(col_min[i])
        out[p] = total


@njit(cache=True, nogil=True, boundscheck=False)
def search_96(shuf, t_start, t_len, t_y, t_k, psi_cols, alpha_start, n_a, n_alpha, out):
    """Match values ``out[p, a]`` for hypotheses (psi column ``psi_cols[p]``, alpha index
    ``alpha_start + a`` modulo n_alpha), ``a < n_a <= 96``.

    ``match = sum_x min_{(y, k) in T[x]} shuf[k, (y - j_psi) mod w, x mod step, x // step + a]``,
    i.e. the sum over snapshot columns ``i = x + j_alpha`` of the best distance to current column
    ``i + y - j_psi``. Minima in uint8 over a fixed number of lanes (so LLVM emits whole AVX2
    vectors), sums in int32.
    """
    w = shuf.shape[1]
    step = shuf.shape[2]
    row_len = np.uint64(shuf.shape[3])
    flat = shuf.ravel()
    best = np.empty(96, np.uint8)
    acc = np.empty(96, np.int32)
    for p in range(psi_cols.shape[0]):
        j_psi = psi_cols[p] % w
        acc[:] = 0
        for x in range(w):
            length = t_len[x]
            if length == 0:
                continue
            res = x % step
            q0 = (x // step + alpha_start) % n_alpha
            best[:] = UINT8_MAX
            for e in range(t_start[x], t_start[x] + length):
                delta = t_y[e] - j_psi
                if delta < 0:
                    delta += w
                if delta < 0:
                    delta += w
                base = np.uint64((t_k[e] * w + delta) * step + res) * row_len + np.uint64(q0)
                for a in range(96):
                    best[a] = min(best[a], flat[base + np.uint64(a)])
            for a in range(96):
                acc[a] += best[a]
        for a in range(n_a):
            out[p, a] = acc[a]


@njit(cache=True, nogil=True, boundscheck=False)
def search_48(shuf, t_start, t_len, t_y, t_k, psi_cols, alpha_start, n_a, n_alpha, out):
    """Match values ``out[p, a]`` for hypotheses (psi column ``psi_cols[p]``, alpha index
    ``alpha_start + a`` modulo n_alpha), ``a < n_a <= 48``.

    ``match = sum_x min_{(y, k) in T[x]} shuf[k, (y - j_psi) mod w, x mod step, x // step + a]``,
    i.e. the sum over snapshot columns ``i = x + j_alpha`` of the best distance to current column
    ``i + y - j_psi``. Minima in uint8 over a fixed number of lanes (so LLVM emits whole AVX2
    vectors), sums in int32.
    """
    w = shuf.shape[1]
    step = shuf.shape[2]
    row_len = np.uint64(shuf.shape[3])
    flat = shuf.ravel()
    best = np.empty(48, np.uint8)
    acc = np.empty(48, np.int32)
    for p in range(psi_cols.shape[0]):
        j_psi = psi_cols[p] % w
        acc[:] = 0
        for x in range(w):
            length = t_len[x]
            if length == 0:
                continue
            res = x % step
            q0 = (x // step + alpha_start) % n_alpha
            best[:] = UINT8_MAX
            for e in range(t_start[x], t_start[x] + length):
                delta = t_y[e] - j_psi
                if delta < 0:
                    delta += w
                if delta < 0:
                    delta += w
                base = np.uint64((t_k[e] * w + delta) * step + res) * row_len + np.uint64(q0)
                for a in range(48):
                    best[a] = min(best[a], flat[base + np.uint64(a)])
            for a in range(48):
                acc[a] += best[a]
        for a in range(n_a):
            out[p, a] = acc[a]


@njit(cache=True, nogil=True, boundscheck=False)
def match_at(sps, t_start, t_len, t_y, t_k, j_alpha, j_psi):
    """Match value of one hypothesis at full column resolution (fine search), int32."""
    w = sps.shape[1]
    total = 0
    for i in range(w):
        x = (i - j_alpha) % w
        length = t_len[x]
        if length == 0:
            continue
        best = UINT8_MAX
        for e in range(t_start[x], t_start[x] + length):
            delta = (t_y[e] - j_psi) % w
            v = sps[t_k[e], delta, i]
            if v < best:
                best = v
        total += int(best)
    return total
