"""The simulator's sensor kernels (floorbot.sim.kernels): contact sensor and laser beams.

The kernels take their random draws as arrays, so these tests set the draws and check each
branch against the formulas of the kernels' docstrings (the segment-geometry kernels are tested
through :mod:`floorbot.sim.collision` in ``test_collision.py``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from floorbot.sim import kernels as K
from floorbot.sim.collision import build_index
from floorbot.sim.params import ContactParams, LaserParams

C = ContactParams()
RHO = C.ldr_radius_m
LDR_POS = RHO * np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])
GAINS = np.array([800.0, 760.0, 830.0, 810.0])
OFFSETS = np.array([120.0, 100.0, 140.0, 110.0])


def _cp(**change: float) -> np.ndarray:
    """The packed contact parameters (``C_*`` layout) of :class:`ContactParams`, changed."""
    v = {
        "C_MAXSHIFT": C.max_shift_m,
        "C_BIAS": C.bias_amplitude_rad,
        "C_DRAG": C.drag_coefficient,
        "C_SPOT": C.spot_width_m,
        "C_NOISE": 0.0,
        "C_ADC": C.adc_max_counts,
        "C_FALSE": 1.0,
        "C_VIBP": C.vibration_prob_per_cycle,
        "C_VIBS": C.vibration_shift_m,
        "C_VIBV": C.vibration_min_speed_mps,
        "C_VMAX": 0.3,
    }
    v.update(change)
    cp = np.zeros(K.CPARAM_SIZE)
    for name, value in v.items():
        cp[getattr(K, name)] = value
    return cp


def _contact(
    comp: float = 0.0,
    phi_world: float = 0.0,
    theta: float = 0.0,
    slip_mps: float = 0.0,
    cp: np.ndarray | None = None,
    rough: bool = False,
    v_fwd: float = 0.0,
    uni: tuple[float, float] = (0.9, 0.0),
    nrm: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    state = np.zeros(K.STATE_SIZE)
    state[K.S_TH], state[K.S_COMP], state[K.S_CANG] = theta, comp, phi_world
    state[K.S_VT], state[K.S_CONTACT] = slip_mps, 1.0 if comp > 0 else 0.0
    ldr, disp = np.zeros(4), np.zeros(2)
    K.contact_sensor(
        state,
        _cp() if cp is None else cp,
        LDR_POS,
        GAINS,
        OFFSETS,
        np.zeros(4) if nrm is None else nrm,
        np.asarray(uni, dtype=np.float64),
        rough,
        v_fwd,
        ldr,
        disp,
    )
    return ldr, disp


def _readings(disp: np.ndarray) -> np.ndarray:
    """The docstring's LDR model without noise."""
    d2 = ((LDR_POS - disp) ** 2).sum(axis=1)
    return OFFSETS + GAINS * np.exp(-d2 / (2 * C.spot_width_m**2))


def test_contact_sensor_at_rest_reads_the_resting_spot():
    ldr, disp = _contact()
    np.testing.assert_array_equal(disp, [0.0, 0.0])
    np.testing.assert_allclose(ldr, OFFSETS + GAINS * math.exp(-(RHO**2) / (2 * C.spot_width_m**2)))
    noisy, _ = _contact(cp=_cp(C_NOISE=2.0), nrm=np.array([1.0, -1.0, 0.5, 0.0]))
    np.testing.assert_allclose(noisy - ldr, [2.0, -2.0, 1.0, 0.0])


@pytest.mark.parametrize("phi_deg", [0.0, 30.0, 90.0, -135.0, 180.0])
def test_contact_shift_saturates_and_follows_the_biased_direction(phi_deg):
    """The cover moves ``max_shift tanh(c / max_shift)`` away from the obstacle, along the
    contact direction rotated by ``bias sin(2 phi)`` (robot frame: world angle - heading)."""
    theta = 0.4
    phi = math.radians(phi_deg)
    for comp in (0.0005, 0.003, 0.05):
        ldr, disp = _contact(comp=comp, phi_world=phi + theta, theta=theta)
        shift = C.max_shift_m * math.tanh(comp / C.max_shift_m)
        ang = phi + C.bias_amplitude_rad * math.sin(2 * phi)
        np.testing.assert_allclose(disp, [-shift * math.cos(ang), -shift * math.sin(ang)])
        np.testing.assert_allclose(ldr, _readings(disp))
    assert np.hypot(*disp) == pytest.approx(C.max_shift_m, rel=1e-6)  # saturated


def test_contact_drag_pushes_against_the_sliding_direction():
    phi = math.radians(20.0)
    shift = C.max_shift_m * math.tanh(1.0)
    ang = phi + C.bias_amplitude_rad * math.sin(2 * phi)
    for slip, drag in ((0.15, 0.5 * C.drag_coefficient), (0.6, C.drag_coefficient)):  # clipped
        _, disp = _contact(comp=C.max_shift_m, phi_world=phi, slip_mps=slip)
        expected = shift * np.array(
            [-math.cos(ang) + drag * math.sin(phi), -math.sin(ang) - drag * math.cos(phi)]
        )
        np.testing.assert_allclose(disp, expected)


