"""Numba shading kernel of the renderer (private; see :mod:`floorbot.camera.render`).

One loop over the rays' first hits: world-anchored texture lookup with mip selection by the
pixel footprint (bilinear within the level), emission, and irradiance from every light of the
set (Lambertian or isotropic lobe, cosine term, inverse-square falloff with softening, visibility
from the precomputed grid or from exact shadow rays, blurred-visibility indirect term).
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

_INV_PI = 1.0 / math.pi
_INV_255 = 1.0 / 255.0


@numba.njit(cache=True, fastmath=True)
def _texel(
    texels: NDArray[np.float32],
    level_start: NDArray[np.int32],
    level_count: NDArray[np.int32],
    level_offset: NDArray[np.int64],
    level_h: NDArray[np.int32],
    level_w: NDArray[np.int32],
    level_inv: NDArray[np.float32],
    tex: int,
    s: float,
    t: float,
    footprint: float,
) -> float:
    if tex < 0:
        return 1.0
    base = level_start[tex]
    x = footprint * level_inv[base]
    lev = 0
    top = level_count[tex] - 1
    while x >= 2.0 and lev < top:
        x *= 0.5
        lev += 1
    li = base + lev
    inv = level_inv[li]
    h = level_h[li]
    w = level_w[li]
    fs = s * inv - 0.5
    ft = t * inv - 0.5
    c0f = math.floor(fs)
    r0f = math.floor(ft)
    ws = fs - c0f
    wt = ft - r0f
    c0 = int(c0f - w * math.floor(c0f / w))
    r0 = int(r0f - h * math.floor(r0f / h))
    if c0 >= w:
        c0 -= w
    if r0 >= h:
        r0 -= h
    c1 = c0 + 1 if c0 + 1 < w else 0
    r1 = r0 + 1 if r0 + 1 < h else 0
    off = level_offset[li]
    a = texels[off + r0 * w + c0]
    b = texels[off + r0 * w + c1]
    c = texels[off + r1 * w + c0]
    d = texels[off + r1 * w + c1]
    return (a * (1.0 - ws) + b * ws) * (1.0 - wt) + (c * (1.0 - ws) + d * ws) * wt


@numba.njit(cache=True, fastmath=True)
def shade(
    origin: NDArray[np.float64],
    dirs: NDArray[np.float32],
    prim: NDArray[np.int32],
    dist: NDArray[np.float32],
    pix_angle: NDArray[np.float32],
    face_mat: NDArray[np.int32],
    face_n: NDArray[np.float32],
    face_sa: NDArray[np.float32],
    face_ta: NDArray[np.float32],
    face_so: NDArray[np.float32],
    face_to: NDArray[np.float32],
    mat_albedo: NDArray[np.float32],
    mat_tex_a: NDArray[np.int32],
    mat_tex_e: NDArray[np.int32],
    mat_emit: NDArray[np.float32],
    texels: NDArray[np.float32],
    level_start: NDArray[np.int32],
    level_count: NDArray[np.int32],
    level_offset: NDArray[np.int64],
    level_h: NDArray[np.int32],
    level_w: NDArray[np.int32],
    level_inv: NDArray[np.float32],
    l_pos: NDArray[np.float32],
    l_int: NDArray[np.float32],
    l_axis: NDArray[np.float32],
    l_lobe: NDArray[np.int32],
    l_soft2: NDArray[np.float32],
    l_ipos: NDArray[np.float32],
    l_side: NDArray[np.float32],
    l_up: NDArray[np.float32],
    grid: NDArray[np.uint8],
    gx0: float,
    gy0: float,
    gcell: float,
    gheights: NDArray[np.float32],
    vis_exact: NDArray[np.float32],
    use_exact: bool,
    normal_offset: float,
    k_indirect: float,
    r_ind2: float,
    ambient: float,
    out: NDArray[np.float32],
) -> None:
    """Radiance of every ray into ``out`` (N,); misses get 0."""
    n_rays = dirs.shape[0]
    n_l = l_pos.shape[0]
    nz = grid.shape[1]
    ny = grid.shape[2]
    nx = grid.shape[3]
    for j in range(n_rays):
        f = prim[j]
        if f < 0:
            out[j] = 0.0
            continue
        t = np.float64(dist[j])  # hit point in float64: grid cell choices are exact
        dx = dirs[j, 0]
        dy = dirs[j, 1]
        dz = dirs[j, 2]
        px = origin[0] + t * dx
        py = origin[1] + t * dy
        pz = origin[2] + t * dz
        nxf = face_n[f, 0]
        nyf = face_n[f, 1]
        nzf = face_n[f, 2]
        cosv = nxf * dx + nyf * dy + nzf * dz
        if cosv > 0.0:
            nxf = -nxf
            nyf = -nyf
            nzf = -nzf
        else:
            cosv = -cosv
        m = face_mat[f]
        s = px * face_sa[f, 0] + py * face_sa[f, 1] + pz * face_sa[f, 2] + face_so[f]
        tt = px * face_ta[f, 0] + py * face_ta[f, 1] + pz * face_ta[f, 2] + face_to[f]
        fp = t * pix_angle[j] / math.sqrt(max(cosv, 0.05))
        # albedo texture, written out here: numba does not inline a helper taking the atlas
        # arrays, and the call (with reference counting of seven arrays) would cost more than
        # the lookup itself
        albedo = mat_albedo[m]
        tex = mat_tex_a[m]
        if tex >= 0:
            base = level_start[tex]
            x = fp * level_inv[base]
            lev = 0
            top = level_count[tex] - 1
            while x >= 2.0 and lev < top:
                x *= 0.5
                lev += 1
            li_t = base + lev
            inv = level_inv[li_t]
            th = level_h[li_t]
            tw = level_w[li_t]
            fs = s * inv - 0.5
            ft = tt * inv - 0.5
            c0f = math.floor(fs)
            r0f = math.floor(ft)
            ws = fs - c0f
            wt = ft - r0f
            c0 = int(c0f - tw * math.floor(c0f / tw))
            r0 = int(r0f - th * math.floor(r0f / th))
            if c0 >= tw:
                c0 -= tw
            if r0 >= th:
                r0 -= th
            c1 = c0 + 1 if c0 + 1 < tw else 0
            r1 = r0 + 1 if r0 + 1 < th else 0
            off = level_offset[li_t]
            ta = texels[off + r0 * tw + c0]
            tb = texels[off + r0 * tw + c1]
            tc = texels[off + r1 * tw + c0]
            td = texels[off + r1 * tw + c1]
            albedo *= (ta * (1.0 - ws) + tb * ws) * (1.0 - wt) + (tc * (1.0 - ws) + td * ws) * wt
        emit = 0.0
        if mat_emit[m] > 0.0:
            emit = mat_emit[m] * _texel(
                texels,
                level_start,
                level_count,
                level_offset,
                level_h,
                level_w,
                level_inv,
                mat_tex_e[m],
                s,
                tt,
                fp,
            )
        irr = ambient
        # grid coordinates of the point moved off the surface
        qx = (px + normal_offset * nxf - gx0) / gcell
        qy = (py + normal_offset * nyf - gy0) / gcell
        qz = pz + normal_offset * nzf
        i0 = math.floor(qx)
        j0 = math.floor(qy)
        inside = i0 >= 0 and j0 >= 0 and i0 < nx - 1 and j0 < ny - 1
        wx = qx - i0
        wy = qy - j0
        k0 = 0
        while k0 < nz - 2 and qz > gheights[k0 + 1]:
            k0 += 1
        wz = (qz - gheights[k0]) / (gheights[k0 + 1] - gheights[k0])
        wz = min(max(wz, 0.0), 1.0)
        kn = k0 if wz < 0.5 else k0 + 1
        jn = j0 if wy < 0.5 else j0 + 1
        i_n = i0 if wx < 0.5 else i0 + 1
        for li in range(n_l):
            # the blurred visibility is zero where no light of this lamp or window can arrive
            # (farther than the blur's reach from any cell it sees directly): skip it
            visb_q = grid[li, kn, jn, i_n, 1] if inside else 0
            if visb_q == 0:
                continue
            visb = visb_q * _INV_255
            lx = l_pos[li, 0] - px
            ly = l_pos[li, 1] - py
            lz = l_pos[li, 2] - pz
            r2 = lx * lx + ly * ly + lz * lz
            inv_r = 1.0 / math.sqrt(max(r2, 1e-12))
            lx *= inv_r
            ly *= inv_r
            lz *= inv_r
            lobe = 1.0
            if l_lobe[li] == 1:
                c_ax = -(l_axis[li, 0] * lx + l_axis[li, 1] * ly + l_axis[li, 2] * lz)
                lobe = l_side[li] + (1.0 - l_side[li]) * max(c_ax, 0.0) if c_ax > 0.0 else 0.0
                if lz < 0.0:  # the point lies above the light (daylight travels downward)
                    lobe *= l_up[li]
            cos_s = nxf * lx + nyf * ly + nzf * lz
            # indirect: blurred visibility (nearest cell), from the light's bounce centroid
            bx = l_ipos[li, 0] - px
            by = l_ipos[li, 1] - py
            bz = l_ipos[li, 2] - pz
            e = k_indirect * l_int[li] * visb / (bx * bx + by * by + bz * bz + r_ind2)
            if cos_s > 0.0 and lobe > 0.0:
                vis = 0.0
                if use_exact:
                    vis = vis_exact[j, li]
                elif inside:
                    v000 = grid[li, k0, j0, i0, 0] * (1 - wx) + grid[li, k0, j0, i0 + 1, 0] * wx
                    v010 = (
                        grid[li, k0, j0 + 1, i0, 0] * (1 - wx)
                        + grid[li, k0, j0 + 1, i0 + 1, 0] * wx
                    )
                    v100 = (
                        grid[li, k0 + 1, j0, i0, 0] * (1 - wx)
                        + grid[li, k0 + 1, j0, i0 + 1, 0] * wx
                    )
                    v110 = (
                        grid[li, k0 + 1, j0 + 1, i0, 0] * (1 - wx)
                        + grid[li, k0 + 1, j0 + 1, i0 + 1, 0] * wx
                    )
                    vis = (
                        (v000 * (1 - wy) + v010 * wy) * (1 - wz)
                        + (v100 * (1 - wy) + v110 * wy) * wz
                    ) * _INV_255
                if vis > 0.0:
                    e += l_int[li] * lobe * cos_s * vis / (r2 + l_soft2[li])
            irr += e
        out[j] = emit + albedo * irr * _INV_PI


@numba.njit(cache=True, fastmath=True)
def rotate_rays(rays: NDArray[np.float64], rotation: NDArray[np.float64]) -> NDArray[np.float64]:
    """``rays @ rotation.T`` for (N, 3) rays, single-threaded (no BLAS thread pool)."""
    n = rays.shape[0]
    out = np.empty((n, 3))
    for i in range(n):
        x, y, z = rays[i, 0], rays[i, 1], rays[i, 2]
        for k in range(3):
            out[i, k] = rotation[k, 0] * x + rotation[k, 1] * y + rotation[k, 2] * z
    return out
