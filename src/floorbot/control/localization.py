"""The robot's pose estimate: a particle filter with map nodes as landmarks (Section 2.5.2).

Following Möller et al. [104] (Robotics and Autonomous Systems 61(12), 2013), as summarised in
Section 2.5.2 of the dissertation:

* **Prediction**, every main-loop cycle: each particle is moved by the cycle's wheel travel
  (:mod:`floorbot.control.odometry`, the differential-drive model) with its own noise.
* **Correction** against map nodes: a node stores the particle cloud the robot had when it was
  created. For a measured relative pose (bearing α̂ and orientation ψ̂ of the current view with
  respect to the node's view, no distance: :class:`floorbot.vision.RelativePose`) every current
  particle ``x_i`` is compared with every stored particle ``s_j``: the relative pose
  ``(α_ij, ψ_ij)`` of ``x_i`` seen from ``s_j`` is compared with ``(α̂, ψ̂)``, giving a pair
  likelihood; a particle's weight is the mean over the stored particles (the Monte Carlo
  marginal over the node's own pose uncertainty). The weights of several nodes (in different
  directions, chosen by the active automaton) multiply; the cloud is then resampled.
* **Pose estimate**: the particle mean (circular mean for the heading).

Only the structure above is given by the dissertation; the values and the robust parts below are
our design (the parameters' docstrings say so field by field, ``docs/control.md`` gives the
reasons):

* the likelihood of each angle is a mixture of a von Mises core and a uniform outlier floor
  (heavy-tailed: a wild estimate costs a particle at most the factor ``1 / ε``, so one outlier
  cannot empty the cloud), and the bearing core fades into the uniform floor as the two positions
  approach each other (the bearing is undefined at zero distance);
* an observation that disagrees with the filter's own prediction by more than a gate (wider for
  bearings when the node is close relative to the cloud's spread) is rejected as a whole, before
  weighting;
* after resampling (low-variance, Thrun et al. [145], Table 4.4) the particles are roughened by a
  small Gaussian jitter so that repeated corrections while standing still do not collapse the
  cloud to one particle.

The P × S comparison runs in a compiled kernel (:func:`pair_log_likelihoods`); a vectorised
numpy reference (:func:`pair_log_likelihoods_reference`) checks it in the tests.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, fields

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray
from scipy.special import i0e

from floorbot.control.odometry import MotionIncrement, apply_motion
from floorbot.errors import InputError
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.vision.minwarp import RelativePose

__all__ = [
    "CorrectionReport",
    "LocalizationParams",
    "NodeObservation",
    "ParticleFilter",
    "PoseSpread",
    "circular_mean",
    "pair_log_likelihoods",
    "pair_log_likelihoods_reference",
]

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class LocalizationParams:
    """Particle-filter settings (Section 2.5.2; Möller et al. [104]).

    The dissertation gives the scheme but none of its numbers; the stored text of [104] available
    to us is its abstract, so every value here is our choice, documented in ``docs/control.md``.

    Attributes
    ----------
    n_particles : int
        Particles in the cloud (our choice: 100. The correction compares P × S pairs, so its cost
        grows with the square: 0.23 / 0.94 / 2.2 ms per observation at P = S = 100 / 200 / 300
        (``python -m floorbot.bench.localization``), while the synthetic meander of the tests
        tracked equally well with all three.
    wheel_noise_fraction : float
        Standard deviation of each wheel's per-cycle travel noise, relative to the travel (our
        choice 0.05: five times the simulator's random encoder error, to cover slip and the
        systematic errors that per-cycle noise alone underestimates).
    wheel_noise_floor_m : float
        Additional constant per-wheel noise while the robot moves (our choice 0.2 mm).
    initial_position_std_m, initial_heading_std_rad : float
        Spread of the initial cloud around the start pose (our choice 0: the start pose defines
        the map frame).
    bearing_std_rad : float
        Width of the bearing likelihood's core, ``κ_α = 1 / σ²`` (our choice 5°: Table 3.1's
        min-warping bearing median 1.73° with p95 8.20°, widened for the in-loop errors in
        apartments, median ≈ 3°).
    orientation_std_rad : float
        Width of the orientation core (our choice 2°: Table 3.1's median 0.54°, p95 3.52°).
    bearing_outlier_weight, orientation_outlier_weight : float
        Weight ε of the uniform outlier component of each angle's likelihood (our choice 0.1
        each: Table 3.1's means, 3.02° and 1.89°, far above the medians, imply a few percent of
        wild estimates; in apartments the p95 reached 19°–96°).
    bearing_min_distance_m : float
        d₀: the bearing core is weighted by ``d² / (d² + d₀²)`` for a pair of particles at
        distance ``d`` (our choice 5 cm: below it a position error of a centimetre turns the
        bearing by more than 10°).
    gate_bearing_rad, gate_orientation_rad : float
        An observation is rejected when its bearing differs from the one predicted by the
        filter's pose estimate and the node's pose by more than ``gate_bearing_rad +
        atan(gate_spread_factor · spread / distance)``, or its orientation by more than
        ``gate_orientation_rad`` (our choice 30° and 15°: several times the cores, well inside
        the ±45° of min-warping's restricted search).
    gate_spread_factor : float
        How many position spreads of the cloud widen the bearing gate (our choice 3).
    roughening_position_m, roughening_heading_rad : float
        Standard deviation of the jitter added to every particle after resampling (our choice
        2 mm and 0.1°).
    """

    n_particles: int = 100
    wheel_noise_fraction: float = 0.05
    wheel_noise_floor_m: float = 2e-4
    initial_position_std_m: float = 0.0
    initial_heading_std_rad: float = 0.0
    bearing_std_rad: float = math.radians(5.0)
    orientation_std_rad: float = math.radians(2.0)
    bearing_outlier_weight: float = 0.1
    orientation_outlier_weight: float = 0.1
    bearing_min_distance_m: float = 0.05
    gate_bearing_rad: float = math.radians(30.0)
    gate_orientation_rad: float = math.radians(15.0)
    gate_spread_factor: float = 3.0
    roughening_position_m: float = 0.002
    roughening_heading_rad: float = math.radians(0.1)

    def __post_init__(self) -> None:
        src = "LocalizationParams"
        for f in fields(self):
            v = getattr(self, f.name)
            if not math.isfinite(v):
                raise InputError(src, f"must be finite, got {v!r}", field=f.name)
        if not isinstance(self.n_particles, int) or self.n_particles < 1:
            raise InputError(src, f"must be an int >= 1, got {self.n_particles!r}", "n_particles")
        for name in (
            "wheel_noise_fraction",
            "wheel_noise_floor_m",
            "initial_position_std_m",
            "initial_heading_std_rad",
            "gate_spread_factor",
            "roughening_position_m",
            "roughening_heading_rad",
        ):
            if getattr(self, name) < 0.0:
                raise InputError(src, f"must be >= 0, got {getattr(self, name)!r}", field=name)
        if not self.bearing_min_distance_m > 0.0:
            raise InputError(src, "must be > 0", field="bearing_min_distance_m")
        for name in ("bearing_std_rad", "orientation_std_rad"):
            if not 0.0 < getattr(self, name) < math.pi:
                raise InputError(src, "must be in (0, pi)", field=name)
        for name in ("bearing_outlier_weight", "orientation_outlier_weight"):
            if not 0.0 < getattr(self, name) <= 1.0:
                raise InputError(src, "must be in (0, 1]", field=name)
        for name in ("gate_bearing_rad", "gate_orientation_rad"):
            if not 0.0 < getattr(self, name) <= math.pi:
                raise InputError(src, "must be in (0, pi]", field=name)

    @property
    def bearing_kappa(self) -> float:
        """Concentration of the bearing core, ``1 / σ_α²``."""
        return 1.0 / self.bearing_std_rad**2

    @property
    def orientation_kappa(self) -> float:
        """Concentration of the orientation core, ``1 / σ_ψ²``."""
        return 1.0 / self.orientation_std_rad**2


@dataclass(frozen=True, eq=False)
class NodeObservation:
    """One measured relative pose to a map node, with what the map stores about the node.

    Attributes
    ----------
    node_particles : (S, 3) float64
        The particle cloud ``(x, y, theta)`` stored at the node's creation.
    node_pose : Pose2D
        The node's estimated pose (the mean of its cloud); used for gating.
    measured : RelativePose
        Bearing and orientation of the current view relative to the node's view.
    """

    node_particles: NDArray[np.float64]
    node_pose: Pose2D
    measured: RelativePose

    def __post_init__(self) -> None:
        s = np.asarray(self.node_particles)
        if s.ndim != 2 or s.shape[1] != 3 or s.shape[0] < 1:
            raise InputError("NodeObservation", f"expected (S, 3), got {s.shape}", "node_particles")
        if not np.all(np.isfinite(s)):
            raise InputError("NodeObservation", "must be finite", field="node_particles")


@dataclass(frozen=True)
class PoseSpread:
    """How wide the cloud is.

    Attributes
    ----------
    position_m : float
        ``sqrt(var(x) + var(y))`` of the particle positions.
    heading_rad : float
        Circular standard deviation ``sqrt(-2 ln R)`` of the headings (R: mean resultant length).
    """

    position_m: float
    heading_rad: float


@dataclass(frozen=True)
class CorrectionReport:
    """What one correction did.

    Attributes
    ----------
    accepted : tuple of bool
        Per observation, whether it passed the gate and entered the weights.
    effective_sample_size : float
        ``1 / Σ w²`` of the normalised weights before resampling (``n_particles`` when nothing
        was accepted).
    resampled : bool
        Whether the cloud was resampled (some observation accepted).
    """

    accepted: tuple[bool, ...]
    effective_sample_size: float
    resampled: bool


@njit(cache=True)
def _pair_kernel(
    cur: NDArray[np.float64],
    stored: NDArray[np.float64],
    alpha_hat: float,
    psi_hat: float,
    kappa_a: float,
    norm_a: float,
    eps_a: float,
    kappa_p: float,
    norm_p: float,
    eps_p: float,
    d0_sq: float,
    out: NDArray[np.float64],
) -> None:
    n_cur, n_st = cur.shape[0], stored.shape[0]
    cs = np.empty(n_st)
    sn = np.empty(n_st)
    for j in range(n_st):
        cs[j] = math.cos(stored[j, 2])
        sn[j] = math.sin(stored[j, 2])
    ca, sa = math.cos(alpha_hat), math.sin(alpha_hat)
    uni = 1.0 / (2.0 * math.pi)
    core_a = (1.0 - eps_a) * norm_a
    core_p = (1.0 - eps_p) * norm_p
    floor_p = eps_p * uni
    for i in range(n_cur):
        xi, yi = cur[i, 0], cur[i, 1]
        # cos(psi_hat - (theta_i - theta_j)) = cos(u + theta_j), u = psi_hat - theta_i
        cu, su = math.cos(psi_hat - cur[i, 2]), math.sin(psi_hat - cur[i, 2])
        acc = 0.0
        for j in range(n_st):
            dx, dy = xi - stored[j, 0], yi - stored[j, 1]
            lx = cs[j] * dx + sn[j] * dy
            ly = -sn[j] * dx + cs[j] * dy
            d_sq = lx * lx + ly * ly
            # at d = 0 (lx = ly = 0) cos_ea is 0 and g is 0: the bearing term is uniform
            cos_ea = (ca * lx + sa * ly) / math.sqrt(d_sq + 1e-300)
            g = d_sq / (d_sq + d0_sq)
            la = g * core_a * math.exp(kappa_a * (cos_ea - 1.0)) + (1.0 - (1.0 - eps_a) * g) * uni
            cos_ep = cu * cs[j] - su * sn[j]
            lp = core_p * math.exp(kappa_p * (cos_ep - 1.0)) + floor_p
            acc += la * lp
        out[i] = math.log(acc / n_st)


def _von_mises_norm(kappa: float) -> float:
    """``1 / (2 π I0(κ) e^{-κ})``: the von Mises density is ``norm · exp(κ (cos e - 1))``."""
    return 1.0 / (_TWO_PI * float(i0e(kappa)))


def pair_log_likelihoods(
    particles: ArrayLike,
    node_particles: ArrayLike,
    measured: RelativePose,
    params: LocalizationParams,
) -> NDArray[np.float64]:
    """Log-likelihood of each current particle given one observation (compiled kernel).

    ``log( (1/S) Σ_j L_α(i, j) L_ψ(i, j) )`` with, for the relative pose ``(α_ij, ψ_ij)`` of
    particle ``x_i`` seen from stored particle ``s_j`` at distance ``d_ij``,

    * ``L_α = g (1 - ε_α) vM(α̂ - α_ij; κ_α) + (1 - g (1 - ε_α)) / 2π``, ``g = d² / (d² + d₀²)``;
    * ``L_ψ = (1 - ε_ψ) vM(ψ̂ - ψ_ij; κ_ψ) + ε_ψ / 2π``;

    where ``vM(e; κ)`` is the von Mises density. Both are proper densities on the circle.

    Parameters
    ----------
    particles : (P, 3) float64
        Current particles ``(x, y, theta)``.
    node_particles : (S, 3) float64
        The node's stored particles.
    measured : RelativePose
        The measured (α̂, ψ̂).
    params : LocalizationParams

    Returns
    -------
    (P,) float64
    """
    cur = np.ascontiguousarray(particles, dtype=np.float64)
    st = np.ascontiguousarray(node_particles, dtype=np.float64)
    out = np.empty(cur.shape[0])
    p = params
    _pair_kernel(
        cur,
        st,
        float(measured.bearing_rad),
        float(measured.orientation_rad),
        p.bearing_kappa,
        _von_mises_norm(p.bearing_kappa),
        p.bearing_outlier_weight,
        p.orientation_kappa,
        _von_mises_norm(p.orientation_kappa),
        p.orientation_outlier_weight,
        p.bearing_min_distance_m**2,
        out,
    )
    return out


def pair_log_likelihoods_reference(
    particles: ArrayLike,
    node_particles: ArrayLike,
    measured: RelativePose,
    params: LocalizationParams,
) -> NDArray[np.float64]:
    """The same as :func:`pair_log_likelihoods`, in plain vectorised numpy (P × S arrays)."""
    cur = np.asarray(particles, dtype=np.float64)
    st = np.asarray(node_particles, dtype=np.float64)
    p = params
    dx = cur[:, None, 0] - st[None, :, 0]
    dy = cur[:, None, 1] - st[None, :, 1]
    c, s = np.cos(st[None, :, 2]), np.sin(st[None, :, 2])
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    d_sq = lx**2 + ly**2
    alpha = np.arctan2(ly, lx)
    psi = cur[:, None, 2] - st[None, :, 2]
    g = d_sq / (d_sq + p.bearing_min_distance_m**2)
    ea = np.cos(measured.bearing_rad - alpha)
    ep = np.cos(measured.orientation_rad - psi)
    vm_a = _von_mises_norm(p.bearing_kappa) * np.exp(p.bearing_kappa * (ea - 1.0))
    vm_p = _von_mises_norm(p.orientation_kappa) * np.exp(p.orientation_kappa * (ep - 1.0))
    eps_a, eps_p = p.bearing_outlier_weight, p.orientation_outlier_weight
    la = g * (1.0 - eps_a) * vm_a + (1.0 - g * (1.0 - eps_a)) / _TWO_PI
    lp = (1.0 - eps_p) * vm_p + eps_p / _TWO_PI
    return np.asarray(np.log(np.mean(la * lp, axis=1)), dtype=np.float64)


def _check_pose_array(name: str, a: ArrayLike) -> NDArray[np.float64]:
    arr = np.asarray(a, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise InputError(name, f"expected shape (N, 3), got {arr.shape}")
    return arr


def circular_mean(angles_rad: ArrayLike) -> float:
    """``atan2(mean sin, mean cos)`` of angles (radians), wrapped."""
    a = np.asarray(angles_rad, dtype=np.float64)
    return float(wrap_angle(math.atan2(float(np.mean(np.sin(a))), float(np.mean(np.cos(a))))))


class ParticleFilter:
    """The localization of Section 2.5.2.

    Parameters
    ----------
    params : LocalizationParams
    initial_pose : Pose2D
        Start pose (the map frame is defined by it).
    rng : numpy.random.Generator
        Every draw (prediction noise, resampling, roughening) comes from it: the same seed and the
        same inputs give the same particles.
    """

    def __init__(
        self, params: LocalizationParams, initial_pose: Pose2D, rng: np.random.Generator
    ) -> None:
        if not isinstance(rng, np.random.Generator):
            raise InputError("rng", f"expected a numpy.random.Generator, got {type(rng).__name__}")
        self.params = params
        self._rng = rng
        n = params.n_particles
        parts = np.tile(initial_pose.as_array(), (n, 1))
        if params.initial_position_std_m > 0.0:
            parts[:, :2] += rng.normal(0.0, params.initial_position_std_m, (n, 2))
        if params.initial_heading_std_rad > 0.0:
            parts[:, 2] += rng.normal(0.0, params.initial_heading_std_rad, n)
        parts[:, 2] = wrap_angle(parts[:, 2])
        self._particles = parts
        # pose and spread of the cloud, keyed by the identity of the particle array: every
        # change of the cloud assigns a new array (never an in-place update), so a cached value
        # is valid while the array it was computed from is the current one
        self._pose_of: tuple[NDArray[np.float64], Pose2D] | None = None
        self._spread_of: tuple[NDArray[np.float64], PoseSpread] | None = None

    # ------------------------------------------------------------------ state
    @property
    def particles(self) -> NDArray[np.float64]:
        """(P, 3) float64 copy of the cloud ``(x, y, theta)`` (what a new node stores)."""
        return self._particles.copy()

    @property
    def pose(self) -> Pose2D:
        """The pose estimate: mean position, circular mean heading (Section 2.5.2)."""
        p = self._particles
        if self._pose_of is not None and self._pose_of[0] is p:
            return self._pose_of[1]
        pose = Pose2D(float(np.mean(p[:, 0])), float(np.mean(p[:, 1])), circular_mean(p[:, 2]))
        self._pose_of = (p, pose)
        return pose

    @property
    def spread(self) -> PoseSpread:
        """Position and heading spread of the cloud."""
        p = self._particles
        if self._spread_of is not None and self._spread_of[0] is p:
            return self._spread_of[1]
        pos = math.sqrt(float(np.var(p[:, 0]) + np.var(p[:, 1])))
        r = math.hypot(float(np.mean(np.cos(p[:, 2]))), float(np.mean(np.sin(p[:, 2]))))
        heading = math.sqrt(-2.0 * math.log(min(1.0, max(r, 1e-300))))
        spread = PoseSpread(pos, heading)
        self._spread_of = (p, spread)
        return spread

    # ------------------------------------------------------------------ prediction
    def predict(self, motion: MotionIncrement) -> None:
        """Move every particle by the cycle's wheel travel with per-particle noise.

        Each wheel's travel gets Gaussian noise of standard deviation ``wheel_noise_fraction
        |d| + wheel_noise_floor_m`` (the floor only while that wheel moves), independently per
        particle and wheel; a robot standing still predicts no motion.
        """
        p = self.params
        n = self._particles.shape[0]
        noise = self._rng.standard_normal((n, 2))
        dl, dr = motion.left_m, motion.right_m
        sl = p.wheel_noise_fraction * abs(dl) + (p.wheel_noise_floor_m if dl != 0.0 else 0.0)
        sr = p.wheel_noise_fraction * abs(dr) + (p.wheel_noise_floor_m if dr != 0.0 else 0.0)
        self._particles = apply_motion(
            self._particles, dl + sl * noise[:, 0], dr + sr * noise[:, 1], motion.wheel_track_m
        )

    # ------------------------------------------------------------------ correction
    def gate(self, observation: NodeObservation) -> bool:
        """Whether an observation agrees with the filter's prediction well enough to be used.

        The prediction is :meth:`RelativePose.from_poses` of the node's estimated pose and the
        filter's pose estimate. The orientation must agree within ``gate_orientation_rad``; the
        bearing (only when the predicted distance exceeds ``bearing_min_distance_m``) within
        ``gate_bearing_rad + atan(gate_spread_factor · spread / distance)``.
        """
        p = self.params
        pose = self.pose
        pred = RelativePose.from_poses(observation.node_pose, pose)
        m = observation.measured
        if (
            abs(float(wrap_angle(m.orientation_rad - pred.orientation_rad)))
            > p.gate_orientation_rad
        ):
            return False
        dist = math.hypot(pose.x - observation.node_pose.x, pose.y - observation.node_pose.y)
        if dist <= p.bearing_min_distance_m:
            return True
        widen = math.atan2(p.gate_spread_factor * self.spread.position_m, dist)
        return (
            abs(float(wrap_angle(m.bearing_rad - pred.bearing_rad))) <= p.gate_bearing_rad + widen
        )

    def correct(self, observations: Sequence[NodeObservation]) -> CorrectionReport:
        """Weight the particles by the observations that pass the gate, then resample.

        Parameters
        ----------
        observations : sequence of NodeObservation
            Measured relative poses to map nodes (several, in different directions: the distance
            is not measured, Section 2.5.2).

        Returns
        -------
        CorrectionReport
        """
        accepted = tuple(self.gate(o) for o in observations)
        n = self._particles.shape[0]
        if not any(accepted):
            return CorrectionReport(accepted, float(n), False)
        log_w = np.zeros(n)
        for obs, ok in zip(observations, accepted, strict=True):
            if ok:
                log_w += pair_log_likelihoods(
                    self._particles, obs.node_particles, obs.measured, self.params
                )
        w = np.exp(log_w - np.max(log_w))
        w /= np.sum(w)
        n_eff = float(1.0 / np.sum(w**2))
        self._resample(w)
        return CorrectionReport(accepted, n_eff, True)

    def _resample(self, weights: NDArray[np.float64]) -> None:
        """Low-variance resampling (Thrun et al. [145], Table 4.4), then roughening."""
        p = self.params
        n = self._particles.shape[0]
        positions = (self._rng.random() + np.arange(n)) / n
        cum = np.cumsum(weights)
        cum[-1] = 1.0
        idx = np.searchsorted(cum, positions, side="right")
        parts = self._particles[np.minimum(idx, n - 1)]
        jitter = self._rng.standard_normal((n, 3))
        parts[:, :2] += p.roughening_position_m * jitter[:, :2]
        parts[:, 2] = wrap_angle(parts[:, 2] + p.roughening_heading_rad * jitter[:, 2])
        self._particles = parts