def test_vibration_jolts_the_cover_forward_only_when_all_conditions_hold():
    fast = C.vibration_min_speed_mps + 0.05
    _, disp = _contact(rough=True, v_fwd=fast, uni=(0.01, 0.5))
    np.testing.assert_allclose(disp, [C.vibration_shift_m * 0.75, 0.0])
    for kw in (
        {"rough": False, "v_fwd": fast, "uni": (0.01, 0.5)},  # smooth floor
        {"rough": True, "v_fwd": 0.05, "uni": (0.01, 0.5)},  # too slow
        {"rough": True, "v_fwd": fast, "uni": (0.9, 0.5)},  # the draw says no
        {"rough": True, "v_fwd": fast, "uni": (0.01, 0.5), "cp": _cp(C_FALSE=0.0)},  # off
    ):
        _, disp = _contact(**kw)
        np.testing.assert_array_equal(disp, [0.0, 0.0], err_msg=str(kw))


def test_ldr_readings_are_clipped_to_the_adc():
    ldr, _ = _contact(cp=_cp(C_NOISE=1e4), nrm=np.array([1.0, -1.0, 0.0, 0.0]))
    assert ldr[0] == C.adc_max_counts and ldr[1] == 0.0
    assert 0.0 < ldr[2] < C.adc_max_counts


# ---------------------------------------------------------------------- laser beams
L = LaserParams()


def _lp(**change: float) -> np.ndarray:
    v = {
        "L_RANGE": L.max_range_m,
        "L_SIG0": L.sigma0_m,
        "L_SIGQ": L.sigma_quadratic_per_m,
        "L_MISS": L.miss_prob,
        "L_SPUR": L.spurious_prob,
        "L_MOUNT": L.mount_radius_m,
    }
    v.update(change)
    lp = np.zeros(K.LPARAM_SIZE)
    for name, value in v.items():
        lp[getattr(K, name)] = value
    return lp


def _beam(
    walls: list[tuple[float, float, float, float, int]],
    pose: tuple[float, float, float] = (0.0, 0.0, 0.0),
    uni: tuple[float, float, float] = (0.9, 0.9, 0.5),
    nrm: float = 0.0,
    lp: np.ndarray | None = None,
) -> np.ndarray:
    """One forward beam mounted at (mount_radius, 0): the points (robot frame) it reports
    (the beam origin, columns 2-3, is checked and dropped)."""
    segs = np.array([w[:4] for w in walls], dtype=np.float64)
    mats = np.array([w[4] for w in walls], dtype=np.int64)
    idx = build_index(segs, mats, (-3.0, -3.0, 3.0, 3.0), 0.5)
    out = np.zeros((8, 4))
    n = K.cast_beams(
        *pose,
        np.array([0], dtype=np.int64),
        np.array([[L.mount_radius_m, 0.0]]),
        np.array([0.0]),
        _lp() if lp is None else lp,
        np.array([nrm]),
        np.asarray(uni, dtype=np.float64),
        idx.segments,
        idx.material,
        idx.meta,
        idx.cell_start,
        idx.cell_items,
        out,
    )
    np.testing.assert_array_equal(out[:n, 2:], np.tile([L.mount_radius_m, 0.0], (n, 1)))
    return out[:n, :2].copy()


WALL_AT_08 = (0.8, -2.0, 0.8, 2.0, K.MAT_ORDINARY)


def test_beam_hits_the_wall_with_the_range_dependent_error():
    np.testing.assert_allclose(_beam([WALL_AT_08]), [[0.8, 0.0]])
    t = 0.8 - L.mount_radius_m
    sigma = L.sigma0_m + L.sigma_quadratic_per_m * t**2
    np.testing.assert_allclose(_beam([WALL_AT_08], nrm=2.0), [[0.8 + 2.0 * sigma, 0.0]])
    # the same wall seen from a robot facing north: the reading is in the robot frame
    north = (0.4, -0.8, 0.0, 0.8, K.MAT_ORDINARY)
    np.testing.assert_allclose(_beam([north], pose=(0.0, 0.0, math.pi / 2)), [[0.8, 0.0]])


def test_beam_materials_glass_passes_chrome_ends():
    glass = (0.5, -2.0, 0.5, 2.0, K.MAT_GLASS)
    np.testing.assert_allclose(_beam([glass, WALL_AT_08]), [[0.8, 0.0]])
    chrome = (0.5, -2.0, 0.5, 2.0, K.MAT_ABSORB)
    assert len(_beam([chrome, WALL_AT_08])) == 0


def test_beam_range_misses_and_spurious_points():
    assert len(_beam([(1.2, -2.0, 1.2, 2.0, K.MAT_ORDINARY)])) == 0  # beyond max_range
    assert len(_beam([WALL_AT_08], uni=(L.miss_prob / 2, 0.9, 0.5))) == 0  # a miss
    tmax = L.max_range_m - L.mount_radius_m  # along the forward beam from its mount
    spurious = _beam([WALL_AT_08], uni=(0.9, L.spurious_prob / 2, 0.25))
    np.testing.assert_allclose(spurious, [[L.mount_radius_m + 0.25 * tmax, 0.0]])
    # a reading pushed beyond the range by its noise is dropped
    near_edge = (0.99, -2.0, 0.99, 2.0, K.MAT_ORDINARY)
    assert len(_beam([near_edge], nrm=3.0)) == 0
    assert len(_beam([near_edge], nrm=-3.0)) == 1
